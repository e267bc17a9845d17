// The speed-against-accuracy sweep (core/rlab/sampling/speed_sweep.h): each point's RMSE is
// the RMSE of a fresh render of its settings against a reference rendered here with the
// 16 x 16 grid, computed by hand; the reference's own point has error 0; more samples and
// finer LOD levels cost more work in the counters (never in time: the machine is shared).
#include "test_support.h"

#include <rlab/base/render.h>
#include <rlab/sampling/speed_sweep.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

using namespace rlab;

namespace {

// sqrt(mean over pixels and channels of (clamp(a) - clamp(b))^2): metrics.h's contract, by hand
// in double (metrics.cpp sums in its own order: equal to 1e-6 relative).
double hand_rmse(const ColorImage& a, const ColorImage& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = std::clamp(double(a.pixels[i][c]), 0.0, 1.0) - std::clamp(double(b.pixels[i][c]), 0.0, 1.0);
      sum += d * d;
    }
  return std::sqrt(sum / (3.0 * double(a.pixels.size())));
}

RenderSettings small_settings() {
  RenderSettings s;
  s.width = 64;
  s.height = 36;
  return s;
}

const SweepPoint* find_point(const SpeedSweep& sweep, const std::string& label) {
  for (const SweepPoint& p : sweep.points)
    if (p.candidate.label() == label) return &p;
  return nullptr;
}

}  // namespace

TEST_CASE("speed sweep: each point's RMSE is a fresh render's against the 16x16 reference; the reference's is 0") {
  auto scene = make_builtin_scene("cycle");
  REQUIRE(scene);
  const Camera camera = *scene->camera;
  RenderSettings current = small_settings();
  current.aa = AntiAliasing::rotated;
  current.samples = 4;
  SweepOptions o;
  o.algorithms = {"zbuffer", "painter", "raycast-bvh"};
  o.patterns = {{AntiAliasing::none, 1}, {AntiAliasing::grid, 4}, {AntiAliasing::grid, 16}};
  o.rounds = 1;
  auto sweep = run_speed_sweep(*scene, camera, current, 0, o);
  REQUIRE(sweep);
  // 3 x 3 points, the current settings (rotated 4: not in the list), the reference.
  REQUIRE(sweep->points.size() == 11);
  REQUIRE(sweep->current == 9);
  CHECK(sweep->points[9].candidate.label() == "zbuffer rotated 4");

  // The reference rendered here, with settings written out rather than taken from the sweep.
  RenderSettings r = small_settings();
  r.aa = AntiAliasing::grid;
  r.samples = 256;
  r.texture_filter = TextureFilter::bilinear;
  auto reference = render(*scene, camera, r);
  REQUIRE(reference);
  for (const SweepPoint& p : sweep->points) {
    CAPTURE(p.candidate.label());
    REQUIRE(p.failed.empty());
    auto frame = render(*scene, camera, p.candidate.settings);
    REQUIRE(frame);
    CHECK(p.error.rmse == doctest::Approx(hand_rmse(frame->color, reference->color)).epsilon(1e-6));
    CHECK(p.ms > 0);
    CHECK(p.round_ms.size() == 1u);
  }
  const SweepPoint& ref = sweep->points.back();
  CHECK(ref.candidate.reference);
  CHECK(ref.candidate.label() == "zbuffer grid 256 (reference)");
  CHECK(ref.error.rmse == 0.0);
  CHECK(ref.edge_error.rmse == 0.0);
  // Sanity of the figures: on this scene of three crossing triangles, 16 samples beat 1.
  const SweepPoint* one = find_point(*sweep, "zbuffer none 1");
  const SweepPoint* sixteen = find_point(*sweep, "zbuffer grid 16");
  REQUIRE(one);
  REQUIRE(sixteen);
  CHECK(sixteen->error.rmse < 0.5 * one->error.rmse);
  CHECK(sixteen->edge_error.rmse < one->edge_error.rmse);
}

