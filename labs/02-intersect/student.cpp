// LAB02 ray-triangle intersection and line of sight: write intersect() and shadow_origin()
// below. README.md explains the task, how to see your picture in the app and how to grade it.
#include "lab02.h"

namespace rlab::labs::lab02 {
namespace {

// LAB02.1 intersect: does `ray` hit the triangle `tri` at a t in [ray.tmin, tmax]?
//
// Moller and Trumbore 1997, "Fast, minimum storage ray/triangle intersection": solve
//   ray.origin + t ray.direction = p0 + b1 (p1 - p0) + b2 (p2 - p0)
// for (t, b1, b2) with Cramer's rule (README.md gives the formulas). Then:
//   - the ray hits when b1 >= 0, b2 >= 0 and b1 + b2 <= 1 (all three: closed, so a ray
//     exactly through an edge still hits) and ray.tmin <= t <= tmax (closed too);
//   - on a hit, write t, b1 and b2 (the barycentrics of p1 and p2; b0 = 1 - b1 - b2) and
//     return true; on a miss return false and write nothing;
//   - both faces count: the determinant is negative when the ray sees the triangle's back
//     (its vertices clockwise); that is still a hit (no back-face culling);
//   - a degenerate triangle (two equal vertices, or all three on a line) or a ray parallel
//     to the triangle's plane gives det == 0: return false (1 / det is infinite, and every
//     comparison with the NaN that follows is false, so the usual "return false when
//     outside" tests do not catch it).
// `tmax` is the far end of the search (the closest hit so far), not always ray.tmax.
bool intersect(const rc::Ray& ray, const rc::TrianglePoints& tri, float tmax, float& t, float& b1,
               float& b2) {
  // TODO(LAB02.1): Moller-Trumbore.
  (void)ray;
  (void)tri;
  (void)tmax;
  (void)t;
  (void)b1;
  (void)b2;
  return false;  // a miss everywhere: the skeleton draws only the background
}

// LAB02.2 shadow_origin: where the shadow ray from the surface point `p` toward a light
// starts.
//
// `p` was computed from a hit's barycentrics, p = b0 p0 + b1 p1 + b2 p2 in float, so it lies
// a few float steps above or below the triangle's plane. `n` is the triangle's unit normal on
// the side of the viewer (and of the light: lights behind the surface get no ray).
//   - Return a point on n's side of the surface, such that a ray from it toward any light
//     (any direction d with dot(d, n) > 0) never hits the triangle p lies on: no shadow acne.
//   - Move p by at most 1e-4 * max(1, max_i |p_i|): a blocker just above the surface must
//     still cast its shadow.
//   - The float step grows with |p| (2^-23 |p|): at 10^4 a step is 0.001, so a fixed epsilon
//     like p + 1e-4 n rounds back to p. Far from 0, move by a number of float steps; near 0
//     (|p_i| < 1/32), where the steps vanish, by a fixed distance (README.md, "Shadow acne").
Vec3 shadow_origin(Vec3 p, Vec3 n) {
  // TODO(LAB02.2): move p off the surface along n.
  (void)n;
  return p;  // no offset: every surface shadows itself (acne)
}

// Only this lab's functions: closest_hit comes from lab 01's reference.
Table make() { return Table{intersect, shadow_origin}; }

}  // namespace
}  // namespace rlab::labs::lab02

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab02::Table, "student", "", rlab::labs::lab02::make);
