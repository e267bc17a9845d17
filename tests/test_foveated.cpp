// Foveated supersampling (sampling/foveated.h): each pixel equals, bit for bit, the render
// with its rate's pattern (16: the 4 x 4 grid, 4: the rotated grid, 1: no AA), and the
// shaded-sample counter is the count of pixels per rate, computed here by another path (rays
// unprojected through the inverse view-projection matrix).
#include "test_support.h"

#include <rlab/base/render.h>
#include <rlab/sampling/foveated.h>
#include <rlab/scene/builtin_scenes.h>

#include <cmath>
#include <cstring>
#include <limits>

using namespace rlab;

namespace {

const Scene& showcase() {
  static const Scene scene = *make_builtin_scene("showcase");
  return scene;
}

RenderSettings small(AntiAliasing aa, int samples) {
  RenderSettings s;
  s.width = 96;
  s.height = 54;
  s.aa = aa;
  s.samples = samples;
  return s;
}

Frame render_with(const RenderSettings& s) {
  auto f = render(showcase(), *showcase().camera, s);
  REQUIRE_MESSAGE(f, (f ? "" : f.error()));
  return std::move(*f);
}

bool same(Vec3 a, Vec3 b) { return std::memcmp(&a, &b, sizeof(Vec3)) == 0; }

// The eccentricity of pixel (x, y) in degrees from the gaze point, by unprojecting both
// through the inverse of the projection and view matrices (not foveated.cpp's intrinsics).
double eccentricity_degrees(const Camera& c, const RenderSettings& s, double x, double y, Vec2 gaze) {
  const Mat4 inv = glm::inverse(projection_matrix(c, float(s.width) / float(s.height), DepthConvention::standard) *
                                view_matrix(c));
  auto ray = [&](double px, double py) {
    const Vec4 p = inv * Vec4(float(2.0 * px / s.width - 1.0), float(1.0 - 2.0 * py / s.height), 1.0f, 1.0f);
    return glm::normalize(glm::dvec3(Vec3(p) / p.w - c.position));
  };
  const double cosine = glm::clamp(glm::dot(ray(x + 0.5, y + 0.5), ray(gaze.x, gaze.y)), -1.0, 1.0);
  return glm::degrees(std::acos(cosine));
}

}  // namespace

TEST_CASE("foveated: the fovea is the 16-sample grid, the ring the rotated grid, outside 1 spp, bit for bit") {
  RenderSettings fov = small(AntiAliasing::foveated, 16);
  fov.gaze = Vec2(32.0f, 24.0f);
  fov.fovea_degrees = 6.0f;
  fov.fovea_ring_degrees = 12.0f;
  const Frame f = render_with(fov);
  const Frame g16 = render_with(small(AntiAliasing::grid, 16));
  const Frame r4 = render_with(small(AntiAliasing::rotated, 4));
  const Frame one = render_with(small(AntiAliasing::none, 1));
  const DepthImage& rate = f.maps.at("rate");
  size_t n[3] = {0, 0, 0}, wrong[3] = {0, 0, 0};
  for (size_t i = 0; i < rate.pixels.size(); ++i) {
    const int k = rate.pixels[i] == 16.0f ? 0 : rate.pixels[i] == 4.0f ? 1 : 2;
    const Frame& expected = k == 0 ? g16 : k == 1 ? r4 : one;
    ++n[k];
    wrong[k] += !same(f.color.pixels[i], expected.color.pixels[i]);
  }
  CHECK(n[0] > 100);
  CHECK(n[1] > 300);
  CHECK(n[2] > 3000);
  CHECK(wrong[0] == 0);
  CHECK(wrong[1] == 0);
  CHECK(wrong[2] == 0);
  CHECK(f.ids.pixels == one.ids.pixels);  // the centre pass's visibility
}

