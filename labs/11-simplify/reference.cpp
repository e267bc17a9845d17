// LAB11 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The functions are core's quadric.h, so the readable path's quadrics,
// costs and positions are core's bit for bit.
#include "lab11.h"

namespace rlab::labs::lab11 {
namespace {

Table make() {
  return Table{lab::reference_triangle_quadric, lab::reference_collapse_cost, lab::reference_optimal_position,
               lab::reference_boundary_quadric};
}

}  // namespace
}  // namespace rlab::labs::lab11

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab11::Table, "reference", "", rlab::labs::lab11::make);
