// LAB13 warp: the lab's table (the rotation warp's homography, the warp's per-pixel lookup,
// the eccentricity of a pixel from the gaze, the foveated sample count) and the readable
// path: a frame rendered at the earlier head pose A with foveated supersampling, on an
// overscanned image, then re-mapped to the later pose B by the rotation-only warp.
//
// Sources: the lecture's slides "Post-Rendering Image Warp" ("render a larger image; once
// error in prediction is detected, move the image that should be sent to the display") and
// "VRSS" (NVIDIA's Variable Rate Supersampling, 2020); Mark, McMillan and Bishop 1997,
// "Post-Rendering 3D Warping", I3D, sec. 3; Hartley and Zisserman, "Multiple View Geometry",
// 2nd ed., sec. 8.4.2 (the homography of a rotating camera, H = K' R K^-1); Guenter et al.
// 2012, "Foveated 3D graphics".
//
// The slides' pipeline, as the readable path runs it:
//   A        = the pose the frame was rendered for, overscanned (warp/view.h: a margin F on
//              each side, the field of view widened so the focal length stays the same)
//   rate(x,y)= samples_for_eccentricity(eccentricity_deg(A, gaze, x, y))   16 | 4 | 1
//   source   = each pixel from the supersampling driver's frame of its rate
//              (grid 16, rotated 4, none 1; sampling.h)
//   H        = warp_homography(A, B)                       B pixel -> A pixel, homogeneous
//   out(x,y) = warp_pixel(source, H, x, y)                 bilinear, or a hole
//
// Numeric contract, with the reference table: the source's colour equals core's
// render_foveated (sampling/foveated.h) bit for bit wherever the table's rate equals core's
// foveated_rate (everywhere on the lab's views: the two compare the same angle, core by its
// cosine, so they could differ only for a pixel within rounding of a radius; tested); the
// warped colour equals warp::warp_rotation's (rotation_warp.h) within 1e-6 of a unit per
// channel with the same holes (core steps the homography along a row, p += H e_x, where the
// readable lookup evaluates H (x + 0.5, y + 0.5, 1) afresh; the positions differ by a few
// 1e-13 pixels, which moves a bilinear weight by at most a float's rounding; tested).
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>
#include <rlab/warp/view.h>

namespace rlab::lab {

using warp::DMat3;
using warp::DVec3;
using warp::View;
using DVec2 = glm::dvec2;

// What warp_pixel returns: a hole (the destination pixel's ray leaves the source), or the
// source's colour there.
struct WarpedPixel {
  bool hole = true;
  Vec3 color{0.0f};  // linear RGB; meaningless for a hole
};

struct WarpLab {
  // LAB13.1 The backward homography of the rotation-only warp: the 3x3 matrix taking a pixel
  // of the destination view b, homogeneous (x + 0.5, y + 0.5, 1), to the source pixel of view a
  // seeing the same direction, up to scale: K_a R_a^T R_b K_b^-1, with K = warp::intrinsics
  // (view.h: each view's own size and field of view, the source's overscanned) and R =
  // warp::rotation (camera to world). Computed in double; the cameras' positions ignored.
  DMat3 (*warp_homography)(const View& a, const View& b);
  // LAB13.2 One destination pixel (x, y) of the warp: p = back (x + 0.5, y + 0.5, 1); a hole
  // unless p.z > 0 (the ray is in front of the source camera) and (u, v) = (p.x, p.y) / p.z
  // lies in [0, W] x [0, H] of the source; otherwise the source's colour at (u, v), bilinear
  // between the four nearest pixel centres (centre of pixel (i, j) at (i + 0.5, j + 0.5)),
  // indices clamped to the image at its border: within 1e-5 of a unit of the exact value.
  WarpedPixel (*warp_pixel)(const ColorImage& source, const DMat3& back, int x, int y);
  // LAB13.3 The eccentricity of pixel (x, y) of view: the angle in degrees between the ray
  // through its centre (x + 0.5, y + 0.5) and the ray through the gaze point (pixels, the
  // same image), both through view's pinhole (focal length f = (H / 2) / tan(fov_y / 2),
  // principal point (W / 2, H / 2)). 0..180, accurate to 1e-6 relative down to 1e-6
  // degrees, never NaN.
  double (*eccentricity_deg)(const View& view, DVec2 gaze_px, int x, int y);
  // LAB13.4 The samples a pixel at eccentricity e gets (the VRSS slide, foveated.h): 16 (the
  // 4 x 4 grid) for e <= fovea_deg, 4 (the rotated grid) for fovea_deg < e <= ring_deg, 1
  // (the centre) beyond. Only 16, 4 and 1 have sample patterns here. fovea_deg <= ring_deg.
  int (*samples_for_eccentricity)(double e_deg, double fovea_deg, double ring_deg);
};

// The lab's two poses and the foveation. B is the camera the user looks through (the app's
// camera, settings' size); A, the pose the frame was rendered for, is B turned back: A =
// yaw(-yaw_deg) B pitch(-pitch_deg) (the head turned by yaw_deg about the world's up axis and
// nodded by pitch_deg about its own right axis between render and scan-out), rendered with
// margin `margin` of overscan. gaze: settings.gaze (pixels of B) when set, else B's centre,
// moved into A's image by the margin.
struct WarpView {
  float yaw_deg = 4.0f;
  float pitch_deg = 2.0f;
  float margin = 0.15f;
};

// The views the lab warps between for camera (B) and settings' size: a and b.
struct WarpViews {
  View a;  // the overscanned source
  View b;  // the destination
  DVec2 gaze_a;  // the gaze point in a's pixels
};
Expected<WarpViews> warp_views(const Camera& camera, const RenderSettings& settings, const WarpView& view = {});

// The overscanned source at view a, foveated by the table (LAB13.3, LAB13.4): each pixel's
// colour from the driver's frame of its rate (render(..) with aa grid 16, rotated 4, none),
// maps["rate"] the samples of each pixel; extra "pixels_fovea", "pixels_ring",
// "pixels_outside", "samples_shaded" as foveated.h's. Error when the table returns a count
// other than 16, 4, 1, naming the function, its arguments and the count.
Expected<Frame> render_foveated_readable(const Scene& scene, const View& a, DVec2 gaze_a, const RenderSettings& settings,
                                         const WarpLab& table);

// The rotation-only warp of source (rendered at a) to b, by the table (LAB13.1, LAB13.2):
// colour, maps["holes"] (1 at a hole), extra["holes"]; holes in hole_color; ids
// kBackgroundId and depth the clear value (the lab warps colour only).
Expected<Frame> warp_readable(const Frame& source, const View& a, const View& b, const WarpLab& table,
                              Vec3 hole_color = Vec3(1.0f, 0.0f, 1.0f));

// The lab's picture: the source foveated at A, warped to B. extra: "holes", "pixels_fovea",
// "pixels_ring", "pixels_outside", "samples_shaded", "source_ms", "warp_ms".
Expected<Frame> render_warp_view(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                 const WarpLab& table, const WarpView& view = {});

}  // namespace rlab::lab
