// What LAB01's tests share: the implementation under test, small analytic scenes, and the
// image comparison against the reference.
#pragma once

#include "lab01.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <string>

namespace rlab::labs::lab01 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

// A triangle facing +z at z = -distance whose point (0, 0, -distance) has barycentrics
// (b1, b2) = (0.25, 0.5): (0, 0) = (-1, -1) + b1 (2, 0) + b2 (1, 2).
inline rc::TrianglePoints facing_triangle(float distance) {
  return {Vec3(-1.0f, -1.0f, -distance), Vec3(1.0f, -1.0f, -distance), Vec3(0.0f, 1.0f, -distance)};
}

inline rc::Ray ray_down_z() {
  rc::Ray ray;
  ray.origin = Vec3(0.0f);
  ray.direction = Vec3(0.0f, 0.0f, -1.0f);
  ray.tmin = 0.0f;
  ray.tmax = 100.0f;
  return ray;
}

inline std::string id_text(uint32_t id) { return id == kBackgroundId ? "background" : "triangle " + std::to_string(id); }

inline std::string describe(const rc::Hit& h) {
  if (!h.valid()) return h.t == kInfinity ? "a miss" : "a miss with t = " + text(h.t) + " (expected infinity)";
  return "triangle " + std::to_string(h.triangle) + " at t = " + text(h.t) + ", b1 = " + text(h.b1) + ", b2 = " + text(h.b2);
}

struct ImageComparison {
  int pixels = 0, different = 0;
  int first_x = -1, first_y = -1;
  uint32_t first_got = 0, first_expected = 0;
};

// Renders the built-in `scene` with the readable ray caster, with `table` and with the
// reference, and compares the triangle seen through each pixel.
inline ImageComparison compare_with_reference(const Table& table, const char* scene_name, int width, int height) {
  Expected<Scene> scene = make_builtin_scene(scene_name);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  const Camera camera = scene->camera.value_or(framing_camera(*scene));
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.shade = false;
  Expected<Frame> got = lab::render_raycast_readable(*scene, camera, settings, table);
  Expected<Frame> want = lab::render_raycast_readable(*scene, camera, settings, reference());
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  ImageComparison c;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ++c.pixels;
      if (got->ids.at(x, y) == want->ids.at(x, y)) continue;
      if (!c.different++) c = {c.pixels, c.different, x, y, got->ids.at(x, y), want->ids.at(x, y)};
    }
  return c;
}

}  // namespace rlab::labs::lab01
