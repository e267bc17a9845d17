// LAB05 mutant 'no_half_texel': bilinear without the half-texel offset: x = u W instead of u W - 0.5, so the image shifts by half a texel
#include "../lab05.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab05 {
namespace {

Vec3 sample_bilinear(const ColorImage& texture, Vec2 uv, Wrap wrap) {
  const float x = uv.x * float(texture.width), y = uv.y * float(texture.height);  // the mistake: no - 0.5
  const float fx = std::floor(x), fy = std::floor(y);
  const float a = x - fx, b = y - fy;
  const int x0 = int(fx), y0 = int(fy);
  const int i0 = wrap_index(x0, texture.width, wrap), i1 = wrap_index(x0 + 1, texture.width, wrap);
  const int j0 = wrap_index(y0, texture.height, wrap), j1 = wrap_index(y0 + 1, texture.height, wrap);
  const Vec3 top = glm::mix(texture.at(i0, j0), texture.at(i1, j0), a);
  const Vec3 bottom = glm::mix(texture.at(i0, j1), texture.at(i1, j1), a);
  return glm::mix(top, bottom, b);
}

Table make() { return Table{nullptr, sample_bilinear, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab05

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab05::Table, "mutant:no_half_texel",
                        "bilinear without the half-texel offset: x = u W instead of u W - 0.5, so the image shifts by half a texel", rlab::labs::lab05::make);
