// LAB07 mutant 'on_plane_back': counts an eye exactly on a plane as behind it (distance > 0 for the front): a picture as good, but not core's order
#include "../lab07.h"

namespace rlab::labs::lab07 {
namespace {

bool eye_in_front(const painter::Plane& plane, Vec3 eye) { return plane.distance(eye) > 0.0; }

Table make() { return Table{eye_in_front, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab07

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab07::Table, "mutant:on_plane_back",
                        "counts an eye exactly on a plane as behind it (distance > 0 for the front): a picture as good, but not core's order", rlab::labs::lab07::make);
