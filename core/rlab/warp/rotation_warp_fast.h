// The fast rotation warp: warp_rotation (rotation_warp.h, the readable one, read it first)
// restructured for a display's last-moment warp, tested against it (tests/test_warp_fast.cpp).
// Sources: Mark, McMillan and Bishop 1997, "Post-Rendering 3D Warping" (the homography of a
// pure rotation); Heckbert 1989, "Fundamentals of Texture Mapping and Image Warping", sec.
// 2.2 and 3.4 (a projective map along a scanline: the homogeneous source position advances
// by a constant per pixel, one division per pixel); the lecture's slide "Post-Rendering
// Image Warp".
//
// What it does differently (not what it computes):
//   - per row, the homogeneous position p = H^-1 (x + 0.5, y + 0.5, 1) is p0 + x step (step
//     = H^-1's first column, a constant per pixel; evaluated as p0 + x step, not by
//     accumulation, so no drift along the row), in float;
//   - the divisions, the bilinear weights, the texel offsets, the nearest pixel and its
//     depth factor are computed 64 pixels at a time in a loop GCC vectorises (AVX2 when the
//     CPU has it, SSE2 otherwise: simd_dispatch.h);
//   - the bilinear fetch reads each of the 4 texels of the source's RGB floats with one
//     16-byte load and blends the three channels in one SSE multiply-add (no packing pass:
//     the frame's own buffer is the source);
//   - the nearest pixel's id and depth are gathered during the fetch and mapped to B's
//     window depth afterwards in a vectorised pass, by one affine map in 1/w (below) instead
//     of two divisions and a double round trip;
//   - every output buffer is written once (no clearing pass; inside a 64-pixel chunk a
//     colour is one 16-byte store whose last 4 bytes the next pixel then overwrites), into
//     a Frame the caller may reuse, as a display's swap chain reuses its buffers (measured:
//     no faster than a new frame here; bench warp reports both).
//
// Measured (renderlab bench warp --cost-only --threads 1, process CPU time, medians of 7, on
// the shared 2-core machine): 4.3x to 6x cheaper than a z-buffer frame at 960 x 540 and
// 1280 x 720 on showcase and stanford-bunny, against 1.0x to 1.2x for the readable warp;
// issue 16's 10x is not reached here: what a display runs, the colour-only 8-bit warp of
// the 8-bit eye buffer (display_warp.h), reaches it (13x to 16x). Where the time goes (showcase, 960 x 540, one thread, about
// 3.7 ms): the positions about 1.1 ms, the bilinear fetch about 1.6 ms, ids and depth about
// 1 ms.
//
// What a warped frame carries, and why: colour (what is shown), ids (the difference view's
// pixels off and the inspector) and depth (the depth view, depth.pfm, a later depth warp),
// ids and depth by nearest lookup, which costs two loads and two stores a pixel. Not carried:
// the barycentrics (left empty: a warped pixel is not a sample of one triangle's interior;
// the readable warp writes zeros) and the hole map (maps["holes"]; the count is in
// extra["holes"] as the readable's).
//
// Numeric contract against warp_rotation (tested):
//   colour: within 1e-4 of a unit per channel wherever the source position is not within
//     float rounding (about 1e-4 pixel at 1000 pixels) of a texel centre's or edge's
//     position: the readable one computes the position in double and snaps within 1e-4
//     pixel of a centre (as this one does, in float); there the two may blend another pair of texels (at most 1 pixel in
//     1000 in the tests, whose colours then differ by the texels' difference times 1e-4 or,
//     at the image edge, pick the clamped texel);
//   holes: the same test (ray behind A, position outside [0, W] x [0, H]), in float: the
//     counts agree within 0.1 %;
//   ids: the nearest pixel, floor(u) on u = position (exact pixel edges may round to the
//     other side: at most 1 pixel in 1000);
//   depth: (where the nearest pixel is the readable's: the ids' 1 in 1000 may pick the
//     neighbour, of the same id or not) B's window depth of the nearest pixel's point, d_B = e0 + (k0 + k1 d_A) / s with
//     1/w_A = c0 + c1 d_A (camera.h's window depth inverted: standard c0 = 1/n, c1 =
//     -(f - n)/(f n); reversed c0 = 1/f, c1 = (f - n)/(n f)), d_B = e0 + e1 / w_B (standard
//     e0 = f/(f - n), e1 = -f n/(f - n); reversed e0 = -n/(f - n), e1 = n f/(f - n)),
//     k = e1_B c, and w_B = w_A s, s = g . (q, 1) (rotation_warp.cpp): within 1e-5 of the
//     readable's; the source's depth unchanged when the orientation, near and far are the
//     same; the clear depth for the background and where s <= 0.
//   Deterministic for any thread count (rows are independent).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/warp/view.h>
#include <rlab/warp/warp_options.h>

namespace rlab::warp {

// warp_rotation's inputs; the result goes into `out` (its buffers re-used when already
// b.width x b.height, allocated otherwise; bary cleared, maps and extra replaced by
// extra["holes"] and extra["warp_ms"]). Returns the hole count, or the readable's errors.
Expected<uint64_t> warp_rotation_fast(const Frame& source, const View& a, DepthConvention depth, const View& b,
                                      Frame& out, const WarpOptions& options = {});

// The same into a new Frame.
Expected<Frame> warp_rotation_fast(const Frame& source, const View& a, DepthConvention depth, const View& b,
                                   const WarpOptions& options = {});

// Which kernel runs the fetch: "sse2" (x86-64, both ISA clones) or "scalar"; for the bench.
const char* warp_fast_kernel();

}  // namespace rlab::warp
