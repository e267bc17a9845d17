// LAB11 mutant 'plane_not_normalised': the plane from the raw cross product, not normalised: each triangle quadric is scaled by |cross|^2 = 4 area^2, so large triangles dominate and the error is no squared distance
#include "../lab11.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab11 {
namespace {

Quadric triangle_quadric(Vec3 p0, Vec3 p1, Vec3 p2) {
  glm::dvec3 a(p0), b(p1), c(p2);
  glm::dvec3 n = glm::cross(b - a, c - a);  // the mistake: |n| = 2 area, not 1
  double len = glm::length(n);
  if (!(len > 0)) return {};
  return simp::plane_quadric(n, a, 0.5 * len);
}

Table make() { return Table{triangle_quadric, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab11

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab11::Table, "mutant:plane_not_normalised",
                        "the plane from the raw cross product, not normalised: each triangle quadric is scaled by |cross|^2 = 4 area^2, so large triangles dominate and the error is no squared distance", rlab::labs::lab11::make);
