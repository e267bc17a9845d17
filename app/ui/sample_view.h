// The sample view of the pixel inspector (docs/antialiasing.md, "In the app"): the sample
// positions of the current anti-aliasing pattern inside one pixel, what each sample sees,
// and how the box filter resolves them. No ImGui here (sample_view_panel.cpp draws it), so the
// numbers are unit-tested (tests/app/test_sample_view.cpp).
//
// Numeric contract:
// - Sample s of pixel (x, y) lies at window position (x + 0.5 + o.x, y + 0.5 + o.y), o =
//   sample_positions(settings.aa, settings.samples, settings.aa_seed)[s] (pixels, row 0 at
//   the top), exactly where render_supersampled() puts pass s (RenderSettings::subpixel_offset).
// - What a sample sees is found by casting the primary ray through that position
//   (rc::primary_ray, the ray casters' camera) against a BVH with settings.intersect (the
//   watertight test of Woop et al. 2013 by default) and the ray casters' tie rule (smallest
//   t, then lowest id). That is the raycast-bvh render at the same subpixel offset, sample
//   for sample. The rasterizers'
//   coverage equals it except for samples within the 1/256-pixel vertex snapping of an
//   edge (24.8 fixed point) and on fill-rule ties (a sample exactly on an edge: the
//   top-left rule against the ray's lower id); tests/app/test_sample_view.cpp counts them.
// - Colours: supersampling shades every sample at its hit (ShadeContext::shade with the
//   hit's barycentrics and the pass's texture footprint, settings.footprint_scale =
//   1 / sqrt(N), as render_supersampled() sets it); multisampling (msaa) shades once per pixel and triangle at the
//   pixel centre (the triangle's plane met by the centre ray, extrapolated outside the
//   triangle, as GPUs do without centroid sampling) and copies that colour to the triangle's
//   samples. Background samples take the scene's background. resolved = the mean of the
//   sample colours (the box filter, linear), what Frame::color holds for the pixel up to
//   the rasterizer's barycentric rounding.
#pragma once

#include <rlab/base/frame.h>
#include <rlab/base/math.h>
#include <rlab/base/settings.h>
#include <rlab/raycast/bvh.h>
#include <rlab/raycast/raycast.h>
#include <rlab/scene/scene.h>
#include <rlab/shading/shade_pass.h>

#include <memory>
#include <vector>

namespace rlab::ui {

struct SampleHit {
  Vec2 offset{0.0f};               // from the pixel centre, in pixels (y down)
  uint32_t triangle = kBackgroundId;
  Vec2 bary{0.0f};                 // (b1, b2) of the hit on `triangle`
  Vec3 color{0.0f};                // the sample's colour in the resolve (linear)
};

struct TriangleCoverage {
  uint32_t triangle = kBackgroundId;  // kBackgroundId: the samples that see nothing
  int samples = 0;
};

struct PixelSamples {
  int x = 0, y = 0;
  bool shaded_once = false;   // msaa: coverage per sample, shading once per triangle at the centre
  std::vector<SampleHit> samples;
  std::vector<TriangleCoverage> coverage;  // one entry per distinct id, most samples first (ties: lower id)
  Vec3 resolved{0.0f};        // mean of samples[].color
};

// A BVH over one scene's world triangles, built once per scene (not per pixel).
class SampleTracer {
 public:
  explicit SampleTracer(std::shared_ptr<const WorldGeometry> world);
  const WorldGeometry* world() const { return world_.get(); }
  // The closest hit of the primary ray through window position (px, py); kBackgroundId
  // for a miss (bary untouched).
  uint32_t trace(const rc::PrimaryRays& rays, float px, float py, IntersectTest test, Vec2* bary) const;

 private:
  std::shared_ptr<const WorldGeometry> world_;
  rc::Bvh bvh_;
};

// The samples of one frame's pixels: the pattern, the camera's rays and the shading
// context (mip chains, Gouraud vertex light) set up once per frame, so each pixel costs
// its N rays and shadings only. camera: the effective camera (near/far overrides applied,
// as Slot::camera() returns). The tracer must outlive it.
class FrameSampler {
 public:
  FrameSampler(const SampleTracer& tracer, std::shared_ptr<const Scene> scene, const Camera& camera,
               const RenderSettings& settings);
  FrameSampler(const FrameSampler&) = delete;  // shade_ refers to its members
  FrameSampler& operator=(const FrameSampler&) = delete;
  // (x, y) must lie in the image.
  PixelSamples pixel(int x, int y) const;

 private:
  const SampleTracer& tracer_;
  std::shared_ptr<const Scene> scene_;
  Camera camera_;
  RenderSettings settings_;
  RenderSettings shade_settings_;  // as render_supersampled() shades: a pass's (see sample_view.cpp)
  std::vector<Vec2> offsets_;
  rc::PrimaryRays rays_;
  ShadeContext shade_;  // refers to the members above
};

// One pixel with a FrameSampler made for it (tests; the app keeps its sampler per frame).
PixelSamples trace_pixel_samples(const SampleTracer& tracer, const Scene& scene, const Camera& camera,
                                 const RenderSettings& settings, int x, int y);

}  // namespace rlab::ui
