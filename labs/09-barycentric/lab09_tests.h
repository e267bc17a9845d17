// What LAB09's tests share: the implementation under test, snapped triangles, coverage
// counts, and the image comparison against the reference.
#pragma once

#include "lab09.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/raster/barycentric.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace rlab::labs::lab09 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

inline std::string box_text(const lab::PixelBox& b) {
  if (b.empty()) return "an empty box (x " + std::to_string(b.x0) + ".." + std::to_string(b.x1) + ", y " +
                        std::to_string(b.y0) + ".." + std::to_string(b.y1) + ")";
  return "columns " + std::to_string(b.x0) + ".." + std::to_string(b.x1) + ", rows " + std::to_string(b.y0) + ".." +
         std::to_string(b.y1);
}

// A triangle in window coordinates snapped to 24.8 fixed point, ordered to positive area
// (as the rasterizer's set-up hands them to covers()).
struct Fixed {
  int32_t x[3], y[3];
};

inline Fixed snap(Vec2 a, Vec2 b, Vec2 c) {
  Fixed f;
  const Vec2 v[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    f.x[i] = int32_t(std::lrint(v[i].x * 256.0f));
    f.y[i] = int32_t(std::lrint(v[i].y * 256.0f));
  }
  const int64_t area2 = int64_t(f.x[1] - f.x[0]) * (f.y[2] - f.y[0]) - int64_t(f.x[2] - f.x[0]) * (f.y[1] - f.y[0]);
  if (area2 < 0) {
    std::swap(f.x[1], f.x[2]);
    std::swap(f.y[1], f.y[2]);
  }
  return f;
}

// How many of `tris` cover each pixel of a size x size image, by `covers`.
struct Coverage {
  int covered = 0, twice = 0, holes = 0;  // holes: pixels the reference covers and this does not
  int first_twice_x = -1, first_twice_y = -1, first_hole_x = -1, first_hole_y = -1;
};

inline Coverage count_coverage(lab::CoversFunction covers, const std::vector<Fixed>& tris, int size) {
  Coverage c;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      int n = 0, want = 0;
      for (const Fixed& f : tris) {
        n += covers(f.x, f.y, x, y);
        want += lab::reference_covers(f.x, f.y, x, y);
      }
      c.covered += n > 0;
      if (n > 1 && !c.twice++) c.first_twice_x = x, c.first_twice_y = y;
      if (n == 0 && want > 0 && !c.holes++) c.first_hole_x = x, c.first_hole_y = y;
    }
  return c;
}

inline std::string coverage_text(const Coverage& c) {
  std::string s = std::to_string(c.covered) + " pixels covered, " + std::to_string(c.twice) + " of them twice or more";
  if (c.twice) s += " (first at x = " + std::to_string(c.first_twice_x) + ", y = " + std::to_string(c.first_twice_y) + ")";
  s += ", " + std::to_string(c.holes) + " holes (covered by neither triangle)";
  if (c.holes) s += " (first at x = " + std::to_string(c.first_hole_x) + ", y = " + std::to_string(c.first_hole_y) + ")";
  return s;
}

inline std::string coverage_hint(const Coverage& c) {
  if (c.twice)
    return "classic mistake: no top-left rule (E_i >= 0 on every edge): a pixel centre exactly on a shared edge is "
           "painted by both triangles.";
  if (c.holes && c.covered)
    return "classic mistake: strict inequalities (E_i > 0 on every edge): a pixel centre exactly on a shared edge "
           "belongs to neither triangle, a hole.";
  return "";
}

struct ImageComparison {
  int pixels = 0, different = 0, first_x = -1, first_y = -1;
  int twice = 0;  // pixels inside two or more triangles where the reference's are inside one
  uint32_t first_got = 0, first_expected = 0;
  float first_got_depth = 0, first_expected_depth = 0;
};

// Renders the built-in `scene_name` with the readable z-buffer, with `table` and with the
// reference, and compares each pixel's triangle, depth and coverage count (equal: the reference's path is
// bit-identical to render_zbuffer, and a right implementation computes the same numbers).
inline ImageComparison compare_with_reference(const Table& table, const char* scene_name, int width, int height,
                                              InsideTest inside, float depth_tolerance) {
  Expected<Scene> scene = make_builtin_scene(scene_name);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  const Camera camera = scene->camera.value_or(framing_camera(*scene));
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.shade = false;
  settings.diagnostic_maps = true;
  settings.inside = inside;
  Expected<Frame> got = lab::render_barycentric_readable(*scene, camera, settings, table);
  Expected<Frame> want = lab::render_barycentric_readable(*scene, camera, settings, reference());
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  ImageComparison c;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ++c.pixels;
      const float got_cover = got->maps.at("coverage").at(x, y), want_cover = want->maps.at("coverage").at(x, y);
      c.twice += got_cover > 1.0f && want_cover <= 1.0f;
      if (got->ids.at(x, y) == want->ids.at(x, y) && got_cover == want_cover &&
          std::fabs(got->depth.at(x, y) - want->depth.at(x, y)) <= depth_tolerance)
        continue;
      if (!c.different++) {
        c.first_x = x;
        c.first_y = y;
        c.first_got = got->ids.at(x, y);
        c.first_expected = want->ids.at(x, y);
        c.first_got_depth = got->depth.at(x, y);
        c.first_expected_depth = want->depth.at(x, y);
      }
    }
  return c;
}

inline std::string id_text(uint32_t id) { return id == kBackgroundId ? "background" : "triangle " + std::to_string(id); }

inline std::string comparison_text(const ImageComparison& c) {
  char depths[96];
  std::snprintf(depths, sizeof depths, " depth %.7g vs %.7g", double(c.first_got_depth), double(c.first_expected_depth));
  return std::to_string(c.different) + " of " + std::to_string(c.pixels) + " pixels differ in triangle, depth or coverage (" +
         std::to_string(c.twice) + " painted twice where the reference paints once)" +
         (c.different ? " (first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) +
                            ": yours " + id_text(c.first_got) + ", the reference's " + id_text(c.first_expected) + "," +
                            depths + ")"
                      : std::string());
}

}  // namespace rlab::labs::lab09
