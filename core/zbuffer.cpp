// The lecture's depth-buffer algorithm (Catmull 1974, "A subdivision algorithm for
// computer display of curved surfaces"; lecture 8, "Depth-Buffer Algorithm" and the
// object-order pseudo-code): every triangle, every pixel of its bounding box, written
// when inside and z < depthBuff(x, y). Visibility first, then one shading per pixel.
#include "zbuffer.h"

#include "raster/pipeline.h"
#include "shade_pass.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>

namespace rlab {

Expected<Frame> render_zbuffer(const Scene& scene, const Camera& camera,
                               const RenderSettings& settings) {
  auto t0 = std::chrono::steady_clock::now();
  WorldGeometry world = flatten(scene);
  raster::ScreenGeometry geometry = raster::project_triangles(world, camera, settings);
  raster::RasterOptions options;
  options.inside = settings.inside;
  options.depth = settings.depth;
  options.interpolation = settings.interpolation;
  options.threads = settings.threads;
  Frame frame;
  // Each band is shaded as soon as it is rasterized, on the same thread, while its ids
  // and barycentrics are still in cache (the same shade_rows shade_frame runs).
  std::optional<ShadeContext> context;
  std::atomic<int64_t> shade_ns{0};
  if (settings.shade) {
    const auto t_setup = std::chrono::steady_clock::now();
    context.emplace(scene, world, camera, settings);
    frame.color = ColorImage::uninitialized(geometry.width, geometry.height);  // every pixel shaded
    shade_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t_setup).count();
    options.band_done = [&](int y0, int y1) {
      const auto t = std::chrono::steady_clock::now();
      shade_rows(*context, frame, y0, y1);
      shade_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t).count();
    };
  }
  raster::rasterize(geometry, options, frame);
  if (settings.shade) {
    // Shading ran inside the raster stage on every thread: its share of the wall time.
    const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
    frame.times.shade_ms = double(shade_ns.load()) / 1e6 / double(threads);
    frame.times.raster_ms = std::max(0.0, frame.times.raster_ms - frame.times.shade_ms);
  }
  frame.times.total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return frame;
}

}  // namespace rlab
