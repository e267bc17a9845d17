// LAB02 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead).
//
// LAB02.1 is the watertight test (Woop, Benthin, Wald 2013, "Watertight ray/triangle
// intersection", JCGT 2(1)), not the Moller-Trumbore test the students write: both give the
// same hits, t and barycentrics up to rounding, and the watertight one never lets a ray
// through an edge shared by two triangles (README.md, "Leaks"). LAB02.2 is Wachter and
// Binder's offset (Ray Tracing Gems, 2019, ch. 6). Both live in core (intersect.h), where
// the fast ray casters use them, so the readable path equals render_raycast bit for bit.
#include "lab02.h"

namespace rlab::labs::lab02 {
namespace {

Table make() { return Table{lab::reference_intersect, lab::reference_shadow_origin}; }

}  // namespace
}  // namespace rlab::labs::lab02

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab02::Table, "reference", "", rlab::labs::lab02::make);
