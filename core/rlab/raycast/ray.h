// Rays and hits for the ray casters (lecture 8, "Ray Tracing": a viewing ray per pixel and
// its nearest intersection among all triangles).
//
// Numeric contract:
// - A ray is o + t d for t in [tmin, tmax]; d need not be unit length (primary rays are).
// - The closest hit is the smallest (t, triangle id) in lexicographic order: when two
//   triangles are hit at exactly the same t (a ray through a shared edge or vertex), the
//   lower id wins. Brute force, BVH and kd-tree all apply this rule, so they return exactly
//   the same hit whatever order they visit the triangles in.
// - RayData holds what every test precomputes once per ray: the reciprocal direction for
//   the slab tests, and the axis permutation and shear of the watertight test (Woop,
//   Benthin, Wald 2013, sec. 3).
#pragma once

#include <rlab/base/math.h>

#include <cstdint>

namespace rlab::rc {

struct Ray {
  Vec3 origin{0.0f};
  Vec3 direction{0.0f, 0.0f, -1.0f};
  float tmin = 0.0f;
  float tmax = kInfinity;
};

struct Hit {
  float t = kInfinity;
  float b1 = 0.0f, b2 = 0.0f;  // barycentrics of vertices 1 and 2; b0 = 1 - b1 - b2
  uint32_t triangle = 0xFFFFFFFFu;
  bool valid() const { return triangle != 0xFFFFFFFFu; }
};

// Pruning margin: a subtree (box or kd-tree cell) whose entry distance exceeds the current
// closest t by less than this factor is still visited. Two triangles hit at one point
// (through a shared edge) get t values a few ulps apart, and the entry distance of the
// cell around the second one is itself rounded, so pruning at exactly best.t could skip a
// hit that wins the tie rule; 1e-5 (about 170 ulps) keeps the result exactly the brute
// force one for a negligible amount of extra work.
inline constexpr float kPruneMargin = 1.0f + 1e-5f;

// True when (t, id) is closer than the current closest hit (the tie rule above).
inline bool closer(float t, uint32_t id, const Hit& best) {
  return t < best.t || (t == best.t && id < best.triangle);
}

struct RayData {
  Vec3 origin, direction;
  Vec3 inv_dir;  // 1 / d where |d_i| >= 1e-30; 0 on the other (parallel) axes
  bool parallel;  // some |d_i| < 1e-30: the slab tests take the exact parallel branch
  int kx, ky, kz;  // watertight: kz = dominant axis; kx, ky keep the winding
  float sx, sy, sz;  // watertight shear: sx = dx/dz, sy = dy/dz, sz = 1/dz (permuted axes)
  float tmin, tmax;
};

inline RayData make_ray_data(const Ray& r) {
  RayData rd;
  rd.origin = r.origin;
  rd.direction = r.direction;
  rd.tmin = r.tmin;
  rd.tmax = r.tmax;
  rd.parallel = false;
  for (int i = 0; i < 3; ++i) {
    float d = r.direction[i];
    bool par = std::fabs(d) < 1e-30f;  // 0 (or a denormal): 1/d would be inf and 0 * inf NaN
    rd.parallel |= par;
    rd.inv_dir[i] = par ? 0.0f : 1.0f / d;
  }
  // Dominant axis kz; swap kx and ky when d_kz < 0 so the triangle winding is preserved.
  Vec3 a = glm::abs(r.direction);
  rd.kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
  rd.kx = (rd.kz + 1) % 3;
  rd.ky = (rd.kx + 1) % 3;
  if (r.direction[rd.kz] < 0.0f) {
    int tmp = rd.kx;
    rd.kx = rd.ky;
    rd.ky = tmp;
  }
  rd.sx = r.direction[rd.kx] / r.direction[rd.kz];
  rd.sy = r.direction[rd.ky] / r.direction[rd.kz];
  rd.sz = 1.0f / r.direction[rd.kz];
  return rd;
}

// Per-ray work counters (what the heat maps show).
struct RayStats {
  uint32_t triangle_tests = 0;
  uint32_t node_tests = 0;  // BVH: boxes tested; kd-tree: nodes visited
};

}  // namespace rlab::rc
