// Ray-triangle intersection tests, selectable per frame (settings.intersect):
//
// - Moller, Trumbore 1997, "Fast, minimum storage ray/triangle intersection", JGT 2(1):
//   Cramer's rule on o + t d = p0 + b1 e1 + b2 e2 with edge vectors e1, e2. Fast, but the
//   in-triangle decisions b1 >= 0, b2 >= 0, b1 + b2 <= 1 are made on rounded values that
//   two triangles sharing an edge compute differently, so a ray exactly through the edge
//   can miss both: the "leak" the lab shows (tests/test_raycast_robust.cpp counts it).
// - Woop, Benthin, Wald 2013, "Watertight ray/triangle intersection", JCGT 2(1): translate
//   to the ray origin, permute and shear so the ray is the +z axis, then evaluate the three
//   2D edge functions U, V, W of the sheared vertices. An edge's function depends only on
//   its two end points (the same rounded numbers in both triangles sharing it) and is
//   re-evaluated in double precision when it is exactly 0, so a ray through an edge or a
//   vertex hits at least one of the triangles sharing it: no leaks.
//
// Both return t and the barycentrics (b1, b2) of p1 and p2 (b0 = 1 - b1 - b2) and accept
// only t in [tmin, tmax] (closed). Neither culls back faces; a degenerate triangle (zero
// determinant) is never hit.
#pragma once

#include <rlab/base/settings.h>
#include <rlab/raycast/ray.h>

namespace rlab::rc {

// A triangle as the ray casters store it (36 bytes).
struct TrianglePoints {
  Vec3 p0, p1, p2;
};

inline bool intersect_moller(const RayData& r, const TrianglePoints& tri, float tmax, float& t,
                             float& b1, float& b2) {
  const Vec3 e1 = tri.p1 - tri.p0, e2 = tri.p2 - tri.p0;
  const Vec3 pvec = glm::cross(r.direction, e2);
  const float det = glm::dot(e1, pvec);
  if (det == 0.0f) return false;  // parallel or degenerate (no epsilon: it breaks at scale)
  const float inv_det = 1.0f / det;
  const Vec3 tvec = r.origin - tri.p0;
  const float u = glm::dot(tvec, pvec) * inv_det;
  if (!(u >= 0.0f && u <= 1.0f)) return false;
  const Vec3 qvec = glm::cross(tvec, e1);
  const float v = glm::dot(r.direction, qvec) * inv_det;
  if (!(v >= 0.0f && u + v <= 1.0f)) return false;
  const float th = glm::dot(e2, qvec) * inv_det;
  if (!(th >= r.tmin && th <= tmax)) return false;
  t = th;
  b1 = u;
  b2 = v;
  return true;
}

// The double-precision re-evaluation of the three edge functions (Woop et al., listing 1,
// "fallback to test against edges using double precision").
void watertight_edges_double(float ax, float ay, float bx, float by, float cx, float cy,
                             float& u, float& v, float& w);

inline bool intersect_watertight(const RayData& r, const TrianglePoints& tri, float tmax,
                                 float& t, float& b1, float& b2) {
  // Vertices relative to the ray origin.
  const Vec3 a = tri.p0 - r.origin, b = tri.p1 - r.origin, c = tri.p2 - r.origin;
  // Shear and scale so the ray becomes the unit +z axis.
  const float ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
  const float bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
  const float cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
  // Scaled barycentrics: the 2D edge functions (U weighs p0, V p1, W p2).
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
  if (u == 0.0f || v == 0.0f || w == 0.0f) watertight_edges_double(ax, ay, bx, by, cx, cy, u, v, w);
  // Inside when all have the same sign (either winding: no back-face culling).
  if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
  const float det = u + v + w;
  if (det == 0.0f) return false;
  // Scaled hit distance, then the divide.
  const float az = r.sz * a[r.kz], bz = r.sz * b[r.kz], cz = r.sz * c[r.kz];
  const float tt = u * az + v * bz + w * cz;
  const float inv_det = 1.0f / det;
  const float th = tt * inv_det;
  if (!(th >= r.tmin && th <= tmax)) return false;
  t = th;
  b1 = v * inv_det;
  b2 = w * inv_det;
  return true;
}

template <IntersectTest Test>
inline bool intersect(const RayData& r, const TrianglePoints& tri, float tmax, float& t,
                      float& b1, float& b2) {
  if constexpr (Test == IntersectTest::moller)
    return intersect_moller(r, tri, tmax, t, b1, b2);
  else
    return intersect_watertight(r, tri, tmax, t, b1, b2);
}

// Closest-hit update of one triangle (the tie rule of ray.h).
template <IntersectTest Test>
inline void intersect_closest(const RayData& r, const TrianglePoints& tri, uint32_t id, Hit& best) {
  float t, b1, b2;
  if (intersect<Test>(r, tri, best.t, t, b1, b2) && closer(t, id, best)) {
    best.t = t;
    best.b1 = b1;
    best.b2 = b2;
    best.triangle = id;
  }
}

// Shadow-ray origin (Wachter, Binder 2019, "A fast and robust method for avoiding
// self-intersection", Ray Tracing Gems ch. 6): moves p along the unit geometric normal n
// by a fixed number of float ulps (256 per unit of n, in integer steps of the bit
// pattern), so the offset scales with |p| and holds at any distance from the origin; near
// the origin (|p_i| < 1/32), where ulps vanish, by the fixed distance n / 65536 instead.
Vec3 offset_ray_origin(Vec3 p, Vec3 n);

}  // namespace rlab::rc
