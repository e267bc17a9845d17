// LAB01 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). Everything but the registration stays in the anonymous namespace,
// so this file pasted over student.cpp (with "reference" renamed "student") is a solution.
#include "lab01.h"

namespace rlab::labs::lab01 {
namespace {

// LAB01.1 (contract in student.cpp). The slide's lines 003-012 with the missing update:
// when a triangle is hit closer than tclosest, tclosest becomes that hit's t, so a later,
// farther triangle can no longer replace it.
rc::Hit closest_hit(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray,
                    lab::IntersectFunction intersect) {
  rc::Hit best;          // triangleClosest = NULL
  best.t = ray.tmax;     // tclosest: nothing beyond the far end of the ray counts
  for (uint32_t id = 0; id < uint32_t(triangles.size()); ++id) {
    float thit, b1, b2;
    if (intersect(ray, triangles[id], best.t, thit, b1, b2) && rc::closer(thit, id, best)) {
      best.triangle = id;
      best.t = thit;  // tclosest = thit: the line the slide leaves out
      best.b1 = b1;
      best.b2 = b2;
    }
  }
  if (!best.valid()) best.t = kInfinity;
  return best;
}

Table make() { return Table{closest_hit, lab::reference_intersect}; }

}  // namespace
}  // namespace rlab::labs::lab01

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab01::Table, "reference", "", rlab::labs::lab01::make);
