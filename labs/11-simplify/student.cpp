// LAB11 quadric-error simplification: write triangle_quadric(), collapse_cost(),
// optimal_position() and boundary_quadric() below. README.md explains the task, how to see
// your meshes in the app and how to grade it. The Quadric type (core/rlab/simplify/quadric.h)
// stores the symmetric 4x4 matrix [A b; b^T c] as its upper triangle:
//   a00 a01 a02 | b0
//       a11 a12 | b1
//           a22 | b2
//               | c       and weight, the sum of the plane weights.
#include "lab11.h"

namespace rlab::labs::lab11 {
namespace {

// LAB11.1 triangle_quadric: the fundamental error quadric of the triangle's plane, weighted by
// its area (G&H sec. 5): area * p p^T with p = (a, b, c, d), (a, b, c) the UNIT normal
// (p1 - p0) x (p2 - p0) / |(p1 - p0) x (p2 - p0)|, d = -(a, b, c) . p0, and weight = area
// (= |cross| / 2). Compute in double (glm::dvec3). A degenerate triangle (|cross| == 0): the
// zero quadric Quadric{}.
Quadric triangle_quadric(Vec3 p0, Vec3 p1, Vec3 p2) {
  // TODO(LAB11.1): the plane, then the ten entries of area * p p^T.
  (void)p0;
  (void)p1;
  (void)p2;
  return Quadric{};  // zero: every collapse looks free
}

// LAB11.2 collapse_cost: the cost of collapsing an edge whose ends carry q1 and q2 to x:
// v^T (q1 + q2) v / (q1.weight + q2.weight) with v = (x, 1): the mean squared distance of x to
// the planes of BOTH ends. Written out: x^T A x + 2 b . x + c. Clamp a negative result (from
// rounding) to 0; a weight of 0 gives 0.
double collapse_cost(const Quadric& q1, const Quadric& q2, const glm::dvec3& x) {
  // TODO(LAB11.2): sum the quadrics, evaluate v^T Q v, divide by the weight.
  (void)q1;
  (void)q2;
  (void)x;
  return 0.0;
}

// LAB11.3 optimal_position: the point minimising v^T q v (G&H sec. 4): solve A x = -b (A the
// 3x3 block, b = (b0, b1, b2)), e.g. by Cramer's rule. Use the solution only when A is
// invertible, |det A| > 1e-9 * max(a00, a11, a22)^3, and it lies within |b - a| of the
// midpoint (a, b here the edge's ends); else return whichever of a, b, (a + b) / 2 has the
// least v^T q v (the first of them on a tie).
glm::dvec3 optimal_position(const Quadric& q, const glm::dvec3& a, const glm::dvec3& b) {
  // TODO(LAB11.3): the 3x3 solve and the fallback.
  (void)q;
  (void)b;
  return a;
}

// LAB11.4 boundary_quadric: the constraint plane of the boundary edge (p0, p1) of a triangle
// with unit normal face_normal (G&H sec. 6): the plane through p0 with unit normal
// normalize((p1 - p0) x face_normal), perpendicular to the triangle and containing the edge,
// weighted by weight * |p1 - p0|^2; its Quadric::weight is set to 0 (a constraint, not
// surface). A zero-length edge: the zero quadric.
Quadric boundary_quadric(Vec3 p0, Vec3 p1, Vec3 face_normal, double weight) {
  // TODO(LAB11.4): the perpendicular plane and its weighted p p^T.
  (void)p0;
  (void)p1;
  (void)face_normal;
  (void)weight;
  return Quadric{};
}

Table make() { return Table{triangle_quadric, collapse_cost, optimal_position, boundary_quadric}; }

}  // namespace
}  // namespace rlab::labs::lab11

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab11::Table, "student", "", rlab::labs::lab11::make);
