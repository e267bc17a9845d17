// LAB12 mutant 'acos_no_abs': 2 acos(a . b) without the absolute value: q and -q (the same orientation) come out 360 degrees apart
#include "../lab12.h"

#include <cmath>

namespace rlab::labs::lab12 {
namespace {


constexpr double kPi = 3.14159265358979323846;

double angle_between_deg(const DQuat& a, const DQuat& b) {
  const double c = std::fmin(1.0, std::fmax(-1.0, glm::dot(a, b)));  // the mistake: no |.|
  return 2.0 * std::acos(c) * (180.0 / kPi);
}

Table make() { return Table{nullptr, angle_between_deg, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "mutant:acos_no_abs",
                        "2 acos(a . b) without the absolute value: q and -q (the same orientation) come out 360 degrees apart", rlab::labs::lab12::make);
