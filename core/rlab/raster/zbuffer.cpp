// The lecture's depth-buffer algorithm (Catmull 1974, "A subdivision algorithm for
// computer display of curved surfaces"; lecture 8, "Depth-Buffer Algorithm" and the
// object-order pseudo-code): every triangle, every pixel of its bounding box, written
// when inside and z < depthBuff(x, y). Visibility first, then one shading per pixel.
#include <rlab/raster/zbuffer.h>

#include <rlab/base/timing.h>
#include <rlab/raster/pipeline.h>
#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <optional>

namespace rlab {

Expected<Frame> render_zbuffer(const Scene& scene, const Camera& camera,
                               const RenderSettings& settings) {
  auto t0 = Clock::now();
  WorldGeometry world = flatten(scene);
  raster::ScreenGeometry geometry = raster::project_triangles(world, camera, settings);
  if (settings.only_pixels) {
    // Foveated supersampling's fovea and ring passes are read only there: each triangle's
    // pixel box is clamped to it, and a triangle left with none is dropped (scene order kept).
    // A fragment's edge functions, depth and weights come from the vertices, not the box, so
    // every pixel inside is the full frame's; outside, the buffers keep their clear values.
    // (Here and not in the shared set-up's screen clamp: the painters' draw reads a box's area
    // to choose between direct and deferred fragments.)
    const RenderSettings::PixelRect& r = *settings.only_pixels;
    size_t kept = 0;
    for (raster::ScreenTriangle t : geometry.triangles) {
      t.min_x = std::max(t.min_x, int32_t(r.x0)), t.max_x = std::min(t.max_x, int32_t(r.x1));
      t.min_y = std::max(t.min_y, int32_t(r.y0)), t.max_y = std::min(t.max_y, int32_t(r.y1));
      if (t.min_x <= t.max_x && t.min_y <= t.max_y) geometry.triangles[kept++] = t;
    }
    geometry.triangles.resize(kept);
  }
  raster::RasterOptions options;
  options.inside = settings.inside;
  options.depth = settings.depth;
  options.interpolation = settings.interpolation;
  options.threads = settings.threads;
  Frame frame;
  // Each band is shaded as soon as it is rasterized (shade_pass.h BandShader).
  std::optional<BandShader> shader;
  if (settings.shade) {
    shader.emplace(scene, world, camera, settings, frame, geometry.width, geometry.height);
    options.band_done = shader->band_done();
  }
  raster::rasterize(geometry, options, frame);
  if (shader) shader->finish(frame);
  frame.times.total_ms = ms_since(t0);
  return frame;
}

}  // namespace rlab
