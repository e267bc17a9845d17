// LAB03 mutant 'first_leaf_hit': returns after the first leaf that gives a hit, though a subtree still on the
// stack may hold a closer one
#include "../lab03.h"

#include <vector>

namespace rlab::labs::lab03 {
namespace {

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
      if (best.valid()) return best;  // the mistake: the first leaf hit ends the search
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

Table make() { return Table{nullptr, closest_hit}; }

}  // namespace
}  // namespace rlab::labs::lab03

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab03::Table, "mutant:first_leaf_hit",
                        "returns as soon as a leaf gives a hit: not the closest one when a nearer triangle lies in another subtree",
                        rlab::labs::lab03::make);
