// LAB08 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The same values as the fast rasterizer's DepthStore
// (core/rlab/raster/rasterize.cpp), so the readable path's frame equals render_zbuffer's.
#include "lab08.h"

#include <cmath>

namespace rlab::labs::lab08 {
namespace {

// LAB08.1 (contracts in student.cpp): the far end of the range, as stored. Not the
// pseudo-code's INFINITY and never 0 (the near end: nothing would pass); reversed-Z's far is 0.
float clear_depth(DepthFormat format) {
  switch (format) {
    case DepthFormat::unorm24: return 16777215.0f;  // 2^24 - 1
    case DepthFormat::unorm16: return 65535.0f;     // 2^16 - 1
    case DepthFormat::float32_reversed: return 0.0f;
    default: return 1.0f;
  }
}

// LAB08.2: strictly closer, so that a tie keeps the triangle drawn first.
bool depth_passes(float z, float stored, DepthFormat format) {
  return format == DepthFormat::float32_reversed ? z > stored : z < stored;
}

// LAB08.3: round to the nearest step (std::nearbyint: ties to even, as the fast path).
float store_depth(float d, DepthFormat format) {
  if (format == DepthFormat::unorm24) return std::nearbyint(d * 16777215.0f);
  if (format == DepthFormat::unorm16) return std::nearbyint(d * 65535.0f);
  return d;
}

Table make() { return Table{clear_depth, depth_passes, store_depth}; }

}  // namespace
}  // namespace rlab::labs::lab08

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab08::Table, "reference", "", rlab::labs::lab08::make);
