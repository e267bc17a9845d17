// The painter's algorithm: sort by depth, draw back to front, no depth test.
// Sources: lecture 8, "Painter's Algorithm"; Newell, Newell and Sancha 1972, "A solution
// to the hidden surface problem" (the depth sort it starts from); Foley, van Dam, Feiner
// and Hughes, Computer Graphics: Principles and Practice, 2nd ed., sec. 15.5.1.
#include "painter.h"

#include "raster/pipeline.h"

#include <omp.h>

#include <algorithm>
#include <numeric>

namespace rlab::painter {

std::vector<float> depth_keys(const WorldGeometry& world, const Camera& camera, PainterSort sort,
                              int threads) {
  const Vec3 eye = camera.position, forward = camera_forward(camera);
  if (threads <= 0) threads = omp_get_max_threads();
  // Each vertex's depth once (a vertex is shared by about six triangles), then each
  // triangle's key from its three: the same dot products, so the same keys.
  std::vector<float> w(world.positions.size());
  const int64_t vertices = int64_t(w.size());
  std::vector<float> keys(world.triangles.size());
  const int64_t n = int64_t(keys.size());
#pragma omp parallel num_threads(threads)
  {
#pragma omp for schedule(static)
    for (int64_t v = 0; v < vertices; ++v) w[size_t(v)] = glm::dot(world.positions[size_t(v)] - eye, forward);
#pragma omp for schedule(static)
    for (int64_t i = 0; i < n; ++i) {
      const glm::uvec3 tri = world.triangles[size_t(i)];
      const float w0 = w[tri.x], w1 = w[tri.y], w2 = w[tri.z];
      keys[size_t(i)] = sort == PainterSort::farthest  ? std::max({w0, w1, w2})
                        : sort == PainterSort::nearest ? std::min({w0, w1, w2})
                                                       : (w0 + w1 + w2) / 3.0f;
    }
  }
  return keys;
}

PainterPlan plan_painter(const WorldGeometry& world, const Camera& camera,
                         const RenderSettings& settings) {
  auto t0 = std::chrono::steady_clock::now();
  PainterPlan plan;
  // Sort the scene's triangles, then project them in that order (a clipped triangle's
  // pieces share its key and stay together), so that the draw reads them in sequence.
  const std::vector<uint32_t> sorted =
      sort_descending(depth_keys(world, camera, settings.painter_sort, settings.threads));
  plan.extra["sort_ms"] = ms_since(t0);
  plan.geometry = raster::project_triangles(world, camera, settings, &sorted);
  plan.order.resize(plan.geometry.triangles.size());
  std::iota(plan.order.begin(), plan.order.end(), 0u);
  plan.plan_ms = ms_since(t0);
  return plan;
}

}  // namespace rlab::painter

namespace rlab {

Expected<Frame> render_painter(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  WorldGeometry world = flatten(scene);
  painter::PainterPlan plan = painter::plan_painter(world, camera, settings);
  // The analysis reads the screen triangles in scene order.
  const raster::ScreenGeometry original = raster::project_triangles(world, camera, settings);
  return painter::finish_painter(std::move(plan), original, scene, world, camera, settings);
}

}  // namespace rlab
