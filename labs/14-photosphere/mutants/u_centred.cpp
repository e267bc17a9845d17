// LAB14 mutant 'u_centred': u = atan2(x, -z) / (2 pi) without the + 0.5: u in (-0.5, 0.5], the view turned half around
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
  const double u = std::atan2(x, -z) / (2.0 * kPi);  // the mistake: no 0.5 +, no wrap
  const double v = std::acos(std::clamp(y / length, -1.0, 1.0)) / kPi;
  return {float(u), float(v)};
}

Table make() { return Table{direction_to_equirect, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab14

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab14::Table, "mutant:u_centred",
                        "u = atan2(x, -z) / (2 pi) without the + 0.5: u in (-0.5, 0.5], the view turned half around", rlab::labs::lab14::make);
