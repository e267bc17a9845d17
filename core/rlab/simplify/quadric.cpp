// The quadric error metric (Garland & Heckbert 1997): see quadric.h.
#include <rlab/simplify/quadric.h>

#include <rlab/base/simd_dispatch.h>

#include <algorithm>
#include <cmath>
#include <cstring>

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

namespace {
// GCC vector extensions: one register of 4 doubles under AVX-512 and AVX2, two of SSE2.
using Lanes = double __attribute__((vector_size(8 * EdgeLanes::kLanes)));
using Mask = long long __attribute__((vector_size(8 * EdgeLanes::kLanes)));
void load(Lanes& v, const double* p) { std::memcpy(&v, p, sizeof v); }
}  // namespace

// solve_on_edge and quadric_mean_error, line for line (quadric.h), on Lanes: std::max is
// (a < b ? b : a), std::abs a sign flip of the negative (the same values; -0 and +0 compare
// alike), && an & of masks.
RLAB_VECTORISED_WIDE void edge_lanes_solve(const EdgeLanes& in, bool solved[EdgeLanes::kLanes], double error[EdgeLanes::kLanes]) {
  Lanes a00, a01, a02, a11, a12, a22, b0, b1, b2, c, weight, ax, ay, az, bx, by, bz;
  load(a00, in.a00), load(a01, in.a01), load(a02, in.a02), load(a11, in.a11), load(a12, in.a12), load(a22, in.a22);
  load(b0, in.b0), load(b1, in.b1), load(b2, in.b2), load(c, in.c), load(weight, in.weight);
  load(ax, in.ax), load(ay, in.ay), load(az, in.az), load(bx, in.bx), load(by, in.by), load(bz, in.bz);
  const Lanes zero = {};
  // solve_on_edge
  Lanes c00 = a11 * a22 - a12 * a12;
  Lanes c01 = a02 * a12 - a01 * a22;
  Lanes c02 = a01 * a12 - a02 * a11;
  Lanes det = a00 * c00 + a01 * c01 + a02 * c02;
  Lanes max01 = a00 < a11 ? a11 : a00;
  Lanes scale = max01 < a22 ? a22 : max01;
  Lanes abs_det = det < 0.0 ? -det : det;
  Mask invertible = (scale > 0.0) & (abs_det > 1e-9 * scale * scale * scale);
  Lanes c11 = a00 * a22 - a02 * a02;
  Lanes c12 = a01 * a02 - a00 * a12;
  Lanes c22 = a00 * a11 - a01 * a01;
  Lanes rx = -b0, ry = -b1, rz = -b2;
  Lanes x = (c00 * rx + c01 * ry + c02 * rz) / det;
  Lanes y = (c01 * rx + c11 * ry + c12 * rz) / det;
  Lanes z = (c02 * rx + c12 * ry + c22 * rz) / det;
  Lanes mx = 0.5 * (ax + bx), my = 0.5 * (ay + by), mz = 0.5 * (az + bz);
  Lanes dx = x - mx, dy = y - my, dz = z - mz, ex = bx - ax, ey = by - ay, ez = bz - az;
  Mask ok = invertible & ((dx * dx + dy * dy) + dz * dz <= (ex * ex + ey * ey) + ez * ez);
  // quadric_mean_error(q, x): quadric_error clamped at 0, over the weight (0 without one)
  Lanes e = a00 * x * x + 2 * a01 * x * y + 2 * a02 * x * z + a11 * y * y + 2 * a12 * y * z + a22 * z * z +
            2 * (b0 * x + b1 * y + b2 * z) + c;
  e = e < 0.0 ? zero : e;
  Lanes mean = weight > 0.0 ? e / weight : zero;
  for (int l = 0; l < EdgeLanes::kLanes; ++l) solved[l] = ok[l] != 0, error[l] = mean[l];
}

}  // namespace rlab::simp
