// LAB05 mutant 'wrap_ignored': the wrap mode ignored: every texture repeats, so clamped textures blend in the texels of the opposite border
#include "../lab05.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab05 {
namespace {

Vec3 sample_nearest(const ColorImage& texture, Vec2 uv, Wrap) {
  const int i = int(std::floor(uv.x * float(texture.width)));
  const int j = int(std::floor(uv.y * float(texture.height)));
  // the mistake: Wrap::repeat whatever the texture asks for
  return texture.at(wrap_index(i, texture.width, Wrap::repeat), wrap_index(j, texture.height, Wrap::repeat));
}

Vec3 sample_bilinear(const ColorImage& texture, Vec2 uv, Wrap) {
  const Wrap wrap = Wrap::repeat;  // the mistake
  const float x = uv.x * float(texture.width) - 0.5f, y = uv.y * float(texture.height) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float a = x - fx, b = y - fy;
  const int x0 = int(fx), y0 = int(fy);
  const int i0 = wrap_index(x0, texture.width, wrap), i1 = wrap_index(x0 + 1, texture.width, wrap);
  const int j0 = wrap_index(y0, texture.height, wrap), j1 = wrap_index(y0 + 1, texture.height, wrap);
  const Vec3 top = glm::mix(texture.at(i0, j0), texture.at(i1, j0), a);
  const Vec3 bottom = glm::mix(texture.at(i0, j1), texture.at(i1, j1), a);
  return glm::mix(top, bottom, b);
}

Table make() { return Table{sample_nearest, sample_bilinear, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab05

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab05::Table, "mutant:wrap_ignored",
                        "the wrap mode ignored: every texture repeats, so clamped textures blend in the texels of the opposite border", rlab::labs::lab05::make);
