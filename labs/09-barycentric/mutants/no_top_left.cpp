// LAB09 mutant 'no_top_left': inside when every E_i >= 0, with no top-left rule, so a pixel centre exactly on an edge shared by two triangles is painted by both
#include "../lab09.h"

#include <rlab/raster/barycentric.h>

namespace rlab::labs::lab09 {
namespace {

bool covers(const int32_t x[3], const int32_t y[3], int px, int py) {
  const int64_t cx = int64_t(px) * 256 + 128, cy = int64_t(py) * 256 + 128;
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    if (edge_function(x[a], y[a], x[b], y[b], cx, cy) < 0) return false;  // the mistake: E_i == 0 always in
  }
  return true;
}

Table make() { return Table{nullptr, nullptr, covers}; }

}  // namespace
}  // namespace rlab::labs::lab09

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab09::Table, "mutant:no_top_left",
                        "inside when every E_i >= 0, with no top-left rule, so a pixel centre exactly on an edge shared by two triangles is painted by both", rlab::labs::lab09::make);
