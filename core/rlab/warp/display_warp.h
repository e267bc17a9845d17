// The display-path rotation warp: warp_rotation (rotation_warp.h, the readable one, read it
// first) as a display's last-moment warp runs it, on the 8-bit sRGB RGBA eye buffer
// (image/srgb8.h) into an 8-bit sRGB RGBA image, colour only; beside the fast float warp
// (rotation_warp_fast.h, which also carries ids and depth); tested against the readable one
// (tests/test_warp_display.cpp).
// Sources: Mark, McMillan and Bishop 1997, "Post-Rendering 3D Warping" (the homography of a
// pure rotation); Heckbert 1989, "Fundamentals of Texture Mapping and Image Warping", sec.
// 2.2 and 3.4 (a projective map along a scanline: p0 + x step, one division a pixel); van
// Waveren 2016, "The Asynchronous Time Warp for Virtual Reality on Consumer Hardware" (VRST:
// the warp samples the eye buffer once per refresh); the lecture's slide "Post-Rendering
// Image Warp".
//
// How (what it computes is the readable's map and sampling; the arithmetic differs):
//   - per row, the homogeneous source position is p0 + x step in float (step = H^-1's first
//     column), 64 pixels at a time in a loop GCC vectorises (AVX2 when the CPU has it, SSE2
//     otherwise: simd_dispatch.h), which also gives each pixel its two texel offsets (the
//     pairs (i, i + 1) of rows j0 and j1, the image's clamp at the edges folded into them)
//     and its bilinear weights as 12-bit fixed point (0..4096);
//   - a row whose two ends lie a pixel inside the source (the position is monotone along a
//     row) skips the hole test and the edge clamps;
//   - the fetch reads each row's two texels with one 8-byte load and blends the four
//     channels in 16-bit integers with two multiply-adds (pmaddwd) a row and one between
//     the rows: one pixel at a time in SSE2, four in AVX2 (run-time dispatch, as
//     simd_dispatch.h's clones; the same integer arithmetic, so the same bits: the ASan
//     build, baseline only, runs the tests on the SSE2 one); no ids, no depth, no float.
//
// It blends the encoded (sRGB) values, as a GPU sampling a UNORM view of an 8-bit eye
// buffer does (an _SRGB view decodes each texel to linear before the blend, in the texture
// unit, for free; here it is 12 table lookups a pixel, 4 texels x 3 channels, where this
// warp spends about 2 ns a pixel in all; not implemented). The readable warp blends linear
// values. Where the four texels are close (smooth shading, the bulk of a frame) the two
// agree within a code; at a hard edge the encoded blend is darker than the linear one (at
// most 29 codes in the test's frames; at worst 74, black and white mixed 3:1).
//
// Measured (renderlab bench warp --cost-only --threads 1, process CPU time, medians of 7,
// same run, on the shared 2-core machine): 1.06 to 1.08 ms at 960 x 540 and 1.83 to 1.90
// ms at 1280 x 720 (2 ns a pixel), 13x to 16x cheaper than the z-buffer frame on showcase
// and stanford-bunny (issue 16's 10x), against 4.4x to 6.4x for the fast float warp. Where
// the time goes (perf, showcase 960 x 540): the fetch about 3/4, mostly waiting on the
// texel loads; the positions about 1/4.
//
// Numeric contract (tested):
//   against the readable warp run on the encoded values (a float frame holding code / 255):
//     within 1 code (of 255) per channel wherever the source position is not within float
//     rounding (about 1e-4 pixel) of a texel centre or edge (there, at most 1 pixel in 1000,
//     another pair of texels may be blended, as the fast warp's contract says); the
//     weights' 12-bit rounding and the blend's truncation add less than 0.1 code before the
//     final rounding;
//   against the readable warp's linear colour encoded by encode_srgb8: within 2 codes at
//     95 % of the pixels or more (96.6 % of showcase at 320 x 180 turned 1 to 5 degrees, in
//     the test; more at larger sizes, with fewer edge pixels), never more than 75 codes (the
//     widest gap of the two blends, 74, at black and white mixed 3:1, plus the weights' 1);
//     bench warp gives the RMSE of both against a fresh render;
//   holes: the readable's test (ray behind A, position outside [0, W] x [0, H]) in float,
//     filled with encode_srgb8 of options.hole_color, alpha 255: the counts agree within
//     0.1 %;
//   the identity and the overscan's centre crop return the source texels bit for bit;
//   alpha: the blend of the source's alphas (255 for an opaque eye buffer).
//   Deterministic for any thread count and in both ISA clones (rows are independent,
//   integer arithmetic).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/image/srgb8.h>
#include <rlab/warp/view.h>
#include <rlab/warp/warp_options.h>

namespace rlab::warp {

// source: the eye buffer rendered at view a (a.width x a.height); out: the image at view b
// (re-used when already b.width x b.height). Returns the hole count, or a one-line error
// naming the input (the readable's for the views).
Expected<uint64_t> warp_rotation_display(const Rgba8Image& source, const View& a, const View& b, Rgba8Image& out,
                                         const WarpOptions& options = {});

// Which kernels run: "positions avx2, fetch avx2", "positions sse2, fetch sse2" or "scalar";
// for the bench.
const char* display_warp_kernel();

}  // namespace rlab::warp
