// LAB13 warp: write the four functions below. README.md explains the task, how to see your
// picture in the app and how to grade it.
//
// A View (rlab/warp/view.h) is a Camera (position, orientation: camera to world, fov_y_degrees:
// the vertical field of view) and the image's width and height in pixels. The pixel (x, y)
// has its centre at (x + 0.5, y + 0.5), row 0 at the top. The helpers you may call:
//   warp::intrinsics(view)  K, 3x3 (double): a camera-space direction d -> K d, whose
//                           division by its third component is the pixel position
//   warp::rotation(camera)  R, 3x3 (double), camera to world; its transpose is world to camera
// DMat3 is glm::dmat3 (column-major: m[column][row]; m * v as in maths), DVec3 glm::dvec3.
// The camera looks down its -Z, +Y up, +X right; pixel rows grow downwards.
#include "lab13.h"

#include <cmath>

namespace rlab::labs::lab13 {
namespace {

// LAB13.1 warp_homography: the backward map of the rotation-only warp, from a pixel of the
// destination view b (where the head is now) to the pixel of the source view a (the
// overscanned frame rendered for where the head was) that sees the same direction:
//   back = K_a R_a^T R_b K_b^-1      (homogeneous: back (x + 0.5, y + 0.5, 1) ~ (u w, v w, w))
// Read it right to left: b's pixel -> b's camera-space ray -> world -> a's camera -> a's pixel.
// Each view has its own K (the source is larger, with a wider field of view). Rotation
// matrices, not differences of yaw, pitch and roll.
DMat3 warp_homography(const View& a, const View& b) {
  // TODO(LAB13.1)
  (void)a;
  (void)b;
  return DMat3(0.0);  // every pixel's ray at infinity: all holes
}

// LAB13.2 warp_pixel: destination pixel (x, y) through `back` (LAB13.1's matrix):
//   p = back (x + 0.5, y + 0.5, 1)
//   a hole ({true, ...}) unless p.z > 0 (in front of the source camera)
//   (u, v) = (p.x / p.z, p.y / p.z); a hole unless 0 <= u <= W and 0 <= v <= H (W x H: source)
//   otherwise {false, the bilinear colour at (u, v)}: the four pixel centres around it,
//   i = floor(u - 0.5), j = floor(v - 0.5), weights u - 0.5 - i and v - 0.5 - j, indices
//   clamped to [0, W - 1] x [0, H - 1] (the half pixel at the border reads the edge pixel).
// Within 1e-4 of a unit of that exact value (float weights are fine).
WarpedPixel warp_pixel(const ColorImage& source, const DMat3& back, int x, int y) {
  // TODO(LAB13.2)
  (void)source;
  (void)back;
  (void)x;
  (void)y;
  return WarpedPixel{};  // a hole
}

// LAB13.3 eccentricity_deg: the angle in degrees between the ray through the centre of pixel
// (x, y) and the ray through the gaze point gaze_px (pixels, the same image) of view:
//   f = (H / 2) / tan(fov_y / 2);  ray(px, py) = ((px - W/2) / f, -(py - H/2) / f, -1)
//   angle = atan2(|d x g|, d . g)   (0..180; exact for tiny angles, never NaN)
// An angle, not a distance in pixels; and not acos of a dot product near 1.
double eccentricity_deg(const View& view, DVec2 gaze_px, int x, int y) {
  // TODO(LAB13.3)
  (void)view;
  (void)gaze_px;
  (void)x;
  (void)y;
  return 180.0;  // every pixel far from the gaze: one sample each
}

// LAB13.4 samples_for_eccentricity: the samples of a pixel at eccentricity e_deg:
//   16 for e <= fovea_deg (the fovea: the 4 x 4 grid)
//    4 for fovea_deg < e <= ring_deg (the ring: the rotated grid)
//    1 beyond (the pixel centre)
// Only 16, 4 and 1 have sample patterns. fovea_deg <= ring_deg.
int samples_for_eccentricity(double e_deg, double fovea_deg, double ring_deg) {
  // TODO(LAB13.4)
  (void)e_deg;
  (void)fovea_deg;
  (void)ring_deg;
  return 1;  // no supersampling anywhere
}

Table make() { return Table{warp_homography, warp_pixel, eccentricity_deg, samples_for_eccentricity}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "student", "", rlab::labs::lab13::make);
