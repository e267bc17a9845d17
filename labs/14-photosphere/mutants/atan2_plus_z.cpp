// LAB14 mutant 'atan2_plus_z': atan2(x, z) instead of atan2(x, -z): the panorama seen mirrored front to back, -Z at the seam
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
  double u = 0.5 + std::atan2(x, z) / (2.0 * kPi);  // the mistake: z, not -z
  if (u >= 1.0) u -= 1.0;
  const double v = std::acos(std::clamp(y / length, -1.0, 1.0)) / kPi;
  return {float(u), float(v)};
}

Table make() { return Table{direction_to_equirect, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab14

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab14::Table, "mutant:atan2_plus_z",
                        "atan2(x, z) instead of atan2(x, -z): the panorama seen mirrored front to back, -Z at the seam", rlab::labs::lab14::make);
