// LAB01 mutant 'no_tclosest_update': the slide's loop as written: thit < tclosest, but tclosest is never updated, so the last triangle hit wins
#include "../lab01.h"

namespace rlab::labs::lab01 {
namespace {

rc::Hit closest_hit(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray,
                    lab::IntersectFunction intersect) {
  const float tclosest = ray.tmax;  // never updated (the slide's lines 008-009)
  rc::Hit best;
  for (uint32_t id = 0; id < uint32_t(triangles.size()); ++id) {
    float thit, b1, b2;
    if (intersect(ray, triangles[id], tclosest, thit, b1, b2) && thit < tclosest) best = rc::Hit{thit, b1, b2, id};
  }
  return best;
}

Table make() { return Table{closest_hit, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab01

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab01::Table, "mutant:no_tclosest_update",
                        "the slide's loop as written: thit < tclosest, but tclosest is never updated, so the last triangle hit wins", rlab::labs::lab01::make);
