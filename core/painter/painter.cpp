// The painter's algorithm: sort by depth, draw back to front, no depth test.
// Sources: lecture 8, "Painter's Algorithm"; Newell, Newell and Sancha 1972, "A solution
// to the hidden surface problem" (the depth sort it starts from); Foley, van Dam, Feiner
// and Hughes, Computer Graphics: Principles and Practice, 2nd ed., sec. 15.5.1.
#include "painter.h"

#include "raster/pipeline.h"

#include <omp.h>

#include <algorithm>

namespace rlab::painter {

std::vector<float> depth_keys(const WorldGeometry& world, const Camera& camera, PainterSort sort,
                              int threads) {
  const Vec3 eye = camera.position, forward = camera_forward(camera);
  std::vector<float> keys(world.triangles.size());
  const int64_t n = int64_t(keys.size());
  if (threads <= 0) threads = omp_get_max_threads();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t i = 0; i < n; ++i) {
    const size_t t = size_t(i);
    const glm::uvec3 tri = world.triangles[t];
    float w0 = glm::dot(world.positions[tri.x] - eye, forward);
    float w1 = glm::dot(world.positions[tri.y] - eye, forward);
    float w2 = glm::dot(world.positions[tri.z] - eye, forward);
    keys[t] = sort == PainterSort::farthest  ? std::max({w0, w1, w2})
              : sort == PainterSort::nearest ? std::min({w0, w1, w2})
                                             : (w0 + w1 + w2) / 3.0f;
  }
  return keys;
}

PainterPlan plan_painter(const WorldGeometry& world, const Camera& camera,
                         const RenderSettings& settings) {
  auto t0 = std::chrono::steady_clock::now();
  PainterPlan plan;
  plan.geometry = raster::project_triangles(world, camera, settings);
  // Sort: one key per screen triangle (its scene triangle's), farthest first.
  auto t1 = std::chrono::steady_clock::now();
  std::vector<float> keys = depth_keys(world, camera, settings.painter_sort, settings.threads);
  std::vector<float> screen_keys(plan.geometry.triangles.size());
  for (size_t i = 0; i < screen_keys.size(); ++i) screen_keys[i] = keys[plan.geometry.triangles[i].id];
  plan.order = sort_descending(screen_keys);
  plan.extra["sort_ms"] = ms_since(t1);
  plan.plan_ms = ms_since(t0);
  return plan;
}

}  // namespace rlab::painter

namespace rlab {

Expected<Frame> render_painter(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  WorldGeometry world = flatten(scene);
  painter::PainterPlan plan = painter::plan_painter(world, camera, settings);
  raster::ScreenGeometry original = plan.geometry;
  return painter::finish_painter(std::move(plan), original, scene, world, camera, settings);
}

}  // namespace rlab
