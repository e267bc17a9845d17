// LAB13 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The same operations in the same order as core's
// warp/rotation_warp.cpp and sampling/foveated.cpp, so the lab's path equals core's (to the
// tolerance warp_lab.h states).
#include "lab13.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab13 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// LAB13.1 (contracts in student.cpp): a destination pixel -> its camera-space ray (K_b^-1) ->
// the world (R_b) -> the source camera (R_a^T) -> the source pixel (K_a). Each view keeps
// its own K: the overscanned source is larger and wider than the destination.
DMat3 warp_homography(const View& a, const View& b) {
  return warp::intrinsics(a) * glm::transpose(warp::rotation(a.camera)) * warp::rotation(b.camera) *
         glm::inverse(warp::intrinsics(b));
}

// x - 0.5 split into the pixel index left of it and the fraction in [0, 1); within 1e-4
// pixel of a centre it reads that pixel exactly (as core does, so an identity warp returns
// the source bit for bit; not required of a student).
void split(double coordinate, int& i, double& frac) {
  double c = coordinate - 0.5;
  const double r = std::round(c);
  if (std::abs(c - r) < 1e-4) c = r;
  i = int(std::floor(c));
  frac = c - double(i);
}

// LAB13.2: the homogeneous position of the pixel centre, divided by its third component
// (a projective map, not an affine one) once that is known to be in front; then bilinear
// between the four pixel centres around it, clamped at the border.
WarpedPixel warp_pixel(const ColorImage& source, const DMat3& back, int x, int y) {
  const DVec3 p = back * DVec3(double(x) + 0.5, double(y) + 0.5, 1.0);
  if (!(p.z > 0.0)) return {};  // behind the source camera (or NaN)
  const double inv = 1.0 / p.z;
  const double u = p.x * inv, v = p.y * inv;
  const int wa = source.width, ha = source.height;
  if (!(u >= 0.0 && u <= double(wa) && v >= 0.0 && v <= double(ha))) return {};  // outside the overscan
  int i, j;
  double fx, fy;
  split(u, i, fx);
  split(v, j, fy);
  const int i0 = std::clamp(i, 0, wa - 1), i1 = std::clamp(i + 1, 0, wa - 1);
  const int j0 = std::clamp(j, 0, ha - 1), j1 = std::clamp(j + 1, 0, ha - 1);
  const float ax = float(fx), ay = float(fy);
  Vec3 c = source.at(i0, j0);
  if (ax != 0.0f) c = c * (1.0f - ax) + source.at(i1, j0) * ax;
  if (ay != 0.0f) {
    Vec3 c1 = source.at(i0, j1);
    if (ax != 0.0f) c1 = c1 * (1.0f - ax) + source.at(i1, j1) * ax;
    c = c * (1.0f - ay) + c1 * ay;
  }
  return {false, c};
}

// The camera-space ray through pixel position (px, py) of view (Z = -1).
DVec3 ray(const View& view, double px, double py) {
  const double f = 0.5 * double(view.height) / std::tan(0.5 * (double(view.camera.fov_y_degrees) * kPi / 180.0));
  return DVec3((px - 0.5 * double(view.width)) / f, -(py - 0.5 * double(view.height)) / f, -1.0);
}

// LAB13.3: the angle between two rays by atan2(|d x g|, d . g): exact for tiny angles, where
// acos of a dot product near 1 loses half the digits (and is NaN a hair above 1).
double eccentricity_deg(const View& view, DVec2 gaze_px, int x, int y) {
  const DVec3 d = ray(view, double(x) + 0.5, double(y) + 0.5);
  const DVec3 g = ray(view, gaze_px.x, gaze_px.y);
  return std::atan2(glm::length(glm::cross(d, g)), glm::dot(d, g)) * (180.0 / kPi);
}

// LAB13.4: the rates of the VRSS slide; each radius belongs to the region inside it.
int samples_for_eccentricity(double e_deg, double fovea_deg, double ring_deg) {
  if (e_deg <= fovea_deg) return 16;
  if (e_deg <= ring_deg) return 4;
  return 1;
}

Table make() { return Table{warp_homography, warp_pixel, eccentricity_deg, samples_for_eccentricity}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "reference", "", rlab::labs::lab13::make);
