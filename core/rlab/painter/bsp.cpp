// BSP tree build and back-to-front traversal (bsp.h).
// Sources: Fuchs, Kedem and Naylor 1980, "On visible surface generation by a priori tree
// structures", SIGGRAPH '80 (the tree, the in-order walk from the eye); Naylor 1993,
// "Constructing good partitioning trees", Graphics Interface (cost of splits vs balance,
// choosing among sampled candidates).
#include <rlab/painter/bsp.h>

#include <rlab/base/timing.h>
#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <cassert>
#include <string>

namespace rlab::painter {

namespace {

// SplitMix64 (Steele, Lea and Flood 2014): a seeded generator with a fixed sequence on
// every platform (std::uniform_int_distribution is not portable).
struct Rng {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  size_t below(size_t n) { return size_t(next() % uint64_t(n)); }
};

struct Work {
  int32_t node;
  int depth;
  std::vector<uint32_t> set;  // indices into the piece pool
};

struct Candidate {
  Plane plane;
  int64_t splitter = -1;  // pool index of the triangle whose plane this is; -1: axis plane
  double cost = 0;
};

std::string with_commas(size_t v) {
  std::string digits = std::to_string(v), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// The state of one build_bsp call: the piece pool (input triangles, then the pieces splits
// make), each piece's own plane, the tree so far and the nodes still to split.
struct BspBuilder {
  const BspOptions& options;
  double eps;
  BspTree tree;
  std::vector<Piece> pool;
  std::vector<Plane> planes;  // planes[i]: the plane of pool[i]'s source triangle
  Rng rng;
  std::vector<std::vector<uint32_t>> node_pieces;  // pool indices lying in each node's plane
  std::vector<Work> stack;
  // Scratch, reused from node to node.
  std::vector<uint32_t> sample, on, front, back;
  std::vector<Piece> split_front, split_back;

  BspBuilder(const BspOptions& o, double plane_eps, std::vector<Piece> pieces)
      : options(o), eps(plane_eps), pool(std::move(pieces)), rng{o.seed} {}

  bool valid(uint32_t i) const { return planes[i].n != glm::dvec3(0.0); }

  // Triangle planes of the set: `candidates` seeded picks (one for BspSplitter::random),
  // else the first valid one. Empty: the set holds only degenerate triangles.
  std::vector<Candidate> triangle_candidates(const std::vector<uint32_t>& set) {
    std::vector<Candidate> candidates;
    const int tries = options.splitter == BspSplitter::random ? 1 : std::max(1, options.candidates);
    for (int k = 0; k < tries; ++k) {
      for (int attempt = 0; attempt < 8; ++attempt) {
        uint32_t i = set[rng.below(set.size())];
        if (valid(i)) {
          candidates.push_back({planes[i], int64_t(i), 0});
          break;
        }
      }
    }
    if (candidates.empty())
      for (uint32_t i : set)
        if (valid(i)) {
          candidates.push_back({planes[i], int64_t(i), 0});
          break;
        }
    return candidates;
  }

  // Naylor's heuristic: adds the three axis planes through the sample's median centroid,
  // then costs every candidate on a sample of the set (strided from a random start):
  // split_weight * spanning + |front - back|.
  void score(std::vector<Candidate>& candidates, const std::vector<uint32_t>& set) {
    const size_t m = std::min(set.size(), size_t(std::max(1, options.sample)));
    sample.clear();
    const size_t start = rng.below(set.size());
    for (size_t k = 0; k < m; ++k) sample.push_back(set[(start + k * set.size() / m) % set.size()]);
    if (options.axis_planes && set.size() >= 8) {
      for (int axis = 0; axis < 3; ++axis) {
        std::vector<float> c(sample.size());
        for (size_t k = 0; k < sample.size(); ++k) {
          const Piece& p = pool[sample[k]];
          c[k] = (p.p[0][axis] + p.p[1][axis] + p.p[2][axis]) / 3.0f;
        }
        std::nth_element(c.begin(), c.begin() + ptrdiff_t(c.size() / 2), c.end());
        Plane plane;
        plane.n[axis] = 1.0;
        plane.d = double(c[c.size() / 2]);
        candidates.push_back({plane, -1, 0});
      }
    }
    for (Candidate& cand : candidates) {
      int64_t f = 0, b = 0, s = 0;
      for (uint32_t i : sample) {
        Side side = classify(pool[i], cand.plane, eps);
        f += side == Side::front;
        b += side == Side::back;
        s += side == Side::spanning;
      }
      cand.cost = options.split_weight * double(s) + double(std::abs(f - b));
      // An axis plane consumes no triangle: it must put triangles on both sides.
      if (cand.splitter < 0 && (f + s == 0 || b + s == 0)) cand.cost = 1e300;
    }
  }

  // Sorts the set into on / front / back by the candidate's plane, splitting the triangles
  // that span it (their pieces join the pool, with their source's plane).
  void partition(const Candidate& cand, const std::vector<uint32_t>& set) {
    on.clear();
    front.clear();
    back.clear();
    for (uint32_t i : set) {
      Side side = int64_t(i) == cand.splitter ? Side::on : classify(pool[i], cand.plane, eps);
      if (side == Side::on) on.push_back(i);
      else if (side == Side::front) front.push_back(i);
      else if (side == Side::back) back.push_back(i);
      else {
        split_front.clear();
        split_back.clear();
        split_piece(pool[i], cand.plane, eps, split_front, split_back);
        tree.splits++;
        for (const Piece& p : split_front) {
          front.push_back(uint32_t(pool.size()));
          pool.push_back(p);
          planes.push_back(planes[i]);
        }
        for (const Piece& p : split_back) {
          back.push_back(uint32_t(pool.size()));
          pool.push_back(p);
          planes.push_back(planes[i]);
        }
      }
    }
  }

  // Partitions the set by the lowest-cost candidate (ties to the earliest; triangle planes
  // come first); an axis plane that makes no progress is undone and the best triangle plane
  // used instead. Returns the candidate used.
  size_t split(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& set) {
    size_t best = 0;
    for (size_t k = 1; k < candidates.size(); ++k)
      if (candidates[k].cost < candidates[best].cost) best = k;
    const size_t pool_before = pool.size(), splits_before = tree.splits;
    partition(candidates[best], set);
    if (candidates[best].splitter < 0 && on.empty() &&
        (front.empty() || back.empty() || std::max(front.size(), back.size()) >= set.size())) {
      size_t tri = 0;
      for (size_t k = 1; k < candidates.size(); ++k)
        if (candidates[k].splitter >= 0 && candidates[k].cost < candidates[tri].cost) tri = k;
      pool.resize(pool_before);
      planes.resize(pool_before);
      tree.splits = splits_before;
      partition(candidates[tri], set);
      best = tri;
    }
    return best;
  }

  // The node takes the plane and the pieces on it; front and back become child nodes.
  void add_children(const Work& work, const Plane& plane) {
    tree.nodes[size_t(work.node)].plane = plane;
    node_pieces[size_t(work.node)] = on;
    for (int side = 0; side < 2; ++side) {
      std::vector<uint32_t>& child = side == 0 ? front : back;
      if (child.empty()) continue;
      int32_t index = int32_t(tree.nodes.size());
      (side == 0 ? tree.nodes[size_t(work.node)].front : tree.nodes[size_t(work.node)].back) = index;
      tree.nodes.push_back({});
      node_pieces.emplace_back();
      stack.push_back({index, work.depth + 1, std::move(child)});
      child = {};
    }
  }

  // Lays the pieces out node by node (BspNode::first, count) and counts the split triangles.
  void lay_out(size_t source_triangles) {
    std::vector<uint32_t> pieces_of_source(source_triangles, 0);
    for (size_t n = 0; n < tree.nodes.size(); ++n) {
      tree.nodes[n].first = uint32_t(tree.pieces.size());
      tree.nodes[n].count = uint32_t(node_pieces[n].size());
      for (uint32_t i : node_pieces[n]) {
        tree.pieces.push_back(pool[i]);
        pieces_of_source[pool[i].source]++;
      }
    }
    for (uint32_t c : pieces_of_source) tree.split_triangles += c > 1;
  }
};

}  // namespace

Expected<BspTree> build_bsp(const WorldGeometry& world, const BspOptions& options) {
  auto t0 = Clock::now();
  if (world.triangles.size() > kMaxBspTriangles)
    return make_error("painter-bsp: the scene has " + with_commas(world.triangles.size()) +
                      " triangles, more than the " + with_commas(kMaxBspTriangles) +
                      " an exact BSP tree is built for (kMaxBspTriangles); use painter or zbuffer");
  // Set up: the pool of the scene's triangles and their planes; the root holds them all.
  Aabb bounds;
  for (const Vec3& p : world.positions) bounds.extend(p);
  BspBuilder b(options, plane_epsilon(bounds), pieces_from_world(world));
  b.tree.input_triangles = world.triangles.size();
  b.planes.resize(b.pool.size());
  for (size_t i = 0; i < b.pool.size(); ++i) b.planes[i] = piece_plane(b.pool[i]);
  if (!b.pool.empty()) {
    Work root{0, 1, {}};
    root.set.resize(b.pool.size());
    for (uint32_t i = 0; i < uint32_t(b.pool.size()); ++i) root.set[i] = i;
    b.tree.nodes.push_back({});
    b.node_pieces.emplace_back();
    b.stack.push_back(std::move(root));
  }
  while (!b.stack.empty()) {
    Work work = std::move(b.stack.back());
    b.stack.pop_back();
    b.tree.depth = std::max(b.tree.depth, work.depth);
    // Choose the candidates: triangle planes (seeded picks), plus axis planes for the
    // heuristic, which costs them all.
    std::vector<Candidate> candidates = b.triangle_candidates(work.set);
    if (candidates.empty()) {  // only degenerate triangles: a leaf, drawn in any order
      b.node_pieces[size_t(work.node)] = work.set;
      continue;
    }
    if (options.splitter == BspSplitter::heuristic && work.set.size() > 1)
      b.score(candidates, work.set);
    // Partition the node's triangles by the chosen plane, splitting those that span it.
    const size_t best = b.split(candidates, work.set);
    if (b.pool.size() > options.max_pieces)
      return make_error("painter-bsp: the tree needs more than " + with_commas(options.max_pieces) +
                        " pieces for these " + with_commas(world.triangles.size()) +
                        " triangles (kMaxBspPieces, about 80 bytes each); use painter-newell or zbuffer");
    // Keep the coplanar pieces in the node; queue the two sides as its children.
    b.add_children(work, candidates[best].plane);
  }
  b.lay_out(world.triangles.size());
  b.tree.build_ms = ms_since(t0);
  return std::move(b.tree);
}

std::vector<uint32_t> back_to_front(const BspTree& tree, Vec3 eye) {
  std::vector<uint32_t> order;
  order.reserve(tree.pieces.size());
  if (tree.nodes.empty()) return order;
  // (node, stage): stage 0 = visit the far side first; stage 1 = the node, then the near side.
  std::vector<std::pair<int32_t, int>> stack{{0, 0}};
  while (!stack.empty()) {
    auto [n, stage] = stack.back();
    stack.pop_back();
    const BspNode& node = tree.nodes[size_t(n)];
    const bool eye_in_front = node.plane.distance(eye) >= 0.0;
    const int32_t near_child = eye_in_front ? node.front : node.back;
    const int32_t far_child = eye_in_front ? node.back : node.front;
    if (stage == 0) {
      stack.push_back({n, 1});
      if (far_child >= 0) stack.push_back({far_child, 0});
    } else {
      for (uint32_t k = node.first; k < node.first + node.count; ++k) order.push_back(k);
      if (near_child >= 0) stack.push_back({near_child, 0});
    }
  }
  return order;
}

Expected<PainterPlan> plan_bsp(const WorldGeometry& world, const Camera& camera,
                               const RenderSettings& settings, const BspOptions& options) {
  Expected<BspPlan> traced = plan_bsp_traced(world, camera, settings, options);
  if (!traced) return make_error(traced.error());
  return std::move(traced->plan);
}

Expected<BspPlan> plan_bsp_traced(const WorldGeometry& world, const Camera& camera,
                                  const RenderSettings& settings, const BspOptions& options) {
  auto t0 = Clock::now();
  Expected<BspTree> tree = build_bsp(world, options);
  if (!tree) return make_error(tree.error());
  auto t1 = Clock::now();
  std::vector<uint32_t> pieces = back_to_front(*tree, camera.position);
  double traverse_ms = ms_since(t1);
  BspPlan out;
  PainterPlan& plan = out.plan;
  PieceGeometry geometry = project_pieces(tree->pieces, camera, settings);
  plan.order = screen_order(geometry, pieces);
  plan.geometry = std::move(geometry.screen);
  plan.extra["bsp_build_ms"] = tree->build_ms;
  plan.extra["traverse_ms"] = traverse_ms;
  plan.extra["bsp_nodes"] = double(tree->nodes.size());
  plan.extra["bsp_depth"] = double(tree->depth);
  plan.extra["bsp_split_triangles"] = double(tree->split_triangles);
  plan.extra["bsp_splits"] = double(tree->splits);
  plan.extra["bsp_pieces"] = double(tree->pieces.size());
  plan.extra["pieces_per_triangle"] =
      world.triangles.empty() ? 0.0 : double(tree->pieces.size()) / double(world.triangles.size());
  plan.plan_ms = ms_since(t0);
  // Outside the timed plan: the screen triangle -> piece map (first[k] .. first[k + 1] are
  // piece k's screen triangles) and the world box.
  out.piece_of_triangle.resize(plan.geometry.triangles.size());
  for (uint32_t k = 0; k + 1 < uint32_t(geometry.first.size()); ++k)
    for (uint32_t i = geometry.first[k]; i < geometry.first[k + 1]; ++i) out.piece_of_triangle[i] = k;
  for (const Vec3& p : world.positions) out.bounds.extend(p);
  out.tree = std::move(*tree);
  return out;
}

BspLayout bsp_layout(const BspTree& tree) {
  BspLayout layout;
  const size_t n = tree.nodes.size();
  layout.parent.assign(n, -1);
  layout.depth.assign(n, 1);
  layout.subtree_pieces.assign(n, 0);
  layout.node_of_piece.assign(tree.pieces.size(), -1);
  // Children are created after their parent (build_bsp pushes them as it splits), so one
  // forward pass sets depths and a backward pass sums the subtrees bottom-up.
  for (size_t i = 0; i < n; ++i) {
    const BspNode& node = tree.nodes[i];
    for (int32_t child : {node.front, node.back}) {
      if (child < 0) continue;
      assert(size_t(child) > i);
      layout.parent[size_t(child)] = int32_t(i);
      layout.depth[size_t(child)] = layout.depth[i] + 1;
    }
    for (uint32_t k = node.first; k < node.first + node.count; ++k) layout.node_of_piece[k] = int32_t(i);
  }
  for (size_t i = n; i-- > 0;) {
    const BspNode& node = tree.nodes[i];
    layout.subtree_pieces[i] += node.count;
    if (layout.parent[i] >= 0) layout.subtree_pieces[size_t(layout.parent[i])] += layout.subtree_pieces[i];
  }
  return layout;
}

std::vector<int32_t> bsp_path(const BspLayout& layout, int32_t node) {
  std::vector<int32_t> path;
  for (int32_t n = node; n >= 0; n = layout.parent[size_t(n)]) path.push_back(n);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace rlab::painter

namespace rlab {

Expected<Frame> render_painter_bsp(const Scene& scene, const Camera& camera,
                                   const RenderSettings& settings) {
  WorldGeometry world = flatten(scene);
  Expected<painter::PainterPlan> plan = painter::plan_bsp(world, camera, settings);
  if (!plan) return make_error(plan.error());
  raster::ScreenGeometry original = raster::project_triangles(world, camera, settings);
  return painter::finish_painter(std::move(*plan), original, scene, world, camera, settings);
}

}  // namespace rlab
