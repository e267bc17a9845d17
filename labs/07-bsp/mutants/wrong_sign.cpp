// LAB07 mutant 'wrong_sign': the side test with the wrong sign (d - n . eye >= 0): the eye is put on the side it is not on, so every node is walked front to back
#include "../lab07.h"

namespace rlab::labs::lab07 {
namespace {

bool eye_in_front(const painter::Plane& plane, Vec3 eye) {
  return plane.d - glm::dot(plane.n, glm::dvec3(eye)) >= 0.0;
}

Table make() { return Table{eye_in_front, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab07

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab07::Table, "mutant:wrong_sign",
                        "the side test with the wrong sign (d - n . eye >= 0): the eye is put on the side it is not on, so every node is walked front to back", rlab::labs::lab07::make);
