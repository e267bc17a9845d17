// Foveated (variable-rate) supersampling: the lecture's slide "VRSS" (NVIDIA's Variable
// Rate Supersampling, 2020: supersampling only where the eye looks, the fovea, since acuity
// falls with eccentricity; Guenter et al. 2012, "Foveated 3D graphics"). Samples a pixel by
// the angle e between its ray and the gaze ray (the ray through the gaze point):
//   e <= fovea_degrees               16 samples, the 4 x 4 grid          footprint 1/4
//   fovea_degrees < e <= ring_degrees 4 samples, the rotated grid        footprint 1/2
//   e > ring_degrees                  1 sample, the pixel centre          footprint 1
// (the rotated grid's offsets are 4 of the 4 x 4 grid's: -3/8, -1/8, 1/8, 3/8).
// Rays through pixel centres: direction ((x + 0.5 - W/2) / f, -(y + 0.5 - H/2) / f, -1) in
// camera space, f = (H / 2) / tan(fov_y / 2); the gaze point (gx, gy) in pixels likewise.
//
// Through the supersampling driver's passes (sampling.h): one visibility pass (ids,
// barycentrics, depth; settings.shade false) per sample position, 16 grid positions and the
// centre, then only the samples each pixel's rate needs are shaded (ShadeContext, with the
// footprint of its rate), so the shading work follows the rate, as on a GPU, where VRSS
// rasterizes coverage at the full rate and shades per region. Each pixel is then bit for
// bit what --aa grid --samples 16, --aa rotated --samples 4 or --aa none gives there (the
// same samples, shaded by the same function, summed in the same order). A grid pass is read
// only in the fovea's (or, for the rotated grid's 4, the ring's) bounding box, which it carries
// as settings.only_pixels: the ray casters trace and the z-buffer rasterizes only there.
// Frame: ids, barycentrics and depth of the centre pass; maps["rate"] the samples of each
// pixel (16, 4, 1), maps["coverage"] as the driver's; extra["samples_shaded"] the shaded
// samples (16 n_fovea + 4 n_ring + n_outside, background samples included),
// extra["pixels_fovea"], ["pixels_ring"], ["pixels_outside"], extra["visibility_passes"] the passes
// rendered (17 with a fovea in view, 5 with only the ring, 1 with neither).
// Not with --shadows (the shadow rays belong to the ray caster's own shading).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/render.h>
#include <rlab/base/settings.h>

#include <functional>

namespace rlab {

// The samples a pixel gets at settings' gaze and radii (16, 4 or 1), for camera.
int foveated_rate(const Camera& camera, const RenderSettings& settings, int x, int y);

// The sampling driver's per-pass renderer (sampling.h declares the same alias).
using SampleRenderFunction = std::function<Expected<Frame>(const Scene&, const Camera&, const RenderSettings&)>;

// settings.aa == foveated (validate() has checked the rest); render_one as the driver's.
Expected<Frame> render_foveated(const SampleRenderFunction& render_one, const Scene& scene, const Camera& camera,
                                const RenderSettings& settings);

}  // namespace rlab
