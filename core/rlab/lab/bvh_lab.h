// LAB03 ray casting with a bounding volume hierarchy: the closest hit found by walking a
// tree of boxes instead of testing every triangle. The lecture (slide "Ray Tracing"):
// "store triangles in a 3D data structure that allows for quick elimination of some
// triangles"; the BVH is that structure for rays.
//
// Sources: Kay, Kajiya 1986, "Ray tracing complex scenes", SIGGRAPH (the slab test of a ray
// against a box); Williams, Barrus, Morley, Shirley 2005, "An efficient and robust ray-box
// intersection algorithm", JGT 10(1) (signs and axis-parallel rays); Ize 2013, "Robust BVH
// ray traversal", JCGT 2(2) (the factor on the exit distance); Pharr, Jakob, Humphreys,
// "Physically Based Rendering" 4th ed., sec. 7.3.5 (closest-hit traversal with a stack,
// nearer child first).
//
//   for (each pixel) {                                        render_raycast_bvh_readable
//     Ray R = computeRayPassingThroughPixel(x, y);              (lab 01's pixel loop)
//     best = none; tbest = R.tmax
//     if (R misses the root's box) continue                     table.ray_box     (LAB03.1)
//     node = root; stack = {}
//     loop {                                                    table.closest_hit (LAB03.2)
//       if (node is a leaf) test its triangles, shrinking tbest on each closer hit
//       else {
//         tl, tr = entry distances of the two children's boxes within [tmin, tbest]
//         both hit: push the farther (with its entry), go on with the nearer
//         one hit: go on with it;  none: fall through to the pop
//       }
//       pop until a node whose entry <= tbest (the others cannot hold a closer hit)
//       stack empty: return best
//     }
//   }
//
// The tree is core's build_bvh (binned SAH) and its node layout (rc::BvhNode, bvh.h): a
// leaf has count > 0 triangles from `first` in the BVH's reordered arrays; an inner node
// has count == 0 and its children at `first` and `first + 1`.
//
// Contract: with the reference table, the frame equals render_raycast_bvh's (settings.intersect
// = watertight, settings.shadows off) bit for bit: ids, barycentrics, depth and colour; and
// the traversal counters equal the fast bvh_closest's (boxes tested = extra["node_tests"],
// triangles tested = extra["triangle_tests"]) (tests/test_lab_paths.cpp).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/raycast/bvh.h>
#include <rlab/raycast/ray.h>
#include <rlab/scene/scene.h>

#include <cstdint>

namespace rlab::lab {

// Ize 2013: the exit distance of a slab test is multiplied by 1 + 2 gamma(3) (gamma(n) =
// n u / (1 - n u), u = 2^-24), so the rounding of the three slab distances can never make a
// ray that hits a triangle miss the box around it (bvh.h's ray_box_interval uses the same).
inline constexpr float kSlabRobust = 1.0f + 2.0f * (3.0f * 0x1p-24f) / (1.0f - 3.0f * 0x1p-24f);

// LAB03.1's signature: the ray/box slab test. The entry distance of `ray` into the box
// [lo, hi] clipped to [ray.tmin, tmax], or kInfinity when the ray misses the box within that
// range. Numeric contract (rc::ray_box's, bvh.h):
//   per axis a with ray.inv_dir[a] != 0: t0 = (lo_a - o_a) inv_dir_a, t1 = (hi_a - o_a) inv_dir_a
//     (multiply by inv_dir, never divide by the direction), near = min(t0, t1),
//     far = max(t0, t1); tn = max(tn, near), tf = min(tf, far), from tn = ray.tmin, tf = tmax;
//   ray.inv_dir[a] == 0 means the ray is parallel to axis a (|d_a| < 1e-30, where 1/d_a is
//     inf and 0 * inf is NaN): the slab holds the whole ray when lo_a <= o_a <= hi_a
//     (boundary included), and none of it otherwise;
//   then tf *= kSlabRobust; a hit when tn <= tf, and the result is tn.
using RayBoxFunction = float (*)(const rc::RayData& ray, Vec3 lo, Vec3 hi, float tmax);

// What one closest-hit traversal did (the app shows the sums; the tests compare them).
struct BvhCounters {
  uint64_t nodes_visited = 0;     // BvhTraversal::visit calls: nodes whose children or triangles were looked at
  uint64_t boxes_tested = 0;      // BvhTraversal::box calls (the fast path's RayStats::node_tests)
  uint64_t triangles_tested = 0;  // BvhTraversal::triangle calls (RayStats::triangle_tests)
};

// The tree as the traversal sees it, with the framework's box and triangle tests; every
// call is counted in `counters`.
class BvhTraversal {
 public:
  static constexpr uint32_t kRoot = 0;

