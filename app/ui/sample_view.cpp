// The samples of one pixel: positions, what each sees, their colours and the resolve
// (contract in sample_view.h).
#include "sample_view.h"

#include <rlab/sampling/sampling.h>

#include <algorithm>
#include <cmath>

namespace rlab::ui {

namespace {

// Barycentrics (b1, b2) where `ray` meets the plane of the triangle (outside [0, 1] when
// the ray misses the triangle itself): multisampling's attribute point at the pixel centre.
// The same construction as core/sampling.cpp's centre_barycentrics (not exported by core).
Vec2 plane_barycentrics(const WorldGeometry& world, uint32_t triangle, const rc::Ray& ray) {
  const glm::uvec3 t = world.triangles[triangle];
  const Vec3 p0 = world.positions[t.x], e1 = world.positions[t.y] - p0, e2 = world.positions[t.z] - p0;
  const Vec3 n = glm::cross(e1, e2);
  const float denom = glm::dot(n, ray.direction);
  if (denom == 0.0f) return {1.0f / 3.0f, 1.0f / 3.0f};  // seen edge-on: its centroid
  const Vec3 q = ray.origin + ray.direction * (glm::dot(n, p0 - ray.origin) / denom) - p0;
  const float nn = glm::dot(n, n);
  return {glm::dot(glm::cross(q, e2), n) / nn, glm::dot(glm::cross(e1, q), n) / nn};
}

// The settings render_supersampled() shades with: a supersampling pass's (one sample, the
// texture footprint of a sample: 1 / sqrt(N) of the pixel's), or with msaa the frame's own
// (it shades once per pixel, with the pixel's footprint).
RenderSettings pass_settings(const RenderSettings& s) {
  if (s.aa == AntiAliasing::msaa) return s;
  RenderSettings pass = s;
  pass.footprint_scale = 1.0f / std::sqrt(float(sample_positions(s.aa, s.samples, s.aa_seed).size()));
  pass.aa = AntiAliasing::none;
  pass.samples = 1;
  return pass;
}

}  // namespace

SampleTracer::SampleTracer(std::shared_ptr<const WorldGeometry> world)
    : world_(std::move(world)), bvh_(rc::build_bvh(rc::triangle_points(*world_))) {}

uint32_t SampleTracer::trace(const rc::PrimaryRays& rays, float px, float py, IntersectTest test,
                             Vec2* bary) const {
  const rc::RayData ray = rc::make_ray_data(rc::primary_ray(rays, px, py));
  rc::RayStats stats;
  const rc::Hit hit = test == IntersectTest::moller
                          ? rc::bvh_closest<IntersectTest::moller>(bvh_, ray, stats)
                          : rc::bvh_closest<IntersectTest::watertight>(bvh_, ray, stats);
  if (!hit.valid()) return kBackgroundId;
  *bary = {hit.b1, hit.b2};
  return hit.triangle;
}

FrameSampler::FrameSampler(const SampleTracer& tracer, std::shared_ptr<const Scene> scene, const Camera& camera,
                           const RenderSettings& settings)
    : tracer_(tracer),
      scene_(std::move(scene)),
      camera_(camera),
      settings_(settings),
      shade_settings_(pass_settings(settings)),
      offsets_(sample_positions(settings.aa, settings.samples, settings.aa_seed)),
      rays_(rc::primary_rays(camera_, settings.width, settings.height)),
      shade_(*scene_, *tracer.world(), camera_, shade_settings_) {}

PixelSamples trace_pixel_samples(const SampleTracer& tracer, const Scene& scene, const Camera& camera,
                                 const RenderSettings& settings, int x, int y) {
  // A non-owning pointer: the caller's scene outlives this call.
  return FrameSampler(tracer, std::shared_ptr<const Scene>(&scene, [](const Scene*) {}), camera, settings).pixel(x, y);
}

PixelSamples FrameSampler::pixel(int x, int y) const {
  PixelSamples out;
  out.x = x;
  out.y = y;
  out.shaded_once = settings_.aa == AntiAliasing::msaa;
  const WorldGeometry& world = *tracer_.world();
  const rc::Ray centre_ray = rc::primary_ray(rays_, float(x) + 0.5f, float(y) + 0.5f);

  // Trace every sample position; shade it (supersampling) or its triangle once (msaa).
  std::vector<std::pair<uint32_t, Vec3>> once;  // msaa: (triangle, colour at the centre)
  for (Vec2 o : offsets_) {
    SampleHit s;
    s.offset = o;
    s.triangle = tracer_.trace(rays_, float(x) + 0.5f + o.x, float(y) + 0.5f + o.y, settings_.intersect, &s.bary);
    if (s.triangle == kBackgroundId) {
      s.color = shade_.background();
    } else if (!out.shaded_once) {
      s.color = shade_.shade(s.triangle, s.bary);
    } else {
      auto it = std::find_if(once.begin(), once.end(), [&](auto& p) { return p.first == s.triangle; });
      if (it == once.end()) {
        once.push_back({s.triangle, shade_.shade(s.triangle, plane_barycentrics(world, s.triangle, centre_ray))});
        it = once.end() - 1;
      }
      s.color = it->second;
    }
    out.samples.push_back(s);
  }

  // Resolve (box filter) and count the samples per id.
  for (const SampleHit& s : out.samples) {
    out.resolved += s.color;
    auto it = std::find_if(out.coverage.begin(), out.coverage.end(),
                           [&](const TriangleCoverage& c) { return c.triangle == s.triangle; });
    if (it == out.coverage.end()) out.coverage.push_back({s.triangle, 1});
    else it->samples++;
  }
  if (!out.samples.empty()) out.resolved /= float(out.samples.size());
  std::sort(out.coverage.begin(), out.coverage.end(), [](const TriangleCoverage& a, const TriangleCoverage& b) {
    return a.samples != b.samples ? a.samples > b.samples : a.triangle < b.triangle;
  });
  return out;
}

}  // namespace rlab::ui
