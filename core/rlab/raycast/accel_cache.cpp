// The ray casters' acceleration structures kept across frames (accel_cache.h).
#include <rlab/raycast/accel_cache.h>

#include <bit>
#include <cstring>

namespace rlab::rc {

namespace {
bool same_bits(const TrianglePoints& a, const TrianglePoints& b) {
  static_assert(sizeof(TrianglePoints) == 9 * sizeof(float), "TrianglePoints has no padding");
  return std::memcmp(&a, &b, sizeof(TrianglePoints)) == 0;
}
bool same_build(const BvhBuildOptions& a, const BvhBuildOptions& b) {
  // threads is not compared: the tree is the same for any thread count.
  return a.bins == b.bins && a.traversal_cost == b.traversal_cost && a.max_leaf == b.max_leaf;
}
}  // namespace

bool built_from(const Bvh& bvh, const std::vector<TrianglePoints>& triangles) {
  if (bvh.ids.size() != triangles.size() || bvh.triangles.size() != triangles.size()) return false;
  for (size_t i = 0; i < triangles.size(); ++i) {
    const uint32_t id = bvh.ids[i];
    if (id >= triangles.size() || !same_bits(bvh.triangles[i], triangles[id])) return false;
  }
  return true;
}

bool built_from(const Bvh4& bvh, const std::vector<TrianglePoints>& triangles) {
  // Every id appears in exactly one lane (collapse_bvh4), so count equality plus every
  // lane equal to its triangle compares all of them.
  if (bvh.triangle_count != triangles.size()) return false;
  size_t lanes = 0;
  for (const TriBlock4& b : bvh.blocks)
    for (int l = 0; l < 4; ++l) {
      const uint32_t id = b.id[l];
      if (id == 0xFFFFFFFFu) continue;
      if (id >= triangles.size()) return false;
      const TrianglePoints& t = triangles[id];
      const Vec3* p[3] = {&t.p0, &t.p1, &t.p2};
      for (int v = 0; v < 3; ++v)
        for (int a = 0; a < 3; ++a)
          if (std::bit_cast<uint32_t>(b.p[v][a][l]) != std::bit_cast<uint32_t>((*p[v])[a])) return false;
      ++lanes;
    }
  return lanes == triangles.size();
}

bool built_from(const KdTree& kd, const std::vector<TrianglePoints>& triangles) {
  return kd.triangles.size() == triangles.size() &&
         (triangles.empty() ||
          std::memcmp(kd.triangles.data(), triangles.data(), triangles.size() * sizeof(TrianglePoints)) == 0);
}

const Bvh& AccelCache::bvh(const std::vector<TrianglePoints>& triangles, const BvhBuildOptions& options,
                           double& built_ms) {
  built_ms = 0.0;
  if (bvh_ && same_build(bvh_options_, options) && built_from(*bvh_, triangles)) return *bvh_;
  bvh_.reset();  // free the old tree before building the new one
  bvh_ = build_bvh(triangles, options);
  bvh_options_ = options;
  built_ms = bvh_->build_ms;
  ++builds_;
  return *bvh_;
}

const Bvh4& AccelCache::bvh4(const std::vector<TrianglePoints>& triangles, const BvhBuildOptions& options,
                             double& built_ms) {
  built_ms = 0.0;
  if (bvh4_ && same_build(bvh4_options_, options) && built_from(*bvh4_, triangles)) return *bvh4_;
  bvh4_.reset();
  bvh4_ = build_bvh4(triangles, options);
  bvh4_options_ = options;
  built_ms = bvh4_->build_ms;
  ++builds_;
  return *bvh4_;
}

const KdTree& AccelCache::kd(const std::vector<TrianglePoints>& triangles, double& built_ms) {
  built_ms = 0.0;
  if (kd_ && built_from(*kd_, triangles)) return *kd_;
  kd_.reset();
  kd_ = build_kdtree(triangles);
  built_ms = kd_->build_ms;
  ++builds_;
  return *kd_;
}

void AccelCache::clear() {
  bvh_.reset();
  bvh4_.reset();
  kd_.reset();
}

}  // namespace rlab::rc
