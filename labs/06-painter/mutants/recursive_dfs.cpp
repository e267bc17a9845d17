// LAB06 mutant 'recursive_dfs': Tarjan's algorithm written recursively: right on small graphs, but a chain of 100000 triangles overflows the call stack
#include "../lab06.h"

#include <algorithm>

namespace rlab::labs::lab06 {
namespace {

struct Tarjan {
  std::vector<std::vector<uint32_t>> out;
  std::vector<uint32_t> index, low, stack;
  std::vector<bool> on_stack;
  std::vector<std::vector<uint32_t>> cycles;
  uint32_t counter = 0;

  void strong_connect(uint32_t v) {  // one call per node along the path: depth = the path's length
    index[v] = low[v] = counter++;
    stack.push_back(v);
    on_stack[v] = true;
    for (uint32_t w : out[v]) {
      if (index[w] == ~0u) {
        strong_connect(w);
        low[v] = std::min(low[v], low[w]);
      } else if (on_stack[w]) {
        low[v] = std::min(low[v], index[w]);
      }
    }
    if (low[v] != index[v]) return;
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
};

std::vector<std::vector<uint32_t>> depth_cycles(uint32_t nodes, const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  Tarjan t;
  t.out.resize(nodes);
  for (const auto& e : edges) t.out[e.first].push_back(e.second);
  t.index.assign(nodes, ~0u);
  t.low.assign(nodes, 0);
  t.on_stack.assign(nodes, false);
  for (uint32_t v = 0; v < nodes; ++v)
    if (t.index[v] == ~0u) t.strong_connect(v);
  return t.cycles;
}

Table make() { return Table{nullptr, nullptr, depth_cycles}; }

}  // namespace
}  // namespace rlab::labs::lab06

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab06::Table, "mutant:recursive_dfs",
                        "Tarjan's algorithm written recursively: right on small graphs, but a chain of 100000 triangles "
                        "overflows the call stack",
                        rlab::labs::lab06::make);
