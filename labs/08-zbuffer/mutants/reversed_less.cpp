// LAB08 mutant 'reversed_less': compares reversed-Z depth with < like the standard formats, so the farthest fragment wins
#include "../lab08.h"

#include <cmath>

namespace rlab::labs::lab08 {
namespace {

bool depth_passes(float z, float stored, DepthFormat) { return z < stored; }

Table make() { return Table{nullptr, depth_passes, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab08

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab08::Table, "mutant:reversed_less",
                        "compares reversed-Z depth with < like the standard formats, so the farthest fragment wins", rlab::labs::lab08::make);
