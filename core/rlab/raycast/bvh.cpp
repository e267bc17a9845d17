// Binned SAH BVH (Wald 2007) and its traversal (see bvh.h for sources and layout).
#include <rlab/raycast/bvh.h>

#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>

#include <algorithm>
#include <array>

namespace rlab::rc {

namespace {

struct PrimRef {
  Vec3 lo, hi, centroid;
};

float half_area(const Aabb& b) {
  if (b.empty()) return 0.0f;
  Vec3 e = b.extent();
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

constexpr int kMaxBins = 64;
// Below this depth only object-median splits are made, so every tree is at most
// kMaxSahDepth + 32 levels deep whatever the input (traversal stacks hold 128).
constexpr int kMaxSahDepth = 64;

struct Builder {
  const std::vector<PrimRef>& refs;
  std::vector<uint32_t>& order;  // permutation of primitive indices
  std::vector<BvhNode>& nodes;
  BvhBuildOptions options;
  int depth = 0;

  Aabb bounds_of(uint32_t begin, uint32_t end, Aabb* centroids) const {
    Aabb b, c;
    for (uint32_t i = begin; i < end; ++i) {
      const PrimRef& r = refs[order[i]];
      b.lo = glm::min(b.lo, r.lo);
      b.hi = glm::max(b.hi, r.hi);
      c.extend(r.centroid);
    }
    *centroids = c;
    return b;
  }

  void make_leaf(uint32_t node, uint32_t begin, uint32_t end) {
    nodes[node].first = begin;
    nodes[node].count = end - begin;
  }

  // The cheapest binned split of order[begin, end) over the three axes: split after bin
  // `split` of `axis` (axis -1: the centroids cannot be separated), its SAH cost sum
  // A_child N_child (before the division by the node's area).
  struct BinnedSplit {
    float cost = kInfinity;
    int axis = -1, split = 0;
  };
  BinnedSplit best_binned_split(uint32_t begin, uint32_t end, const Aabb& centroids, int bins) const {
    const uint32_t n = end - begin;
    BinnedSplit best;
    const Vec3 extent = centroids.extent();
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0.0f)) continue;
      const float scale = float(bins) / extent[axis];
      std::array<Aabb, kMaxBins> box;
      std::array<uint32_t, kMaxBins> count{};
      for (uint32_t i = begin; i < end; ++i) {
        const PrimRef& r = refs[order[i]];
        int b = std::min(bins - 1, int((r.centroid[axis] - centroids.lo[axis]) * scale));
        box[size_t(b)].lo = glm::min(box[size_t(b)].lo, r.lo);
        box[size_t(b)].hi = glm::max(box[size_t(b)].hi, r.hi);
        count[size_t(b)]++;
      }
      // Sweep from the right, then from the left: cost of splitting after bin i.
      std::array<float, kMaxBins> right_cost{};
      Aabb acc;
      uint32_t acc_n = 0;
      for (int i = bins - 1; i > 0; --i) {
        acc.extend(box[size_t(i)]);
        acc_n += count[size_t(i)];
        right_cost[size_t(i)] = half_area(acc) * float(acc_n);
      }
      acc = Aabb{};
      acc_n = 0;
      for (int i = 0; i < bins - 1; ++i) {
        acc.extend(box[size_t(i)]);
        acc_n += count[size_t(i)];
        if (acc_n == 0 || acc_n == n) continue;
        float cost = half_area(acc) * float(acc_n) + right_cost[size_t(i + 1)];
        if (cost < best.cost) best = {cost, axis, i};
      }
    }
    return best;
  }

