// LAB14 mutant 'y_not_normalised': v = acos(d.y) / pi without dividing d.y by |d|: wrong latitudes for the non-unit rays of the pixels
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
  double u = 0.5 + std::atan2(x, -z) / (2.0 * kPi);
  if (u >= 1.0) u -= 1.0;
  const double v = std::acos(std::clamp(y, -1.0, 1.0)) / kPi;  // the mistake: y, not y / |d|
  (void)length;
  return {float(u), float(v)};
}

Table make() { return Table{direction_to_equirect, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab14

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab14::Table, "mutant:y_not_normalised",
                        "v = acos(d.y) / pi without dividing d.y by |d|: wrong latitudes for the non-unit rays of the pixels", rlab::labs::lab14::make);
