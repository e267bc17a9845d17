// The pixel inspector's sample view and the live error against the reference (app/ui,
// docs/antialiasing.md "In the app"), checked against a second algorithm (core's renders
// at the same subpixel offsets) and against analytic coverage.
#include "../raster_support.h"
#include "../test_support.h"

#include "reference_error.h"
#include "sample_view.h"

#include <rlab/base/render.h>
#include <rlab/image/metrics.h>
#include <rlab/sampling/sampling.h>
#include <rlab/scene/builtin_scenes.h>

#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

using namespace rlab;
using namespace rlab::ui;

namespace {

Camera scene_camera(const Scene& scene) { return scene.camera ? *scene.camera : framing_camera(scene); }

// Core's frame for one sample position: one pass of `algorithm` at subpixel offset o.
Frame pass_at(const Scene& scene, const Camera& camera, RenderSettings s, const char* algorithm, Vec2 o) {
  s.algorithm = algorithm;
  s.aa = AntiAliasing::none;
  s.samples = 1;
  s.subpixel_offset = o;
  auto f = render(scene, camera, s);
  REQUIRE(f);
  return std::move(f).value();
}

// A big triangle covering the half-plane x <= edge_x (world, z = 0) seen head-on by a
// camera at (0, 0, 5): with an odd image width the world line x = 0 projects to the centre
// of the middle column, so pixel (W / 2, H / 2) is cut by the edge at offset
// edge_x / (world size of a pixel).
struct EdgeSetup {
  Scene scene;
  Camera camera;
  RenderSettings settings;
  int px, py;
};
EdgeSetup edge_setup(float edge_offset_pixels, AntiAliasing aa, int samples) {
  EdgeSetup e;
  e.settings = test::flat_settings(9, 9);
  e.settings.aa = aa;
  e.settings.samples = samples;
  e.camera = look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40.0f, 0.1f, 100.0f);
  const float pixel = 2.0f * 5.0f * std::tan(glm::radians(20.0f)) / 9.0f;  // world size at z = 0
  const float x = edge_offset_pixels * pixel;
  e.scene = test::triangle_scene({{x, -100, 0}, {x, 100, 0}, {x - 100, 0, 0}});
  e.scene.background = Vec3(0.0f);  // flat white on black: a pixel's value is its coverage
  e.scene.materials[0].diffuse = Vec3(1.0f);
  e.px = 4;
  e.py = 4;
  return e;
}

}  // namespace

TEST_CASE("sample view: each sample sees what core's render at that subpixel offset sees (cycle, edge pixels)") {
  auto scene = make_builtin_scene("cycle");
  REQUIRE(scene);
  const Camera camera = scene_camera(*scene);
  auto world = std::make_shared<const WorldGeometry>(flatten(*scene));
  const SampleTracer tracer(world);
  for (AntiAliasing aa : {AntiAliasing::rotated, AntiAliasing::grid, AntiAliasing::jittered}) {
    RenderSettings s;
    s.width = 192;
    s.height = 108;
    s.aa = aa;
    s.samples = aa == AntiAliasing::rotated ? 4 : 9;
    s.aa_seed = 7;
    const std::vector<Vec2> offsets = sample_positions(s.aa, s.samples, s.aa_seed);
    std::vector<Frame> ray, raster;
    for (Vec2 o : offsets) {
      ray.push_back(pass_at(*scene, camera, s, "raycast-bvh", o));
      raster.push_back(pass_at(*scene, camera, s, "zbuffer", o));
    }
    const Image<uint8_t> edges = edge_mask(ray[0].ids);
    uint64_t samples = 0, ray_differs = 0, raster_differs = 0, partial = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        if (!edges.at(x, y)) continue;
        PixelSamples p = trace_pixel_samples(tracer, *scene, camera, s, x, y);
        REQUIRE(p.samples.size() == offsets.size());
        for (size_t k = 0; k < offsets.size(); ++k) {
          CHECK(p.samples[k].offset == offsets[k]);
          ++samples;
          ray_differs += p.samples[k].triangle != ray[k].ids.at(x, y);
          raster_differs += p.samples[k].triangle != raster[k].ids.at(x, y);
        }
        partial += p.coverage.size() > 1;
      }
    MESSAGE(std::string(to_string(aa)) << " " << s.samples << ": " << samples << " edge-pixel samples, "
                          << partial << " pixels with more than one id, differing from raycast-bvh "
                          << ray_differs << ", from zbuffer " << raster_differs);
    CHECK(samples > 2000);
    CHECK(partial > 200);           // the view has something to show on these pixels
    CHECK(ray_differs == 0);        // the same rays, the same tie rule: exactly equal
    CHECK(raster_differs * 500 <= samples);  // snapping and fill-rule ties only (< 0.2%)
  }
}

