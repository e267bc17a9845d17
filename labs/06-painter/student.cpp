// LAB06 the painter's algorithm and depth cycles: write the three functions below. README.md
// explains the task, how to see your picture in the app and how to grade it.
//
// The lecture's "Painter's Algorithm": sort the triangles by their depths, draw them from the
// farthest to the closest, closer ones painting over farther ones, no depth buffer. Its
// "Depth Cycles": triangles that overlap each other in a cycle (A over B over C over A) have
// no right order at all. renderlab projects, draws and shades
// (core/rlab/lab/painter_lab.cpp); you write the order, the "must A be drawn before B" rule
// for two overlapping triangles, and the detection of the cycles in the graph of those rules.
#include "lab06.h"

#include <algorithm>
#include <numeric>

namespace rlab::labs::lab06 {
namespace {

// LAB06.1 draw_order: the order to draw the triangles in, back to front. depths[i].w[0..2]
// are triangle i's vertices' eye depths (larger is farther). Return a permutation of
// 0 .. depths.size()-1 sorted by the key max(w0, w1, w2), the farthest vertex, largest key
// first. Equal keys must keep index order (the smaller index first): a stable sort, so that
// your picture is the reference's bit for bit.
std::vector<uint32_t> draw_order(const std::vector<lab::TriangleDepths>& depths) {
  // TODO(LAB06.1)
  (void)depths;
  return {};  // draws nothing: the skeleton shows only the background
}

// LAB06.2 drawn_before: triangles A and B overlap on screen, and `relation` says how their
// depths compare inside the overlap (painter::compare_overlap, rlab/painter/depth_order.h):
//   a_behind_b   A is behind B everywhere in the overlap
//   b_behind_a   B is behind A
//   crossing     they interpenetrate: A is in front in one part of the overlap, B in another
//   touching     same depth (coplanar) or the overlap is only an edge: any order is right
//   none         no overlap
// Return the "must be drawn before" edges between them: a_first (A -> B) when A must be drawn
// before B, b_first (B -> A) when B must be drawn before A; both for a crossing pair (no order
// is right: a cycle of two), neither when any order will do.
lab::DrawnBefore drawn_before(painter::Overlap relation) {
  // TODO(LAB06.2)
  (void)relation;
  return {false, false};
}

// LAB06.3 depth_cycles: the graph has nodes 0 .. nodes-1 and directed edges (from, to), "from
// must be drawn before to" (no self-loops; an edge may repeat). Return its strongly connected
// components of two or more nodes (Tarjan's or Kosaraju's algorithm), each as a list of its
// nodes, in any order: exactly the nodes that lie on a cycle, grouped by cycle. A node on a
// path leading into a cycle (or out of it) is not on it. Write the depth-first search with a
// stack of your own, not recursion: a chain of 100000 triangles each overlapping the next must
// not overflow the call stack.
std::vector<std::vector<uint32_t>> depth_cycles(uint32_t nodes, const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  // TODO(LAB06.3)
  (void)nodes;
  (void)edges;
  return {};  // no cycles found
}

Table make() { return Table{draw_order, drawn_before, depth_cycles}; }

}  // namespace
}  // namespace rlab::labs::lab06

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab06::Table, "student", "", rlab::labs::lab06::make);
