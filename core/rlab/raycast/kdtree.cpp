// SAH kd-tree build (binned planes) and front-to-back traversal; see kdtree.h.
#include <rlab/raycast/kdtree.h>

#include <rlab/base/timing.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace rlab::rc {

namespace {

constexpr int kBins = 32;
constexpr int kStackSize = 128;  // > the depth cap 8 + 1.3 * 32

float half_area(Vec3 e) { return e.x * e.y + e.y * e.z + e.z * e.x; }

struct KdBuilder {
  const std::vector<Aabb>& boxes;  // per triangle
  KdTree& tree;
  KdBuildOptions options;

  void make_leaf(uint32_t node, const std::vector<uint32_t>& ids) {
    tree.nodes[node].first = uint32_t(tree.refs.size());
    tree.nodes[node].bits = (uint32_t(ids.size()) << 2) | 3u;
    tree.refs.insert(tree.refs.end(), ids.begin(), ids.end());
  }

  void build(uint32_t node, const Aabb& cell, std::vector<uint32_t>& ids, int depth, int bad) {
    tree.depth = std::max(tree.depth, depth);
    const size_t n = ids.size();
    if (n <= size_t(options.max_leaf) || depth >= options.max_depth) return make_leaf(node, ids);

    // Binned SAH over the planes i / kBins of the cell on each axis: N_left counts the
    // (cell-clipped) boxes starting below the plane, N_right those ending above it.
    const Vec3 extent = cell.extent();
    const float inv_area = 1.0f / half_area(extent);
    float best_cost = kInfinity, best_split = 0.0f;
    int best_axis = -1;
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0.0f)) continue;
      const float scale = float(kBins) / extent[axis];
      std::array<uint32_t, kBins> starts{}, ends{};
      for (uint32_t id : ids) {
        const Aabb& b = boxes[id];
        float lo = std::max(b.lo[axis], cell.lo[axis]), hi = std::min(b.hi[axis], cell.hi[axis]);
        starts[size_t(std::clamp(int((lo - cell.lo[axis]) * scale), 0, kBins - 1))]++;
        ends[size_t(std::clamp(int((hi - cell.lo[axis]) * scale), 0, kBins - 1))]++;
      }
      uint32_t n_left = 0, n_right = uint32_t(n);
      for (int i = 1; i < kBins; ++i) {
        n_left += starts[size_t(i - 1)];
        n_right -= ends[size_t(i - 1)];
        const float split = cell.lo[axis] + float(i) * extent[axis] / float(kBins);
        if (!(split > cell.lo[axis] && split < cell.hi[axis])) continue;
        Vec3 el = extent, er = extent;
        el[axis] = split - cell.lo[axis];
        er[axis] = cell.hi[axis] - split;
        float bonus = (n_left == 0 || n_right == 0) ? 1.0f - options.empty_bonus : 1.0f;
        float cost = options.traversal_cost +
                     bonus * (half_area(el) * float(n_left) + half_area(er) * float(n_right)) * inv_area;
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_split = split;
        }
      }
    }
    // Leaf when no plane pays off. (pbrt allows a few unprofitable splits in a row; with
    // C_t = C_i each of them doubles the straddling references, so none is allowed here.)
    const float leaf_cost = float(n);
    if (best_cost >= leaf_cost) ++bad;
    if (best_axis < 0 || bad >= 1) return make_leaf(node, ids);

    // Classify: below when the box starts below the plane, above when it ends above it,
    // both when it straddles; a triangle lying in the plane goes below.
    std::vector<uint32_t> below, above;
    below.reserve(n);
    above.reserve(n);
    for (uint32_t id : ids) {
      const Aabb& b = boxes[id];
      bool l = b.lo[best_axis] < best_split, r = b.hi[best_axis] > best_split;
      if (l || !r) below.push_back(id);
      if (r) above.push_back(id);
    }
    std::vector<uint32_t>().swap(ids);
    Aabb cell_below = cell, cell_above = cell;
    cell_below.hi[best_axis] = best_split;
    cell_above.lo[best_axis] = best_split;
    tree.nodes[node].split = best_split;
    const uint32_t below_index = uint32_t(tree.nodes.size());
    tree.nodes.push_back({});
    build(below_index, cell_below, below, depth + 1, bad);
    const uint32_t above_index = uint32_t(tree.nodes.size());
    tree.nodes.push_back({});
    tree.nodes[node].bits = (above_index << 2) | uint32_t(best_axis);
    build(above_index, cell_above, above, depth + 1, bad);
  }
};

}  // namespace

