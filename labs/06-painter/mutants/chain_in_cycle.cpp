// LAB06 mutant 'chain_in_cycle': a depth-first search that, on finding an edge back into its path, reports the whole path from the root as the cycle, the chain leading into it included
#include "../lab06.h"

#include <algorithm>

namespace rlab::labs::lab06 {
namespace {

std::vector<std::vector<uint32_t>> depth_cycles(uint32_t nodes, const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  std::vector<std::vector<uint32_t>> out(nodes);
  for (const auto& e : edges) out[e.first].push_back(e.second);
  enum State : uint8_t { unseen, on_path, done };
  std::vector<State> state(nodes, unseen);
  std::vector<bool> cyclic(nodes, false);
  std::vector<std::vector<uint32_t>> cycles;
  struct Call {
    uint32_t node;
    size_t next;
  };
  for (uint32_t root = 0; root < nodes; ++root) {
    if (state[root] != unseen) continue;
    std::vector<Call> path{{root, 0}};
    state[root] = on_path;
    std::vector<uint32_t> found;  // this search's "cycle"
    while (!path.empty()) {
      Call& call = path.back();
      if (call.next < out[call.node].size()) {
        const uint32_t w = out[call.node][call.next++];
        if (state[w] == unseen) {
          state[w] = on_path;
          path.push_back({w, 0});
        } else if (state[w] == on_path) {
          for (const Call& c : path)  // the mistake: the whole path, not just from w on
            if (!cyclic[c.node]) cyclic[c.node] = true, found.push_back(c.node);
        }
        continue;
      }
      state[call.node] = done;
      path.pop_back();
    }
    if (found.size() >= 2) cycles.push_back(std::move(found));
  }
  return cycles;
}

Table make() { return Table{nullptr, nullptr, depth_cycles}; }

}  // namespace
}  // namespace rlab::labs::lab06

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab06::Table, "mutant:chain_in_cycle",
                        "a depth-first search that, on finding an edge back into its path, reports the whole path from "
                        "the root as the cycle, the chain leading into it included",
                        rlab::labs::lab06::make);
