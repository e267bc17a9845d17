#include "bench.h"

#include <algorithm>

namespace rlab::bench {

int bench_zbuffer_vs_gl(const std::vector<std::string>& args);  // bench_zbuffer.cpp
int bench_default_scene(const std::vector<std::string>& args);  // bench_zbuffer.cpp
int bench_painter(const std::vector<std::string>& args);        // bench_painter.cpp
int bench_raycast(const std::vector<std::string>& args);        // bench_raycast.cpp
int bench_quality(const std::vector<std::string>& args);        // bench_quality.cpp
int bench_raycast_failures(const std::vector<std::string>& args);  // bench_raycast_failures.cpp
int bench_panorama(const std::vector<std::string>& args);       // bench_panorama.cpp
int bench_lod(const std::vector<std::string>& args);            // bench_lod.cpp
int bench_warp(const std::vector<std::string>& args);           // bench_warp.cpp
int bench_lod_scene(const std::vector<std::string>& args);      // bench_lod_scene.cpp
int bench_charts(const std::vector<std::string>& args);         // bench_charts.cpp

const std::vector<BenchCase>& bench_cases() {
  // One line per case, in listing order.
  static const std::vector<BenchCase> kCases = {
      {"zbuffer-vs-gl", "core z-buffer vs Mesa llvmpipe (EGL) on one mesh, same camera, per-pixel Blinn-Phong",
       bench_zbuffer_vs_gl},
      {"default-scene", "the default scene at 960x540 with the z-buffer: FPS against the 90 FPS VR rate",
       bench_default_scene},
      {"raycast", "primary rays on the bunny at 1280x720: BVH and kd-tree vs Embree 3; --sweep CSV: 1k..1M triangles", bench_raycast},
      {"raycast-failures", "pictures of ray casting's failures: Moller-Trumbore leaks, shadow acne without the origin offset",
       bench_raycast_failures},
      {"quality", "time per frame vs RMSE/PSNR against a 16x16 reference: algorithms x AA patterns x texture filters, CSV/JSON", bench_quality},
      {"panorama", "photospheres: re-sampling vs the z-buffer, stitched rigs vs the ray-cast panorama, parallax vs distance", bench_panorama},
      {"lod", "simplification vs meshoptimizer: time, Hausdorff/mean distance, image RMSE and silhouette over 8 views, CSV",
       bench_lod},
      {"warp", "post-rendering warps (rotation, depth) vs a z-buffer frame: cost, error for turned and moved heads; foveated vs full 16x", bench_warp},
      {"lod-scene", "lod-field at 960x540: CPU ms/FPS and RMSE with LOD off, per level, auto by pixel error, within 11.1 ms; CSV, PNG",
       bench_lod_scene},
      {"painter", "painters vs z-buffer: BSP build/splits, draw times, wrong pixels on a mesh; sweep 1k..1M triangles", bench_painter},
      {"charts", "redraw a bench's PNG charts from its CSV without measuring again: charts quality|raycast|painter CSV OUT", bench_charts},
  };
  return kCases;
}

double median(std::vector<double> samples) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  size_t n = samples.size();
  return n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
}

}  // namespace rlab::bench