  BvhTraversal(const rc::Bvh& bvh, const rc::RayData& ray, RayBoxFunction ray_box, BvhCounters& counters)
      : bvh_(bvh), ray_(ray), ray_box_(ray_box), counters_(counters) {}

  const rc::RayData& ray() const { return ray_; }
  // A tree without triangles (every ray misses; its root box is empty).
  bool empty() const { return bvh_.ids.empty(); }
  // Node `index` (rc::BvhNode: lo, hi, first, count); counted as a visit.
  const rc::BvhNode& visit(uint32_t index) const {
    ++counters_.nodes_visited;
    return bvh_.nodes[index];
  }
  // The entry distance of the ray into node `index`'s box within [ray.tmin, tmax], or
  // kInfinity (the table's ray_box, LAB03.1).
  float box(uint32_t index, float tmax) const {
    ++counters_.boxes_tested;
    const rc::BvhNode& n = bvh_.nodes[index];
    return ray_box_(ray_, n.lo, n.hi, tmax);
  }
  // Tests triangle `index` of a leaf (node.first <= index < node.first + node.count) with
  // the watertight test within [ray.tmin, best.t] and makes it `best` when closer (ray.h's
  // tie rule: at an equal t the lower scene id wins; best.triangle is a scene id).
  // Returns true when it became the best.
  bool triangle(uint32_t index, rc::Hit& best) const;

 private:
  const rc::Bvh& bvh_;
  const rc::RayData& ray_;
  RayBoxFunction ray_box_;
  BvhCounters& counters_;
};

// LAB03.2's signature: the closest hit of tree.ray() in [ray.tmin, ray.tmax] (ray.h's tie
// rule), found by the traversal above: an explicit stack, no recursion; a child whose box
// entry is beyond best.t * rc::kPruneMargin is not visited (kPruneMargin, ray.h: a
// subtree entered at exactly, or a rounding error beyond, the best t may still hold an
// equal-t hit of a lower id); of two children hit, the one with the smaller entry is
// visited first (the left one when equal). A miss is rc::Hit{} (t = kInfinity).
using BvhClosestHitFunction = rc::Hit (*)(const BvhTraversal& tree);

struct BvhLab {
  RayBoxFunction ray_box = nullptr;             // LAB03.1
  BvhClosestHitFunction closest_hit = nullptr;  // LAB03.2
};

// rc::ray_box (bvh.h): the reference slab test.
float reference_ray_box(const rc::RayData& ray, Vec3 lo, Vec3 hi, float tmax);

// The lecture's pixel loop (lab 01's render_primary_hits) with core's BVH (build_bvh) and
// the table's traversal for every primary ray, serial; settings.shadows is ignored (no shadow
// rays). Frame::extra: nodes_visited, node_tests (boxes tested), triangle_tests,
// primary_rays, build_ms, tree_nodes, tree_depth; Frame::maps: "nodes" (boxes tested) and
// "tests" (triangles tested) per pixel, as render_raycast_bvh's.
Expected<Frame> render_raycast_bvh_readable(const Scene& scene, const Camera& camera,
                                            const RenderSettings& settings, const BvhLab& table);

}  // namespace rlab::lab
