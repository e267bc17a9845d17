// LAB14 photospheres: write the four functions below. README.md explains the task, how to see
// your picture in the app and how to grade it.
//
// An equirectangular panorama is a W x H image with W = 2 H: longitude across, latitude down.
// Texture coordinates (u, v) run from (0, 0) at the top-left corner to (1, 1) at the
// bottom-right; the direction down -Z is the image centre (0.5, 0.5), +X is (0.75, 0.5), -X
// (0.25, 0.5), +Z the left and right border (the seam, u = 0 = 1), +Y the top row (v = 0), -Y
// the bottom row (v = 1). Texel (i, j) has its centre at ((i + 0.5) / W, (j + 0.5) / H);
// level.at(i, j) is its linear RGB colour (Vec3), row 0 at the top.
//
// Vec2 and Vec3 are glm vectors: .x .y .z, +, -, * (per component and by a float),
// glm::length. std::atan2, std::acos, std::sin, std::cos, std::floor, std::log2 are in
// <cmath>; wrap_index(i, n, Wrap::repeat or Wrap::clamp) maps any integer index into 0 .. n - 1
// (core/rlab/texture/texture.h). Compute the angles in double (as core does) and convert the
// result to float: your picture then equals the reference's bit for bit.
#include "lab14.h"

#include <rlab/texture/texture.h>

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab14 {
namespace {

// LAB14.1 direction_to_equirect: the (u, v) where the panorama stores what is seen along d.
// d has ANY length > 0 (a pixel's ray is not unit length).
//   u = 0.5 + atan2(d.x, -d.z) / (2 pi)     in [0, 1): atan2 returns +pi along +Z (x = +0),
//                                           which gives 1: the seam is u = 0, so wrap 1 to 0
//   v = acos(d.y / |d|) / pi                in [0, 1]: clamp d.y / |d| to [-1, 1] first (rounding)
// Mind the minus in -d.z (the centre looks down -Z) and the + 0.5 (atan2 alone is in -pi .. pi).
Vec2 direction_to_equirect(Vec3 d) {
  // TODO(LAB14.1)
  (void)d;
  return Vec2(0.0f);  // the top-left corner for every direction: the skeleton's view is black
}

// LAB14.2 equirect_to_direction: the unit direction of (u, v), the inverse of LAB14.1:
//   phi = 2 pi (u - 0.5)            (the longitude; any u: sin and cos repeat, so u wraps)
//   theta = pi clamp(v, 0, 1)       (the angle from +Y; clamp: v past a pole stays at the pole)
//   d = (sin theta sin phi, cos theta, -sin theta cos phi)
// The capture casts one ray per texel centre along this direction.
Vec3 equirect_to_direction(Vec2 uv) {
  // TODO(LAB14.2)
  (void)uv;
  return Vec3(0.0f, 0.0f, -1.0f);  // straight ahead for every (u, v)
}

// LAB14.3 sample_bilinear: the colour at uv in one level (W = level.width, H = level.height),
// blended from the four texel centres around it. In units where the centres are the integers:
//   x = u W - 0.5, y = v H - 0.5 (the half texel!), i0 = floor(x), j0 = floor(y),
//   a = x - i0, b = y - j0, i1 = i0 + 1, j1 = j0 + 1;
//   columns i0, i1 with Wrap::repeat: left of the first centre is the LAST column, across the
//   seam (clamping draws a line at the back, +Z);
//   rows j0, j1 with Wrap::clamp: above the top row is the pole, not the bottom row;
//   top = T(i0, j0) (1 - a) + T(i1, j0) a, bottom = T(i0, j1) (1 - a) + T(i1, j1) a,
//   result = top (1 - b) + bottom b.
// The texels are linear light, so this averages light (no sRGB decoding here).
Vec3 sample_bilinear(const ColorImage& level, Vec2 uv) {
  // TODO(LAB14.3)
  (void)level;
  (void)uv;
  return Vec3(0.0f);  // black
}

// LAB14.4 mip_lambda: the mip level for a pixel that sees `pixel_angle` radians of a panorama
// `height` texels high. A texel of level 0 spans pi / height radians (height rows over 180
// degrees), each next level twice that: lambda = log2(pixel_angle / (pi / height)).
// One texel per pixel gives 0; four texels per pixel 2; below 0 the view magnifies.
float mip_lambda(float pixel_angle, int height) {
  // TODO(LAB14.4)
  (void)pixel_angle;
  (void)height;
  return 0.0f;  // level 0 everywhere
}

Table make() { return Table{direction_to_equirect, equirect_to_direction, sample_bilinear, mip_lambda}; }

}  // namespace
}  // namespace rlab::labs::lab14

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab14::Table, "student", "", rlab::labs::lab14::make);
