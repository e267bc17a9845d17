// What LAB02's tests share: the implementation under test, small analytic triangles and rays,
// the double-precision ground truth of Moller-Trumbore's equations, the shadow-acne count, and
// the image comparison against the reference.
#pragma once

#include "lab02.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace rlab::labs::lab02 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

// A triangle facing +z (counter-clockwise seen from the origin) at z = -distance. Its point
// (x, y, -distance) has barycentrics b2 = (y + 1) / 2, b1 = (x + 1 - b2) / 2:
// (x, y) = (-1, -1) + b1 (2, 0) + b2 (1, 2). So (0, 0) has (b1, b2) = (0.25, 0.5).
inline rc::TrianglePoints facing_triangle(float distance) {
  return {Vec3(-1.0f, -1.0f, -distance), Vec3(1.0f, -1.0f, -distance), Vec3(0.0f, 1.0f, -distance)};
}

// The ray from the origin through (x, y, -z) (direction not normalised: t = 1 there).
inline rc::Ray ray_to(float x, float y, float z) {
  rc::Ray ray;
  ray.origin = Vec3(0.0f);
  ray.direction = Vec3(x, y, -z);
  ray.tmin = 0.0f;
  ray.tmax = 100.0f;
  return ray;
}

inline rc::Ray ray_down_z() {
  rc::Ray ray = ray_to(0.0f, 0.0f, 1.0f);
  return ray;
}

struct Result {
  bool hit = false;
  float t = 0.0f, b1 = 0.0f, b2 = 0.0f;
};

// Calls `intersect` with outputs preset to a marker, so "wrote nothing" is visible too.
inline Result call(lab::IntersectFunction intersect, const rc::Ray& ray, const rc::TrianglePoints& tri, float tmax) {
  Result r;
  r.t = r.b1 = r.b2 = -12345.0f;
  r.hit = intersect(ray, tri, tmax, r.t, r.b1, r.b2);
  return r;
}

inline std::string ray_text(const rc::Ray& r) {
  char range[64];
  std::snprintf(range, sizeof range, ", tmin = %.7g, tmax = %.7g", double(r.tmin), double(r.tmax));
  return "ray from " + text(r.origin) + " along " + text(r.direction) + range;
}

inline std::string tri_text(const rc::TrianglePoints& t) {
  return "triangle " + text(t.p0) + " " + text(t.p1) + " " + text(t.p2);
}

inline std::string result_text(const Result& r) {
  if (!r.hit) return "false (a miss)";
  char text[128];
  std::snprintf(text, sizeof text, "true with t = %.7g, b1 = %.7g, b2 = %.7g", double(r.t), double(r.b1), double(r.b2));
  return text;
}

// Moller-Trumbore's equations o + t d = p0 + b1 e1 + b2 e2 solved in double (Cramer's rule):
// the ground truth of a (ray, triangle) pair, with no in-triangle decision made yet.
struct Exact {
  bool degenerate = true;  // det == 0: parallel ray or degenerate triangle
  double t = 0, b1 = 0, b2 = 0, det = 0;
};

inline Exact solve_exact(const rc::Ray& ray, const rc::TrianglePoints& tri) {
  using D3 = glm::dvec3;
  const D3 o(ray.origin), d(ray.direction), p0(tri.p0), e1 = D3(tri.p1) - p0, e2 = D3(tri.p2) - p0;
  const D3 pvec = glm::cross(d, e2);
  Exact x;
  x.det = glm::dot(e1, pvec);
  if (x.det == 0.0) return x;
  x.degenerate = false;
  const D3 tvec = o - p0, qvec = glm::cross(tvec, e1);
  x.b1 = glm::dot(tvec, pvec) / x.det;
  x.b2 = glm::dot(d, qvec) / x.det;
  x.t = glm::dot(e2, qvec) / x.det;
  return x;
}

// Shadow acne: shadow rays from points of `tris` toward random lights on the lit side, with
// the origin from `shadow_origin` and the reference's intersection test; nothing but the
// point's own triangle is tested, so every hit is the surface shadowing itself.
struct Acne {
  int rays = 0, self_hits = 0, too_far = 0, wrong_side = 0;
  Vec3 first_p{0.0f}, first_origin{0.0f}, first_n{0.0f};
  std::string first;
};

