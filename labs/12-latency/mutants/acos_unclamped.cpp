// LAB12 mutant 'acos_unclamped': 2 acos(|a . b|) unclamped: NaN when rounding puts the dot a hair above 1, and tiny angles lost
#include "../lab12.h"

#include <cmath>

namespace rlab::labs::lab12 {
namespace {


constexpr double kPi = 3.14159265358979323846;

double angle_between_deg(const DQuat& a, const DQuat& b) {
  return 2.0 * std::acos(std::abs(glm::dot(a, b))) * (180.0 / kPi);  // the mistake: acos near 1
}

Table make() { return Table{nullptr, angle_between_deg, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "mutant:acos_unclamped",
                        "2 acos(|a . b|) unclamped: NaN when rounding puts the dot a hair above 1, and tiny angles lost", rlab::labs::lab12::make);
