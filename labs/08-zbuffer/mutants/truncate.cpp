// LAB08 mutant 'truncate': truncates d (2^b - 1) to an integer instead of rounding it
#include "../lab08.h"

#include <cmath>

namespace rlab::labs::lab08 {
namespace {

float store_depth(float d, DepthFormat format) {
  if (format == DepthFormat::unorm24) return std::floor(d * 16777215.0f);
  if (format == DepthFormat::unorm16) return std::floor(d * 65535.0f);
  return d;
}

Table make() { return Table{nullptr, nullptr, store_depth}; }

}  // namespace
}  // namespace rlab::labs::lab08

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab08::Table, "mutant:truncate",
                        "truncates d (2^b - 1) to an integer instead of rounding it", rlab::labs::lab08::make);