  // Reorders order[begin, end) into two halves and returns where the second starts: by
  // bin, or at the object median when the centroids cannot be separated (or the SAH depth
  // limit is reached, which bounds the depth).
  uint32_t partition(uint32_t begin, uint32_t end, const Aabb& centroids, int bins,
                     const BinnedSplit& split, int level) {
    const uint32_t n = end - begin;
    const Vec3 extent = centroids.extent();
    uint32_t mid;
    if (level >= kMaxSahDepth) {
      // Object median along the widest centroid axis: halves the count, bounds the depth.
      int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
      mid = begin + n / 2;
      std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                       [&](uint32_t a, uint32_t b) { return refs[a].centroid[axis] < refs[b].centroid[axis]; });
    } else if (split.axis >= 0) {
      const float scale = float(bins) / extent[split.axis];
      const float lo = centroids.lo[split.axis];
      auto it = std::partition(order.begin() + begin, order.begin() + end, [&](uint32_t p) {
        int b = std::min(bins - 1, int((refs[p].centroid[split.axis] - lo) * scale));
        return b <= split.split;
      });
      mid = uint32_t(it - order.begin());
    } else {
      mid = begin + n / 2;  // order within [begin, end) is arbitrary: any half will do
    }
    if (mid == begin || mid == end) mid = begin + n / 2;
    return mid;
  }

  // Builds the subtree of `node` over order[begin, end) (its box already set).
  void build(uint32_t node, uint32_t begin, uint32_t end, const Aabb& centroids, int level) {
    depth = std::max(depth, level);
    const uint32_t n = end - begin;
    if (n == 1) return make_leaf(node, begin, end);

    // Find the cheapest binned split over the three axes.
    const int bins = std::clamp(options.bins, 2, kMaxBins);
    const BinnedSplit split = best_binned_split(begin, end, centroids, bins);

    // SAH: split cost C_t + sum A_child N_child / A vs leaf cost N (C_i = 1).
    const float area = half_area(Aabb{nodes[node].lo, nodes[node].hi});
    const float leaf_cost = float(n);
    float split_cost = split.axis >= 0 && area > 0.0f
                           ? options.traversal_cost + split.cost / area
                           : kInfinity;
    if (n <= uint32_t(options.max_leaf) && (leaf_cost <= split_cost || level >= kMaxSahDepth))
      return make_leaf(node, begin, end);

    // Partition: by bin, or at the object median when the centroids cannot be separated.
    const uint32_t mid = partition(begin, end, centroids, bins, split, level);

    // Children in a pair; the left subtree follows depth first.
    const uint32_t left = uint32_t(nodes.size());
    nodes.push_back({});
    nodes.push_back({});
    nodes[node].first = left;
    nodes[node].count = 0;
    Aabb cl, cr;
    Aabb bl = bounds_of(begin, mid, &cl), br = bounds_of(mid, end, &cr);
    nodes[left].lo = bl.lo;
    nodes[left].hi = bl.hi;
    nodes[left + 1].lo = br.lo;
    nodes[left + 1].hi = br.hi;
    build(left, begin, mid, cl, level + 1);
    build(left + 1, mid, end, cr, level + 1);
  }
};

}  // namespace

Bvh build_bvh(const std::vector<TrianglePoints>& triangles, const BvhBuildOptions& options) {
  auto t0 = Clock::now();
  Bvh bvh;
  const size_t n = triangles.size();
  std::vector<PrimRef> refs(n);
  const int threads = thread_count(options.threads);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t i = 0; i < int64_t(n); ++i) {
    const TrianglePoints& t = triangles[size_t(i)];
    PrimRef& r = refs[size_t(i)];
    r.lo = glm::min(t.p0, glm::min(t.p1, t.p2));
    r.hi = glm::max(t.p0, glm::max(t.p1, t.p2));
    r.centroid = 0.5f * (r.lo + r.hi);
  }
  std::vector<uint32_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = uint32_t(i);
  bvh.nodes.reserve(n > 0 ? 2 * n : 1);
  bvh.nodes.push_back({});
  if (n == 0) {
    // An empty root leaf with an empty box: every ray misses it.
    bvh.nodes[0].lo = Vec3(kInfinity);
    bvh.nodes[0].hi = Vec3(-kInfinity);
  } else {
    Builder builder{refs, order, bvh.nodes, options};
    Aabb centroids;
    Aabb root = builder.bounds_of(0, uint32_t(n), &centroids);
    bvh.nodes[0].lo = root.lo;
    bvh.nodes[0].hi = root.hi;
    builder.build(0, 0, uint32_t(n), centroids, 0);
    bvh.depth = builder.depth;
  }
  bvh.nodes.shrink_to_fit();
  bvh.triangles.resize(n);
  bvh.ids = order;
  for (size_t i = 0; i < n; ++i) bvh.triangles[i] = triangles[order[i]];
  bvh.build_ms = ms_since(t0);
  return bvh;
}

