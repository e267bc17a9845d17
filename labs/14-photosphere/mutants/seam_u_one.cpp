// LAB14 mutant 'seam_u_one': u = 1 along +Z: the atan2 = pi case not wrapped to u = 0, so u leaves [0, 1)
#include "../lab14.h"

#include <rlab/texture/texture.h>

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab14 {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 direction_to_equirect(Vec3 d) {
  const double x = d.x, y = d.y, z = d.z;
  const double length = std::sqrt(x * x + y * y + z * z);
  const double u = 0.5 + std::atan2(x, -z) / (2.0 * kPi);  // the mistake: 1 is not wrapped to 0
  const double v = std::acos(std::clamp(y / length, -1.0, 1.0)) / kPi;
  return {float(u), float(v)};
}

Table make() { return Table{direction_to_equirect, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab14

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab14::Table, "mutant:seam_u_one",
                        "u = 1 along +Z: the atan2 = pi case not wrapped to u = 0, so u leaves [0, 1)", rlab::labs::lab14::make);
