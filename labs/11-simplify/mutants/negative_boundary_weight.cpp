// LAB11 mutant 'negative_boundary_weight': the boundary plane weighted by -weight |e|^2 (a sign slip): the constraint rewards leaving the border instead of penalising it
#include "../lab11.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab11 {
namespace {

Quadric boundary_quadric(Vec3 p0, Vec3 p1, Vec3 n, double weight) { return lab::reference_boundary_quadric(p0, p1, n, -weight); }

Table make() { return Table{nullptr, nullptr, nullptr, boundary_quadric}; }

}  // namespace
}  // namespace rlab::labs::lab11

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab11::Table, "mutant:negative_boundary_weight",
                        "the boundary plane weighted by -weight |e|^2 (a sign slip): the constraint rewards leaving the border instead of penalising it", rlab::labs::lab11::make);