TEST_CASE("sample view: an analytic edge through the pixel covers the samples left of it") {
  // Grid n x n: columns at offsets (i + 0.5) / n - 0.5; an edge at offset a covers the
  // columns left of it, n * #{i : (i + 0.5) / n - 0.5 < a} samples. a = 0 halves the pixel.
  for (int n : {2, 4, 16}) {
    for (float a : {0.0f, 0.2f, -0.3f, 0.45f}) {
      EdgeSetup e = edge_setup(a, AntiAliasing::grid, n * n);
      auto world = std::make_shared<const WorldGeometry>(flatten(e.scene));
      PixelSamples p = trace_pixel_samples(SampleTracer(world), e.scene, e.camera, e.settings, e.px, e.py);
      int expected = 0;
      for (int i = 0; i < n; ++i) expected += (float(i) + 0.5f) / float(n) - 0.5f < a ? n : 0;
      int covered = 0;
      for (const TriangleCoverage& c : p.coverage)
        if (c.triangle == 0) covered = c.samples;
      INFO("n = " << n << ", edge at offset " << a);
      CHECK(covered == expected);
      if (a == 0.0f) CHECK(covered == n * n / 2);
      // Flat white on black: the resolve is the covered fraction.
      CHECK(p.resolved.x == doctest::Approx(double(expected) / double(n * n)).epsilon(1e-6));
      // core's supersampled render agrees on the pixel's colour.
      auto frame = render(e.scene, e.camera, e.settings);
      REQUIRE(frame);
      CHECK(frame->color.at(e.px, e.py).x == doctest::Approx(p.resolved.x).epsilon(1e-6));
    }
  }
  // Rotated grid: x offsets -3/8, -1/8, 1/8, 3/8, one sample each.
  EdgeSetup e = edge_setup(0.0f, AntiAliasing::rotated, 4);
  auto world = std::make_shared<const WorldGeometry>(flatten(e.scene));
  PixelSamples p = trace_pixel_samples(SampleTracer(world), e.scene, e.camera, e.settings, e.px, e.py);
  REQUIRE(p.coverage.size() == 2);
  CHECK(p.coverage[0].samples == 2);
  CHECK(p.coverage[1].samples == 2);
}

