// LAB14 mutant 'v_wrapped': bilinear wraps v like u: the top row is blended with the bottom row, the other pole
#include "../lab14.h"

#include <rlab/texture/texture.h>

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab14 {
namespace {

Vec3 sample_bilinear(const ColorImage& level, Vec2 uv) {
  const float x = uv.x * float(level.width) - 0.5f, y = uv.y * float(level.height) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float a = x - x0, b = y - y0;
  const int i0 = wrap_index(int(x0), level.width, Wrap::repeat), i1 = wrap_index(int(x0) + 1, level.width, Wrap::repeat);
  const int j0 = wrap_index(int(y0), level.height, Wrap::repeat), j1 = wrap_index(int(y0) + 1, level.height, Wrap::repeat);
  const Vec3 top = level.at(i0, j0) * (1.0f - a) + level.at(i1, j0) * a;
  const Vec3 bottom = level.at(i0, j1) * (1.0f - a) + level.at(i1, j1) * a;
  return top * (1.0f - b) + bottom * b;
}

Table make() { return Table{nullptr, nullptr, sample_bilinear, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab14

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab14::Table, "mutant:v_wrapped",
                        "bilinear wraps v like u: the top row is blended with the bottom row, the other pole", rlab::labs::lab14::make);
