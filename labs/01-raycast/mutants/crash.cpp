// LAB01 mutant 'crash': the reference, but a null-pointer read whenever there are two or more triangles (checks that a crash costs only the tests it happens in)
#include "../lab01.h"

namespace rlab::labs::lab01 {
namespace {

rc::Hit closest_hit(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray,
                    lab::IntersectFunction intersect) {
  if (triangles.size() >= 2) {
    volatile const rc::TrianglePoints* nothing = nullptr;
    return rc::Hit{nothing->p0.x, 0.0f, 0.0f, 0};
  }
  return find_implementation<Table>("reference")->make().closest_hit(triangles, ray, intersect);
}

Table make() { return Table{closest_hit, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab01

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab01::Table, "mutant:crash",
                        "the reference, but a null-pointer read whenever there are two or more triangles (checks that a crash costs only the tests it happens in)", rlab::labs::lab01::make);
