// LAB05 mutant 'nearest_round': nearest by rounding, round(u W), instead of floor(u W): the right half of every texel reads the next one
#include "../lab05.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab05 {
namespace {

Vec3 sample_nearest(const ColorImage& texture, Vec2 uv, Wrap wrap) {
  const int i = int(std::round(uv.x * float(texture.width)));  // the mistake: round, not floor
  const int j = int(std::round(uv.y * float(texture.height)));
  return texture.at(wrap_index(i, texture.width, wrap), wrap_index(j, texture.height, wrap));
}

Table make() { return Table{sample_nearest, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab05

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab05::Table, "mutant:nearest_round",
                        "nearest by rounding, round(u W), instead of floor(u W): the right half of every texel reads the next one", rlab::labs::lab05::make);
