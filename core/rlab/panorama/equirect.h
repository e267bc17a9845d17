// Equirectangular panoramas (lecture, "Immersive Photos and Videos": a photosphere is mapped
// onto a sphere around the user, rendered once, and only re-sampled as the view turns).
//
// Convention (docs/panoramas.md), for a direction d (any length > 0):
//   u = 0.5 + atan2(d.x, -d.z) / (2 pi)     the image centre u = 0.5 looks down -Z, u grows toward +X
//   v = acos(d.y / |d|) / pi                 v = 0 is +Y (the top row), v = 1 is -Y
// and back: phi = 2 pi (u - 0.5), theta = pi v, d = (sin theta sin phi, cos theta, -sin theta cos phi).
// Texel (i, j) of a W x H image has its centre at ((i + 0.5) / W, (j + 0.5) / H); u wraps
// (the seam at u = 0 / 1 is the direction +Z), v clamps (the poles). An equirectangular image
// is exactly 2:1 (W = 2 H), so a texel spans pi / H radians in both u and v at the equator.
//
// Filtering happens in linear light (texels are linear RGB, as every ColorImage): bilinear
// within a level, and trilinear between the levels of a box-filtered mip chain
// (texture.h build_mip_chain) where the view minifies. The level of detail is isotropic:
// lambda = log2(pixel angle / texel angle), the texel angle being pi / H. Near the poles a
// texel covers less than pi / H horizontally (by sin theta), so this under-filters along u
// there instead of blurring the pole to the coarsest level as a uv-derivative rule
// (OpenGL's) would.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/math.h>
#include <rlab/image/image.h>

#include <vector>

namespace rlab::pano {

// (u, v) of direction d (|d| > 0, finite); u in [0, 1), v in [0, 1].
Vec2 direction_to_equirect(Vec3 d);
// The unit direction of (u, v); u outside [0, 1) wraps, v is clamped to [0, 1].
Vec3 equirect_to_direction(Vec2 uv);

// An equirectangular panorama: level 0 and its mip chain, linear RGB.
struct Panorama {
  std::vector<ColorImage> levels;  // levels[0] is W x H with W = 2 H
  IdImage ids;  // optional (captured panoramas), W x H: the triangle seen through each texel
  // The levels again as RGBA floats (alpha 0), 16 bytes a texel, so that the fast lookup
  // (photosphere.cpp) reads a texel with one SSE load; built by make_panorama. Empty: the
  // lookup reads `levels`.
  std::vector<std::vector<float>> packed;
  int width() const { return levels.empty() ? 0 : levels[0].width; }
  int height() const { return levels.empty() ? 0 : levels[0].height; }
  // Radians per texel of level 0 (pi / H).
  float texel_angle() const;
};

// Checks the 2:1 shape (and at least 2 x 1), then builds the mip chain. `name` (a file) is
// named in the error.
Expected<Panorama> make_panorama(ColorImage level0, const std::string& name = "panorama");

// The texel of a width x height image that contains uv: (floor(u W), floor(v H)), the column
// wrapped and the row clamped (for per-texel data such as ids and distances: no filtering).
struct TexelIndex {
  int i, j;
};
TexelIndex texel_containing(Vec2 uv, int width, int height);

// Bilinear between the four texel centres around uv, u wrapping and v clamped.
Vec3 sample_equirect_bilinear(const ColorImage& level, Vec2 uv);
// Trilinear: bilinear in levels floor(lambda) and floor(lambda) + 1, blended by the fraction
// (lambda <= 0: level 0 alone, magnification; beyond the last level: the last).
Vec3 sample_equirect(const Panorama& pano, Vec2 uv, float lambda);
// The panorama seen along direction d, with a footprint of `pixel_angle` radians.
Vec3 sample_direction(const Panorama& pano, Vec3 d, float pixel_angle);

}  // namespace rlab::pano
