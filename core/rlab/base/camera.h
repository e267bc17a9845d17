// The lecture's transformation chain: model -> world -> camera (view) -> canonical view
// volume (perspective projection) -> viewport. Right-handed world, the camera looks down
// its local -Z, OpenGL clip space (x, y, z in [-w, w]).
//
// Window depth (what the depth buffer stores) is:
//   standard:  d = (z_ndc + 1) / 2 = f (w - n) / (w (f - n))   near -> 0, far -> 1
//   reversed:  d = z_ndc          = n (f - w) / (w (f - n))   near -> 1, far -> 0
// with w = -z_eye. Both are affine in screen space (linear in 1/w), so a rasterizer may
// interpolate d with screen-space barycentrics.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/math.h>

namespace rlab {

struct Camera {
  Vec3 position{0.0f, 0.0f, 5.0f};
  Quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // camera-to-world rotation
  float fov_y_degrees = 45.0f;               // vertical field of view
  float near_plane = 0.1f;
  float far_plane = 100.0f;
};

enum class DepthConvention { standard, reversed };

// A camera at eye looking at target; up need not be orthogonal to the view direction.
Camera look_at(Vec3 eye, Vec3 target, Vec3 up = {0, 1, 0}, float fov_y_degrees = 45.0f,
               float near_plane = 0.1f, float far_plane = 100.0f);

// 0 < near < far < infinity, 0 < fov < 180 degrees, a finite position.
Status validate(const Camera& camera);

Vec3 camera_forward(const Camera& camera);  // world-space -Z of the camera
Vec3 camera_up(const Camera& camera);
Vec3 camera_right(const Camera& camera);

Mat4 view_matrix(const Camera& camera);  // world -> camera
Mat4 projection_matrix(const Camera& camera, float aspect, DepthConvention depth);

// Window depth of a clip-space point (see the header comment).
inline float window_depth(float z_clip, float w_clip, DepthConvention depth) {
  float z_ndc = z_clip / w_clip;
  return depth == DepthConvention::standard ? 0.5f * z_ndc + 0.5f : z_ndc;
}

// Viewport: NDC to pixel coordinates, row 0 at the top, pixel (x, y) centred at
// (x + 0.5, y + 0.5). x_win = (x_ndc + 1) W / 2, y_win = (1 - y_ndc) H / 2.
inline Vec2 ndc_to_window(Vec2 ndc, int width, int height) {
  return {(ndc.x + 1.0f) * 0.5f * float(width), (1.0f - ndc.y) * 0.5f * float(height)};
}

// Eye-space distance along -Z for a standard window depth d (inverse of the formula above).
float eye_depth_from_window(float d, const Camera& camera, DepthConvention depth);

}  // namespace rlab
