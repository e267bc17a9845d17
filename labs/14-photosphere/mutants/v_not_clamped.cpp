// LAB14 mutant 'v_not_clamped': equirect_to_direction without clamping v: a v past a pole walks over it to the other side
#include "../lab14.h"

#include <rlab/texture/texture.h>

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab14 {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 equirect_to_direction(Vec2 uv) {
  const double phi = 2.0 * kPi * (double(uv.x) - 0.5);
  const double theta = kPi * double(uv.y);  // the mistake: v not clamped to [0, 1]
  const double s = std::sin(theta);
  return {float(s * std::sin(phi)), float(std::cos(theta)), float(-s * std::cos(phi))};
}

Table make() { return Table{nullptr, equirect_to_direction, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab14

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab14::Table, "mutant:v_not_clamped",
                        "equirect_to_direction without clamping v: a v past a pole walks over it to the other side", rlab::labs::lab14::make);
