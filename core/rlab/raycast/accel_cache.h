// The ray casters' acceleration structures kept across frames: a scene's BVH or kd-tree
// is built once and reused while only the camera, the shading or settings that do not
// move geometry change (`renderlab render --frames N`, the app's render workers, the
// benches). Issue 18, item 3; the structures themselves are bvh.h and kdtree.h.
//
// Key: the flattened triangles themselves (rc::triangle_points of flatten(scene), in id
// order). A cached structure is reused only when the triangles it was built from are
// bit for bit those of the new frame (the BVH compares its reordered copy through its
// ids, the kd-tree its copy in id order: no second copy of the geometry is kept), and,
// for the BVH, the build options other than the thread count are the same. build_bvh and
// build_kdtree are deterministic (the same tree for any thread count), so a frame with a
// reused structure is bit-identical to one with a fresh build. The comparison reads 36
// bytes per triangle (about 0.3 ms on the bunny's 69k triangles, against a 35 ms build)
// and cannot go stale: there is no version number to forget to bump.
//
// Not thread-safe: one cache per thread that renders (the app keeps one per worker).
#pragma once

#include <rlab/raycast/bvh.h>
#include <rlab/raycast/bvh4.h>
#include <rlab/raycast/kdtree.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace rlab::rc {

class AccelCache {
 public:
  // The BVH over `triangles` (triangle i has id i), built now if the cached one was built
  // from other triangles or options. built_ms: the build's time when this call built it,
  // 0 when it reused the cached tree.
  const Bvh& bvh(const std::vector<TrianglePoints>& triangles, const BvhBuildOptions& options, double& built_ms);
  // The same for the 4-wide BVH the render path traces (bvh4.h): build_bvh with `options`
  // collapsed; only the 4-wide tree is kept. Its key is compared through its blocks' ids.
  const Bvh4& bvh4(const std::vector<TrianglePoints>& triangles, const BvhBuildOptions& options, double& built_ms);
  // The same for the kd-tree (default build options).
  const KdTree& kd(const std::vector<TrianglePoints>& triangles, double& built_ms);

  uint64_t builds() const { return builds_; }  // structures built so far (BVH and kd-tree)
  void clear();

 private:
  std::optional<Bvh> bvh_;
  BvhBuildOptions bvh_options_;
  std::optional<Bvh4> bvh4_;
  BvhBuildOptions bvh4_options_;
  std::optional<KdTree> kd_;
  uint64_t builds_ = 0;
};

// Whether `bvh` was built from exactly `triangles` (bitwise, through its ids).
bool built_from(const Bvh& bvh, const std::vector<TrianglePoints>& triangles);
bool built_from(const Bvh4& bvh, const std::vector<TrianglePoints>& triangles);
bool built_from(const KdTree& kd, const std::vector<TrianglePoints>& triangles);

}  // namespace rlab::rc
