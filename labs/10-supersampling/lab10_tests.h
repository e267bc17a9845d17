// What LAB10's tests share: the implementation under test, the reference, an edge scene (white
// on black, flat colour: a pixel's colour is the fraction of its samples inside), and the
// comparisons of the readable path's frames with core's render and with a 16 x 16 ground truth.
#pragma once

#include "lab10.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/base/render.h>
#include <rlab/image/image.h>
#include <rlab/image/metrics.h>
#include <rlab/sampling/sampling.h>
#include <rlab/scene/procedural.h>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace rlab::labs::lab10 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

inline std::string text(double f) {
  char s[40];
  std::snprintf(s, sizeof s, "%.9g", f);
  return s;
}

inline std::string text(Vec2 p) { return "(" + text(p.x) + ", " + text(p.y) + ")"; }
inline std::string text(Vec3 c) { return "(" + text(c.x) + ", " + text(c.y) + ", " + text(c.z) + ")"; }

inline std::string text(const std::vector<Vec2>& offsets) {
  std::string s = "{";
  for (size_t i = 0; i < offsets.size(); ++i) s += (i ? ", " : "") + text(offsets[i]);
  return s + "}";
}

inline bool same(Vec2 a, Vec2 b, float tolerance) {
  return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance;
}

inline bool same(const std::vector<Vec2>& a, const std::vector<Vec2>& b, float tolerance) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i], tolerance)) return false;
  return true;
}

inline Vec2 centroid(const std::vector<Vec2>& offsets) {
  Vec2 sum(0.0f);
  for (Vec2 p : offsets) sum += p;
  return offsets.empty() ? sum : sum / float(offsets.size());
}

// The grid's offsets with the samples at the cells' corners (the classic mistake).
inline bool at_corners(const std::vector<Vec2>& offsets, int n) {
  if (offsets.size() != size_t(n) * size_t(n)) return false;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (!same(offsets[size_t(j * n + i)], Vec2(float(i) / float(n) - 0.5f, float(j) / float(n) - 0.5f), 1e-6f))
        return false;
  return true;
}

// Every offset k = j n + i inside its own cell [i / n - 0.5, (i + 1) / n - 0.5) x (same in j).
inline int outside_own_cell(const std::vector<Vec2>& offsets, int n) {
  int outside = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const size_t k = size_t(j * n + i);
      if (k >= offsets.size()) return n * n;
      const Vec2 p = offsets[k] + Vec2(0.5f);
      const bool in = p.x >= float(i) / float(n) && p.x < float(i + 1) / float(n) && p.y >= float(j) / float(n) &&
                      p.y < float(j + 1) / float(n);
      outside += !in;
    }
  return outside;
}

// --- the edge scene ----------------------------------------------------------------------
// Camera at z = 5 looking down -z (fov 45); everything white (d = 1), flat colour, no
// ambient, on black: a pixel's colour is exactly the fraction of its samples inside.
//   a rectangle over the left of the image whose right edge runs down the middle of column
//   kEdgeColumn (window x = kEdgeColumn + 0.5): every sample pattern with as many samples
//   left of the centre as right of it covers that column half;
//   a triangle on the right with a long edge at 20 degrees and one at 80 degrees: staircases.
inline constexpr int kEdgeWidth = 64, kEdgeHeight = 48, kEdgeColumn = 20;