TEST_CASE("sample view: msaa shades once at the centre and copies the colour to the covered samples") {
  auto scene = make_builtin_scene("cycle");
  REQUIRE(scene);
  const Camera camera = scene_camera(*scene);
  auto world = std::make_shared<const WorldGeometry>(flatten(*scene));
  const SampleTracer tracer(world);
  RenderSettings s;
  s.width = 192;
  s.height = 108;
  s.aa = AntiAliasing::msaa;
  s.samples = 4;
  auto frame = render(*scene, camera, s);
  REQUIRE(frame);
  const Image<uint8_t> edges = edge_mask(frame->ids);
  int checked = 0;
  double worst = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      if (!edges.at(x, y)) continue;
      PixelSamples p = trace_pixel_samples(tracer, *scene, camera, s, x, y);
      CHECK(p.shaded_once);
      for (const SampleHit& a : p.samples)
        for (const SampleHit& b : p.samples)
          if (a.triangle == b.triangle) CHECK(a.color == b.color);  // one shading per triangle
      worst = std::max(worst, double(glm::length(p.resolved - frame->color.at(x, y))));
      ++checked;
    }
  MESSAGE(checked << " edge pixels, largest |resolved - core's msaa colour| " << worst);
  CHECK(checked > 500);
  // The rare coverage differences (snapping) move a pixel by a quarter of a colour step.
  CHECK(worst < 0.3);

  // cycle is flat-coloured: shading at a sample or at the centre gives the same colour. On
  // shading's Blinn-Phong spheres the colour varies within a triangle: each sample must
  // carry ShadeContext::shade at the barycentrics where the pixel-centre ray meets its
  // triangle's plane (computed here in double), not at its own hit.
  auto lit = make_builtin_scene("shading");
  REQUIRE(lit);
  const Camera lit_camera = scene_camera(*lit);
  auto lit_world = std::make_shared<const WorldGeometry>(flatten(*lit));
  const SampleTracer lit_tracer(lit_world);
  const FrameSampler sampler(lit_tracer, std::make_shared<const Scene>(*lit), lit_camera, s);
  const ShadeContext context(*lit, *lit_world, lit_camera, s);
  const rc::PrimaryRays rays = rc::primary_rays(lit_camera, s.width, s.height);
  auto centre_bary = [&](uint32_t tri, int x, int y) {
    const rc::Ray ray = rc::primary_ray(rays, float(x) + 0.5f, float(y) + 0.5f);
    const glm::uvec3 t = lit_world->triangles[tri];
    const glm::dvec3 p0(lit_world->positions[t.x]), e1 = glm::dvec3(lit_world->positions[t.y]) - p0,
        e2 = glm::dvec3(lit_world->positions[t.z]) - p0, o(ray.origin), d(ray.direction);
    const glm::dvec3 n = glm::cross(e1, e2);
    const glm::dvec3 q = o + d * (glm::dot(n, p0 - o) / glm::dot(n, d)) - p0;
    return Vec2(float(glm::dot(glm::cross(q, e2), n) / glm::dot(n, n)),
                float(glm::dot(glm::cross(e1, q), n) / glm::dot(n, n)));
  };
  size_t samples_checked = 0, varies = 0;
  double centre_worst = 0;
  for (int y = 0; y < s.height; y += 2)
    for (int x = 0; x < s.width; x += 2) {
      const PixelSamples p = sampler.pixel(x, y);
      CHECK(p.shaded_once);
      for (const SampleHit& a : p.samples) {
        if (a.triangle == kBackgroundId) continue;
        const Vec3 at_centre = context.shade(a.triangle, centre_bary(a.triangle, x, y));
        centre_worst = std::max(centre_worst, double(glm::length(a.color - at_centre)));
        varies += glm::length(context.shade(a.triangle, a.bary) - at_centre) > 1e-3f;
        ++samples_checked;
      }
    }
  MESSAGE("shading msaa 4: " << samples_checked << " samples, largest |colour - shade at the centre| " << centre_worst
                             << ", " << varies << " samples whose own hit shades differently (by > 1e-3)");
  CHECK(samples_checked > 10000);
  CHECK(centre_worst < 1e-4);
  CHECK(varies * 10 > samples_checked);  // the scene tells the centre from the sample apart
}

TEST_CASE("reference error: 0 for the reference itself, falling from 1 to 4 to 16 samples on cycle") {
  auto scene = make_builtin_scene("cycle");
  REQUIRE(scene);
  const Camera camera = scene_camera(*scene);
  RenderSettings s;
  s.width = 160;
  s.height = 90;
  int progress_calls = 0;
  auto ref = render_reference(*scene, camera, reference_settings(s), [&](int done, int total) {
    CHECK(done == progress_calls + 1);
    CHECK(total == kMaxSamples);
    ++progress_calls;
    return true;
  });
  REQUIRE(ref);
  CHECK(progress_calls == kMaxSamples);

  // Bit-identical to core's render with aa = grid, samples = 256.
  auto core_ref = render(*scene, camera, reference_settings(s));
  REQUIRE(core_ref);
  FrameError self = frame_error(core_ref->color, *ref);
  CHECK(self.whole.rmse == 0.0);
  CHECK(self.edges.rmse == 0.0);
  CHECK(std::isinf(self.whole.psnr));
  CHECK(ref->ids.pixels == core_ref->ids.pixels);
  CHECK(self.edges.pixels > 300);
  CHECK(self.edges.pixels < self.whole.pixels / 4);

  double last_whole = 1e9, last_edges = 1e9;
  for (int n : {1, 4, 16}) {
    RenderSettings f = s;
    f.aa = n == 1 ? AntiAliasing::none : AntiAliasing::grid;
    f.samples = n;
    auto frame = render(*scene, camera, f);
    REQUIRE(frame);
    FrameError e = frame_error(frame->color, *ref);
    MESSAGE("grid " << n << ": RMSE " << e.whole.rmse << " (" << e.whole.psnr << " dB), edges " << e.edges.rmse);
    CHECK(e.whole.rmse > 0.0);
    CHECK(e.whole.rmse < last_whole);
    CHECK(e.edges.rmse < last_edges);
    CHECK(e.edges.rmse > e.whole.rmse);  // the error lives at the edges
    CHECK(e.whole.psnr == doctest::Approx(-20.0 * std::log10(e.whole.rmse)));
    last_whole = e.whole.rmse;
    last_edges = e.edges.rmse;
  }

  // Stopping between passes: the render ends with "superseded" after the pass it was told.
  auto stopped = render_reference(*scene, camera, reference_settings(s), [](int done, int) { return done < 3; });
  REQUIRE(!stopped);
  CHECK(stopped.error() == "superseded");
}

