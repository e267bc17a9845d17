// LAB11 mutant 'no_boundary_term': no boundary term: an open mesh's border edges get no perpendicular constraint plane, so border vertices drift off the outline and the border shrinks
#include "../lab11.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab11 {
namespace {

Quadric boundary_quadric(Vec3, Vec3, Vec3, double) { return Quadric{}; }  // the mistake: nothing

Table make() { return Table{nullptr, nullptr, nullptr, boundary_quadric}; }

}  // namespace
}  // namespace rlab::labs::lab11

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab11::Table, "mutant:no_boundary_term",
                        "no boundary term: an open mesh's border edges get no perpendicular constraint plane, so border vertices drift off the outline and the border shrinks", rlab::labs::lab11::make);