namespace {

constexpr int kStackSize = 128;  // > kMaxSahDepth + log2(2^32): see Builder::build

// Shared traversal: nearest child first, far child on a stack with its entry distance,
// skipped when a closer hit was found meanwhile. AnyHit returns at the first hit.
template <IntersectTest Test, bool AnyHit>
bool traverse(const Bvh& bvh, const RayData& ray, Hit& best, RayStats& stats, RayRecord* record) {
  struct Entry {
    uint32_t node;
    float t;
  };
  Entry stack[kStackSize];
  int sp = 0;
  if (bvh.ids.empty()) return false;  // (an empty box passes the slab test: lo = inf, hi = -inf)
  const BvhNode* nodes = bvh.nodes.data();
  stats.node_tests++;
  if (record) record->nodes.push_back(0);
  if (ray_box(ray, nodes[0].lo, nodes[0].hi, best.t) == kInfinity) return false;
  uint32_t current = 0;
  for (;;) {
    const BvhNode& node = nodes[current];
    if (node.count > 0) {
      // Leaf: test its triangles.
      for (uint32_t i = node.first, e = node.first + node.count; i < e; ++i) {
        stats.triangle_tests++;
        if (record) record->triangles.push_back(bvh.ids[i]);
        if constexpr (AnyHit) {
          float t, b1, b2;
          if (intersect<Test>(ray, bvh.triangles[i], ray.tmax, t, b1, b2)) return true;
        } else {
          intersect_closest<Test>(ray, bvh.triangles[i], bvh.ids[i], best);
        }
      }
    } else {
      // Inner: both children's boxes, nearer first.
      const uint32_t l = node.first, r = l + 1;
      stats.node_tests += 2;
      if (record) {
        record->nodes.push_back(l);
        record->nodes.push_back(r);
      }
      const float limit = best.t * kPruneMargin;
      float tl = ray_box(ray, nodes[l].lo, nodes[l].hi, limit);
      float tr = ray_box(ray, nodes[r].lo, nodes[r].hi, limit);
      if (tl != kInfinity) {
        if (tr != kInfinity) {
          if (tr < tl) {
            stack[sp++] = {l, tl};
            current = r;
          } else {
            stack[sp++] = {r, tr};
            current = l;
          }
        } else {
          current = l;
        }
        continue;
      }
      if (tr != kInfinity) {
        current = r;
        continue;
      }
    }
    // Pop the next subtree that can still hold a closer hit.
    for (;;) {
      if (sp == 0) return best.valid();
      const Entry& e = stack[--sp];
      if (e.t <= best.t * kPruneMargin) {
        current = e.node;
        break;
      }
    }
  }
}

}  // namespace

template <IntersectTest Test>
Hit bvh_closest(const Bvh& bvh, const RayData& ray, RayStats& stats, RayRecord* record) {
  Hit best;
  best.t = ray.tmax;
  traverse<Test, false>(bvh, ray, best, stats, record);
  if (!best.valid()) best.t = kInfinity;
  return best;
}

template <IntersectTest Test>
bool bvh_any(const Bvh& bvh, const RayData& ray, RayStats& stats) {
  Hit best;
  best.t = ray.tmax;
  return traverse<Test, true>(bvh, ray, best, stats, nullptr);
}

template Hit bvh_closest<IntersectTest::moller>(const Bvh&, const RayData&, RayStats&, RayRecord*);
template Hit bvh_closest<IntersectTest::watertight>(const Bvh&, const RayData&, RayStats&, RayRecord*);
template bool bvh_any<IntersectTest::moller>(const Bvh&, const RayData&, RayStats&);
template bool bvh_any<IntersectTest::watertight>(const Bvh&, const RayData&, RayStats&);

}  // namespace rlab::rc
