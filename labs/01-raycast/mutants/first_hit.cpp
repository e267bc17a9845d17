// LAB01 mutant 'first_hit': returns the first triangle hit in list order instead of the closest one
#include "../lab01.h"

namespace rlab::labs::lab01 {
namespace {

rc::Hit closest_hit(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray,
                    lab::IntersectFunction intersect) {
  for (uint32_t id = 0; id < uint32_t(triangles.size()); ++id) {
    float thit, b1, b2;
    if (intersect(ray, triangles[id], ray.tmax, thit, b1, b2)) return rc::Hit{thit, b1, b2, id};
  }
  return rc::Hit{};
}

Table make() { return Table{closest_hit, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab01

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab01::Table, "mutant:first_hit",
                        "returns the first triangle hit in list order instead of the closest one", rlab::labs::lab01::make);