TEST_CASE("foveated: the ray casters and the z-buffer compute a grid pass only in its box, and the frame stays bit for bit") {
  // The fovea's 12 grid passes are read only in the fovea's bounding box, the ring's 4 in the
  // ring's (only_pixels): the ray casters trace no other ray there. The frame must not change:
  // each region equals its pattern's full render, and the primary rays are the boxes' pixels,
  // the boxes taken here from the rate map.
  for (const char* algo : {"raycast", "raycast-bvh", "raycast-bvh4", "raycast-kd", "zbuffer"}) {
    CAPTURE(algo);
    RenderSettings fov = small(AntiAliasing::foveated, 16);
    fov.algorithm = algo;
    fov.gaze = Vec2(40.0f, 20.0f);
    fov.fovea_degrees = 6.0f;
    fov.fovea_ring_degrees = 12.0f;
    auto with = [&](AntiAliasing aa, int samples) {
      RenderSettings s = fov;
      s.aa = aa, s.samples = samples;
      return render_with(s);
    };
    const Frame f = render_with(fov), g16 = with(AntiAliasing::grid, 16), r4 = with(AntiAliasing::rotated, 4),
                one = with(AntiAliasing::none, 1);
    const DepthImage& rate = f.maps.at("rate");
    int fovea[4] = {fov.width, fov.height, -1, -1}, ring[4] = {fov.width, fov.height, -1, -1};
    size_t wrong = 0;
    for (int y = 0; y < fov.height; ++y)
      for (int x = 0; x < fov.width; ++x) {
        const size_t i = size_t(y) * size_t(fov.width) + size_t(x);
        const float r = rate.pixels[i];
        for (int* box : {fovea, ring})
          if (r == 16.0f || (box == ring && r == 4.0f))
            box[0] = std::min(box[0], x), box[1] = std::min(box[1], y), box[2] = std::max(box[2], x), box[3] = std::max(box[3], y);
        const Frame& expected = r == 16.0f ? g16 : r == 4.0f ? r4 : one;
        wrong += !same(f.color.pixels[i], expected.color.pixels[i]);
      }
    CHECK(wrong == 0);
    CHECK(f.ids.pixels == one.ids.pixels);
    const double fovea_pixels = double(fovea[2] - fovea[0] + 1) * double(fovea[3] - fovea[1] + 1);
    const double ring_pixels = double(ring[2] - ring[0] + 1) * double(ring[3] - ring[1] + 1);
    REQUIRE(fovea_pixels > 50);
    REQUIRE(ring_pixels < 0.5 * fov.width * fov.height);
    if (fov.algorithm != "zbuffer")
      CHECK(f.extra.at("primary_rays") == 12.0 * fovea_pixels + 4.0 * ring_pixels + double(fov.width * fov.height));
    else  // the bounding-box pixels tested: the centre pass's and the boxes', not 17 frames'
      CHECK(f.counters.pixels_tested < 8 * one.counters.pixels_tested);  // (17 passes over the frame: about 17 times; here 4.3)
  }
}

TEST_CASE("foveated: a pass with only_pixels is the full frame inside and background outside") {
 for (const char* algo : {"raycast-bvh", "zbuffer"}) {
  CAPTURE(algo);
  RenderSettings s = small(AntiAliasing::none, 1);
  s.algorithm = algo;
  s.shade = false;
  s.subpixel_offset = Vec2(0.125f, -0.375f);
  const Frame full = render_with(s);
  s.only_pixels = RenderSettings::PixelRect{13, 7, 60, 41};
  const Frame part = render_with(s);
  size_t inside = 0, wrong = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = size_t(y) * size_t(s.width) + size_t(x);
      const bool in = x >= 13 && x <= 60 && y >= 7 && y <= 41;
      inside += in;
      const Vec2 b = part.bary.pixels[i], fb = full.bary.pixels[i];
      if (in)
        wrong += part.ids.pixels[i] != full.ids.pixels[i] || std::memcmp(&b, &fb, sizeof b) != 0 ||
                 std::memcmp(&part.depth.pixels[i], &full.depth.pixels[i], sizeof(float)) != 0;
      else
        wrong += part.ids.pixels[i] != kBackgroundId || b != Vec2(0.0f) || part.depth.pixels[i] != part.depth_clear;
    }
  CHECK(wrong == 0);
  if (s.algorithm != "zbuffer") CHECK(part.extra.at("primary_rays") == double(inside));
  CHECK(inside == 48 * 35);
  s.only_pixels = RenderSettings::PixelRect{-5, -5, 500, 500};  // beyond the frame: clamped to it
  CHECK(render_with(s).ids.pixels == full.ids.pixels);
 }
}

