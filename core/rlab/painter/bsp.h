// Binary space partitioning tree for a priori visibility order (Fuchs, Kedem and Naylor
// 1980, "On visible surface generation by a priori tree structures", SIGGRAPH '80): the
// world triangles are partitioned once by splitting planes; at draw time an in-order walk
// that visits, at each node, the side away from the eye, then the node's own (coplanar)
// triangles, then the eye's side, yields an exact back-to-front order for any eye point.
// Triangles spanning a plane are split (pieces.h), which is how the tree resolves depth
// cycles and interpenetration.
//
// Splitting-plane choice (documented in docs/painter.md, measured in bench_painter):
// - heuristic (default): among kCandidates planes (triangle planes picked with a seeded
//   generator, plus the three axis-aligned planes through the median centroid of the
//   sample), take the lowest cost = split_weight * splits + |front - back|, both counted
//   on a sample of at most kSample triangles of the node (so a level costs O(n), not
//   O(n * candidates)). The split weight (default 16) trades extra pieces against depth:
//   on the bunny, weight 4 gives 4.2 pieces per triangle at depth 34, 16 gives 2.8 at 175.
//   The axis-aligned candidates are an addition to FKN's polygon planes: on a convex
//   surface every polygon plane has all other polygons on one side, so a pure
//   autopartition degenerates into a chain of depth n (O(n^2) build).
// - random: one triangle plane picked uniformly with the seeded generator (FKN's baseline).
// Degenerate triangles never give a plane; a node of only degenerate triangles is a leaf.
//
// Limits: the input is refused above kMaxBspTriangles, and the build stops with an error
// when the pieces would exceed kMaxBspPieces (each piece costs ~80 bytes: 320 MB).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/painter/painter_frame.h>
#include <rlab/painter/pieces.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <vector>

namespace rlab::painter {

inline constexpr size_t kMaxBspTriangles = size_t(1) << 21;  // 2,097,152
inline constexpr size_t kMaxBspPieces = size_t(1) << 22;     // 4,194,304

enum class BspSplitter { heuristic, random };

struct BspOptions {
  BspSplitter splitter = BspSplitter::heuristic;
  double split_weight = 16.0;
  int candidates = 12;  // triangle planes tried per node (heuristic)
  int sample = 256;     // triangles each candidate is scored on
  bool axis_planes = true;  // add the three axis-aligned candidates (heuristic)
  uint32_t seed = 1980u;
  size_t max_pieces = kMaxBspPieces;
};

struct BspNode {
  Plane plane;            // unit normal
  int32_t front = -1;     // child on the positive side, -1 for none
  int32_t back = -1;
  uint32_t first = 0;     // the node's coplanar pieces: pieces[first, first + count)
  uint32_t count = 0;
};

struct BspTree {
  std::vector<BspNode> nodes;  // nodes[0] is the root (empty tree: no nodes)
  std::vector<Piece> pieces;   // grouped by node
  size_t input_triangles = 0;
  size_t split_triangles = 0;  // scene triangles cut into two or more pieces
  size_t splits = 0;           // plane cuts performed
  int depth = 0;               // longest root-to-leaf path in nodes (a single node: 1)
  double build_ms = 0;
};

// Builds the tree over every scene triangle (the tree does not depend on the camera).
// Errors name the limit that was hit.
Expected<BspTree> build_bsp(const WorldGeometry& world, const BspOptions& options = {});

// Piece indices from back to front as seen from `eye` (iterative in-order walk).
std::vector<uint32_t> back_to_front(const BspTree& tree, Vec3 eye);

// Build, walk from the camera, project the pieces: what painter-bsp draws. extra:
// bsp_build_ms, traverse_ms, bsp_nodes, bsp_depth, bsp_split_triangles, bsp_splits,
// bsp_pieces, pieces_per_triangle.
Expected<PainterPlan> plan_bsp(const WorldGeometry& world, const Camera& camera,
                               const RenderSettings& settings, const BspOptions& options = {});

// The tree's shape, derived from its nodes (the tree is not changed): what the app's
// step-through shows for the piece drawn at step k, and what the tests check the order by.
struct BspLayout {
  std::vector<int32_t> parent;          // per node; -1 for the root
  std::vector<int> depth;               // per node; the root is 1 (as BspTree::depth)
  std::vector<uint32_t> subtree_pieces; // per node: pieces in its subtree, its own included
  std::vector<int32_t> node_of_piece;   // per piece: the node whose range holds it
};
BspLayout bsp_layout(const BspTree& tree);

// The nodes from the root down to `node` (both included); empty for node < 0.
std::vector<int32_t> bsp_path(const BspLayout& layout, int32_t node);

// plan_bsp, keeping what it drew from: the tree, and for every screen triangle of
// plan.geometry the tree piece it is (part of: the near plane may clip a piece into
// several screen triangles). bounds: the world positions' box (the planes' outlines).
struct BspPlan {
  PainterPlan plan;
  BspTree tree;
  std::vector<uint32_t> piece_of_triangle;  // plan.geometry.triangles.size() entries
  Aabb bounds;
};
Expected<BspPlan> plan_bsp_traced(const WorldGeometry& world, const Camera& camera,
                                  const RenderSettings& settings, const BspOptions& options = {});

}  // namespace rlab::painter

namespace rlab {

// --algo painter-bsp.
Expected<Frame> render_painter_bsp(const Scene& scene, const Camera& camera,
                                   const RenderSettings& settings);

}  // namespace rlab
