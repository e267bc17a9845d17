#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace rlab::ui {

namespace {
constexpr float kMaxPitch = 1.55f;  // ~89 degrees: look_at's up vector stays valid
}

Orbit orbit_from_camera(const Camera& camera, Vec3 pivot_hint, float min_distance) {
  Orbit o;
  Vec3 f = camera_forward(camera);
  float along = glm::dot(pivot_hint - camera.position, f);
  o.distance = std::max(along, min_distance);
  o.target = camera.position + f * o.distance;
  Vec3 back = -f;  // from target to eye
  o.pitch = std::asin(std::clamp(back.y, -1.0f, 1.0f));
  o.yaw = std::atan2(back.x, back.z);
  return o;
}

Camera camera_from_orbit(const Orbit& o, const Camera& base) {
  float cp = std::cos(o.pitch);
  Vec3 back{cp * std::sin(o.yaw), std::sin(o.pitch), cp * std::cos(o.yaw)};
  Camera c = look_at(o.target + back * o.distance, o.target, {0, 1, 0}, base.fov_y_degrees,
                     base.near_plane, base.far_plane);
  return c;
}

void orbit_rotate(Orbit& o, float dx, float dy) {
  o.yaw -= dx * 0.008f;
  o.pitch = std::clamp(o.pitch + dy * 0.008f, -kMaxPitch, kMaxPitch);
}

void orbit_pan(Orbit& o, const Camera& camera, float dx, float dy, float view_height_px) {
  // World units per pixel at the target's distance: 2 d tan(fov/2) / height.
  float per_px = 2.0f * o.distance * std::tan(glm::radians(camera.fov_y_degrees) * 0.5f) /
                 std::max(1.0f, view_height_px);
  o.target += (-camera_right(camera) * dx + camera_up(camera) * dy) * per_px;
}

void orbit_dolly(Orbit& o, float wheel_steps) {
  o.distance = std::max(1e-4f, o.distance * std::pow(0.88f, wheel_steps));
}

}  // namespace rlab::ui