KdTree build_kdtree(const std::vector<TrianglePoints>& triangles, const KdBuildOptions& opt) {
  auto t0 = Clock::now();
  KdTree tree;
  tree.triangles = triangles;
  std::vector<Aabb> boxes(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) {
    boxes[i].extend(triangles[i].p0);
    boxes[i].extend(triangles[i].p1);
    boxes[i].extend(triangles[i].p2);
    tree.bounds.extend(boxes[i]);
  }
  KdBuildOptions options = opt;
  if (options.max_depth <= 0)
    options.max_depth = int(std::lround(8.0 + 1.3 * std::log2(double(std::max<size_t>(1, triangles.size())))));
  options.max_depth = std::min(options.max_depth, 100);
  std::vector<uint32_t> ids(triangles.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = uint32_t(i);
  tree.nodes.push_back({});
  KdBuilder builder{boxes, tree, options};
  builder.build(0, tree.bounds, ids, 0, 0);
  tree.build_ms = ms_since(t0);
  return tree;
}

namespace {

template <IntersectTest Test, bool AnyHit>
bool kd_traverse(const KdTree& tree, const RayData& ray, Hit& best, RayStats& stats, RayRecord* record) {
  if (tree.triangles.empty()) return false;
  // Clip the ray to the root box (conservatively, as the BVH does).
  const Aabb& b = tree.bounds;
  float tmin = ray.tmin, tmax = best.t;
  if (!ray_box_interval(ray, b.lo, b.hi, tmin, tmax)) return false;
  tmin -= std::fabs(tmin) * (kPruneMargin - 1.0f);
  tmax += std::fabs(tmax) * (kPruneMargin - 1.0f);
  struct Todo {
    uint32_t node;
    float tmin, tmax;
  };
  Todo todo[kStackSize];
  int sp = 0;
  uint32_t node = 0;
  const KdNode* nodes = tree.nodes.data();
  for (;;) {
    if (tmin <= best.t * kPruneMargin) {
      const KdNode& n = nodes[node];
      stats.node_tests++;
      if (record) record->nodes.push_back(node);
      if (!n.leaf()) {
        // Inner: the child on the origin's side first; the far child only when the
        // widened plane distance lies inside [tmin, tmax].
        const int a = n.axis();
        const float o = ray.origin[a], split = n.split;
        // (Parallel to the plane: inv_dir = 0, the ray stays on the origin's side.)
        const float tplane = ray.inv_dir[a] == 0.0f ? -1.0f : (split - o) * ray.inv_dir[a];
        const float margin = std::fabs(tplane) * (kPruneMargin - 1.0f);
        const bool below_first = o < split || (o == split && ray.direction[a] <= 0.0f);
        const uint32_t first = below_first ? node + 1 : n.above();
        const uint32_t second = below_first ? n.above() : node + 1;
        if (o == split && ray.inv_dir[a] == 0.0f) {
          // The ray lies in the plane: both cells hold it.
          todo[sp++] = {second, tmin, tmax};
          node = first;
        } else if (tplane <= 0.0f || tplane - margin > tmax) {
          node = first;
        } else if (tplane + margin < tmin) {
          node = second;
        } else {
          todo[sp++] = {second, std::max(tmin, tplane - margin), tmax};
          node = first;
          tmax = std::min(tmax, tplane + margin);
        }
        continue;
      }
      // Leaf: a hit anywhere on the ray counts (the tie rule picks the brute-force one).
      for (uint32_t i = n.first, e = n.first + n.count(); i < e; ++i) {
        const uint32_t id = tree.refs[i];
        stats.triangle_tests++;
        if (record) record->triangles.push_back(id);
        if constexpr (AnyHit) {
          float t, b1, b2;
          if (intersect<Test>(ray, tree.triangles[id], ray.tmax, t, b1, b2)) return true;
        } else {
          intersect_closest<Test>(ray, tree.triangles[id], id, best);
        }
      }
    }
    if (sp == 0) return best.valid();
    --sp;
    node = todo[sp].node;
    tmin = todo[sp].tmin;
    tmax = todo[sp].tmax;
  }
}

}  // namespace

template <IntersectTest Test>
Hit kd_closest(const KdTree& tree, const RayData& ray, RayStats& stats, RayRecord* record) {
  Hit best;
  best.t = ray.tmax;
  kd_traverse<Test, false>(tree, ray, best, stats, record);
  if (!best.valid()) best.t = kInfinity;
  return best;
}

template <IntersectTest Test>
bool kd_any(const KdTree& tree, const RayData& ray, RayStats& stats) {
  Hit best;
  best.t = ray.tmax;
  return kd_traverse<Test, true>(tree, ray, best, stats, nullptr);
}

template Hit kd_closest<IntersectTest::moller>(const KdTree&, const RayData&, RayStats&, RayRecord*);
template Hit kd_closest<IntersectTest::watertight>(const KdTree&, const RayData&, RayStats&, RayRecord*);
template bool kd_any<IntersectTest::moller>(const KdTree&, const RayData&, RayStats&);
template bool kd_any<IntersectTest::watertight>(const KdTree&, const RayData&, RayStats&);

}  // namespace rlab::rc
