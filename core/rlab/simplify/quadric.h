// The quadric error metric of Garland & Heckbert 1997, "Surface Simplification Using
// Quadric Error Metrics" (SIGGRAPH 97), sec. 4 and 5.
//
// A plane n.x + d = 0 with |n| = 1 gives the fundamental quadric K_p = p p^T, p = (n, d), so
// that v^T K_p v (v = (x, 1)) is the squared distance of x to the plane. A vertex's quadric is
// the sum of the quadrics of the planes around it, each scaled by a weight (the triangle's
// area, as G&H suggest at the end of sec. 6; a large factor for the boundary constraint
// planes, sec. 6). Numeric contract:
//   - everything in double: a quadric holds squares of coordinates, which float loses first;
//   - `weight` is the sum of the plane weights, so error(Q, x) / weight is the weighted mean
//     squared distance of x to Q's planes (a length squared, independent of the mesh's
//     triangle density); the collapse loop orders by it and reports its square root;
//   - optimal_position solves A x = -b (A the 3x3 part, b the linear part, G&H sec. 4) and
//     falls back to the best of the two endpoints and the midpoint when A is singular (a
//     flat or straight neighbourhood: every point of a plane or line is optimal) or the
//     solution lies far from the edge (an almost singular A).
#pragma once

#include <rlab/base/math.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rlab::simp {

struct Quadric {
  // Symmetric 4x4 [A b; b^T c] stored as its upper triangle:
  //   a00 a01 a02 | b0
  //       a11 a12 | b1
  //           a22 | b2
  //               | c
  double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;
  double b0 = 0, b1 = 0, b2 = 0, c = 0;
  double weight = 0;  // sum of the plane weights

  // Inline below, and always: the collapse loop adds quadrics per candidate, the setup three
  // per triangle (GCC left the setup's out of line).
  [[gnu::always_inline]] Quadric& operator+=(const Quadric& q);
};

// weight * (plane through `point` with unit normal `normal`)^2.
inline Quadric plane_quadric(const glm::dvec3& normal, const glm::dvec3& point, double weight);

// The quadric of a triangle's plane weighted by its area; zero for a degenerate triangle.
Quadric triangle_quadric(const Vec3& p0, const Vec3& p1, const Vec3& p2);

// G&H sec. 6: the plane through the edge (p0, p1) perpendicular to the face with unit normal
// face_normal, weighted by weight * |p1 - p0|^2 (scaled like an area, so the constraint
// keeps the same strength at every level of detail).
Quadric boundary_quadric(const Vec3& p0, const Vec3& p1, const Vec3& face_normal, double weight);

// v^T Q v: the weighted sum of squared distances (>= 0 up to rounding; clamped to 0).
inline double quadric_error(const Quadric& q, const glm::dvec3& x);

// error / weight: the weighted mean squared distance (0 for an empty quadric).
inline double quadric_mean_error(const Quadric& q, const glm::dvec3& x);

// The position minimising Q on the collapse of the edge (a, b): the solution of A x = -b when
// A is invertible (|det A| above a small fraction of its scale) and the solution lies within
// |b - a| of the midpoint; else the best of a, b and (a + b) / 2.
inline glm::dvec3 optimal_position(const Quadric& q, const glm::dvec3& a, const glm::dvec3& b);

// Many edges at once (the simplifier's sweep evaluates thousands per pass): lane l holds the
// summed quadric of an edge and its ends a, b. edge_lanes_solve computes, per lane, exactly
// what solve_on_edge and quadric_mean_error(q, x) compute (the same operations in the same
// order, vectorised across lanes: SIMD add, mul, div and compares round as the scalar ones do,
// and core is built without FMA contraction), so the results are the same bits
// (tests/test_simplify.cpp checks them against the scalar functions). Compiled for AVX-512,
// AVX2 and the baseline (simd_dispatch.h).
struct EdgeLanes {
  static constexpr int kLanes = 4;  // (8 was 2 % slower: more lanes gathered and padded per batch)
  double a00[kLanes], a01[kLanes], a02[kLanes], a11[kLanes], a12[kLanes], a22[kLanes];
  double b0[kLanes], b1[kLanes], b2[kLanes], c[kLanes], weight[kLanes];
  double ax[kLanes], ay[kLanes], az[kLanes], bx[kLanes], by[kLanes], bz[kLanes];
  void set(int lane, const Quadric& q, const glm::dvec3& a, const glm::dvec3& b);
};
// solved[l]: solve_on_edge's answer; error[l]: quadric_mean_error at its x (meaningful when
// solved).
void edge_lanes_solve(const EdgeLanes& in, bool solved[EdgeLanes::kLanes], double error[EdgeLanes::kLanes]);

inline void EdgeLanes::set(int l, const Quadric& q, const glm::dvec3& a, const glm::dvec3& b) {
  a00[l] = q.a00, a01[l] = q.a01, a02[l] = q.a02, a11[l] = q.a11, a12[l] = q.a12, a22[l] = q.a22;
  b0[l] = q.b0, b1[l] = q.b1, b2[l] = q.b2, c[l] = q.c, weight[l] = q.weight;
  ax[l] = a.x, ay[l] = a.y, az[l] = a.z, bx[l] = b.x, by[l] = b.y, bz[l] = b.z;
}

