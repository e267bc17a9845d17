// The quadric error metric (Garland & Heckbert 1997): see quadric.h.
#include <rlab/simplify/quadric.h>

#include <algorithm>
#include <cmath>

namespace rlab::simp {

Quadric triangle_quadric(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  glm::dvec3 a(p0), b(p1), c(p2);
  glm::dvec3 n = glm::cross(b - a, c - a);
  double len = glm::length(n);
  if (!(len > 0)) return {};
  return plane_quadric(n / len, a, 0.5 * len);  // weight: the area
}

Quadric boundary_quadric(const Vec3& p0, const Vec3& p1, const Vec3& face_normal, double weight) {
  glm::dvec3 a(p0), b(p1);
  glm::dvec3 e = b - a;
  glm::dvec3 m = glm::cross(e, glm::dvec3(face_normal));
  double len = glm::length(m);
  if (!(len > 0)) return {};
  Quadric q = plane_quadric(m / len, a, weight * glm::dot(e, e));
  q.weight = 0;  // a constraint, not surface: the mean error stays a mean over the surface's planes
  return q;
}

}  // namespace rlab::simp
