// The quadric error metric (Garland & Heckbert 1997): see quadric.h.
#include <rlab/simplify/quadric.h>

#include <algorithm>
#include <cmath>

namespace rlab::simp {

Quadric plane_quadric(const glm::dvec3& n, const glm::dvec3& point, double w) {
  double d = -glm::dot(n, point);
  Quadric q;
  q.a00 = w * n.x * n.x, q.a01 = w * n.x * n.y, q.a02 = w * n.x * n.z;
  q.a11 = w * n.y * n.y, q.a12 = w * n.y * n.z, q.a22 = w * n.z * n.z;
  q.b0 = w * n.x * d, q.b1 = w * n.y * d, q.b2 = w * n.z * d;
  q.c = w * d * d;
  q.weight = w;
  return q;
}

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


glm::dvec3 optimal_position(const Quadric& q, const glm::dvec3& a, const glm::dvec3& b) {
  // Cramer's rule on the symmetric A x = -b (cofactors).
  double c00 = q.a11 * q.a22 - q.a12 * q.a12;
  double c01 = q.a02 * q.a12 - q.a01 * q.a22;
  double c02 = q.a01 * q.a12 - q.a02 * q.a11;
  double det = q.a00 * c00 + q.a01 * c01 + q.a02 * c02;
  // Scale of det: the cube of A's largest diagonal (A is positive semi-definite, so its
  // diagonal bounds every entry). Below 1e-9 of it A is treated as singular.
  double scale = std::max({q.a00, q.a11, q.a22});
  glm::dvec3 mid = 0.5 * (a + b);
  if (scale > 0 && std::abs(det) > 1e-9 * scale * scale * scale) {
    double c11 = q.a00 * q.a22 - q.a02 * q.a02;
    double c12 = q.a01 * q.a02 - q.a00 * q.a12;
    double c22 = q.a00 * q.a11 - q.a01 * q.a01;
    glm::dvec3 r(-q.b0, -q.b1, -q.b2);
    glm::dvec3 x((c00 * r.x + c01 * r.y + c02 * r.z) / det, (c01 * r.x + c11 * r.y + c12 * r.z) / det,
                 (c02 * r.x + c12 * r.y + c22 * r.z) / det);
    if (glm::dot(x - mid, x - mid) <= glm::dot(b - a, b - a)) return x;  // |x - mid| <= |b - a|
  }
  glm::dvec3 best = a;
  double best_error = quadric_error(q, a);
  for (const glm::dvec3& p : {b, mid}) {
    double e = quadric_error(q, p);
    if (e < best_error) best = p, best_error = e;
  }
  return best;
}

}  // namespace rlab::simp
