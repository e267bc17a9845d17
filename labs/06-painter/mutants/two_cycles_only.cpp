// LAB06 mutant 'two_cycles_only': looks only for pairs with edges both ways (A before B and B before A), so it misses a 3-cycle A < B < C < A
#include "../lab06.h"

#include <algorithm>
#include <numeric>

namespace rlab::labs::lab06 {
namespace {

std::vector<std::vector<uint32_t>> depth_cycles(uint32_t nodes, const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  std::vector<std::pair<uint32_t, uint32_t>> sorted = edges;
  std::sort(sorted.begin(), sorted.end());
  // Union the two ends of every edge whose reverse is there too.
  std::vector<uint32_t> parent(nodes);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<bool> paired(nodes, false);
  for (const auto& [a, b] : sorted)
    if (std::binary_search(sorted.begin(), sorted.end(), std::make_pair(b, a))) {
      parent[find(a)] = find(b);
      paired[a] = paired[b] = true;
    }
  std::vector<std::vector<uint32_t>> by_root(nodes);
  for (uint32_t v = 0; v < nodes; ++v)
    if (paired[v]) by_root[find(v)].push_back(v);
  std::vector<std::vector<uint32_t>> cycles;
  for (auto& c : by_root)
    if (c.size() >= 2) cycles.push_back(std::move(c));
  return cycles;
}

Table make() { return Table{nullptr, nullptr, depth_cycles}; }

}  // namespace
}  // namespace rlab::labs::lab06

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab06::Table, "mutant:two_cycles_only",
                        "looks only for pairs with edges both ways (A before B and B before A), so it misses a 3-cycle "
                        "A < B < C < A",
                        rlab::labs::lab06::make);
