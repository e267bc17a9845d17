// LAB10 mutant 'grid_corners': puts the grid's samples at the cells' corners i / n instead of their centres (i + 0.5) / n
#include "../lab10.h"

namespace rlab::labs::lab10 {
namespace {

// The pattern's centroid moves half a cell up and left: the image shifts by 0.5 / n pixel.
std::vector<Vec2> grid_offsets(int n) {
  std::vector<Vec2> out;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) out.push_back({float(i) / float(n) - 0.5f, float(j) / float(n) - 0.5f});
  return out;
}

Table make() { return Table{grid_offsets, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab10

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab10::Table, "mutant:grid_corners",
                        "puts the grid's samples at the cells' corners i / n instead of their centres (i + 0.5) / n",
                        rlab::labs::lab10::make);
