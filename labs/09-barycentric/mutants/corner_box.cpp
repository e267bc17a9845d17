// LAB09 mutant 'corner_box': the box from ceil(min) to floor(max), the integer points inside the rectangle rather than the pixels whose centres are: the first column or row is lost when min's fraction is below 0.5, and a needle triangle thinner than a pixel can vanish
#include "../lab09.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab09 {
namespace {

lab::PixelBox bounding_box(Vec2 a, Vec2 b, Vec2 c, int width, int height) {
  lab::PixelBox box;
  // The mistake: no - 0.5 for the pixel centres.
  box.x0 = std::max(0, int(std::ceil(std::min({a.x, b.x, c.x}))));
  box.x1 = std::min(width - 1, int(std::floor(std::max({a.x, b.x, c.x}))));
  box.y0 = std::max(0, int(std::ceil(std::min({a.y, b.y, c.y}))));
  box.y1 = std::min(height - 1, int(std::floor(std::max({a.y, b.y, c.y}))));
  return box;
}

Table make() { return Table{nullptr, bounding_box, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab09

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab09::Table, "mutant:corner_box",
                        "the box from ceil(min) to floor(max), the integer points inside the rectangle rather than the pixels whose centres are: the first column or row is lost when min's fraction is below 0.5, and a needle triangle thinner than a pixel can vanish", rlab::labs::lab09::make);
