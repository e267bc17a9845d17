// Capturing a photosphere from a scene, the two ways of the lecture's slide "Two Methods to
// Capture Photospheres": one camera turned to N directions over time, or a rig of K cameras
// at once. Either way the views are ordinary perspective renders (any algorithm), stitched
// into one equirectangular image with feathered blending where they overlap (Szeliski 2006,
// "Image Alignment and Stitching", sec. 6.2: weights falling linearly to 0 at each image's
// border). The views share one centre of projection, so they agree wherever they overlap;
// what remains is resampling error and the seams the blending hides.
//
// Ground truth: raycast_equirect, the ray caster with a spherical camera, one ray per
// equirectangular texel centre (equirect.h's direction), shaded by the shared pass.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/settings.h>
#include <rlab/image/image.h>
#include <rlab/scene/scene.h>

#include <string>
#include <vector>

namespace rlab::pano {

// A panorama rendered or stitched from a scene, equirectangular (width = 2 height).
struct ScenePanorama {
  ColorImage color;      // linear RGB
  DepthImage distance;   // distance from the eye to the surface seen (infinity: background); ray cast only
  IdImage ids;           // triangle ids (kBackgroundId: background); ray cast only
  DepthImage coverage;   // stitched only: the number of views that saw each texel (0: a hole)
  double ms = 0;         // time to render (all views) and stitch
  int views = 0;
};

// The scene seen from `eye` in every direction, one ray per texel centre (BVH, watertight test,
// no shadows); settings give the shading (algorithm, size and anti-aliasing are ignored).
Expected<ScenePanorama> raycast_equirect(const Scene& scene, Vec3 eye, int height, const RenderSettings& settings);

// The cameras of a capture, all at `eye`, square images:
//   "cube"  six views along +-X, +-Y, +-Z, each fov_degrees wide (90 covers the sphere exactly;
//           more overlaps the neighbours)
//   "ring"  `views` views turned about the vertical axis (yaw 360 k / views) at pitch 0, plus
//           one straight up and one straight down, each fov_degrees wide
// An error for fov outside (0, 179), fewer than 3 ring views, a cube narrower than 90 degrees
// or a ring of 90 degrees or less (it leaves holes).
// radius > 0 is a real rig: each camera sits `radius` out from `eye` along its own view
// direction, as the lenses of a rig sit on a sphere around its centre; the views then see
// nearby objects from different points and disagree in their overlaps (parallax between the
// cameras), which the blending spreads over the overlap. radius 0: one centre of
// projection (a single camera turned about its nodal point).
Expected<std::vector<Camera>> capture_cameras(const std::string& rig, int views, float fov_degrees, Vec3 eye,
                                              float radius = 0.0f);

// Renders each camera with settings.algorithm at view_size x view_size, then stitches.
Expected<ScenePanorama> capture_equirect(const Scene& scene, const std::vector<Camera>& cameras, int view_size,
                                         int height, const RenderSettings& settings);

// The stitching alone: for each texel centre's direction, every view whose image contains it
// contributes its bilinear colour with weight w = min(1 - |a|, 1 - |b|) (a, b its position in
// the image in [-1, 1]); the texel is the weighted mean. Texels no view sees are 0 and have
// coverage 0.
ScenePanorama stitch_views(const std::vector<Camera>& cameras, const std::vector<ColorImage>& views, int height);

// Root mean square difference in linear RGB (clamped to [0, 1]) over texels, weighted by the
// solid angle each covers (sin theta), so the stretched poles do not dominate.
double panorama_rmse(const ColorImage& a, const ColorImage& b);

}  // namespace rlab::pano
