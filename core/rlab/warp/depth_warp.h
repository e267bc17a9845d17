// Depth-based reprojection (Mark, McMillan and Bishop 1997, "Post-Rendering 3D Warping",
// sec. 4-5: 3D warping of a reference image with per-pixel depth, reconstructed as a mesh
// torn at depth discontinuities; the lecture's slide "Post-Rendering Image Warp"). Unlike
// the rotation warp it handles a translation of the head (parallax), at the price of
// disocclusions: surfaces B sees that A did not, shown as holes.
//
// Forward warp, in two steps:
//   1. Every source pixel centre of A with eye depth w_A (warp_options.h: from the stored
//      window depth) is unprojected, P = position_A + R_A (K_A^-1 p) w_A, and projected into
//      B: its pixel position (snapped to 1/256 pixel, as the rasterizer snaps vertices) and
//      1 / w_B. Background pixels are directions (rotated, no translation), 1 / w = 0.
//      Points behind B's near plane are dropped.
//   2. Reconstruction with a z-test on 1 / w_B (larger is nearer), strict: the first of
//      equal depths stays. (a) Mesh: each 2 x 2 block of source pixels of one kind (all
//      geometry or all background) whose eye depths stay within the discontinuity ratio is
//      two triangles (00, 10, 11) and (00, 11, 01); every B pixel centre inside one
//      (inclusive edges) gets 1 / w and the linear colour interpolated with screen-space
//      barycentrics (1 / w is affine in screen space for a plane; for the colour this is
//      the approximation of a triangle about a pixel across) and the id of the vertex with
//      the largest barycentric. (b) Points: each source pixel is then splatted into the B
//      pixel containing it where that pixel is still empty or where the point lies in
//      front by more than the discontinuity ratio (thin objects whose blocks were all torn).
//   What stays empty is a hole (warp_options.h). At B = A every pixel centre is a vertex
//   and the result equals the source (colour, ids; depth up to the float round trip).
// Parallel over bands of B's rows, each walking the blocks in the same order: the same
// result for any thread count.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/warp/view.h>
#include <rlab/warp/warp_options.h>

namespace rlab::warp {

// source rendered at view a (its size a.width x a.height); the result at view b.
Expected<Frame> warp_depth(const Frame& source, const View& a, DepthConvention depth, const View& b,
                           const WarpOptions& options = {});

}  // namespace rlab::warp
