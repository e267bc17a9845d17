// Rotation-only post-rendering warp (the lecture's slide "Post-Rendering Image Warp"; Mark,
// McMillan and Bishop 1997, sec. 3): when the head only turned, the new view is the old
// image re-mapped by the homography H = K_B R_B^T R_A K_A^-1 (view.h), whatever the depth.
// A translation of the head is ignored: that is the warp's known failure (no parallax).
//
// Backward mapping: every pixel centre p of B is sent through H^-1 = K_A R_A^T R_B K_B^-1
// into A; colour is read there bilinearly (linear RGB, the pixel centres of A as the
// samples, edge pixels clamped within the image), ids and depth from the nearest pixel of
// A (depth re-expressed as B's window depth of that pixel's point, for a shared position).
// A position within 1e-4 pixel of a pixel centre reads that pixel exactly, so the
// identity warp returns the source bit for bit. A p whose ray falls behind A or outside
// A's image [0, W] x [0, H] is a hole (warp_options.h). Parallel over rows; the same
// result for any thread count.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/warp/view.h>
#include <rlab/warp/warp_options.h>

namespace rlab::warp {

// source rendered at view a (a.width x a.height must be its size); the result at view b.
Expected<Frame> warp_rotation(const Frame& source, const View& a, DepthConvention depth, const View& b,
                              const WarpOptions& options = {});

// Shared checks of both warps: the source frame's buffers match view a, both views valid.
Status validate_warp_input(const Frame& source, const View& a, const View& b);

// camera.h's window depth of eye depth w > 0 for camera c (its near and far).
float window_depth_of(double w, const Camera& c, DepthConvention depth);

}  // namespace rlab::warp

namespace rlab::warp {

// The fast path of a display's last-moment warp: the colour only (no ids, depth or maps),
// in float, each row's homography evaluated as p0 + x step (no accumulation). Equal to
// warp_rotation's colour within 1e-4 of a unit (and the same holes) where the source
// position is not within rounding of a pixel edge; tested against it. Holes get
// options.hole_color; the return value is their count, or an error as warp_rotation's.
Expected<uint64_t> warp_rotation_color(const Frame& source, const View& a, const View& b, ColorImage& out,
                                       const WarpOptions& options = {});

}  // namespace rlab::warp
