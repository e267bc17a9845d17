// Supersampling and multisampling against a 16 x 16 reference: the error falls as samples
// grow, the rotated grid beats the ordered 2 x 2 grid on near-axis edges, and the resolve is
// a box filter in linear space.
#include "raster_support.h"
#include "test_support.h"

#include <rlab/image/metrics.h>
#include <rlab/sampling/sampling.h>
#include <rlab/scene/builtin_scenes.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace rlab;

namespace {

// A white flat-shaded triangle on black with one long edge at `degrees` from horizontal.
Scene edge_scene(float degrees) {
  float a = glm::radians(degrees);
  Vec3 dir{std::cos(a), std::sin(a), 0.0f};
  Vec3 normal{-dir.y, dir.x, 0.0f};
  Scene scene = test::triangle_scene({-10.0f * dir, 10.0f * dir, -10.0f * normal});
  scene.background = Vec3(0.0f);
  scene.materials[0].diffuse = Vec3(1.0f);
  return scene;
}

double error_with(const Scene& scene, const Camera& camera, RenderSettings s, AntiAliasing aa,
                  int samples, const ColorImage& reference) {
  s.aa = aa;
  s.samples = samples;
  auto frame = render(scene, camera, s);
  REQUIRE(frame);
  return color_error(frame->color, reference).rmse;
}

ColorImage reference_of(const Scene& scene, const Camera& camera, RenderSettings s) {
  s.aa = AntiAliasing::grid;
  s.samples = 256;
  auto frame = render(scene, camera, s);
  REQUIRE(frame);
  return frame->color;
}

}  // namespace

TEST_CASE("lab10.1 sample patterns lie inside the pixel and are what they claim") {
  auto g = sample_positions(AntiAliasing::grid, 4, 1);
  REQUIRE(g.size() == 4);
  CHECK(g[0] == Vec2(-0.25f, -0.25f));
  CHECK(g[3] == Vec2(0.25f, 0.25f));
  auto r = sample_positions(AntiAliasing::rotated, 4, 1);
  // The rotated grid by hand: one sample per row and per column of a 4 x 4 stratification
  // (centres -3/8, -1/8, 1/8, 3/8), the rows taking columns 1, 3, 0, 2 (the 2 x 2 grid rotated
  // by atan(1/2)); msaa 4 uses the same pattern. Sample 0 first: its depth and ids are the frame's.
  const std::vector<Vec2> rotated{{-0.125f, -0.375f}, {0.375f, -0.125f}, {-0.375f, 0.125f}, {0.125f, 0.375f}};
  CHECK(r == rotated);
  CHECK(sample_positions(AntiAliasing::msaa, 4, 1) == rotated);
  CHECK(sample_positions(AntiAliasing::none, 1, 1) == std::vector<Vec2>{Vec2(0.0f)});
  // Every pattern, every count it takes: that many offsets, all strictly inside the pixel.
  for (AntiAliasing aa : {AntiAliasing::grid, AntiAliasing::rotated, AntiAliasing::jittered, AntiAliasing::msaa})
    for (int n : {1, 4, 9, 16, 64, 256}) {
      if (aa == AntiAliasing::rotated && n != 4) continue;
      for (uint32_t seed : {1u, 7u, 12345u}) {
        auto p = sample_positions(aa, n, seed);
        CAPTURE(int(aa));
        CAPTURE(n);
        CHECK(p.size() == size_t(n));
        for (Vec2 o : p) {
          CHECK(std::abs(o.x) < 0.5f);
          CHECK(std::abs(o.y) < 0.5f);
        }
      }
    }
  // Rotated grid: four distinct rows and four distinct columns (an ordered 2x2 has two).
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      CHECK(r[size_t(i)].x != r[size_t(j)].x);
      CHECK(r[size_t(i)].y != r[size_t(j)].y);
    }
  auto j1 = sample_positions(AntiAliasing::jittered, 16, 7), j2 = sample_positions(AntiAliasing::jittered, 16, 7),
       j3 = sample_positions(AntiAliasing::jittered, 16, 8);
  CHECK(j1 == j2);  // a fixed seed gives a fixed pattern
  CHECK(j1 != j3);
  for (size_t k = 0; k < j1.size(); ++k) {  // one sample per stratum
    int i = int(k % 4), j = int(k / 4);
    CHECK(j1[k].x >= float(i) / 4 - 0.5f);
    CHECK(j1[k].x < float(i + 1) / 4 - 0.5f);
    CHECK(j1[k].y >= float(j) / 4 - 0.5f);
    CHECK(j1[k].y < float(j + 1) / 4 - 0.5f);
  }
}

