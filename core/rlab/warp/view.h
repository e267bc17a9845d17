// The pinhole views a post-rendering warp maps between (Mark, McMillan and Bishop 1997,
// "Post-Rendering 3D Warping", I3D; the lecture's slide "Post-Rendering Image Warp"): a
// camera (core's Camera: position, camera-to-world orientation, vertical field of view)
// and an image size. Rendering a larger image with a wider field of view (the overscan
// margin) keeps the warped view of a slightly turned head inside the rendered one.
//
// Numeric contract:
//   intrinsics K: focal length f = (H / 2) / tan(fov_y / 2) in pixels (square pixels, as
//   projection_matrix with aspect W / H), principal point (W / 2, H / 2); pixel (x, y) has
//   its centre at (x + 0.5, y + 0.5), row 0 at the top. A camera-space direction
//   (X, Y, Z), Z < 0 in front, lands at (W/2 + f X / -Z, H/2 - f Y / -Z): exactly what
//   projection_matrix and ndc_to_window give (test_warp checks the two against each other).
//   overscan: margin F adds m_x = round(F W) and m_y = round(F H) pixels on each side and
//   widens the field of view so that f stays the same: tan(fov'/2) = tan(fov/2) (H + 2 m_y) / H.
//   So the target view at the same pose is the source's centre crop, pixel for pixel.
//   rotation homography: with R_A, R_B the cameras' orientations (camera to world; the
//   slide's world-to-camera rotations are their transposes), a pixel of A maps to B by
//   H = K_B R_B^T R_A K_A^-1 (the slide's H = K_B R_B R_A^T K_A^-1 with view rotations),
//   computed in double. It is exact for points at infinity and for any point when the
//   cameras share their position.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>

#include <glm/glm.hpp>

namespace rlab::warp {

using DMat3 = glm::dmat3;
using DVec3 = glm::dvec3;

// A camera and the size of the image rendered (or wanted) through it.
struct View {
  Camera camera;
  int width = 0;
  int height = 0;
};

// Camera validate() plus a finite, non-zero orientation quaternion and a size in
// [1, kMaxResolution]; `what` names the view in the message ("warp source camera").
Status validate_view(const View& view, const char* what);

// K as a 3x3 matrix acting on camera-space directions (X, Y, Z): K d = (f X - c_x Z,
// -f Y - c_y Z, -Z), whose division by its third component gives the pixel position.
DMat3 intrinsics(const View& view);

// The rotation part as a double matrix (camera to world).
DMat3 rotation(const Camera& camera);

// The pixel position of a camera-space direction; false when it is not in front (Z >= 0).
bool pixel_of_direction(const View& view, DVec3 camera_dir, double& u, double& v);

// The forward homography A pixel -> B pixel (homogeneous): H = K_B R_B^T R_A K_A^-1.
DMat3 rotation_homography(const View& a, const View& b);

// The overscan view for a target view and margin F in [0, 2] (a fraction of the width and
// height added on each side); error when F is not finite or out of range, or the enlarged
// image exceeds kMaxResolution or the widened field of view reaches 179 degrees.
struct Overscan {
  View view;         // what to render
  int margin_x = 0;  // pixels added left and right
  int margin_y = 0;  // pixels added top and bottom
};
Expected<Overscan> overscan_view(const View& target, float margin);

}  // namespace rlab::warp
