// Mouse camera control: orbit around a target, pan the target in the view plane, dolly
// toward it. The scene's (or --camera's) camera is used exactly until the first drag;
// the orbit parameters are then derived from it (roll is dropped: up stays +Y).
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/math.h>

namespace rlab::ui {

struct Orbit {
  Vec3 target{0.0f};
  float distance = 5.0f;
  float yaw = 0.0f;    // radians around +Y; 0 looks down -Z
  float pitch = 0.0f;  // radians above the horizon
};

// The orbit that reproduces `camera` (up to roll), pivoting at the point of the view axis
// nearest to `pivot_hint` (the scene's centre), at least `min_distance` in front.
Orbit orbit_from_camera(const Camera& camera, Vec3 pivot_hint, float min_distance);

// Camera at the orbit, keeping fov / near / far of `base`.
Camera camera_from_orbit(const Orbit& orbit, const Camera& base);

// dx, dy in window pixels; view_height_px is the height of the view the drag happened in.
void orbit_rotate(Orbit& orbit, float dx, float dy);
void orbit_pan(Orbit& orbit, const Camera& camera, float dx, float dy, float view_height_px);
void orbit_dolly(Orbit& orbit, float wheel_steps);

}  // namespace rlab::ui