// With `near_centroid` > 0 the points are the centroid's neighbours (barycentrics
// 1/3 +- near_centroid), else anywhere on the triangle.
inline Acne count_acne(lab::ShadowOriginFunction shadow_origin, const std::vector<rc::TrianglePoints>& tris, int points,
                       uint32_t seed, float near_centroid = 0.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f), s(-1.0f, 1.0f);
  Acne acne;
  for (const rc::TrianglePoints& tri : tris) {
    Vec3 n = glm::normalize(glm::cross(tri.p1 - tri.p0, tri.p2 - tri.p0));
    for (int i = 0; i < points; ++i) {
      // A point of the triangle as the ray caster computes it (a few ulps off the plane).
      float b1 = u(rng), b2 = u(rng);
      if (b1 + b2 > 1.0f) b1 = 1.0f - b1, b2 = 1.0f - b2;
      if (near_centroid > 0.0f) b1 = 1.0f / 3.0f + near_centroid * s(rng), b2 = 1.0f / 3.0f + near_centroid * s(rng);
      const Vec3 p = (1.0f - b1 - b2) * tri.p0 + b1 * tri.p1 + b2 * tri.p2;
      const Vec3 nn = (i & 1) ? -n : n;  // both sides of the surface
      const Vec3 o = shadow_origin(p, nn);
      const float moved = glm::length(o - p), scale = std::max({1.0f, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
      acne.too_far += !(moved <= 1.01e-4f * scale);  // 1e-4, and 1% for the rounding of p + 1e-4 n
      acne.wrong_side += !(glm::dot(o - p, nn) > 0.0f);
      // Lights on the lit side, from straight up to grazing (dot(l, n) down to ~0.01).
      for (float up : {1.0f, 0.3f, 0.05f, 0.01f}) {
        Vec3 l = glm::normalize(Vec3(s(rng), s(rng), s(rng)));
        l = l - glm::dot(l, nn) * nn;
        if (!(glm::length(l) > 1e-3f)) continue;
        l = glm::normalize(glm::normalize(l) + up * nn);
        rc::Ray r;
        r.origin = o;
        r.direction = l;
        r.tmin = 0.0f;
        r.tmax = kInfinity;
        float t, c1, c2;
        ++acne.rays;
        if (lab::reference_intersect(r, tri, r.tmax, t, c1, c2) && !acne.self_hits++) {
          acne.first_p = p;
          acne.first_origin = o;
          acne.first_n = nn;
          acne.first = "shadow_origin(p = " + text(p) + ", n = " + text(nn) + ") returned " + text(o) +
                       "; the ray from there along " + text(l) + " hit its own triangle at t = " + text(t);
        }
      }
    }
  }
  return acne;
}

inline std::string acne_text(const Acne& a) {
  std::string s = std::to_string(a.self_hits) + " of " + std::to_string(a.rays) +
                  " shadow rays hit the triangle they start on";
  if (a.self_hits) s += " (first: " + a.first + ")";
  s += "; " + std::to_string(a.wrong_side) + " origins not on n's side, " + std::to_string(a.too_far) +
       " moved more than 1e-4 * max(1, max |p_i|)";
  return s;
}

// The classic mistake behind an acne count, if one explains it.
inline std::string acne_hint(const Acne& a) {
  if (a.self_hits && a.first_origin == a.first_p)
    return "classic mistake: no offset. The shadow ray starts on the surface point itself, which rounding puts below "
           "the surface about half the time, so the surface shadows itself: shadow acne.";
  if (a.self_hits && glm::dot(a.first_origin - a.first_p, a.first_n) <= 0.0f)
    return "classic mistake: the origin moves along -n (or not along n at all): it ends below the surface.";
  if (a.self_hits)
    return "classic mistake: an offset too small for the size of the coordinates. A float step is 2^-23 |p|: a fixed "
           "epsilon vanishes far from the origin, and a number of float steps vanishes near it.";
  if (a.too_far) return "classic mistake: the offset is too large: a blocker close to the surface no longer casts its shadow.";
  return "";
}

struct ImageComparison {
  int pixels = 0, different = 0;
  int first_x = -1, first_y = -1;
  uint32_t first_got = 0, first_expected = 0;
  Vec3 first_got_color{0.0f}, first_expected_color{0.0f};
};

// Renders the built-in `scene_name` with the lab's readable path (shadow rays on), with
// `table` and with the reference, and compares each pixel's triangle and colour (a lit
// pixel and a shadowed one differ by far more than `color_tolerance`).
inline ImageComparison compare_with_reference(const Table& table, const char* scene_name, int width, int height,
                                              float color_tolerance) {
  Expected<Scene> scene = make_builtin_scene(scene_name);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  const Camera camera = scene->camera.value_or(framing_camera(*scene));
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings = lab_settings(settings);
  Expected<lab::RaycastLab> mine = raycast_table(table), theirs = raycast_table(reference());
  REQUIRE((mine.ok() && theirs.ok()));
  Expected<Frame> got = lab::render_raycast_readable(*scene, camera, settings, *mine);
  Expected<Frame> want = lab::render_raycast_readable(*scene, camera, settings, *theirs);
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  ImageComparison c;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ++c.pixels;
      const Vec3 d = glm::abs(got->color.at(x, y) - want->color.at(x, y));
      if (got->ids.at(x, y) == want->ids.at(x, y) && std::max({d.x, d.y, d.z}) <= color_tolerance) continue;
      if (!c.different++) {
        c.first_x = x;
        c.first_y = y;
        c.first_got = got->ids.at(x, y);
        c.first_expected = want->ids.at(x, y);
        c.first_got_color = got->color.at(x, y);
        c.first_expected_color = want->color.at(x, y);
      }
    }
  return c;
}

inline std::string id_text(uint32_t id) { return id == kBackgroundId ? "background" : "triangle " + std::to_string(id); }

}  // namespace rlab::labs::lab02
