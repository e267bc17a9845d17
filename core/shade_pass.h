// Shading of the visible samples: every algorithm first resolves visibility into
// Frame::ids and Frame::bary (the triangle and the point on it seen through each pixel),
// then this pass computes the colour with the shared shading function, so the z-buffer,
// the painters and the ray casters shade identically.
#pragma once

#include "frame.h"
#include "scene.h"
#include "settings.h"
#include "shading.h"

namespace rlab {

// What the shading of one visible point is made of (for the pixel inspector).
struct SurfacePoint {
  Vec3 position;  // world
  Vec3 normal;    // unit, facing the viewer
  Vec3 view;      // unit, toward the eye
  Vec2 uv;
  Vec3 diffuse;   // d after texture and overrides
  Vec3 specular;  // s
  float shininess;
};

SurfacePoint surface_point(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                           const RenderSettings& settings, uint32_t triangle, Vec2 bary);

ShadingSetup shading_setup(const Scene& scene, const RenderSettings& settings);

// Everything the shading of one frame needs, resolved once per frame (per-vertex light sums
// for Gouraud shading included), so shading a sample is a pure function of (triangle, bary).
class ShadeContext {
 public:
  ShadeContext(const Scene& scene, const WorldGeometry& world, const Camera& camera,
               const RenderSettings& settings);
  // The colour of the point at barycentrics bary = (b1, b2) on triangle. Bit k of
  // light_mask clear: light k is occluded there (Gouraud shading sums the lights at the
  // vertices and ignores the mask).
  Vec3 shade(uint32_t triangle, Vec2 bary, uint32_t light_mask = ~0u) const;
  Vec3 background() const { return scene_.background; }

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
  bool gouraud_;
  std::vector<VertexLight> vertex_light_;
};

// Fills frame.color from frame.ids and frame.bary (background where id is kBackgroundId).
// visible_lights (ray casters' shadow rays): when given, bit k of a pixel's value is set
// when light k is visible from its point (scenes have at most kMaxLights = 32 lights).
void shade_frame(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                 const RenderSettings& settings, Frame& frame,
                 const Image<uint32_t>* visible_lights = nullptr);

}  // namespace rlab
