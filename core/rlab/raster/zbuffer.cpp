// The lecture's depth-buffer algorithm (Catmull 1974, "A subdivision algorithm for
// computer display of curved surfaces"; lecture 8, "Depth-Buffer Algorithm" and the
// object-order pseudo-code): every triangle, every pixel of its bounding box, written
// when inside and z < depthBuff(x, y). Visibility first, then one shading per pixel.
#include <rlab/raster/zbuffer.h>

#include <rlab/base/timing.h>
#include <rlab/raster/pipeline.h>
#include <rlab/shading/shade_pass.h>

#include <optional>

namespace rlab {

Expected<Frame> render_zbuffer(const Scene& scene, const Camera& camera,
                               const RenderSettings& settings) {
  auto t0 = Clock::now();
  WorldGeometry world = flatten(scene);
  raster::ScreenGeometry geometry = raster::project_triangles(world, camera, settings);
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
