// LAB08 mutant 'clear_to_infinity': clears to the pseudo-code INFINITY instead of the far end of the format (1, 2^b - 1, reversed 0)
#include "../lab08.h"

#include <cmath>

namespace rlab::labs::lab08 {
namespace {

float clear_depth(DepthFormat) { return INFINITY; }

Table make() { return Table{clear_depth, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab08

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab08::Table, "mutant:clear_to_infinity",
                        "clears to the pseudo-code INFINITY instead of the far end of the format (1, 2^b - 1, reversed 0)", rlab::labs::lab08::make);
