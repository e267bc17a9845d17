// LAB01 mutant 'ties_to_last': compares with <= instead of the tie rule, so of two hits at the same t the higher id wins
#include "../lab01.h"

namespace rlab::labs::lab01 {
namespace {

rc::Hit closest_hit(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray,
                    lab::IntersectFunction intersect) {
  rc::Hit best;
  best.t = ray.tmax;
  for (uint32_t id = 0; id < uint32_t(triangles.size()); ++id) {
    float thit, b1, b2;
    if (intersect(ray, triangles[id], best.t, thit, b1, b2) && thit <= best.t) best = rc::Hit{thit, b1, b2, id};
  }
  if (!best.valid()) best.t = kInfinity;
  return best;
}

Table make() { return Table{closest_hit, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab01

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab01::Table, "mutant:ties_to_last",
                        "compares with <= instead of the tie rule, so of two hits at the same t the higher id wins", rlab::labs::lab01::make);
