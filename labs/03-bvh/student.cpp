// LAB03 ray casting with a BVH: write ray_box() and closest_hit() below. README.md explains
// the task, how to see your picture in the app and how to grade it.
#include "lab03.h"

#include <algorithm>
#include <vector>

namespace rlab::labs::lab03 {
namespace {

// LAB03.1 ray_box: where `ray` enters the box [lo, hi], within [ray.tmin, tmax].
//
// Kay and Kajiya's slab test: the box is the intersection of three slabs lo_a <= x_a <= hi_a.
// For each axis a:
//   - ray.inv_dir[a] is 1 / d_a: t0 = (lo[a] - ray.origin[a]) * ray.inv_dir[a] and
//     t1 = (hi[a] - ray.origin[a]) * ray.inv_dir[a] (multiply, do not divide by d);
//     the ray is inside the slab for t between min(t0, t1) and max(t0, t1) (a negative d_a
//     meets hi first);
//   - ray.inv_dir[a] == 0 means the ray is parallel to the slab (d_a == 0): it is inside it
//     for every t when lo[a] <= ray.origin[a] <= hi[a] (boundary included), for no t otherwise;
//   - tn = the largest entry, tf = the smallest exit, starting from tn = ray.tmin, tf = tmax.
// Then tf *= lab::kSlabRobust (rounding must never make a hit triangle's box be missed), and
// return tn when tn <= tf, kInfinity (a miss) otherwise.
float ray_box(const rc::RayData& ray, Vec3 lo, Vec3 hi, float tmax) {
  // TODO(LAB03.1): the three slabs.
  (void)ray;
  (void)lo;
  (void)hi;
  (void)tmax;
  return kInfinity;  // every box missed: the skeleton draws only the background
}

// LAB03.2 closest_hit: the closest triangle tree.ray() hits, walking the BVH.
//
// The tree: tree.visit(i) returns node i (rc::BvhNode) and counts the visit; the root is
// lab::BvhTraversal::kRoot. A leaf has node.count > 0 triangles first .. first + count - 1;
// an inner node has count == 0 and its children at node.first and node.first + 1.
// tree.box(i, tmax) is the entry distance of the ray into node i's box within
// [ray.tmin, tmax] (kInfinity when missed; your LAB03.1 in the app, the reference's in the
// LAB03.2 tests). tree.triangle(i, best) tests triangle i and replaces `best` when closer
// (t, then the lower id on a tie), so best.t shrinks as hits are found.
//   - start with best.t = tree.ray().tmax; an empty tree or a missed root box is a miss;
//   - no recursion: keep the subtrees still to visit on a stack, with their entry distance;
//   - inner node: test both children with tmax = best.t * rc::kPruneMargin; when both are
//     hit, push the farther one and go on with the nearer (the left one when equal);
//   - when nothing is left to do at the current node, pop until a node whose entry is
//     <= best.t * rc::kPruneMargin (the others cannot hold a closer hit); an empty stack ends;
//   - return best, or rc::Hit{} (t = kInfinity) when nothing was hit.
// Beware: an entry EQUAL to best.t may hold a hit at the same t with a lower id.
rc::Hit closest_hit(const lab::BvhTraversal& tree) {
  // TODO(LAB03.2): the traversal.
  (void)tree;
  return rc::Hit{};  // a miss everywhere: the skeleton draws only the background
}

Table make() { return Table{ray_box, closest_hit}; }

}  // namespace
}  // namespace rlab::labs::lab03

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab03::Table, "student", "", rlab::labs::lab03::make);