TEST_CASE("speed sweep: more samples and finer LOD levels cost more work in the counters") {
  Scene s;
  s.materials.push_back(Material{});
  s.lights.push_back(Light{});
  Mesh sphere = make_uv_sphere(1.0f, 48, 24);
  sphere.name = "sphere";
  sphere.model = glm::translate(Mat4(1.0f), Vec3(0, 0, -4));
  s.meshes.push_back(sphere);
  const Camera camera = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.1f, 100.0f);
  SweepOptions o;
  o.algorithms = {"zbuffer"};
  o.patterns = {{AntiAliasing::none, 1}, {AntiAliasing::grid, 4}, {AntiAliasing::grid, 16}};
  o.rounds = 1;
  o.include_lod = true;
  o.lod_levels = 3;
  o.lod_hausdorff_samples = 500;
  auto sweep = run_speed_sweep(s, camera, small_settings(), 0, o);
  REQUIRE(sweep);
  // 3 patterns, 3 levels (current pattern none: one each), the reference.
  REQUIRE(sweep->points.size() == 7);
  CHECK(sweep->current == 0);
  const SweepPoint* p1 = find_point(*sweep, "zbuffer none 1");
  const SweepPoint* p4 = find_point(*sweep, "zbuffer grid 4");
  const SweepPoint* p16 = find_point(*sweep, "zbuffer grid 16");
  REQUIRE((p1 && p4 && p16));
  // One visibility pass per sample: the samples found inside triangles scale with the count
  // (exactly 4x and 16x up to the edge samples each pass places differently).
  CHECK(p1->counters.pixels_inside > 0);
  CHECK(double(p4->counters.pixels_inside) == doctest::Approx(4.0 * double(p1->counters.pixels_inside)).epsilon(0.05));
  CHECK(double(p16->counters.pixels_inside) == doctest::Approx(16.0 * double(p1->counters.pixels_inside)).epsilon(0.05));
  CHECK(p16->counters.triangles_in == 16 * p1->counters.triangles_in);
  size_t previous = p1->triangles;
  CHECK(previous == triangle_count(s));
  for (int level = 1; level <= 3; ++level) {
    const SweepPoint* p = find_point(*sweep, "zbuffer none 1 LOD " + std::to_string(level));
    REQUIRE(p);
    CAPTURE(level);
    CHECK(p->triangles < previous);
    CHECK(p->counters.triangles_in == p->triangles);
    CHECK(p->error.rmse > 0);
    previous = p->triangles;
  }
  CHECK(sweep->lod_build_ms > 0);
}

TEST_CASE("speed sweep: the candidate list, the current settings found, bad input refused") {
  RenderSettings current = small_settings();
  current.algorithm = "raycast-bvh";
  current.aa = AntiAliasing::jittered;
  current.samples = 16;
  SweepOptions o;  // the defaults: zbuffer, painter, painter-bsp, raycast-bvh x 6 patterns
  auto list = sweep_candidates(current, 0, o, 1000, false);
  REQUIRE(list.size() == 4 * 6 + 2);
  CHECK(find_candidate(list, current, 0) == 24);
  CHECK(list.back().reference);
  CHECK(list.back().settings.samples == 256);
  CHECK(list.back().settings.algorithm == "zbuffer");
  // The tree painters are left out of a scene they would take minutes over.
  auto big = sweep_candidates(current, 0, o, 4500000, false);
  CHECK(big.size() == 3 * 6 + 2);
  for (const SweepCandidate& c : big) CHECK(c.settings.algorithm != "painter-bsp");
  // The LOD points: z-buffer with none and with the current pattern, levels 1..4.
  auto lod = sweep_candidates(current, 2, o, 1000, true);
  CHECK(lod.size() == 4 * 6 + 8 + 2);
  CHECK(find_candidate(lod, current, 2) == 4 * 6 + 8);  // raycast-bvh at LOD 2: added
  RenderSettings z = current;
  z.algorithm = "zbuffer";
  CHECK(lod[size_t(find_candidate(lod, z, 2))].label() == "zbuffer jittered 16 LOD 2");

  auto scene = make_builtin_scene("cycle");
  REQUIRE(scene);
  o.rounds = 0;
  auto bad = run_speed_sweep(*scene, *scene->camera, small_settings(), 0, o);
  REQUIRE_FALSE(bad);
  CHECK(bad.error() == "speed sweep: rounds 0 is not in 1..100");
  o.rounds = 1;
  RenderSettings odd = small_settings();
  odd.width = 0;
  auto bad_size = run_speed_sweep(*scene, *scene->camera, odd, 0, o);
  REQUIRE_FALSE(bad_size);
  CHECK(bad_size.error().find("width") != std::string::npos);
  // Stopped from the progress callback: the error says so, after the reference.
  int calls = 0;
  auto stopped = run_speed_sweep(*scene, *scene->camera, small_settings(), 0, o, [&](int done, int total) {
    ++calls;
    CHECK(done == 1);
    CHECK(total == 4 * 6 + 1 + 1);
    return false;
  });
  REQUIRE_FALSE(stopped);
  CHECK(stopped.error() == "superseded");
  CHECK(calls == 1);
}
