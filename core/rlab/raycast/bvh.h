// Bounding volume hierarchy over triangles: binned SAH build, flattened compact nodes,
// nearest-child-first traversal with early exit, closest hit and any hit.
//
// Sources: Goldsmith, Salmon 1987 and MacDonald, Booth 1990 (the surface area heuristic);
// Wald 2007, "On fast construction of SAH-based bounding volume hierarchies" (binning);
// Ize 2013, "Robust BVH ray traversal", JCGT 2(2) (the conservative slab test);
// madmann91/bvh and pbrt-v4 sec. 7.3 (flattened layout).
//
// Memory layout (bytes_per_triangle() reports it; the target is <= 64):
//   BvhNode   32 bytes: lo (12) | first (4) | hi (12) | count (4).
//             Leaf: count > 0 triangles starting at `first` in the reordered arrays.
//             Inner: count == 0, children at `first` and `first + 1` (allocated in pairs,
//             so one index serves both).
//   triangles 36 bytes per triangle (p0, p1, p2), reordered so each leaf is contiguous.
//   ids        4 bytes per triangle: the scene triangle id of each reordered triangle.
//
// Robustness: the slab test multiplies the far distance by 1 + 2 gamma(3) (Ize 2013), so
// a ray that hits a triangle never misses a box around it through rounding; a watertight
// triangle test therefore stays watertight inside the BVH. Degenerate input (all
// centroids at one point, zero-area or coincident triangles, flat scenes) is split at the
// object median when the SAH cannot separate it, so leaves stay small and the build ends.
#pragma once

#include <rlab/raycast/intersect.h>

#include <vector>

namespace rlab::rc {

struct BvhNode {
  Vec3 lo;
  uint32_t first;
  Vec3 hi;
  uint32_t count;
};
static_assert(sizeof(BvhNode) == 32);

struct BvhBuildOptions {
  int bins = 16;                 // SAH candidates per axis
  // C_t relative to one triangle test (C_i = 1). 3 (not 1) makes leaves of ~2-4 triangles:
  // on the bunny 54.6 instead of 74.5 bytes per triangle, and no slower (fewer nodes to visit).
  float traversal_cost = 3.0f;
  int max_leaf = 8;              // leaves never hold more (the object median enforces it)
  int threads = 0;               // 0: every core; the tree is the same for any value
};

struct Bvh {
  std::vector<BvhNode> nodes;  // nodes[0] is the root
  std::vector<TrianglePoints> triangles;
  std::vector<uint32_t> ids;
  int depth = 0;
  double build_ms = 0;
  size_t bytes() const {
    return nodes.size() * sizeof(BvhNode) + triangles.size() * sizeof(TrianglePoints) +
           ids.size() * sizeof(uint32_t);
  }
  double bytes_per_triangle() const { return ids.empty() ? 0.0 : double(bytes()) / double(ids.size()); }
};

// Builds over triangles[i] with id i.
Bvh build_bvh(const std::vector<TrianglePoints>& triangles, const BvhBuildOptions& options = {});

// What one ray touched, for the ray inspector (only filled when a record is passed).
struct RayRecord {
  std::vector<uint32_t> nodes;      // node indices whose box was tested, in order
  std::vector<uint32_t> triangles;  // scene triangle ids tested, in order
};

// Closest hit in [ray.tmin, ray.tmax] (the tie rule of ray.h); hit.triangle is a scene id.
template <IntersectTest Test>
Hit bvh_closest(const Bvh& bvh, const RayData& ray, RayStats& stats, RayRecord* record = nullptr);

// Any hit in [ray.tmin, ray.tmax]: true as soon as one triangle is hit (shadow rays).
template <IntersectTest Test>
bool bvh_any(const Bvh& bvh, const RayData& ray, RayStats& stats);

// Slab test of Ize 2013 on a box: clips [tn, tf] (in: the ray's range) to the box; the
// far distance is multiplied by 1 + 2 gamma(3) so rounding never loses a hit on the
// boundary. An axis the ray is parallel to (d_i = 0, e.g. a ray along an axis-aligned
// edge) keeps the whole range when lo_i <= o_i <= hi_i, boundary included.
inline bool ray_box_interval(const RayData& r, const Vec3& lo, const Vec3& hi, float& tn, float& tf) {
  constexpr float kRobust = 1.0f + 2.0f * (3.0f * 0x1p-24f) / (1.0f - 3.0f * 0x1p-24f);
  if (!r.parallel) [[likely]] {
    float t0x = (lo.x - r.origin.x) * r.inv_dir.x, t1x = (hi.x - r.origin.x) * r.inv_dir.x;
    float t0y = (lo.y - r.origin.y) * r.inv_dir.y, t1y = (hi.y - r.origin.y) * r.inv_dir.y;
    float t0z = (lo.z - r.origin.z) * r.inv_dir.z, t1z = (hi.z - r.origin.z) * r.inv_dir.z;
    tn = std::max(std::max(std::min(t0x, t1x), std::min(t0y, t1y)), std::max(std::min(t0z, t1z), tn));
    tf = std::min(std::min(std::max(t0x, t1x), std::max(t0y, t1y)), std::min(std::max(t0z, t1z), tf));
  } else {
    for (int a = 0; a < 3; ++a) {
      if (r.inv_dir[a] == 0.0f) {
        if (!(r.origin[a] >= lo[a] && r.origin[a] <= hi[a])) return false;
        continue;
      }
      float t0 = (lo[a] - r.origin[a]) * r.inv_dir[a], t1 = (hi[a] - r.origin[a]) * r.inv_dir[a];
      tn = std::max(tn, std::min(t0, t1));
      tf = std::min(tf, std::max(t0, t1));
    }
  }
  tf *= kRobust;
  return tn <= tf;
}

// Entry distance of the box within [r.tmin, tmax], or +inf when missed.
inline float ray_box(const RayData& r, const Vec3& lo, const Vec3& hi, float tmax) {
  float tn = r.tmin, tf = tmax;
  return ray_box_interval(r, lo, hi, tn, tf) ? tn : kInfinity;
}

}  // namespace rlab::rc
