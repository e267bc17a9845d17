// LAB05 mutant 'truncate_toward_zero': int() instead of floor in nearest and bilinear: truncation toward zero reads the wrong texel left of u = 0 (repeat) and weights below 0
#include "../lab05.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab05 {
namespace {

Vec3 sample_nearest(const ColorImage& texture, Vec2 uv, Wrap wrap) {
  const int i = int(uv.x * float(texture.width));  // the mistake: int() truncates -0.4 to 0
  const int j = int(uv.y * float(texture.height));
  return texture.at(wrap_index(i, texture.width, wrap), wrap_index(j, texture.height, wrap));
}

Vec3 sample_bilinear(const ColorImage& texture, Vec2 uv, Wrap wrap) {
  const float x = uv.x * float(texture.width) - 0.5f, y = uv.y * float(texture.height) - 0.5f;
  const int x0 = int(x), y0 = int(y);  // the mistake: int(-0.5) = 0, not -1
  const float a = x - float(x0), b = y - float(y0);
  const int i0 = wrap_index(x0, texture.width, wrap), i1 = wrap_index(x0 + 1, texture.width, wrap);
  const int j0 = wrap_index(y0, texture.height, wrap), j1 = wrap_index(y0 + 1, texture.height, wrap);
  const Vec3 top = glm::mix(texture.at(i0, j0), texture.at(i1, j0), a);
  const Vec3 bottom = glm::mix(texture.at(i0, j1), texture.at(i1, j1), a);
  return glm::mix(top, bottom, b);
}

Table make() { return Table{sample_nearest, sample_bilinear, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab05

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab05::Table, "mutant:truncate_toward_zero",
                        "int() instead of floor in nearest and bilinear: truncation toward zero reads the wrong texel left of u = 0 (repeat) and weights below 0", rlab::labs::lab05::make);
