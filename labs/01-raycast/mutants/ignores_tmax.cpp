// LAB01 mutant 'ignores_tmax': starts tclosest at infinity instead of ray.tmax, so triangles beyond the far plane are hit
#include "../lab01.h"

namespace rlab::labs::lab01 {
namespace {

rc::Hit closest_hit(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray,
                    lab::IntersectFunction intersect) {
  rc::Hit best;  // t = infinity, not ray.tmax
  for (uint32_t id = 0; id < uint32_t(triangles.size()); ++id) {
    float thit, b1, b2;
    if (intersect(ray, triangles[id], best.t, thit, b1, b2) && rc::closer(thit, id, best)) best = rc::Hit{thit, b1, b2, id};
  }
  return best;
}

Table make() { return Table{closest_hit, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab01

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab01::Table, "mutant:ignores_tmax",
                        "starts tclosest at infinity instead of ray.tmax, so triangles beyond the far plane are hit", rlab::labs::lab01::make);
