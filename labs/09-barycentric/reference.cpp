// LAB09 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The functions are the fast z-buffer's own (raster/barycentric.h,
// and the set-up's bounding box written in float), so the readable path equals render_zbuffer
// bit for bit.
#include "lab09.h"

namespace rlab::labs::lab09 {
namespace {

Table make() { return Table{lab::reference_barycentric, lab::reference_bounding_box, lab::reference_covers}; }

}  // namespace
}  // namespace rlab::labs::lab09

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab09::Table, "reference", "", rlab::labs::lab09::make);