TEST_CASE("reference error: the reference depends on shading and size, not on algorithm or pattern") {
  RenderSettings a;
  RenderSettings b = a;
  b.algorithm = "painter-bsp";
  b.aa = AntiAliasing::rotated;
  b.samples = 4;
  b.texture_filter = TextureFilter::nearest;
  b.depth = DepthFormat::unorm16;
  CHECK(same_reference_inputs(a, b));
  CHECK(reference_settings(b).samples == kMaxSamples);
  CHECK(reference_settings(b).algorithm == "zbuffer");
  b.shading = ShadingModel::lambert;
  CHECK(!same_reference_inputs(a, b));
  b = a;
  b.width = 480;
  CHECK(!same_reference_inputs(a, b));
  b = a;
  b.diffuse = Vec3(0.5f);
  CHECK(!same_reference_inputs(a, b));
}

TEST_CASE("reference worker: a newer job supersedes the one in flight; only the newest result arrives") {
  auto scene = std::make_shared<const Scene>(make_builtin_scene("cycle").value());
  const Camera camera = scene_camera(*scene);
  RenderSettings s;
  s.width = 96;
  s.height = 54;
  std::mutex m;
  std::condition_variable cv;
  int done_calls = 0;
  ReferenceWorker worker([&] {
    std::lock_guard lock(m);
    ++done_calls;
    cv.notify_all();
  });
  RenderSettings lambert = s;
  lambert.shading = ShadingModel::lambert;
  worker.submit({scene, camera, reference_settings(s)});
  worker.submit({scene, camera, reference_settings(lambert)});  // supersedes the first
  {
    std::unique_lock lock(m);
    REQUIRE(cv.wait_for(lock, std::chrono::seconds(120), [&] { return done_calls >= 1; }));
  }
  while (worker.busy()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  auto result = worker.take_result();
  REQUIRE(result);
  REQUIRE(result->frame);
  CHECK(result->job.settings.shading == ShadingModel::lambert);
  CHECK(done_calls == 1);  // the first job was dropped before it started, or stopped between passes
  CHECK(!worker.take_result());
  auto expected = render_reference(*scene, camera, reference_settings(lambert));
  REQUIRE(expected);
  CHECK(result->frame->color.pixels == expected->color.pixels);
}

TEST_CASE("sample view: textured samples use the pass's footprint (checker, grid 4, trilinear)") {
  auto scene = make_builtin_scene("checker");
  REQUIRE(scene);
  const Camera camera = scene_camera(*scene);
  auto world = std::make_shared<const WorldGeometry>(flatten(*scene));
  const SampleTracer tracer(world);
  RenderSettings s;
  s.width = 192;
  s.height = 108;
  s.aa = AntiAliasing::grid;
  s.samples = 4;
  s.texture_filter = TextureFilter::trilinear;
  auto frame = render(*scene, camera, s);
  REQUIRE(frame);
  const FrameSampler sampler(tracer, std::shared_ptr<const Scene>(&*scene, [](const Scene*) {}), camera, s);
  double worst = 0, sum = 0;
  int n = 0;
  for (int y = 0; y < s.height; y += 3)
    for (int x = 0; x < s.width; x += 3) {
      const PixelSamples p = sampler.pixel(x, y);
      if (p.coverage.size() != 1 || p.coverage[0].triangle == kBackgroundId) continue;  // one floor triangle
      const double d = glm::length(p.resolved - frame->color.at(x, y));
      worst = std::max(worst, d);
      sum += d;
      ++n;
    }
  MESSAGE(n << " pixels inside one floor triangle: largest |resolved - core's| " << worst << ", mean " << sum / n);
  CHECK(n > 300);
  // The rasterizer's barycentrics against the ray's: rounding, a few texel-blend steps at
  // most. (A whole-pixel footprint per sample instead gives 0.23 largest, 0.032 mean.)
  CHECK(worst < 5e-3);
  CHECK(sum / n < 5e-4);
}