// Inline: evaluated for every candidate of every edge (simplify.cpp); optimal_position too (a
// call per candidate was 14 % of the small meshes' time, its operands spilled through memory).
// The eleven adds, the first eight four at a time (GCC vectors on the fields' bytes: the struct
// is 11 doubles in a row; each field is still a + b, rounded once). Field by field, each add was
// a load, an add and a store: the setup's three quadric adds a triangle and the sweep's one an
// edge were limited by that count of instructions (2-3 % of the time).
[[gnu::always_inline]] inline Quadric& Quadric::operator+=(const Quadric& q) {
  static_assert(sizeof(Quadric) == 11 * sizeof(double), "11 doubles in a row");
  using Four = double __attribute__((vector_size(32)));
  Four x0, x1, y0, y1;
  char* to = reinterpret_cast<char*>(this);
  const char* from = reinterpret_cast<const char*>(&q);
  std::memcpy(&x0, to, 32), std::memcpy(&x1, to + 32, 32);  // a00 a01 a02 a11 | a12 a22 b0 b1
  std::memcpy(&y0, from, 32), std::memcpy(&y1, from + 32, 32);
  x0 += y0, x1 += y1;
  std::memcpy(to, &x0, 32), std::memcpy(to + 32, &x1, 32);
  b2 += q.b2, c += q.c, weight += q.weight;
  return *this;
}

inline Quadric plane_quadric(const glm::dvec3& n, const glm::dvec3& point, double w) {
  double d = -glm::dot(n, point);
  Quadric q;
  q.a00 = w * n.x * n.x, q.a01 = w * n.x * n.y, q.a02 = w * n.x * n.z;
  q.a11 = w * n.y * n.y, q.a12 = w * n.y * n.z, q.a22 = w * n.z * n.z;
  q.b0 = w * n.x * d, q.b1 = w * n.y * d, q.b2 = w * n.z * d;
  q.c = w * d * d;
  q.weight = w;
  return q;
}

inline double quadric_error(const Quadric& q, const glm::dvec3& v) {
  double x = v.x, y = v.y, z = v.z;
  double e = q.a00 * x * x + 2 * q.a01 * x * y + 2 * q.a02 * x * z + q.a11 * y * y + 2 * q.a12 * y * z +
             q.a22 * z * z + 2 * (q.b0 * x + q.b1 * y + q.b2 * z) + q.c;
  return std::max(e, 0.0);
}

inline double quadric_mean_error(const Quadric& q, const glm::dvec3& x) {
  return q.weight > 0 ? quadric_error(q, x) / q.weight : 0.0;
}

// optimal_position's solve without its fallback, and without a branch: x = -A^-1 b, computed
// even when A is singular (then inf or NaN, and false); true when optimal_position takes it.
inline bool solve_on_edge(const Quadric& q, const glm::dvec3& a, const glm::dvec3& b, glm::dvec3& x) {
  // Cramer's rule on the symmetric A x = -b (cofactors).
  double c00 = q.a11 * q.a22 - q.a12 * q.a12;
  double c01 = q.a02 * q.a12 - q.a01 * q.a22;
  double c02 = q.a01 * q.a12 - q.a02 * q.a11;
  double det = q.a00 * c00 + q.a01 * c01 + q.a02 * c02;
  // Scale of det: the cube of A's largest diagonal (A is positive semi-definite, so its
  // diagonal bounds every entry). Below 1e-9 of it A is treated as singular.
  double scale = std::max({q.a00, q.a11, q.a22});
  bool invertible = (scale > 0) & (std::abs(det) > 1e-9 * scale * scale * scale);
  double c11 = q.a00 * q.a22 - q.a02 * q.a02;
  double c12 = q.a01 * q.a02 - q.a00 * q.a12;
  double c22 = q.a00 * q.a11 - q.a01 * q.a01;
  glm::dvec3 r(-q.b0, -q.b1, -q.b2);
  x = glm::dvec3((c00 * r.x + c01 * r.y + c02 * r.z) / det, (c01 * r.x + c11 * r.y + c12 * r.z) / det,
                 (c02 * r.x + c12 * r.y + c22 * r.z) / det);
  glm::dvec3 mid = 0.5 * (a + b);
  return invertible & (glm::dot(x - mid, x - mid) <= glm::dot(b - a, b - a));  // |x - mid| <= |b - a|
}

inline glm::dvec3 optimal_position(const Quadric& q, const glm::dvec3& a, const glm::dvec3& b) {
  glm::dvec3 x;
  if (solve_on_edge(q, a, b, x)) return x;
  glm::dvec3 mid = 0.5 * (a + b);
  glm::dvec3 best = a;
  double best_error = quadric_error(q, a);
  for (const glm::dvec3& p : {b, mid}) {
    double e = quadric_error(q, p);
    if (e < best_error) best = p, best_error = e;
  }
  return best;
}

}  // namespace rlab::simp
