// The 8-bit sRGB RGBA image a display's eye buffer holds, and the conversion of a linear
// float frame into it (what a renderer writing 8-bit pays once per rendered frame, and a
// display warp then reads for every refresh: core/rlab/warp/display_warp.h).
// Sources: IEC 61966-2-1 (sRGB) for the transfer function (image.h's linear_to_srgb);
// the OpenGL 4.6 specification, sec. 8.24 (sRGB texture conversion) and sec. 17.3.9
// (sRGB framebuffer conversion) for what an 8-bit sRGB buffer holds.
//
// Layout: one uint32_t a pixel, bytes R, G, B, A in memory order (R = bits 0..7 on x86's
// little-endian), row 0 at the top; alpha 255 (an opaque eye buffer).
//
// Numeric contract of encode_srgb8_image: every channel is exactly encode_srgb8(c) (image.h:
// round-to-nearest code of the clamped linear value; NaN gives 0), by a table instead of a
// pow a channel: 4096 buckets of [0, 1] give the code at the bucket's start, and one
// comparison with the linear threshold of the next code (found once by bisection over float
// bits on encode_srgb8 itself) adds the 1 a bucket may straddle (no bucket spans two code
// steps: the steepest slope, 12.92 x 255 codes a unit at the toe, is 0.81 code a bucket).
// Tested against encode_srgb8 at every threshold and over a dense sweep of floats.
// Deterministic for any thread count (rows are independent).
//
// Measured (one thread, process CPU time, 1248 x 702, the overscan source of 960 x 540):
// about 2.6 ms, 3 ns a pixel, against 15.7 ms for encode_srgb8 (powf) a channel; bench warp
// reports it on its own line ("sRGB8 source (once a render)").
#pragma once

#include <rlab/image/image.h>

#include <cstdint>

namespace rlab {

using Rgba8Image = Image<uint32_t>;

inline uint32_t pack_rgba8(uint32_t r, uint32_t g, uint32_t b, uint32_t a = 255) {
  return r | (g << 8) | (b << 16) | (a << 24);
}
inline uint8_t rgba8_channel(uint32_t texel, int c) { return uint8_t(texel >> (8 * c)); }

// encode_srgb8 of every channel, alpha 255, into out (re-used when already the size).
void encode_srgb8_image(const ColorImage& linear, Rgba8Image& out, int threads = 0);
Rgba8Image encode_srgb8_image(const ColorImage& linear, int threads = 0);

// The table's encoding of one value (what encode_srgb8_image does a channel): encode_srgb8
// exactly, without its pow(); for tests and the app's views (view_image.cpp).
uint8_t encode_srgb8_table(float linear);

// srgb_to_linear(code / 255) of every channel (alpha dropped): for tests and the app's views.
ColorImage decode_srgb8_image(const Rgba8Image& image);

}  // namespace rlab
