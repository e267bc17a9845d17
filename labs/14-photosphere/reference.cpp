// LAB14 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The same operations in the same order as core's equirect.h
// (double-precision atan2 and acos, float blends a (1 - t) + b t), so the lab's view equals
// core's render_photosphere_readable bit for bit.
#include "lab14.h"

#include <rlab/texture/texture.h>

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab14 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// LAB14.1 (contracts in student.cpp): atan2(x, -z) is 0 down -Z and +-pi toward +Z, so
// 0.5 + atan2 / (2 pi) puts -Z at the image centre and the seam at +Z. atan2 returns +pi for
// x = +0, which would make u = 1: the seam belongs to u = 0. v divides y by the length first,
// since d is any length (a pixel's ray is not unit), and clamps for rounding.
Vec2 direction_to_equirect(Vec3 d) {
  const double x = d.x, y = d.y, z = d.z;
  const double length = std::sqrt(x * x + y * y + z * z);
  double u = 0.5 + std::atan2(x, -z) / (2.0 * kPi);
  if (u >= 1.0) u -= 1.0;
  const double v = std::acos(std::clamp(y / length, -1.0, 1.0)) / kPi;
  return {float(u), float(v)};
}

// LAB14.2: the inverse. Any u is fine (sin and cos repeat every 2 pi); v is clamped, or a v
// past a pole would walk over it onto the other side of the sphere.
Vec3 equirect_to_direction(Vec2 uv) {
  const double phi = 2.0 * kPi * (double(uv.x) - 0.5);
  const double theta = kPi * std::clamp(double(uv.y), 0.0, 1.0);
  const double s = std::sin(theta);
  return {float(s * std::sin(phi)), float(std::cos(theta)), float(-s * std::cos(phi))};
}

// LAB14.3: texel centres at (i + 0.5) / W, so in centre units x = u W - 0.5 the column left
// of uv is floor(x). Columns wrap (the first and the last are neighbours across the seam),
// rows clamp (beyond the top row is the pole, not the bottom row).
Vec3 sample_bilinear(const ColorImage& level, Vec2 uv) {
  const float x = uv.x * float(level.width) - 0.5f, y = uv.y * float(level.height) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float a = x - x0, b = y - y0;
  const int i0 = wrap_index(int(x0), level.width, Wrap::repeat), i1 = wrap_index(int(x0) + 1, level.width, Wrap::repeat);
  const int j0 = wrap_index(int(y0), level.height, Wrap::clamp), j1 = wrap_index(int(y0) + 1, level.height, Wrap::clamp);
  const Vec3 top = level.at(i0, j0) * (1.0f - a) + level.at(i1, j0) * a;
  const Vec3 bottom = level.at(i0, j1) * (1.0f - a) + level.at(i1, j1) * a;
  return top * (1.0f - b) + bottom * b;
}

// LAB14.4: a texel of level 0 spans pi / H radians (H rows over 180 degrees); a pixel seeing
// 2^k texels reads level k.
float mip_lambda(float pixel_angle, int height) {
  const float texel_angle = height > 0 ? float(kPi / height) : 0.0f;
  return std::log2(pixel_angle / texel_angle);
}

Table make() { return Table{direction_to_equirect, equirect_to_direction, sample_bilinear, mip_lambda}; }

}  // namespace
}  // namespace rlab::labs::lab14

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab14::Table, "reference", "", rlab::labs::lab14::make);
