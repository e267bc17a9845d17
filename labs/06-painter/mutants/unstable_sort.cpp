// LAB06 mutant 'unstable_sort': std::sort by the farthest depth: equal keys come out in no defined order, not index order
#include "../lab06.h"

#include <algorithm>
#include <numeric>

namespace rlab::labs::lab06 {
namespace {

std::vector<uint32_t> draw_order(const std::vector<lab::TriangleDepths>& depths) {
  std::vector<float> key(depths.size());
  for (size_t i = 0; i < depths.size(); ++i) key[i] = std::max({depths[i].w[0], depths[i].w[1], depths[i].w[2]});
  std::vector<uint32_t> order(depths.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] > key[b]; });
  return order;
}

Table make() { return Table{draw_order, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab06

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab06::Table, "mutant:unstable_sort",
                        "std::sort by the farthest depth: equal keys come out in no defined order, not index order",
                        rlab::labs::lab06::make);
