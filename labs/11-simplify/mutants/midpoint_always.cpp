// LAB11 mutant 'midpoint_always': the midpoint always, never solving A x = -b: a curved surface is flattened (every collapse cuts the corner), a worse error than the optimal point
#include "../lab11.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab11 {
namespace {

glm::dvec3 optimal_position(const Quadric&, const glm::dvec3& a, const glm::dvec3& b) { return 0.5 * (a + b); }

Table make() { return Table{nullptr, nullptr, optimal_position, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab11

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab11::Table, "mutant:midpoint_always",
                        "the midpoint always, never solving A x = -b: a curved surface is flattened (every collapse cuts the corner), a worse error than the optimal point", rlab::labs::lab11::make);
