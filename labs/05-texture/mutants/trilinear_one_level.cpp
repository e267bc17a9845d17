// LAB05 mutant 'trilinear_one_level': trilinear reads only the nearest mip level, round(lambda), with no blend between floor(lambda) and floor(lambda) + 1: seams where the level changes
#include "../lab05.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab05 {
namespace {

Vec3 sample_trilinear(const TextureView& texture, Vec2 uv, float lambda, lab::SampleBilinearFunction bilinear) {
  if (!(lambda > 0.0f)) return bilinear(*texture.level0, uv, texture.wrap);
  const int last = texture.levels() - 1;
  if (lambda >= float(last)) return bilinear(texture.level(last), uv, texture.wrap);
  const int level = std::min(last, int(std::round(lambda)));  // the mistake: one level, no blend
  return bilinear(texture.level(level), uv, texture.wrap);
}

Table make() { return Table{nullptr, nullptr, nullptr, sample_trilinear}; }

}  // namespace
}  // namespace rlab::labs::lab05

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab05::Table, "mutant:trilinear_one_level",
                        "trilinear reads only the nearest mip level, round(lambda), with no blend between floor(lambda) and floor(lambda) + 1: seams where the level changes", rlab::labs::lab05::make);
