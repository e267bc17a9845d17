// What LAB04's tests share: the implementation under test, the reference, printing vectors,
// and the image comparison against the reference.
#pragma once

#include "lab04.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <cmath>
#include <string>

namespace rlab::labs::lab04 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

// |a - b| <= tolerance in every channel (false for NaNs).
inline bool near(Vec3 a, Vec3 b, float tolerance = 1e-5f) {
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(a[k] - b[k]) <= tolerance)) return false;
  return true;
}
inline bool near(float a, float b, float tolerance = 1e-5f) { return std::abs(a - b) <= tolerance; }

inline Light point_light_at(Vec3 position, Vec3 intensity = Vec3(1.0f)) {
  Light l;
  l.type = LightType::point;
  l.position = position;
  l.intensity = intensity;
  return l;
}

inline Light directional_light(Vec3 direction, Vec3 intensity = Vec3(1.0f)) {
  Light l;
  l.type = LightType::directional;
  l.direction = direction;
  l.intensity = intensity;
  return l;
}

struct ImageComparison {
  int pixels = 0, covered = 0, different = 0;
  int first_x = -1, first_y = -1;
  Vec3 first_got{0.0f}, first_expected{0.0f};
};

// Renders the built-in `scene` with the readable shading path, with `table` and with the
// reference, and compares the colours of the pixels that see a triangle. A pixel differs
// when a channel is off by more than 1e-4 (a student may add in another order: a few ulps).
inline ImageComparison compare_with_reference(const Table& table, const char* scene_name, int width, int height) {
  Expected<Scene> scene = make_builtin_scene(scene_name);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  const Camera camera = scene->camera.value_or(framing_camera(*scene));
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  Expected<Frame> got = lab::render_shading_readable(*scene, camera, settings, table);
  Expected<Frame> want = lab::render_shading_readable(*scene, camera, settings, reference());
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  ImageComparison c;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ++c.pixels;
      if (want->ids.at(x, y) == kBackgroundId) continue;
      ++c.covered;
      const Vec3 g = got->color.at(x, y), e = want->color.at(x, y);
      if (near(g, e, 1e-4f)) continue;
      if (!c.different++) c.first_x = x, c.first_y = y, c.first_got = g, c.first_expected = e;
    }
  return c;
}

}  // namespace rlab::labs::lab04
