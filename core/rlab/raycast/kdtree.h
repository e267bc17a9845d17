// kd-tree: the lecture's "Binary Space Partitioning (BSP) trees" with axis-aligned
// splitting planes, built with the surface area heuristic, traversed front to back.
//
// Sources: Havran 2000, "Heuristic ray shooting algorithms" (PhD thesis; SAH kd-tree,
// recursive traversal TA_B^rec); Wald, Havran 2006, "On building fast kd-trees for ray
// tracing, and on doing that in O(N log N)" (SAH with the empty-space bonus, cost
// constants); pbrt-v3 sec. 4.4 (8-byte node layout, traversal with a todo stack).
// The build bins the candidate planes (32 per axis at each node) instead of sweeping
// sorted events: O(N log N) and close to the exact sweep in quality. Triangle boxes are
// clipped to the cell (not the triangles themselves), the usual simplification.
//
// Memory layout:
//   KdNode 8 bytes: split (float) or first (uint32) | bits (uint32).
//          bits & 3 = split axis (0, 1, 2) or 3 for a leaf; bits >> 2 = index of the
//          child above the plane (the child below is the next node) or the leaf's count.
//   refs   4 bytes per triangle reference (a triangle straddling a plane is in both
//          children, so there are more references than triangles).
//   triangles 36 bytes per triangle, in scene id order.
//
// Robustness: a triangle touching the plane goes to both sides; the traversal widens each
// cell's [tmin, tmax] by kPruneMargin around the plane distance, so a hit on a cell
// boundary is never lost; hits are accepted anywhere along the ray (not only inside the
// current cell) and the tie rule of ray.h picks the same triangle as brute force. The
// depth is capped at 8 + 1.3 log2 N (Havran), so degenerate input terminates.
#pragma once

#include <rlab/raycast/bvh.h>  // RayRecord, ray_box
#include <rlab/raycast/intersect.h>

#include <vector>

namespace rlab::rc {

struct KdNode {
  union {
    float split;
    uint32_t first;
  };
  uint32_t bits;
  bool leaf() const { return (bits & 3u) == 3u; }
  int axis() const { return int(bits & 3u); }
  uint32_t above() const { return bits >> 2; }
  uint32_t count() const { return bits >> 2; }
};
static_assert(sizeof(KdNode) == 8);

struct KdBuildOptions {
  float traversal_cost = 1.0f;  // C_t relative to one triangle test
  float empty_bonus = 0.2f;     // cost reduction when one side is empty (Wald, Havran: 0.8 factor)
  int max_depth = 0;            // 0: 8 + 1.3 log2 N
  int max_leaf = 2;             // stop at or below this many triangles
};

struct KdTree {
  std::vector<KdNode> nodes;
  std::vector<uint32_t> refs;  // scene ids referenced by the leaves
  std::vector<TrianglePoints> triangles;
  Aabb bounds;
  int depth = 0;
  double build_ms = 0;
  size_t bytes() const {
    return nodes.size() * sizeof(KdNode) + refs.size() * sizeof(uint32_t) +
           triangles.size() * sizeof(TrianglePoints);
  }
  double bytes_per_triangle() const {
    return triangles.empty() ? 0.0 : double(bytes()) / double(triangles.size());
  }
};

KdTree build_kdtree(const std::vector<TrianglePoints>& triangles, const KdBuildOptions& options = {});

template <IntersectTest Test>
Hit kd_closest(const KdTree& tree, const RayData& ray, RayStats& stats, RayRecord* record = nullptr);

template <IntersectTest Test>
bool kd_any(const KdTree& tree, const RayData& ray, RayStats& stats);

}  // namespace rlab::rc
