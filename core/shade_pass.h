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

// Fills frame.color from frame.ids and frame.bary (background where id is kBackgroundId).
// visible_lights (ray casters' shadow rays): when given, bit k of a pixel's value is set
// when light k (k < 32) is visible from its point; an occluded light adds nothing there.
// Lights 32 and up count as visible. Gouraud shading sums the lights at the vertices, so
// it ignores the mask.
void shade_frame(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                 const RenderSettings& settings, Frame& frame,
                 const Image<uint32_t>* visible_lights = nullptr);

}  // namespace rlab
