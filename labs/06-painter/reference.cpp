// LAB06 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The order is render_painter's (--sort far: its radix sort is stable,
// so ties stay in index order) and the cycles are find_depth_cycles' (depth_cycles.cpp), so the
// readable path's frame equals render_painter's.
#include "lab06.h"

#include <algorithm>
#include <numeric>

namespace rlab::labs::lab06 {
namespace {

// LAB06.1 (contracts in student.cpp): farthest vertex first, a stable sort so that equal keys
// keep index order.
std::vector<uint32_t> draw_order(const std::vector<lab::TriangleDepths>& depths) {
  std::vector<float> key(depths.size());
  for (size_t i = 0; i < depths.size(); ++i) key[i] = std::max({depths[i].w[0], depths[i].w[1], depths[i].w[2]});
  std::vector<uint32_t> order(depths.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] > key[b]; });
  return order;
}

// LAB06.2: the one behind is drawn first; interpenetrating pairs need both edges.
lab::DrawnBefore drawn_before(painter::Overlap relation) {
  switch (relation) {
    case painter::Overlap::a_behind_b: return {true, false};
    case painter::Overlap::b_behind_a: return {false, true};
    case painter::Overlap::crossing: return {true, true};
    default: return {false, false};  // none, touching: any order is right
  }
}

// LAB06.3: Tarjan's strongly connected components with an explicit stack of calls, so that
// the depth of the search is a vector's size, not the call stack's.
std::vector<std::vector<uint32_t>> depth_cycles(uint32_t nodes, const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  // Adjacency in compressed form: the targets of node v are target[first[v] .. first[v + 1]).
  std::vector<uint32_t> first(size_t(nodes) + 1, 0), target(edges.size());
  for (const auto& e : edges) first[e.first + 1]++;
  for (uint32_t v = 0; v < nodes; ++v) first[v + 1] += first[v];
  {
    std::vector<uint32_t> fill(first.begin(), first.end() - 1);
    for (const auto& e : edges) target[fill[e.first]++] = e.second;
  }
  constexpr uint32_t kUnvisited = ~0u;
  std::vector<uint32_t> index(nodes, kUnvisited), low(nodes, 0);
  std::vector<bool> on_stack(nodes, false);
  std::vector<uint32_t> stack;  // Tarjan's stack of visited nodes not yet in a component
  struct Call {
    uint32_t node, next_edge;
  };
  std::vector<Call> calls;  // the depth-first search's path, in place of recursion
  uint32_t counter = 0;
  std::vector<std::vector<uint32_t>> cycles;
  auto visit = [&](uint32_t v) {
    index[v] = low[v] = counter++;
    stack.push_back(v);
    on_stack[v] = true;
    calls.push_back({v, first[v]});
  };
  for (uint32_t root = 0; root < nodes; ++root) {
    if (index[root] != kUnvisited) continue;
    visit(root);
    while (!calls.empty()) {
      Call& call = calls.back();
      const uint32_t v = call.node;
      if (call.next_edge < first[v + 1]) {  // the next edge v -> w
        const uint32_t w = target[call.next_edge++];
        if (index[w] == kUnvisited) visit(w);  // "recurse" (call is invalid from here)
        else if (on_stack[w]) low[v] = std::min(low[v], index[w]);
        continue;
      }
      // Every edge of v done: "return" to the caller, which takes v's low.
      calls.pop_back();
      if (!calls.empty()) low[calls.back().node] = std::min(low[calls.back().node], low[v]);
      if (low[v] != index[v]) continue;
      // v is the root of a component: it and everything above it on the stack.
      std::vector<uint32_t> component;
      uint32_t w;
      do {
        w = stack.back();
        stack.pop_back();
        on_stack[w] = false;
        component.push_back(w);
      } while (w != v);
      if (component.size() >= 2) cycles.push_back(std::move(component));
    }
  }
  return cycles;
}

Table make() { return Table{draw_order, drawn_before, depth_cycles}; }

}  // namespace
}  // namespace rlab::labs::lab06

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab06::Table, "reference", "", rlab::labs::lab06::make);
