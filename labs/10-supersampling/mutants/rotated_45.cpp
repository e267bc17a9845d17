// LAB10 mutant 'rotated_45': rotates the 2 x 2 grid by 45 degrees instead of atan(1/2)
#include "../lab10.h"

#include <cmath>

namespace rlab::labs::lab10 {
namespace {

// The 2 x 2 grid's points (+-1/4, +-1/4) turned by 45 degrees: a diamond (0, -r), (r, 0),
// (-r, 0), (0, r) with r = sqrt(2) / 4. Two samples share x = 0 and two share y = 0, so a
// near-vertical edge sees 4 coverage levels (0, 1/4, 3/4, 1), not 5.
std::vector<Vec2> rotated_offsets() {
  const float r = std::sqrt(2.0f) / 4.0f;
  return {{0.0f, -r}, {r, 0.0f}, {-r, 0.0f}, {0.0f, r}};
}

Table make() { return Table{nullptr, rotated_offsets, nullptr, nullptr, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab10

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab10::Table, "mutant:rotated_45",
                        "rotates the 2 x 2 grid by 45 degrees instead of atan(1/2)", rlab::labs::lab10::make);
