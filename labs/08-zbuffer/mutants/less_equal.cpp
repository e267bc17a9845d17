// LAB08 mutant 'less_equal': depth test with <= (>= for reversed-Z), so of two fragments at the same depth the later triangle wins
#include "../lab08.h"

#include <cmath>

namespace rlab::labs::lab08 {
namespace {

bool depth_passes(float z, float stored, DepthFormat format) {
  return format == DepthFormat::float32_reversed ? z >= stored : z <= stored;
}

Table make() { return Table{nullptr, depth_passes, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab08

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab08::Table, "mutant:less_equal",
                        "depth test with <= (>= for reversed-Z), so of two fragments at the same depth the later triangle wins", rlab::labs::lab08::make);
