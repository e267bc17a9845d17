// What LAB05's tests share: the implementation under test, the reference, tiny textures with
// hand-picked texel values, printing, and the image comparison against the reference.
#pragma once

#include "lab05.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

namespace rlab::labs::lab05 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

using labs::text;  // lab_test_support.h: 7 significant digits

inline std::string text(Wrap w) { return w == Wrap::repeat ? "repeat" : "clamp"; }

// |a - b| <= tolerance in every channel (false for NaNs).
inline bool near(Vec3 a, Vec3 b, float tolerance = 1e-5f) {
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(a[k] - b[k]) <= tolerance)) return false;
  return true;
}
inline bool near(float a, float b, float tolerance = 1e-5f) { return std::abs(a - b) <= tolerance; }
// A grey texel value: all three channels equal to g.
inline bool near_grey(Vec3 a, float g, float tolerance = 1e-5f) { return near(a, Vec3(g), tolerance); }

// A width x height texture of grey texels, row by row from the top (values.size() = w h).
inline ColorImage grey_texture(int width, int height, std::initializer_list<float> values) {
  ColorImage t(width, height);
  size_t k = 0;
  for (float g : values) t.pixels[k++] = Vec3(g);
  return t;
}

// 4 x 1: texels 0.1, 0.2, 0.4, 0.8 from left to right (centres at u = 0.125, 0.375, 0.625, 0.875).
inline ColorImage row4() { return grey_texture(4, 1, {0.1f, 0.2f, 0.4f, 0.8f}); }

// 2 x 2: top row 0.1, 0.3; bottom row 0.5, 0.9 (centres at u, v = 0.25 and 0.75).
inline ColorImage square2() { return grey_texture(2, 2, {0.1f, 0.3f, 0.5f, 0.9f}); }

// A texture with its mip chain (texture.h build_mip_chain: each level the 2 x 2 box mean).
struct MippedTexture {
  ColorImage level0;
  std::vector<ColorImage> mips;
  Wrap wrap = Wrap::repeat;
  TextureView view() const { return TextureView{&level0, &mips, wrap}; }
};
inline MippedTexture mipped(ColorImage level0, Wrap wrap = Wrap::repeat) {
  MippedTexture t;
  t.level0 = std::move(level0);
  t.mips = build_mip_chain(t.level0);
  t.wrap = wrap;
  return t;
}

struct ImageComparison {
  int pixels = 0, covered = 0, different = 0;
  float max_difference = 0.0f;
  int first_x = -1, first_y = -1;
  Vec3 first_got{0.0f}, first_expected{0.0f};
};

// Renders the built-in `scene_name` with the readable texture path and `filter`, with `table`
// and with the reference, and compares the colours of the pixels that see a triangle. A pixel
// differs when a channel is off by more than 1e-5 (an equivalent blend, a + t (b - a) for
// glm::mix's a (1 - t) + b t, may differ in the last bits).
inline ImageComparison compare_with_reference(const Table& table, const char* scene_name, TextureFilter filter,
                                              int width, int height) {
  Expected<Scene> scene = make_builtin_scene(scene_name);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  const Camera camera = scene->camera.value_or(framing_camera(*scene));
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.texture_filter = filter;
  Expected<Frame> got = lab::render_texture_readable(*scene, camera, settings, table);
  Expected<Frame> want = lab::render_texture_readable(*scene, camera, settings, reference());
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  ImageComparison c;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ++c.pixels;
      if (want->ids.at(x, y) == kBackgroundId) continue;
      ++c.covered;
      const Vec3 g = got->color.at(x, y), e = want->color.at(x, y);
      for (int k = 0; k < 3; ++k) {
        const float d = std::abs(g[k] - e[k]);
        c.max_difference = std::isnan(d) ? INFINITY : std::max(c.max_difference, d);
      }
      if (near(g, e)) continue;
      if (!c.different++) c.first_x = x, c.first_y = y, c.first_got = g, c.first_expected = e;
    }
  return c;
}

inline std::string describe(const ImageComparison& c) {
  std::string s = std::to_string(c.different) + " of " + std::to_string(c.covered) +
                  " pixels on a surface have another colour than the reference's (largest difference " +
                  text(c.max_difference) + ")";
  if (c.different)
    s += "; first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) + ": yours " +
         text(c.first_got) + ", the reference's " + text(c.first_expected);
  return s;
}

}  // namespace rlab::labs::lab05
