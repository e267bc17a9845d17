// LAB01 image-order ray casting: write closest_hit() below. README.md explains the task,
// how to see your picture in the app and how to grade it.
#include "lab01.h"

namespace rlab::labs::lab01 {
namespace {

// LAB01.1 closest_hit: the closest triangle that `ray` hits.
//
// The lecture's image-order loop (slide "Image-Order Rendering Pseudo-Code", lines 003-012)
// for one ray:
//   - test every triangle of `triangles` with `intersect(ray, triangles[id], tmax, t, b1, b2)`,
//     which returns true when the ray hits it at a t in [ray.tmin, tmax] and then writes t
//     and the barycentrics (b1, b2) of the hit;
//   - return the hit with the smallest t: rc::Hit{t, b1, b2, id}. When two triangles are hit at
//     exactly the same t, the lower id wins (rc::closer(t, id, best) says whether (t, id) beats
//     `best`);
//   - hits beyond ray.tmax do not count;
//   - when nothing is hit, return rc::Hit{} (triangle 0xFFFFFFFF, t = infinity).
// Beware: the slide's loop never updates tclosest (lines 008 and 014).
rc::Hit closest_hit(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray,
                    lab::IntersectFunction intersect) {
  // TODO(LAB01.1): loop over the triangles and keep the closest hit.
  (void)triangles;
  (void)ray;
  (void)intersect;
  return rc::Hit{};  // a miss everywhere: the skeleton draws only the background
}

// Only this lab's function: the intersection test comes from the reference (lab 02 is yours
// to write there).
Table make() { return Table{closest_hit, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab01

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab01::Table, "student", "", rlab::labs::lab01::make);
