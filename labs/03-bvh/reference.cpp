// LAB03 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). Everything but the registration stays in the anonymous namespace,
// so this file pasted over student.cpp (with "reference" renamed "student") is a solution.
#include "lab03.h"

#include <algorithm>
#include <vector>

namespace rlab::labs::lab03 {
namespace {

// LAB03.1 (contract in student.cpp): Kay and Kajiya's slabs, one axis at a time.
float ray_box(const rc::RayData& ray, Vec3 lo, Vec3 hi, float tmax) {
  float tn = ray.tmin, tf = tmax;
  for (int a = 0; a < 3; ++a) {
    if (ray.inv_dir[a] == 0.0f) {
      // Parallel to this slab: inside it everywhere or nowhere.
      if (!(ray.origin[a] >= lo[a] && ray.origin[a] <= hi[a])) return kInfinity;
      continue;
    }
    const float t0 = (lo[a] - ray.origin[a]) * ray.inv_dir[a];
    const float t1 = (hi[a] - ray.origin[a]) * ray.inv_dir[a];
    tn = std::max(tn, std::min(t0, t1));  // a negative d_a enters at hi: min/max, not t0/t1
    tf = std::min(tf, std::max(t0, t1));
  }
  tf *= lab::kSlabRobust;
  return tn <= tf ? tn : kInfinity;
}

// LAB03.2 (contract in student.cpp): nearer child first, the farther one on a stack with
// its entry distance, popped only while it can still hold a hit as close as the best.
rc::Hit closest_hit(const lab::BvhTraversal& tree) {
  rc::Hit best;
  best.t = tree.ray().tmax;  // tbest: nothing beyond the far end of the ray counts
  if (tree.empty() || tree.box(lab::BvhTraversal::kRoot, best.t) == kInfinity) return rc::Hit{};
  struct Pending {
    uint32_t node;
    float entry;
  };
  std::vector<Pending> stack;
  uint32_t current = lab::BvhTraversal::kRoot;
  for (;;) {
    const rc::BvhNode& node = tree.visit(current);
    if (node.count > 0) {
      // Leaf: every triangle; each closer hit shrinks best.t for the tests after it.
      for (uint32_t i = node.first; i < node.first + node.count; ++i) tree.triangle(i, best);
    } else {
      // Inner: both children's boxes within [tmin, best.t (+ margin)].
      const float limit = best.t * rc::kPruneMargin;
      const uint32_t left = node.first, right = node.first + 1;
      const float tl = tree.box(left, limit), tr = tree.box(right, limit);
      if (tl != kInfinity && tr != kInfinity) {
        // Both: the nearer now, the farther later (the left one first when equal).
        if (tr < tl) {
          stack.push_back({left, tl});
          current = right;
        } else {
          stack.push_back({right, tr});
          current = left;
        }
        continue;
      }
      if (tl != kInfinity) {
        current = left;
        continue;
      }
      if (tr != kInfinity) {
        current = right;
        continue;
      }
    }
    // Pop the next subtree that can still hold a hit as close as the best (<=, with the
    // margin: an entry equal to best.t may hold an equal-t hit of a lower id).
    for (;;) {
      if (stack.empty()) return best.valid() ? best : rc::Hit{};
      const Pending next = stack.back();
      stack.pop_back();
      if (next.entry <= best.t * rc::kPruneMargin) {
        current = next.node;
        break;
      }
    }
  }
}

Table make() { return Table{ray_box, closest_hit}; }

}  // namespace
}  // namespace rlab::labs::lab03

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab03::Table, "reference", "", rlab::labs::lab03::make);
