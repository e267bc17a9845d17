// The photosphere view: a pinhole camera looking around inside an equirectangular panorama.
// Nothing is rendered but a lookup per pixel, which is why a photosphere is cheap to show:
// the world was rendered (or photographed) once, and each frame only re-samples it as the
// view direction changes (lecture, "Immersive Photos and Videos"). The camera's position is
// ignored: a panorama has no parallax (capture.h measures what that costs).
//
// Pixel (x, y) looks along d = forward + a right + b up with a = (2 (x + 0.5) / W - 1) tan(fov / 2)
// aspect, b = (1 - 2 (y + 0.5) / H) tan(fov / 2), the rasterizer's pixel centres. Its angular
// footprint is s / sqrt(1 + a^2 + b^2), s = 2 tan(fov / 2) / H (the larger of the pixel's
// radial and tangential extents on the unit sphere), which gives the mip level (equirect.h).
//
// Two versions: render_photosphere_readable calls equirect.h's functions per pixel, serial;
// render_photosphere (the app's and the CLI's) is the same lookup with a polynomial atan2
// (max error 1.7e-6 rad, 0.002 texels of an 8192-wide panorama; v = atan2(sqrt(x^2 + z^2), y)
// for the acos) over rows in parallel, a chunk of 64 pixels at a time: coordinates, levels and
// texel indices 8 or 16 pixels an instruction, the texel rows prefetched a chunk ahead, the
// two mip levels blended in one 256-bit register (photosphere.cpp). tests/test_panorama.cpp
// holds the two within 1e-3 in linear RGB per channel (measured: below 6e-4 on a panorama of
// random texels, at the seam and the poles too).
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/panorama/equirect.h>

namespace rlab::pano {

// Frame::color holds the view; depth is the clear value everywhere (a panorama has no depth
// here); ids are the panorama's ids at the nearest texel when it has them (a captured one),
// else the background. render_photosphere leaves bary empty (0 x 0: no triangles to
// interpolate); the readable version fills it with zeros. times.total_ms (and shade_ms) and extra["resample_ms"] hold the
// lookup's time.
Expected<Frame> render_photosphere(const Panorama& pano, const Camera& camera, const RenderSettings& settings);
Expected<Frame> render_photosphere_readable(const Panorama& pano, const Camera& camera, const RenderSettings& settings);

// The direction and angular footprint of pixel (x, y) (for tests and the readable version).
struct PixelRay {
  Vec3 direction;  // not unit length
  float angle;     // radians
};
struct ViewRays {
  Vec3 forward, right, up;
  float tan_half, aspect, step;
  int width, height;
};
ViewRays view_rays(const Camera& camera, int width, int height);
PixelRay pixel_ray(const ViewRays& rays, int x, int y);

}  // namespace rlab::pano
