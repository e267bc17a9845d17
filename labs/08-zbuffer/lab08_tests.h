// What LAB08's tests share: the implementation under test, the reference, a scene of two
// coplanar triangles, and the image comparison against the reference.
#pragma once

#include "lab08.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace rlab::labs::lab08 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

inline std::string text(float f) {
  char s[40];
  std::snprintf(s, sizeof s, "%.9g", double(f));
  return s;
}

inline std::string id_text(uint32_t id) { return id == kBackgroundId ? "background" : "triangle " + std::to_string(id); }

// Two copies of the same triangle, facing the camera at z = -3 (scene ids 0 and 1): every
// pixel it covers has exactly the same depth from both.
inline Scene coplanar_scene() {
  Scene s;
  s.name = "coplanar";
  s.materials.push_back(Material{});
  for (int k = 0; k < 2; ++k) {
    Mesh m;
    m.name = k == 0 ? "first" : "second";
    m.positions = {Vec3(-1.0f, -1.0f, -3.0f), Vec3(1.0f, -1.0f, -3.0f), Vec3(0.0f, 1.0f, -3.0f)};
    m.indices = {0, 1, 2};
    s.meshes.push_back(m);
  }
  s.camera = look_at(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f), {0, 1, 0}, 60.0f, 0.5f, 20.0f);
  return s;
}

inline Expected<Frame> render_with(const Table& table, const Scene& scene, DepthFormat format, int width, int height) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.depth = format;
  settings.shade = false;
  return lab::render_zbuffer_readable(scene, scene.camera.value_or(framing_camera(scene)), settings, table);
}

struct ImageComparison {
  int pixels = 0, covered = 0, different = 0;
  int first_x = -1, first_y = -1;
  uint32_t first_got = 0, first_expected = 0;
  float got_depth = 0, expected_depth = 0;
};

// Renders `scene_name` with the readable z-buffer in `format`, with `table` and with the
// reference, and compares the triangle and the depth of every pixel.
inline ImageComparison compare_with_reference(const Table& table, const char* scene_name, DepthFormat format, int width,
                                              int height) {
  Expected<Scene> scene = make_builtin_scene(scene_name);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  Expected<Frame> got = render_with(table, *scene, format, width, height);
  Expected<Frame> want = render_with(reference(), *scene, format, width, height);
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  ImageComparison c;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ++c.pixels;
      c.covered += want->ids.at(x, y) != kBackgroundId;
      const float gd = got->depth.at(x, y), wd = want->depth.at(x, y);
      if (got->ids.at(x, y) == want->ids.at(x, y) && (gd == wd)) continue;
      if (!c.different++)
        c.first_x = x, c.first_y = y, c.first_got = got->ids.at(x, y), c.first_expected = want->ids.at(x, y),
        c.got_depth = gd, c.expected_depth = wd;
    }
  return c;
}

inline std::string describe(const ImageComparison& c) {
  std::string s = std::to_string(c.different) + " of " + std::to_string(c.pixels) +
                  " pixels see another triangle or hold another depth than the reference's";
  if (c.different)
    s += " (first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) + ": yours " +
         id_text(c.first_got) + " at depth " + text(c.got_depth) + ", the reference's " + id_text(c.first_expected) +
         " at depth " + text(c.expected_depth) + ")";
  return s;
}

}  // namespace rlab::labs::lab08

namespace rlab::labs::lab08 {
inline bool near_equal(float a, float b) { return std::abs(a - b) <= 1e-6f; }
}  // namespace rlab::labs::lab08
