// What LAB13's tests share: the implementation under test, the reference, a table that is
// the reference except for the functions under test, views built from an orientation, the
// ground truths (the pixel of a world direction in each view, an exact bilinear sample, the
// angle between two rays on one image row) and the classic mistakes, to name them.
#pragma once

#include "lab13.h"

#include "../framework/lab_test_support.h"

#include <rlab/warp/view.h>

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace rlab::labs::lab13 {

inline Table under_test() { return require_table(table(implementation_under_test())); }
inline Table reference() { return require_table(table("reference")); }

// The reference with the entries of one half of the lab taken from the implementation under
// test, so that a test of LAB13.k fails only for LAB13.k's (or its partner's) mistakes.
inline Table only_homography() {
  Table t = reference();
  t.warp_homography = under_test().warp_homography;
  return t;
}
inline Table only_warp() {  // LAB13.1 and LAB13.2: the warp
  Table t = reference();
  t.warp_homography = under_test().warp_homography;
  t.warp_pixel = under_test().warp_pixel;
  return t;
}
inline Table only_foveation() {  // LAB13.3 and LAB13.4: the rates
  Table t = reference();
  t.eccentricity_deg = under_test().eccentricity_deg;
  t.samples_for_eccentricity = under_test().samples_for_eccentricity;
  return t;
}

inline constexpr double kPi = 3.14159265358979323846;
inline double deg(double rad) { return rad * 180.0 / kPi; }
inline double rad(double deg) { return deg * kPi / 180.0; }

inline std::string text(double x) {
  char s[40];
  std::snprintf(s, sizeof s, "%.12g", x);
  return s;
}
using labs::text;  // the framework's for Vec3 (lab_test_support.h), beside the double above
inline std::string text(const WarpedPixel& p) { return p.hole ? std::string("a hole") : "the colour " + text(p.color); }

// A view of the given size and vertical field of view, at the origin, with `orientation`.
inline View make_view(int w, int h, float fov_deg, Quat orientation = Quat(1, 0, 0, 0)) {
  View v;
  v.camera.position = Vec3(0.0f);
  v.camera.orientation = orientation;
  v.camera.fov_y_degrees = fov_deg;
  v.camera.near_plane = 0.1f;
  v.camera.far_plane = 100.0f;
  v.width = w;
  v.height = h;
  return v;
}
inline Quat axis_angle(Vec3 axis, float degrees) { return glm::angleAxis(glm::radians(degrees), glm::normalize(axis)); }

// Where the world direction d lands in view v (pixels); false when it is behind v. The
// ground truth of a homography: the projection of one direction through each camera.
inline bool pixel_of_world(const View& v, DVec3 d, double& u, double& x_v) {
  return warp::pixel_of_direction(v, glm::transpose(warp::rotation(v.camera)) * d, u, x_v);
}

// The position m (x, y, 1) / third component, and whether that is positive.
struct Mapped {
  bool front = false;
  double u = 0, v = 0;
};
inline Mapped map_point(const DMat3& m, double x, double y) {
  const DVec3 p = m * DVec3(x, y, 1.0);
  return {p.z > 0.0, p.x / p.z, p.y / p.z};
}

// The classic wrong homographies, named for the failure message.
struct NamedMatrix {
  DMat3 m;
  const char* mistake;
};
inline DMat3 euler_homography(const View& a, const View& b) {
  // The relative rotation from differences of glm's Euler angles (pitch, yaw, roll).
  const glm::dquat qa(a.camera.orientation.w, a.camera.orientation.x, a.camera.orientation.y, a.camera.orientation.z);
  const glm::dquat qb(b.camera.orientation.w, b.camera.orientation.x, b.camera.orientation.y, b.camera.orientation.z);
  const DMat3 r = glm::mat3_cast(glm::dquat(glm::eulerAngles(qb) - glm::eulerAngles(qa)));
  return warp::intrinsics(a) * r * glm::inverse(warp::intrinsics(b));
}
inline std::vector<NamedMatrix> homography_mistakes(const View& a, const View& b) {
  using warp::intrinsics;
  using warp::rotation;
  const DMat3 ra = rotation(a.camera), rb = rotation(b.camera);
  return {
      {intrinsics(a) * glm::transpose(rb) * ra * glm::inverse(intrinsics(b)),
       "classic mistake: the rotation inverted (R_b^T R_a for R_a^T R_b): the image turns the wrong way, twice as far"},
      {intrinsics(b) * glm::transpose(rb) * ra * glm::inverse(intrinsics(a)),
       "classic mistake: the forward homography A -> B (K_b R_b^T R_a K_a^-1); the backward warp needs B -> A"},
      {intrinsics(b) * glm::transpose(ra) * rb * glm::inverse(intrinsics(b)),
       "classic mistake: K_b for the source too: the overscanned source is larger with a wider field of view, use "
       "each view's own K (the picture shifts by the margin)"},
      {intrinsics(a) * glm::transpose(ra) * rb * intrinsics(b),
       "classic mistake: K_b instead of K_b^-1 on the right"},
      {euler_homography(a, b),
       "classic mistake: Euler angles: the rotation from differences of yaw, pitch and roll is right only about one "
       "axis; use the matrices R_a^T R_b"},
  };
}
// The mistake whose matrix maps the probe pixels of b where `got` does ("" when none).
inline bool same_map(const DMat3& m, const DMat3& n, const View& b) {
  bool same = true;
  for (double fx : {0.1, 0.5, 0.9})
    for (double fy : {0.2, 0.8}) {
      const Mapped p = map_point(m, fx * b.width, fy * b.height), q = map_point(n, fx * b.width, fy * b.height);
      same = same && p.front == q.front && std::abs(p.u - q.u) < 1e-6 && std::abs(p.v - q.v) < 1e-6;
    }
  return same;
}
inline std::string homography_hint(const DMat3& got, const View& a, const View& b) {
  const DMat3 right = warp::intrinsics(a) * glm::transpose(warp::rotation(a.camera)) * warp::rotation(b.camera) *
                      glm::inverse(warp::intrinsics(b));
  for (const NamedMatrix& k : homography_mistakes(a, b))
    if (!same_map(k.m, right, b) && same_map(got, k.m, b)) return k.mistake;
  return "";
}

// A small test image whose channels vary differently along x and y (no two neighbours
// alike, so every interpolation mistake changes the colour).
inline ColorImage test_image(int w, int h) {
  ColorImage im(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      im.at(i, j) = Vec3(float(i + 1) / float(w + 1), float(j + 1) / float(h + 1), float((3 * i + 5 * j) % 7) / 7.0f);
  return im;
}

// The exact bilinear colour at (u, v) (pixel centres at i + 0.5; indices clamped), in double.
inline Vec3 bilinear_truth(const ColorImage& im, double u, double v) {
  const double cu = u - 0.5, cv = v - 0.5;
  const int i = int(std::floor(cu)), j = int(std::floor(cv));
  const double fx = cu - i, fy = cv - j;
  auto at = [&](int x, int y) {
    const Vec3 c = im.at(std::clamp(x, 0, im.width - 1), std::clamp(y, 0, im.height - 1));
    return glm::dvec3(c);
  };
  const glm::dvec3 c = (at(i, j) * (1 - fx) + at(i + 1, j) * fx) * (1 - fy) + (at(i, j + 1) * (1 - fx) + at(i + 1, j + 1) * fx) * fy;
  return Vec3(c);
}
inline bool inside(const ColorImage& im, double u, double v) {
  return u >= 0 && u <= im.width && v >= 0 && v <= im.height;
}
inline float max_diff(Vec3 a, Vec3 b) {
  const Vec3 d = glm::abs(a - b);
  return std::max(d.x, std::max(d.y, d.z));
}

// What a wrong warp_pixel looks like at (x, y) through m, for the failure message.
inline std::string warp_pixel_hint(const WarpedPixel& got, const ColorImage& im, const DMat3& m, int x, int y) {
  const DVec3 p = m * DVec3(x + 0.5, y + 0.5, 1.0);
  const DVec3 p0 = m * DVec3(double(x), double(y), 1.0);
  auto matches = [&](double u, double v) {
    return !got.hole && inside(im, u, v) && max_diff(got.color, bilinear_truth(im, u, v)) < 2e-4f;
  };
  if (!got.hole && !(p.z > 0))
    return "classic mistake: a point behind the source camera (p.z <= 0) taken for a sample: p / p.z lands in the "
           "image, but the ray points away from it";
  if (p0.z > 0 && matches(p0.x / p0.z, p0.y / p0.z))
    return "classic mistake: no half pixel: the destination pixel's centre is (x + 0.5, y + 0.5), not (x, y)";
  if (std::abs(p.z - 1.0) > 1e-9 && p.z > 0 &&
      (matches(p.x, p.y) || (got.hole && inside(im, p.x / p.z, p.y / p.z) && !inside(im, p.x, p.y))))
    return "classic mistake: p.x and p.y used without dividing by p.z: the homography is projective, not affine";
  if (p.z > 0) {
    const double u = p.x / p.z, v = p.y / p.z;
    if (!got.hole && inside(im, u, v) && u >= 0.5 && v >= 0.5 && matches(u + 0.5, v + 0.5))
      return "classic mistake: bilinear without the half-pixel offset: the weights are u - 0.5 - i, pixel centres "
             "at i + 0.5";
    if (!got.hole && inside(im, u, v)) {
      const int i = std::clamp(int(std::floor(u)), 0, im.width - 1), j = std::clamp(int(std::floor(v)), 0, im.height - 1);
      if (max_diff(got.color, im.at(i, j)) < 1e-6f && max_diff(got.color, bilinear_truth(im, u, v)) > 1e-3f)
        return "the nearest pixel, not the bilinear blend of the four around (u, v)";
    }
    if (got.hole && inside(im, u, v) && p0.z > 0 && !inside(im, p0.x / p0.z, p0.y / p0.z))
      return "classic mistake: no half pixel: the destination pixel's centre is (x + 0.5, y + 0.5), not (x, y)";
    if (got.hole && inside(im, u, v) && (u == 0 || v == 0 || u == im.width || v == im.height))
      return "classic mistake: the image's edges excluded: 0 <= u <= W and 0 <= v <= H are inside";
  }
  return "";
}

// The angle between the rays through (x1, y) and (x2, y) of one image row through the
// principal point (y = H / 2), exactly: atan2(|X1 - X2|, 1 + X1 X2) with X = (x - W/2) / f.
inline double row_angle_deg(const View& v, double x1, double x2) {
  const double f = 0.5 * v.height / std::tan(0.5 * rad(v.camera.fov_y_degrees));
  const double X1 = (x1 - 0.5 * v.width) / f, X2 = (x2 - 0.5 * v.width) / f;
  return deg(std::atan2(std::abs(X1 - X2), 1.0 + X1 * X2));
}

inline std::string eccentricity_hint(double got, const View& v, DVec2 g, int x, int y, double want) {
  if (std::isnan(got))
    return "classic mistake: acos of a dot product that rounds above 1 is NaN (at the gaze itself); use "
           "atan2(|d x g|, d . g)";
  const double f = 0.5 * v.height / std::tan(0.5 * rad(v.camera.fov_y_degrees));
  const double dist = std::hypot(x + 0.5 - g.x, y + 0.5 - g.y);
  const double tol = 1e-6 * std::max(want, 1e-12);
  if (std::abs(got - want) > tol &&
      (std::abs(got - deg(std::atan(dist / f))) < tol || std::abs(got - deg(dist / f)) < tol))
    return "classic mistake: the distance in pixels from the gaze point turned into an angle (atan(distance / f)): "
           "right only when the gaze is at the image centre; take the angle between the two rays";
  const double dist0 = std::hypot(x - g.x, y - g.y);
  if (std::abs(got - deg(std::atan(dist0 / f))) < 1e-6 * std::max(1.0, want) && dist0 != dist)
    return "classic mistake: no half pixel: pixel (x, y)'s ray goes through its centre (x + 0.5, y + 0.5)";
  if (want > 0 && std::abs(got - want * kPi / 180) < 1e-9) return "radians: the contract is degrees";
  if (want < 1e-3 && std::abs(got - want) > 1e-6 * want)
    return "classic mistake: acos(d . g) near 1 loses half the digits: tiny angles come out 0 or far off; use "
           "atan2(|d x g|, d . g)";
  return "";
}

inline std::string samples_hint(int got, double e, double fovea, double ring, int want) {
  if (got != 16 && got != 4 && got != 1)
    return "classic mistake: " + std::to_string(got) +
           " samples: a count with no sample pattern (only the 4 x 4 grid 16, the rotated grid 4 and the centre 1)";
  if ((e == fovea && want == 16 && got == 4) || (e == ring && want == 4 && got == 1))
    return "classic mistake: the boundary exclusive: a pixel exactly on a radius belongs to the region inside it "
           "(e <= fovea: 16, e <= ring: 4)";
  if ((want == 16 && got == 4) || (want == 4 && got == 16)) return "the fovea's and the ring's counts swapped";
  return "";
}

}  // namespace rlab::labs::lab13
