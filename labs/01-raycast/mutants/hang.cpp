// LAB01 mutant 'hang': the reference, but an endless loop whenever there are two or more triangles (checks that the grader stops it and grades the rest)
#include "../lab01.h"

namespace rlab::labs::lab01 {
namespace {

rc::Hit closest_hit(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray,
                    lab::IntersectFunction intersect) {
  volatile float t = ray.tmin;
  while (triangles.size() >= 2) t = t + 0.0f;
  return find_implementation<Table>("reference")->make().closest_hit(triangles, ray, intersect);
}

Table make() { return Table{closest_hit, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab01

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab01::Table, "mutant:hang",
                        "the reference, but an endless loop whenever there are two or more triangles (checks that the grader stops it and grades the rest)", rlab::labs::lab01::make);
