// LAB06 mutant 'front_to_back': sorts front to back (nearest key first), so farther triangles paint over nearer ones
#include "../lab06.h"

#include <algorithm>
#include <numeric>

namespace rlab::labs::lab06 {
namespace {

std::vector<uint32_t> draw_order(const std::vector<lab::TriangleDepths>& depths) {
  std::vector<float> key(depths.size());
  for (size_t i = 0; i < depths.size(); ++i) {
    const float* w = depths[i].w;
    key[i] = std::max({w[0], w[1], w[2]});
  }
  std::vector<uint32_t> order(depths.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] < key[b]; });
  return order;
}

Table make() { return Table{draw_order, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab06

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab06::Table, "mutant:front_to_back",
                        "sorts front to back (nearest key first), so farther triangles paint over nearer ones", rlab::labs::lab06::make);
