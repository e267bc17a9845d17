// What LAB14's tests share: the implementation under test, the reference, tiny panoramas with
// hand-picked texels, printing, the directions of the axes, and the comparison of a whole view
// with the reference's.
#pragma once

#include "lab14.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/panorama/capture.h>
#include <rlab/panorama/equirect.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

namespace rlab::labs::lab14 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

inline constexpr double kPi = 3.14159265358979323846;

using labs::text;  // lab_test_support.h: 7 significant digits

// |a - b| <= tolerance in every component (false for NaNs).
inline bool near(float a, float b, float tolerance = 1e-6f) { return std::abs(a - b) <= tolerance; }
inline bool near(Vec2 a, Vec2 b, float tolerance = 1e-6f) { return near(a.x, b.x, tolerance) && near(a.y, b.y, tolerance); }
inline bool near(Vec3 a, Vec3 b, float tolerance = 1e-6f) {
  return near(a.x, b.x, tolerance) && near(a.y, b.y, tolerance) && near(a.z, b.z, tolerance);
}
inline bool near_grey(Vec3 a, float g, float tolerance = 1e-5f) { return near(a, Vec3(g), tolerance); }

// How far apart two u are on the circle (u and u + 1 are the same longitude).
inline float u_distance(float a, float b) {
  const float d = std::abs(a - b);
  return std::min(d, std::abs(1.0f - d));
}

// A width x height panorama of grey texels, row by row from the top (values.size() = w h).
inline ColorImage grey_panorama(int width, int height, std::initializer_list<float> values) {
  ColorImage t(width, height);
  size_t k = 0;
  for (float g : values) t.pixels[k++] = Vec3(g);
  return t;
}

// 4 x 2, the smallest equirectangular panorama worth the name. Column centres at
// u = 0.125, 0.375, 0.625, 0.875, row centres at v = 0.25, 0.75:
//   top row    0.1 0.2 0.4 0.8      (the northern half, +Y)
//   bottom row 1.0 2.0 3.0 4.0      (the southern half, -Y)
inline ColorImage pano4x2() { return grey_panorama(4, 2, {0.1f, 0.2f, 0.4f, 0.8f, 1.0f, 2.0f, 3.0f, 4.0f}); }

// A panorama whose every texel has its own colour: red the column, green the row, blue a
// checker of 8 x 8 texel squares, so that a shift, a mirror, a seam or a pole shows.
inline ColorImage pattern_panorama(int height) {
  const int width = 2 * height;
  ColorImage t(width, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      t.at(i, j) = Vec3((float(i) + 0.5f) / float(width), (float(j) + 0.5f) / float(height),
                        ((i / 8 + j / 8) % 2) ? 0.9f : 0.1f);
  return t;
}

inline pano::Panorama make_pano(ColorImage level0) {
  Expected<pano::Panorama> p = pano::make_panorama(std::move(level0), "the test's panorama");
  REQUIRE_MESSAGE(p.ok(), (p.ok() ? "" : p.error()));
  return std::move(*p);
}

// The built-in scene `name` captured by core's ray caster from its camera's position.
inline pano::Panorama captured_pano(const char* name, int height, Camera* camera_out) {
  Expected<Scene> scene = make_builtin_scene(name);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  const Camera camera = scene->camera.value_or(framing_camera(*scene));
  Expected<pano::ScenePanorama> captured = pano::raycast_equirect(*scene, camera.position, height, RenderSettings{});
  REQUIRE_MESSAGE(captured.ok(), (captured.ok() ? "" : captured.error()));
  pano::Panorama p = make_pano(std::move(captured->color));
  p.ids = std::move(captured->ids);
  if (camera_out) *camera_out = camera;
  return p;
}

struct ViewComparison {
  int pixels = 0, different = 0;
  float max_difference = 0.0f;
  int first_x = -1, first_y = -1;
  Vec3 first_got{0.0f}, first_expected{0.0f};
};

// The view of `pano` through `camera` (width x height) with `table` and with the reference,
// pixel by pixel. A pixel differs when a channel is off by more than 1e-5 (an equivalent
// formula in other float operations may differ in the last bits, never by that much).
inline ViewComparison compare_view(const Table& table, const pano::Panorama& pano, const Camera& camera, int width,
                                   int height) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  Expected<Frame> got = lab::render_photosphere_readable(pano, camera, settings, table);
  Expected<Frame> want = lab::render_photosphere_readable(pano, camera, settings, reference());
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  ViewComparison c;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ++c.pixels;
      const Vec3 g = got->color.at(x, y), e = want->color.at(x, y);
      for (int k = 0; k < 3; ++k) {
        const float d = std::abs(g[k] - e[k]);
        c.max_difference = std::isnan(d) ? INFINITY : std::max(c.max_difference, d);
      }
      if (near(g, e, 1e-5f)) continue;
      if (!c.different++) c.first_x = x, c.first_y = y, c.first_got = g, c.first_expected = e;
    }
  return c;
}

inline std::string describe(const ViewComparison& c) {
  std::string s = std::to_string(c.different) + " of " + std::to_string(c.pixels) +
                  " pixels have another colour than the reference's (largest difference " + text(c.max_difference) + ")";
  if (c.different)
    s += "; first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) + ": yours " +
         text(c.first_got) + ", the reference's " + text(c.first_expected);
  return s;
}

}  // namespace rlab::labs::lab14
