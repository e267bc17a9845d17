// Transformation chain: LaValle, Virtual Reality, ch. 3.4-3.5 (eye, canonical view and
// viewport transforms); the matrices are OpenGL's (glm::perspective with a [-1,1] depth
// range) and, for reversed-Z, the [0,1]-range matrix with near and far swapped.
#include <rlab/base/camera.h>

#include <glm/gtc/matrix_transform.hpp>

#include <string>

namespace rlab {

Camera look_at(Vec3 eye, Vec3 target, Vec3 up, float fov_y_degrees, float near_plane,
               float far_plane) {
  Camera camera;
  camera.position = eye;
  Vec3 forward = glm::normalize(target - eye);
  Vec3 right = glm::cross(forward, up);
  if (glm::dot(right, right) < 1e-12f) right = glm::cross(forward, Vec3(0, 0, 1));
  right = glm::normalize(right);
  Vec3 true_up = glm::cross(right, forward);
  Mat3 rotation(right, true_up, -forward);  // columns: camera x, y, z in world space
  camera.orientation = glm::normalize(glm::quat_cast(rotation));
  camera.fov_y_degrees = fov_y_degrees;
  camera.near_plane = near_plane;
  camera.far_plane = far_plane;
  return camera;
}

Status validate(const Camera& c) {
  if (!(c.near_plane > 0 && c.far_plane > c.near_plane && std::isfinite(c.far_plane)))
    return make_error("camera: near " + std::to_string(c.near_plane) + " and far " +
                      std::to_string(c.far_plane) + " must satisfy 0 < near < far");
  if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
    return make_error("camera: vertical field of view " + std::to_string(c.fov_y_degrees) +
                      " must be in (0, 180) degrees");
  if (!is_finite(c.position)) return make_error("camera: position is NaN or infinite");
  return ok_status();
}

Vec3 camera_forward(const Camera& c) { return c.orientation * Vec3(0, 0, -1); }
Vec3 camera_up(const Camera& c) { return c.orientation * Vec3(0, 1, 0); }
Vec3 camera_right(const Camera& c) { return c.orientation * Vec3(1, 0, 0); }

Mat4 view_matrix(const Camera& camera) {
  Mat4 rotation = glm::mat4_cast(glm::conjugate(camera.orientation));
  return rotation * glm::translate(Mat4(1.0f), -camera.position);
}

Mat4 projection_matrix(const Camera& camera, float aspect, DepthConvention depth) {
  float n = camera.near_plane, f = camera.far_plane;
  float fov = glm::radians(camera.fov_y_degrees);
  if (depth == DepthConvention::standard) return glm::perspective(fov, aspect, n, f);
  // Reversed-Z: z_clip = A w + B with w = -z_eye, d = z_clip / w in [0,1],
  // d(w = n) = 1 and d(w = f) = 0, so A = -n / (f - n) and B = n f / (f - n).
  Mat4 m = glm::perspective(fov, aspect, n, f);
  m[2][2] = n / (f - n);      // coefficient of z_eye: -A
  m[3][2] = n * f / (f - n);  // constant: B
  return m;
}

float eye_depth_from_window(float d, const Camera& camera, DepthConvention depth) {
  double n = camera.near_plane, f = camera.far_plane;
  // standard: d = f (w - n) / (w (f - n))  =>  w = f n / (f - d (f - n))
  // reversed: d = n (f - w) / (w (f - n))  =>  w = n f / (n + d (f - n))
  if (depth == DepthConvention::standard) return float(f * n / (f - double(d) * (f - n)));
  return float(n * f / (n + double(d) * (f - n)));
}

}  // namespace rlab
