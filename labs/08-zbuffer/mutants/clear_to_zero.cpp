// LAB08 mutant 'clear_to_zero': clears the depth buffer to 0 (the near end) in every format, so no fragment is ever closer
#include "../lab08.h"

#include <cmath>

namespace rlab::labs::lab08 {
namespace {

float clear_depth(DepthFormat) { return 0.0f; }

Table make() { return Table{clear_depth, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab08

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab08::Table, "mutant:clear_to_zero",
                        "clears the depth buffer to 0 (the near end) in every format, so no fragment is ever closer", rlab::labs::lab08::make);
