// Shading of the visible samples: every algorithm first resolves visibility into
// Frame::ids and Frame::bary (the triangle and the point on it seen through each pixel),
// then this pass computes the colour with the shared shading function, so the z-buffer,
// the painters and the ray casters shade identically.
#pragma once

#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>
#include <rlab/shading/shading.h>

#include <atomic>
#include <functional>

namespace rlab {

// What the shading of one visible point is made of (for the pixel inspector).
struct SurfacePoint {
  Vec3 position;  // world
  Vec3 normal;    // unit, facing the viewer
  Vec3 view;      // unit, toward the eye
  Vec2 uv;
  Vec2 duv_dx{0.0f}, duv_dy{0.0f};  // uv change to the next pixel centre right and down (on the triangle's plane)
  float mip_level = 0.0f;  // level the colour texture was read from (texture.h mip_level_used)
  Vec3 diffuse;   // d after texture and overrides
  Vec3 specular;  // s
  float shininess;
};

SurfacePoint surface_point(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                           const RenderSettings& settings, uint32_t triangle, Vec2 bary);

// The texture footprint of a pixel (texture.h mip_lambda): the rays through the centres of
// the next pixels right and down, met with the plane of the triangle at the shaded point
// (forward differences, as a GPU's 2 x 2 quad takes them). A ray through pixel (x, y) has
// direction forward + (2 (x + 0.5) / W - 1) tan(fov / 2) aspect right + (1 - 2 (y + 0.5) / H)
// tan(fov / 2) up; step_x and step_y are its change per pixel (times
// settings.footprint_scale: per sample in supersampling passes). A neighbour ray that misses
// the plane (beyond the horizon) gives an infinite footprint: the coarsest mip level.
struct PixelFootprint {
  Vec3 eye, forward, step_x, step_y;
};
PixelFootprint pixel_footprint(const Camera& camera, const RenderSettings& settings);

ShadingSetup shading_setup(const Scene& scene, const RenderSettings& settings);

struct MaterialParams;  // shade_cache.h

// Everything the shading of one frame needs, resolved once per frame (per-vertex light sums
// for Gouraud shading included), so shading a sample is a pure function of (triangle, bary).
class ShadeContext {
 public:
  // vertex_lighting false: for surface_point() only (no per-vertex light sums, so shade()
  // must not be called under Gouraud shading); the pixel inspector's one point a frame
  // then does not light every vertex of the scene.
  ShadeContext(const Scene& scene, const WorldGeometry& world, const Camera& camera,
               const RenderSettings& settings, bool vertex_lighting = true);
  ~ShadeContext();
  // Not copied or moved: the materials point into mips_.
  ShadeContext(const ShadeContext&) = delete;
  ShadeContext& operator=(const ShadeContext&) = delete;
  // The colour of the point at barycentrics bary = (b1, b2) on triangle. Bit k of
  // light_mask clear: light k is occluded there (Gouraud shading sums the lights at the
  // vertices and ignores the mask).
  Vec3 shade(uint32_t triangle, Vec2 bary, uint32_t light_mask = ~0u) const;

  // The same, with the per-triangle set-up kept in a cache that callers shading many
  // samples in a row reuse (prepare() does nothing when the cache holds that triangle).
  struct TriangleCache;  // shade_pass.cpp
  void prepare(TriangleCache& cache, uint32_t triangle) const;
  Vec3 shade(const TriangleCache& cache, Vec2 bary, uint32_t light_mask = ~0u) const;
  SurfacePoint surface_point(const TriangleCache& cache, Vec2 bary) const;
  // The colours of count samples of one triangle, with no shadow mask, computed in SIMD
  // batches (shade_span.cpp), equal bit for bit to shade(cache, bary[i]). false (nothing
  // written) where that batch path does not apply: Gouraud shading, normal or bump maps.
  bool shade_span(const TriangleCache& cache, const Vec2* bary, int count, Vec3* out) const;
  Vec3 background() const { return scene_.background; }

  // The two halves of shade(cache, bary), for readable paths that make the surface point
  // themselves (lab 05 samples its textures with the student's functions):
  // uv change to the next pixel centres right and down at p on the cached triangle's plane
  // (PixelFootprint; +infinity beyond the horizon), and the light at a finished surface
  // point: shade(cache, bary, mask) = light(cache, surface_point(cache, bary), bary, mask).
  void footprint(const TriangleCache& cache, Vec3 p, Vec2& duv_dx, Vec2& duv_dy) const;
  Vec3 light(const TriangleCache& cache, const SurfacePoint& point, Vec2 bary, uint32_t light_mask = ~0u) const;

  struct VertexLight {  // [0] with the vertex normal, [1] with its negation
    Vec3 diffuse[2];
    Vec3 specular[2];
  };

 private:
  const Scene& scene_;
  const WorldGeometry& world_;
  const Camera& camera_;
  const RenderSettings& settings_;
  ShadingSetup setup_;
  PixelFootprint footprint_;
  std::vector<std::vector<ColorImage>> mips_;  // chains of textures whose Texture::mips is empty
  std::vector<MaterialParams> materials_;      // each scene material with the overrides applied
  bool gouraud_;
  std::vector<VertexLight> vertex_light_;
};

// Fills frame.color from frame.ids and frame.bary (background where id is kBackgroundId).
// visible_lights (ray casters' shadow rays): when given, bit k of a pixel's value is set
// when light k is visible from its point (scenes have at most kMaxLights = 32 lights).
void shade_frame(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                 const RenderSettings& settings, Frame& frame,
                 const Image<uint32_t>* visible_lights = nullptr);

// Rows y0..y1 of the same (frame.color allocated, frame.ids and frame.bary final there),
// on the calling thread: what shade_frame does for each block of rows, and what the
// z-buffer calls for each band as soon as it is rasterized.
void shade_rows(const ShadeContext& context, Frame& frame, int y0, int y1,
                const Image<uint32_t>* visible_lights = nullptr);

// Shading fused into the raster stage: band_done() is the RasterOptions::band_done that
// shades each band as soon as it is rasterized, on its thread, while the band's ids and
// barycentrics are still in cache. finish() after rasterize() moves the shading's share of
// the wall time (summed over threads, divided by their number) from raster_ms to shade_ms.
class BandShader {
 public:
  BandShader(const Scene& scene, const WorldGeometry& world, const Camera& camera,
             const RenderSettings& settings, Frame& frame, int width, int height);
  std::function<void(int, int)> band_done();
  void finish(Frame& frame) const;

 private:
  ShadeContext context_;
  Frame& frame_;
  int threads_;
  std::atomic<int64_t> ns_{0};
};

}  // namespace rlab