TEST_CASE("foveated: samples shaded = 16 n_fovea + 4 n_ring + n_outside, counted by hand") {
  const Camera& cam = *showcase().camera;
  SUBCASE("the limits: everything fovea, everything ring, nothing but single samples") {
    RenderSettings s = small(AntiAliasing::foveated, 16);
    s.width = 40;
    s.height = 24;
    s.fovea_degrees = 180.0f;
    s.fovea_ring_degrees = 180.0f;
    CHECK(render_with(s).extra.at("samples_shaded") == 16.0 * 40 * 24);
    s.fovea_degrees = 0.0f;
    CHECK(render_with(s).extra.at("samples_shaded") == 4.0 * 40 * 24);
    s.fovea_ring_degrees = 0.0f;
    const Frame f = render_with(s);
    CHECK(f.extra.at("samples_shaded") == 40.0 * 24);
    CHECK(f.extra.at("visibility_passes") == 1.0);
  }
  SUBCASE("a gaze off-centre: the count by eccentricity from unprojected rays") {
    RenderSettings s = small(AntiAliasing::foveated, 16);
    s.gaze = Vec2(64.0f, 16.0f);
    s.fovea_degrees = 4.5f;
    s.fovea_ring_degrees = 11.5f;
    double expected = 0, fovea = 0, ring = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const double e = eccentricity_degrees(cam, s, x, y, *s.gaze);
        REQUIRE(std::abs(e - 4.5) > 1e-3);  // no pixel on a boundary, where rounding could decide
        REQUIRE(std::abs(e - 11.5) > 1e-3);
        const int r = e <= 4.5 ? 16 : e <= 11.5 ? 4 : 1;
        expected += r;
        fovea += r == 16;
        ring += r == 4;
        REQUIRE(foveated_rate(cam, s, x, y) == r);
      }
    const Frame f = render_with(s);
    CHECK(f.extra.at("samples_shaded") == expected);
    CHECK(f.extra.at("pixels_fovea") == fovea);
    CHECK(f.extra.at("pixels_ring") == ring);
    CHECK(f.extra.at("visibility_passes") == 17.0);
    CHECK(expected < 0.25 * 16.0 * s.width * s.height);  // under a quarter of full supersampling's
  }
}

TEST_CASE("foveated: bad settings are refused with the setting named") {
  RenderSettings s = small(AntiAliasing::foveated, 4);
  auto f = render(showcase(), *showcase().camera, s);
  REQUIRE_FALSE(f);
  CHECK(f.error().find("--samples: foveated supersampling takes 16") == 0);
  s.samples = 16;
  s.fovea_degrees = std::numeric_limits<float>::quiet_NaN();
  CHECK(render(showcase(), *showcase().camera, s).error().find("--fovea:") == 0);
  s.fovea_degrees = 8.0f;
  s.fovea_ring_degrees = 4.0f;
  CHECK(render(showcase(), *showcase().camera, s).error().find("--fovea-ring:") == 0);
  s.fovea_ring_degrees = 10.0f;
  s.gaze = Vec2(std::numeric_limits<float>::infinity(), 0.0f);
  CHECK(render(showcase(), *showcase().camera, s).error().find("--gaze:") == 0);
  s.gaze.reset();
  s.shadows = true;
  CHECK(render(showcase(), *showcase().camera, s).error().find("--aa foveated: --shadows") == 0);
}
