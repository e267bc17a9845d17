// What both post-rendering warps (rotation_warp.h, depth_warp.h) take besides the frames, and
// what they return. Sources: Mark, McMillan and Bishop 1997, "Post-Rendering 3D Warping";
// the lecture's slide "Post-Rendering Image Warp".
//
// The source: a Frame rendered at view A (the effective camera it was rendered with: near
// and far overrides applied, and its image size) and its depth convention. Its depth buffer
// holds window depth d in [0, 1] as Frame::depth does for every format (unorm24 / unorm16
// decoded, i.e. already divided by depth_scale(); reversed-Z: 1 near, 0 far); depth.pfm
// writes exactly these values. Eye depth w = -z_eye comes back through
// eye_depth_from_window(d, camera_A, convention). A pixel whose id is kBackgroundId is the
// background: a direction, at infinity, whatever its stored depth.
//
// The result: a Frame at view B (its size may differ from A's: the pixels map through the
// intrinsics, view.h), colour in linear RGB, depth as window depth of B (same convention,
// B's near and far; float, not re-quantised to a unorm format), ids, bary zero.
// Holes (pixels the source does not cover) get hole_color, kBackgroundId and the clear
// depth; maps["holes"] is 1 there; extra["holes"] counts them; extra["warp_ms"] is the time
// of the warp alone (the source render not included).
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/frame.h>
#include <rlab/warp/view.h>

namespace rlab::warp {

struct WarpOptions {
  Vec3 hole_color{1.0f, 0.0f, 1.0f};  // magenta, linear RGB
  // Depth warp only: fill each hole from the nearer of the valid pixels left and right on
  // its row, taking the farther of the two (disocclusions uncover what lies behind). Off by
  // default; holes are counted before the fill either way.
  bool fill_holes = false;
  // Depth warp only: a 2 x 2 block of source pixels is drawn as two triangles (a mesh)
  // unless its eye depths differ by more than this ratio (max / min > 1 + it): a depth
  // discontinuity, where the mesh is torn and the disocclusion shows as holes.
  float discontinuity = 0.1f;
  int threads = 0;  // 0: every core; the result is the same for any count
};

enum class WarpMethod { rotation, depth };
const char* to_string(WarpMethod m);
Expected<WarpMethod> parse_warp_method(const std::string& s);  // "rotation" | "depth"

}  // namespace rlab::warp
