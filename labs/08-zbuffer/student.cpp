// LAB08 the z-buffer and its depth formats: write the three functions below. README.md
// explains the task, how to see your picture in the app and how to grade it.
//
// The lecture's "Depth-Buffer Algorithm": initialise depthBuff(x, y) = 1 for every pixel;
// for each pixel (x, y) of each triangle with depth z: if z < depthBuff(x, y), then
// depthBuff(x, y) = z and frameBuff(x, y) = the surface colour. renderlab runs the loops
// (core/rlab/lab/zbuffer_lab.cpp); you write the clear value, the test and the stored depth,
// for four depth formats (DepthFormat):
//   float32           window depth d in [0, 1] (near 0, far 1) as a float
//   unorm24, unorm16  d as an integer round(d (2^b - 1)), kept in a float (exact up to 2^24)
//   float32_reversed  reversed-Z: near is 1 and far is 0, as a float
#include "lab08.h"

namespace rlab::labs::lab08 {
namespace {

// LAB08.1 clear_depth: the value every pixel starts with, as stored: the far end of the
// range (float32 1, unorm24 2^24 - 1, unorm16 2^16 - 1, float32_reversed 0). The
// pseudo-code's INFINITY is not a window depth.
float clear_depth(DepthFormat format) {
  // TODO(LAB08.1)
  (void)format;
  return 0.0f;
}

// LAB08.2 depth_passes: does a fragment with stored depth z replace the value `stored`
// already there? Only when it is strictly closer: z < stored (for float32_reversed, where
// near is 1, z > stored). On a tie the triangle drawn first stays.
bool depth_passes(float z, float stored, DepthFormat format) {
  // TODO(LAB08.2)
  (void)z;
  (void)stored;
  (void)format;
  return false;  // nothing passes: the skeleton draws only the background
}

// LAB08.3 store_depth: window depth d in [0, 1] as the format stores it: unorm24 and
// unorm16 round(d (2^b - 1)) (std::nearbyint or std::round: rounded, not truncated);
// float32 and float32_reversed d itself.
float store_depth(float d, DepthFormat format) {
  // TODO(LAB08.3)
  (void)d;
  (void)format;
  return 0.0f;
}

Table make() { return Table{clear_depth, depth_passes, store_depth}; }

}  // namespace
}  // namespace rlab::labs::lab08

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab08::Table, "student", "", rlab::labs::lab08::make);
