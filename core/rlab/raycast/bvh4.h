// The fast BVH beside the readable one (bvh.h): the binary SAH tree collapsed into a
// 4-wide tree, four child boxes tested at once in SSE, children visited nearest first,
// triangles stored four to a block and intersected four at once. What --algo raycast-bvh4
// traces; --algo raycast-bvh keeps the readable binary Bvh, whose counters lab 03 grades and
// whose nodes the ray inspector numbers. docs/raycast-fast.md explains it.
//
// Sources: Wald, Benthin, Boulos 2008, "Getting rid of packets: efficient SIMD single-ray
// traversal using multi-branching BVHs" (collapsing a binary SAH BVH into a 4-wide one,
// ordered traversal); Dammertz, Hanika, Keller 2008, "Shallow bounding volume hierarchies
// for fast SIMD ray tracing of incoherent rays" (QBVH node layout: the four children's
// boxes as SoA); Embree (Wald et al. 2014), its triangle4 blocks.
//
// Numeric contract: exactly the readable BVH's, hit for hit and bit for bit (t, b1, b2,
// id). The boxes are the binary tree's boxes (collapsing drops levels, never changes a
// box), tested with the same conservative slab test (Ize 2013: the far distance times
// 1 + 2 gamma(3)), evaluated lane-wise with the same operations in the same order; the
// triangle tests are intersect.h's Moller-Trumbore and watertight tests written lane-wise
// with the same operations in the same order (SSE arithmetic is IEEE single precision, and
// core compiles with -ffp-contract=off, so a lane rounds as the scalar code does); a lane
// whose watertight edge function is exactly 0 is re-evaluated in double by the same
// watertight_edges_double. Closest hits use ray.h's tie rule and pruning margin, so the
// visiting order never changes the result.
//
// Memory layout (bytes_per_triangle() reports it):
//   Bvh4Node   112 bytes: bounds[axis][lo, hi][child] (96) | child[4] (16).
//              child: kEmpty (no child), an inner node index, or kLeafBit | first block
//              << 4 | (blocks - 1) (a leaf of 1..16 blocks: build_bvh's max_leaf <= 64).
//   TriBlock4  160 bytes: p[vertex][axis][lane] (144) | id[lane] (16); unused lanes have
//              id kBackgroundId and a copy of lane 0's triangle (finite, never reported).
#pragma once

#include <rlab/raycast/bvh.h>

#include <vector>

namespace rlab::rc {

struct alignas(16) Bvh4Node {
  float bounds[3][2][4];
  uint32_t child[4];
};
static_assert(sizeof(Bvh4Node) == 112);

struct alignas(16) TriBlock4 {
  float p[3][3][4];
  uint32_t id[4];
};
static_assert(sizeof(TriBlock4) == 160);

struct Bvh4 {
  static constexpr uint32_t kEmpty = 0xFFFFFFFFu;
  static constexpr uint32_t kLeafBit = 0x80000000u;
  std::vector<Bvh4Node> nodes;  // nodes[0] is the root (none for an empty scene)
  std::vector<TriBlock4> blocks;
  size_t triangle_count = 0;
  int depth = 0;
  double build_ms = 0;  // the collapse alone (the binary build is the Bvh's build_ms)
  size_t bytes() const { return nodes.size() * sizeof(Bvh4Node) + blocks.size() * sizeof(TriBlock4); }
  double bytes_per_triangle() const {
    return triangle_count == 0 ? 0.0 : double(bytes()) / double(triangle_count);
  }
  // Filled lanes over all lanes of the blocks (1 when every block holds four triangles).
  double block_fill() const {
    return blocks.empty() ? 0.0 : double(triangle_count) / double(4 * blocks.size());
  }
};

// build_bvh, then collapse_bvh4 (build_ms: both; the binary tree is not kept).
Bvh4 build_bvh4(const std::vector<TrianglePoints>& triangles, const BvhBuildOptions& options = {});

// Collapses `bvh` (built by build_bvh) into the 4-wide tree: each node takes its binary
// children and keeps replacing the inner child of largest surface area by that child's
// two children until it has four (or only leaves are left).
Bvh4 collapse_bvh4(const Bvh& bvh);

// Closest hit in [ray.tmin, ray.tmax]; the same Hit as bvh_closest on the tree it was
// collapsed from (and as brute_closest). stats: boxes and triangles tested.
template <IntersectTest Test>
Hit bvh4_closest(const Bvh4& bvh, const RayData& ray, RayStats& stats);
// The same Hit, and for a hit the triangle's vertices (*vertices, untouched for a miss),
// copied from the leaf block it was found in: the same floats as the scene's triangle, but
// read from the cache lines the traversal just loaded instead of the scene's triangle
// array (a cache miss per hit pixel in the render path).
template <IntersectTest Test>
Hit bvh4_closest(const Bvh4& bvh, const RayData& ray, RayStats& stats, TrianglePoints* vertices);

// Any hit in [ray.tmin, ray.tmax] (shadow rays).
template <IntersectTest Test>
bool bvh4_any(const Bvh4& bvh, const RayData& ray, RayStats& stats);

}  // namespace rlab::rc