inline Camera edge_camera() { return look_at({0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 45.0f, 0.5f, 20.0f); }

// World x on the plane z = 0 of window x (pixels) in the edge camera's image.
inline float world_x(float window_x) {
  const float aspect = float(kEdgeWidth) / float(kEdgeHeight);
  return (2.0f * window_x / float(kEdgeWidth) - 1.0f) * aspect * std::tan(glm::radians(22.5f)) * 5.0f;
}

inline Scene edge_scene() {
  Scene s;
  s.name = "edges";
  Material white;
  white.diffuse = Vec3(1.0f);
  s.materials.push_back(white);
  const float edge = world_x(float(kEdgeColumn) + 0.5f);
  s.meshes.push_back(make_quad({-10.0f, -10.0f, 0.0f}, {edge, -10.0f, 0.0f}, {edge, 10.0f, 0.0f}, {-10.0f, 10.0f, 0.0f}));
  const float a = glm::radians(20.0f), b = glm::radians(80.0f);
  const Vec3 corner(world_x(34.0f), -1.6f, 0.0f);
  s.meshes.push_back(make_triangle(corner, corner + 3.0f * Vec3(std::cos(a), std::sin(a), 0.0f),
                                   corner + 3.2f * Vec3(std::cos(b), std::sin(b), 0.0f)));
  for (Mesh& m : s.meshes) m.name = "white", m.material = 0;
  s.lights.push_back(Light{LightType::directional, {}, {0, 0, -1}, Vec3(1.0f)});
  s.background = Vec3(0.0f);
  s.camera = edge_camera();
  return s;
}

inline RenderSettings edge_settings(AntiAliasing aa, int samples, uint32_t seed = 1) {
  RenderSettings s;
  s.width = kEdgeWidth;
  s.height = kEdgeHeight;
  s.shading = ShadingModel::flat_color;
  s.ambient = false;
  s.aa = aa;
  s.samples = samples;
  s.aa_seed = seed;
  return s;
}

inline std::string pattern(const RenderSettings& s) {
  return std::string("--aa ") + to_string(s.aa) + " --samples " + std::to_string(s.samples) +
         (s.aa == AntiAliasing::jittered ? " --aa-seed " + std::to_string(s.aa_seed) : std::string());
}

// The readable path with `t`, failing the test with its message when it cannot render.
inline Frame readable_frame(const Table& t, const Scene& scene, const RenderSettings& s) {
  Expected<Frame> f = lab::render_supersampled_readable(scene, edge_camera(), s, t);
  REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
  return *f;
}

inline Frame core_frame(const Scene& scene, const RenderSettings& s) {
  Expected<Frame> f = render(scene, edge_camera(), s);
  REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
  return *f;
}

struct FrameComparison {
  int pixels = 0, differing = 0, beyond_tolerance = 0;
  float max_difference = 0.0f;
  int first_x = -1, first_y = -1;
  Vec3 got{0.0f}, expected{0.0f};
};

// Colour differences of two frames (linear RGB); `tolerance` for rounding in another order.
inline FrameComparison compare_color(const Frame& got, const Frame& expected, float tolerance) {
  FrameComparison c;
  for (int y = 0; y < expected.color.height; ++y)
    for (int x = 0; x < expected.color.width; ++x) {
      ++c.pixels;
      const Vec3 g = got.color.at(x, y), e = expected.color.at(x, y);
      const float d = std::max({std::abs(g.x - e.x), std::abs(g.y - e.y), std::abs(g.z - e.z)});
      if (!(d == 0.0f)) ++c.differing;
      if (!(d <= tolerance)) {
        if (!c.beyond_tolerance++) c.first_x = x, c.first_y = y, c.got = g, c.expected = e;
      }
      if (d > c.max_difference || d != d) c.max_difference = d;
    }
  return c;
}

inline std::string describe(const FrameComparison& c) {
  std::string s = std::to_string(c.differing) + " of " + std::to_string(c.pixels) + " pixels differ, " +
                  std::to_string(c.beyond_tolerance) + " by more than the tolerance, at most by " + text(c.max_difference);
  if (c.beyond_tolerance)
    s += " (first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) + ": yours " +
         text(c.got) + ", core's " + text(c.expected) + ")";
  return s;
}

// RMSE (linear colour) of the readable path with `t` against core's 16 x 16 grid.
inline double error_against_truth(const Table& t, const Scene& scene, const ColorImage& truth, AntiAliasing aa,
                                  int samples) {
  return color_error(readable_frame(t, scene, edge_settings(aa, samples)).color, truth).rmse;
}

}  // namespace rlab::labs::lab10
