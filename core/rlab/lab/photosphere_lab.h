// LAB14 photospheres: the lecture's last part, "Immersive Photos and Videos" to "Two Methods to
// Capture Photospheres": a photosphere (a 360-degree panorama) is mapped onto a sphere around
// the viewer, rendered (or photographed) once, and each frame only re-samples it as the view
// turns. Storage: the equirectangular projection (latitude and longitude on a 2:1 image; Greene
// 1986, "Environment mapping and other applications of world projections"), sampled as in the
// OpenGL 4.6 core specification sec. 8.14 (GL_LINEAR, the level of detail, trilinear mip maps;
// Williams 1983, "Pyramidal parametrics"). Written to be read, serial, with the lab's
// functions called through a table:
//
//   capture: for (each texel (i, j) of a 2H x H image)     pano::raycast_equirect (core, once,
//     d = the direction of its centre ((i + 0.5) / W, (j + 0.5) / H)      cached; its directions
//     texel = the ray cast from the eye along d                           are LAB14.2's)
//   view: for (each pixel (x, y))                          render_photosphere_readable
//     d, angle = pixel_ray(x, y)     the pinhole camera's ray and its angular footprint
//     (u, v) = direction_to_equirect(d)                    table.direction_to_equirect (LAB14.1)
//     lambda = log2(angle / (pi / H))                      table.mip_lambda            (LAB14.4)
//     colour = trilinear(levels floor(lambda), + 1, each  table.sample_bilinear       (LAB14.3)
//              bilinear with u wrapped and v clamped)
//
// Conventions (rlab/panorama/equirect.h): u = 0.5 + atan2(d.x, -d.z) / (2 pi) in [0, 1) (the
// centre looks down -Z, u grows toward +X, the seam u = 0 = 1 is +Z), v = acos(d.y / |d|) / pi
// (0 at +Y, 1 at -Y); texel (i, j) has its centre at ((i + 0.5) / W, (j + 0.5) / H); texels are
// linear RGB, so the filter averages light.
//
// Contract: with the reference table, render_photosphere_readable equals core's
// pano::render_photosphere_readable bit for bit (colour and ids; tests/test_lab_paths.cpp):
// the reference performs equirect.h's operations in their order (the same double-precision
// atan2 and acos, the same float blends), and the trilinear blend and the ids below are core's.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/image/image.h>
#include <rlab/panorama/equirect.h>
#include <rlab/scene/scene.h>

#include <memory>

namespace rlab::lab {

// LAB14.1 the (u, v) of a direction d of any length > 0: u = 0.5 + atan2(d.x, -d.z) / (2 pi),
// wrapped into [0, 1) (+Z, atan2 = pi, gives u = 0, not 1), v = acos(d.y / |d|) / pi in [0, 1].
using DirectionToEquirectFunction = Vec2 (*)(Vec3 d);
// LAB14.2 the unit direction of (u, v): phi = 2 pi (u - 0.5) (any u: sin and cos wrap it),
// theta = pi clamp(v, 0, 1), d = (sin theta sin phi, cos theta, -sin theta cos phi).
using EquirectToDirectionFunction = Vec3 (*)(Vec2 uv);
// LAB14.3 bilinear in one level of a W x H panorama: x = u W - 0.5, y = v H - 0.5,
// i0 = floor(x), j0 = floor(y), a = x - i0, b = y - j0; columns i0, i0 + 1 taken modulo W (u
// wraps across the seam), rows j0, j0 + 1 clamped to 0 .. H - 1 (v stops at the poles);
// top = T(i0, j0) (1 - a) + T(i1, j0) a, bottom likewise, result = top (1 - b) + bottom b.
using SampleEquirectBilinearFunction = Vec3 (*)(const ColorImage& level, Vec2 uv);
// LAB14.4 the mip level of a pixel seeing `pixel_angle` radians of a panorama `height` texels
// high: lambda = log2(pixel_angle / (pi / height)), pi / height being a texel's angle.
using PanoramaLambdaFunction = float (*)(float pixel_angle, int height);

struct PhotosphereLab {
  DirectionToEquirectFunction direction_to_equirect = nullptr;  // LAB14.1
  EquirectToDirectionFunction equirect_to_direction = nullptr;  // LAB14.2
  SampleEquirectBilinearFunction sample_bilinear = nullptr;     // LAB14.3
  PanoramaLambdaFunction mip_lambda = nullptr;                  // LAB14.4
};

// Trilinear with the table's bilinear (equirect.h sample_equirect): lambda <= 0 or NaN reads
// level 0, lambda >= the last level the last, otherwise levels floor(lambda) and + 1 blended
// by its fraction.
Vec3 sample_trilinear_with(const PhotosphereLab& table, const pano::Panorama& pano, Vec2 uv, float lambda);

// The view of `pano` through `camera` (its orientation and fov; its position is ignored: a
// panorama has no parallax), one lookup per pixel with the table's functions. Frame as core's
// render_photosphere_readable: colour, ids of the nearest texel (when the panorama has ids),
// the clear depth, times.
Expected<Frame> render_photosphere_readable(const pano::Panorama& pano, const Camera& camera,
                                            const RenderSettings& settings, const PhotosphereLab& table);

// The photosphere of `scene` seen from `eye`, ray cast by core (pano::raycast_equirect with
// `settings`' shading), `height` texels high, with its mip chain and ids. Kept: the last
// capture is returned again while the scene (its address and triangle count), the eye, the
// height and the shading settings stay the same, so turning the view does not re-capture.
Expected<std::shared_ptr<const pano::Panorama>> capture_photosphere(const Scene& scene, Vec3 eye, int height,
                                                                    const RenderSettings& settings);
inline constexpr int kLabPanoramaHeight = 512;  // 1024 x 512 texels, 0.35 degree each

// Where the lab captures a scene: the position of the camera it opens with (its own, or the
// framing camera). Fixed, so that the capture is made once per scene: moving the view's camera
// only turns the view, as the lecture's photosphere does (no parallax).
Vec3 photosphere_eye(const Scene& scene);

// The lab's view of a scene: capture_photosphere at photosphere_eye (kLabPanoramaHeight), then
// render_photosphere_readable with the table and the view's camera (its orientation and fov).
// extra: capture_ms (about 0 when the capture was kept), panorama_height, parallax (the view
// camera's distance from the capture point: what a panorama cannot show).
Expected<Frame> render_scene_photosphere(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                         const PhotosphereLab& table);

}  // namespace rlab::lab
