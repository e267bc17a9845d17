// LAB13 mutant 'affine_no_divide': p.x and p.y used without dividing by p.z: an affine map where the homography is projective
#include "../lab13.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab13 {
namespace {

// The bilinear sample at (u, v), pixel centres at i + 0.5, clamped (correct here).
Vec3 bilinear(const ColorImage& s, double u, double v) {
  const double cu = u - 0.5, cv = v - 0.5;
  const int i = int(std::floor(cu)), j = int(std::floor(cv));
  const float ax = float(cu - i), ay = float(cv - j);
  auto at = [&](int x, int y) { return s.at(std::clamp(x, 0, s.width - 1), std::clamp(y, 0, s.height - 1)); };
  return (at(i, j) * (1 - ax) + at(i + 1, j) * ax) * (1 - ay) + (at(i, j + 1) * (1 - ax) + at(i + 1, j + 1) * ax) * ay;
}

// The mistake: the third component checked but never divided by.
WarpedPixel warp_pixel(const ColorImage& source, const DMat3& back, int x, int y) {
  const DVec3 p = back * DVec3(double(x) + 0.5, double(y) + 0.5, 1.0);
  if (!(p.z > 0.0)) return {};
  const double u = p.x, v = p.y;
  if (!(u >= 0 && u <= source.width && v >= 0 && v <= source.height)) return {};
  return {false, bilinear(source, u, v)};
}

Table make() { return Table{nullptr, warp_pixel, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "mutant:affine_no_divide",
                        "p.x and p.y used without dividing by p.z: an affine map where the homography is projective", rlab::labs::lab13::make);