TEST_CASE("the resolve of a half-covered pixel of linear value 1 is 0.5, sRGB 188") {
  // A vertical edge through the pixel centres of column 8: the 2x2 grid's left samples are
  // outside, the right ones inside.
  Scene scene = edge_scene(90.0f);
  Camera camera = look_at({0, 0, 5}, {0, 0, 0});
  // The edge (x = 0) projects onto the pixel border x = 8; move it half a pixel right, onto
  // the centres of column 8. One pixel spans 2 * 5 * tan(22.5 deg) / 16 world units here.
  float pixel = 2.0f * 5.0f * std::tan(glm::radians(22.5f)) / 16.0f;
  scene.meshes[0].model = glm::translate(Mat4(1.0f), Vec3(0.5f * pixel, 0.0f, 0.0f));
  RenderSettings s = test::flat_settings(16, 16);
  s.aa = AntiAliasing::grid;
  s.samples = 4;
  auto frame = render(scene, camera, s);
  REQUIRE(frame);
  // Find the column where the resolved value is neither 0 nor 1.
  int partial = 0;
  for (int x = 0; x < 16; ++x) {
    float v = frame->color.at(x, 8).x;
    if (v > 0.0f && v < 1.0f) {
      ++partial;
      CHECK(v == 0.5f);
      CHECK(encode_srgb8(v) == 188);
      CHECK(frame->maps["coverage"].at(x, 8) == 0.5f);
    }
  }
  CHECK(partial == 1);
}

TEST_CASE("error against the 16x16 reference falls as samples grow, for every pattern") {
  struct Named {
    std::string name;
    Scene scene;
    Camera camera;
  };
  std::vector<Named> scenes;
  auto cycle = make_builtin_scene("cycle");
  auto checker = make_builtin_scene("checker");
  REQUIRE(cycle);
  REQUIRE(checker);
  scenes.push_back({"cycle", *cycle, *cycle->camera});
  scenes.push_back({"checker", *checker, *checker->camera});
  for (float deg : {3.0f, 30.0f, 87.0f})
    scenes.push_back({"edge", edge_scene(deg), look_at({0, 0, 5}, {0, 0, 0})});
  for (Named& n : scenes) {
    RenderSettings s = test::flat_settings(96, 54);
    if (n.name == "checker") s.shading = ShadingModel::lambert;
    ColorImage reference = reference_of(n.scene, n.camera, s);
    double e1 = error_with(n.scene, n.camera, s, AntiAliasing::none, 1, reference);
    double grid[4];
    int counts[4] = {4, 9, 16, 64};
    for (int i = 0; i < 4; ++i) grid[i] = error_with(n.scene, n.camera, s, AntiAliasing::grid, counts[i], reference);
    double jit4 = error_with(n.scene, n.camera, s, AntiAliasing::jittered, 4, reference);
    double jit64 = error_with(n.scene, n.camera, s, AntiAliasing::jittered, 64, reference);
    double rot = error_with(n.scene, n.camera, s, AntiAliasing::rotated, 4, reference);
    double msaa4 = error_with(n.scene, n.camera, s, AntiAliasing::msaa, 4, reference);
    double msaa16 = error_with(n.scene, n.camera, s, AntiAliasing::msaa, 16, reference);
    CAPTURE(n.name);
    MESSAGE(n.name << ": rmse 1spp " << e1 << ", grid 4/9/16/64 " << grid[0] << " " << grid[1] << " " << grid[2]
                   << " " << grid[3] << ", jittered 4/64 " << jit4 << " " << jit64 << ", rotated " << rot
                   << ", msaa 4/16 " << msaa4 << " " << msaa16);
    CHECK(grid[0] < e1);
    CHECK(grid[1] < grid[0]);
    CHECK(grid[2] < grid[1] * 1.05);  // 16 vs 9: close on some edges, never clearly worse
    CHECK(grid[3] < grid[2]);
    CHECK(jit4 < e1);
    CHECK(jit64 < jit4);
    CHECK(rot < e1);
    if (n.name == "checker") {
      // What multisampling misses: the checker's edges are in the texture, shaded once per pixel.
      CHECK(msaa16 > 2.0 * grid[2]);
    } else {
      CHECK(msaa4 < e1);
      CHECK(msaa16 < msaa4);
    }
  }
}

TEST_CASE("the rotated grid beats the ordered 2x2 grid on near-horizontal and near-vertical edges") {
  for (float deg : {2.0f, 5.0f, 85.0f, 88.0f}) {
    Scene scene = edge_scene(deg);
    Camera camera = look_at({0, 0, 5}, {0, 0, 0});
    RenderSettings s = test::flat_settings(128, 128);
    ColorImage reference = reference_of(scene, camera, s);
    double rotated = error_with(scene, camera, s, AntiAliasing::rotated, 4, reference);
    double grid = error_with(scene, camera, s, AntiAliasing::grid, 4, reference);
    CAPTURE(deg);
    MESSAGE("edge at " << deg << " degrees: rmse rotated " << rotated << ", grid 2x2 " << grid);
    CHECK(rotated < grid);
  }
}

TEST_CASE("an absurd sample count is refused with the allowed range") {
  Scene scene = edge_scene(10.0f);
  RenderSettings s = test::flat_settings(8, 8);
  s.aa = AntiAliasing::grid;
  s.samples = 100000;
  auto frame = render(scene, look_at({0, 0, 5}, {0, 0, 0}), s);
  REQUIRE(!frame);
  CHECK(frame.error().find("--samples") != std::string::npos);
  CHECK(frame.error().find("256") != std::string::npos);
  s.samples = 5;
  auto not_square = render(scene, look_at({0, 0, 5}, {0, 0, 0}), s);
  REQUIRE(!not_square);
  CHECK(not_square.error().find("square") != std::string::npos);
}
