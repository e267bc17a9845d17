// Robustness of the ray casters. Watertightness (Woop, Benthin, Wald 2013): rays from
// inside a closed mesh aimed exactly at its vertices and at points of its edges must all
// hit it; the watertight test lets none through, Moller-Trumbore's leaks are counted (the
// failure mode the lab shows). Shadow acne (Wachter, Binder 2019): shadow rays from lit
// points of planes and spheres at the origin, 10^4 and 10^6 units away must never hit
// their own surface.
#include <rlab/base/render.h>
#include <rlab/raycast/raycast.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>
#include <rlab/shading/shading.h>
#include "test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <random>

using namespace rlab;
using namespace rlab::rc;

namespace {

struct Leaks {
  size_t rays = 0, watertight = 0, moller = 0;
};

// Rays from `origins` to every vertex and to `edge_points` points on every edge.
Leaks count_leaks(const std::vector<TrianglePoints>& tris, const std::vector<Vec3>& origins, int edge_points,
                  size_t min_rays) {
  std::vector<Vec3> targets;
  for (const TrianglePoints& t : tris) {
    const Vec3 v[3] = {t.p0, t.p1, t.p2};
    for (int k = 0; k < 3; ++k) {
      targets.push_back(v[k]);
      for (int j = 1; j <= edge_points; ++j)
        targets.push_back(glm::mix(v[k], v[(k + 1) % 3], float(j) / float(edge_points + 1)));
    }
  }
  const Bvh bvh = build_bvh(tris);
  Leaks leaks;
  size_t passes = std::max<size_t>(1, (min_rays + targets.size() * origins.size() - 1) / (targets.size() * origins.size()));
  size_t rays = 0, wt = 0, mt = 0;
  for (size_t pass = 0; pass < passes; ++pass) {
    for (size_t o = 0; o < origins.size(); ++o) {
      // Each pass nudges the origin by a few ulps so the rays are new ones.
      Vec3 origin = origins[o] + Vec3(float(pass) * 1e-6f, float(pass) * -7e-7f, float(pass) * 3e-7f);
#pragma omp parallel for reduction(+ : rays, wt, mt) schedule(static)
      for (int64_t i = 0; i < int64_t(targets.size()); ++i) {
        Ray r;
        r.origin = origin;
        r.direction = targets[size_t(i)] - origin;
        const RayData rd = make_ray_data(r);
        RayStats s;
        rays++;
        wt += !bvh_closest<IntersectTest::watertight>(bvh, rd, s).valid();
        mt += !bvh_closest<IntersectTest::moller>(bvh, rd, s).valid();
      }
    }
  }
  leaks.rays = rays;
  leaks.watertight = wt;
  leaks.moller = mt;
  return leaks;
}

std::vector<TrianglePoints> mesh_triangles(const Mesh& m) {
  std::vector<TrianglePoints> t;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3)
    t.push_back({Vec3(m.model * Vec4(m.positions[m.indices[i]], 1)), Vec3(m.model * Vec4(m.positions[m.indices[i + 1]], 1)),
                 Vec3(m.model * Vec4(m.positions[m.indices[i + 2]], 1))});
  return t;
}

}  // namespace

TEST_CASE("raycast: watertight lets no ray through a closed sphere; Moller-Trumbore leaks") {
  Mesh sphere = make_uv_sphere(1.0f, 96, 48);
  sphere.model = glm::translate(Mat4(1.0f), Vec3(0.3f, -0.2f, 0.1f));
  const auto tris = mesh_triangles(sphere);
  const std::vector<Vec3> origins = {{0.3f, -0.2f, 0.1f}, {0.0f, 0.1f, 0.3f}, {0.7f, -0.5f, -0.2f}};
  Leaks l = count_leaks(tris, origins, 2, 1000000);
  MESSAGE("sphere (" << tris.size() << " triangles): " << l.rays << " rays at vertices and edges, watertight leaks "
                     << l.watertight << ", Moller-Trumbore leaks " << l.moller);
  CHECK(l.rays >= 1000000);
  CHECK(l.watertight == 0);
  CHECK(l.moller > 0);  // the failure mode exists (if this ever fails, the lab loses its demo)
}

TEST_CASE("raycast: watertight lets no ray through spot.obj") {
  auto scene = load_scene_file(test::asset_model("spot.obj"));
  REQUIRE(scene.ok());
  const auto tris = triangle_points(flatten(*scene));
  Vec3 c(0.0f);
  for (const auto& t : tris) c += (t.p0 + t.p1 + t.p2) / 3.0f;
  c /= float(tris.size());
  Leaks l = count_leaks(tris, {c, c + Vec3(0.02f, 0.01f, -0.015f)}, 1, 1000000);
  MESSAGE("spot.obj (" << tris.size() << " triangles): " << l.rays << " rays from inside, watertight leaks "
                       << l.watertight << ", Moller-Trumbore leaks " << l.moller);
  CHECK(l.rays >= 1000000);
  CHECK(l.watertight == 0);
}

namespace {

struct Acne {
  size_t shadow_rays = 0, self_hits = 0, self_hits_without_offset = 0;
};

// Shadow rays from points of `tris` seen from `eye` toward directional and point lights
// on the lit side; nothing else is in the scene, so any hit is the surface hitting itself.
Acne count_acne(const std::vector<TrianglePoints>& tris, Vec3 eye, Vec3 target, float spread, uint32_t seed) {
  const Bvh bvh = build_bvh(tris);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Acne acne;
  for (int i = 0; i < 40000; ++i) {
    Ray primary;
    primary.origin = eye;
    primary.direction = target + spread * Vec3(u(rng), u(rng), u(rng)) - eye;
    RayStats s;
    Hit h = bvh_closest<IntersectTest::watertight>(bvh, make_ray_data(primary), s);
    if (!h.valid()) continue;
    const TrianglePoints& t = tris[h.triangle];
    Vec3 p = (1.0f - h.b1 - h.b2) * t.p0 + h.b1 * t.p1 + h.b2 * t.p2;
    Vec3 ng = glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
    if (glm::dot(ng, eye - t.p0) < 0.0f) ng = -ng;
    // A directional light and a point light, both at random on the lit side (some grazing).
    Vec3 l = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
    if (glm::dot(l, ng) <= 0.0f) l = l - 2.0f * glm::dot(l, ng) * ng;
    if (!(glm::dot(l, ng) > 0.0f)) continue;
    Vec3 light_pos = p + l * (spread * 4.0f);
    for (int k = 0; k < 2; ++k) {
      for (int with_offset = 0; with_offset < 2; ++with_offset) {
        Ray r;
        r.origin = with_offset ? offset_ray_origin(p, ng) : p;
        r.direction = k == 0 ? l : light_pos - r.origin;
        r.tmin = 0.0f;
        r.tmax = k == 0 ? kInfinity : 1.0f;
        bool hit = bvh_any<IntersectTest::watertight>(bvh, make_ray_data(r), s);
        if (with_offset) {
          acne.shadow_rays++;
          acne.self_hits += hit;
        } else {
          acne.self_hits_without_offset += hit;
        }
      }
    }
  }
  return acne;
}

}  // namespace

TEST_CASE("raycast: no shadow acne on planes and spheres near the origin, at 1e4 and at 1e6") {
  for (float distance : {0.0f, 1e4f, 1e6f}) {
    const Vec3 centre = distance == 0.0f ? Vec3(0.0f) : glm::normalize(Vec3(1, 0.6f, -0.8f)) * distance;
    const float size = std::max(1.0f, distance * 1e-3f);  // big enough to stay convex after rounding
    // Plane (tilted, so it is not axis-aligned) and sphere.
    Mesh plane = make_plane({4 * size, 4 * size}, {1, 1}, 8);
    plane.model = glm::translate(Mat4(1.0f), centre) * glm::rotate(Mat4(1.0f), 0.3f, Vec3(1, 0, 0.4f));
    Mesh sphere = make_uv_sphere(size, 48, 24);
    sphere.model = glm::translate(Mat4(1.0f), centre);
    const Vec3 eye = centre + Vec3(0.5f, 3.0f, 2.5f) * size;
    for (const Mesh* m : {&plane, &sphere}) {
      Acne a = count_acne(mesh_triangles(*m), eye, centre, size * (m == &plane ? 1.5f : 0.9f), 42u);
      MESSAGE(std::string(m == &plane ? "plane" : "sphere") << " at " << distance << ": " << a.shadow_rays
                                                 << " shadow rays, self-shadowed " << a.self_hits
                                                 << " (without the offset: " << a.self_hits_without_offset << ")");
      CHECK(a.shadow_rays > 20000);
      CHECK(a.self_hits == 0);
      // The offset is what prevents it: without it, acne exists (measured: about half of
      // the shadow rays hit their own surface).
      CHECK(a.self_hits_without_offset * 10 > a.shadow_rays);
    }
  }
}

TEST_CASE("raycast: shadow rays darken exactly the occluded pixels") {
  // A small quad floating over a floor, a directional light straight down: the floor under
  // the quad is in shadow (ambient only), the rest is lit as without shadows.
  Scene s;
  s.materials.push_back(Material{});
  s.meshes.push_back(make_plane({6, 6}, {1, 1}, 2));
  Mesh blocker = make_quad({-0.5f, 1, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 1, -0.5f}, {-0.5f, 1, -0.5f});
  s.meshes.push_back(blocker);
  Light l;
  l.type = LightType::directional;
  l.direction = {0, -1, 0};
  l.intensity = Vec3(0.8f);
  s.lights.push_back(l);
  Camera cam = look_at({0, 6, 0.01f}, {0, 0, 0}, {0, 0, -1}, 60.0f, 0.1f, 50.0f);
  RenderSettings st;
  st.width = 64;
  st.height = 64;
  st.algorithm = "raycast-bvh";
  auto lit = render(s, cam, st);
  st.shadows = true;
  auto shadowed = render(s, cam, st);
  REQUIRE((lit.ok() && shadowed.ok()));
  size_t dark = 0, same = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (shadowed->color.at(x, y) == lit->color.at(x, y)) same++;
      else dark++;
    }
  // Seen from straight above, the blocker covers its own shadow: nothing visible is shadowed.
  CHECK(dark == 0);
  // Tilt the light: a shadow appears next to the blocker, on the floor only.
  s.lights[0].direction = glm::normalize(Vec3(1, -1, 0));
  st.shadows = false;
  lit = render(s, cam, st);
  st.shadows = true;
  shadowed = render(s, cam, st);
  REQUIRE((lit.ok() && shadowed.ok()));
  dark = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (shadowed->color.at(x, y) != lit->color.at(x, y)) {
        dark++;
        CHECK(shadowed->ids.at(x, y) < 8u);  // a floor triangle
        CHECK(shadowed->color.at(x, y).x == doctest::Approx(s.ambient.x));
      }
    }
  CHECK(dark > 20);
  CHECK(shadowed->extra.at("shadow_rays") > 0.0);

  // The analytic shadow: from a floor point (x, 0, z) toward the light, (-1, 1, 0) / sqrt 2,
  // the ray meets y = 1 at (x - 1, 1, z), so the floor is in shadow on x in [0.5, 1.5],
  // z in [-0.5, 0.5], except where the blocker itself hides it from the eye. Classify each
  // pixel by its primary ray against the two planes; pixels whose class changes within one
  // pixel of their centre (the border band) are not compared.
  const PrimaryRays rays = primary_rays(cam, 64, 64);
  auto in_shadow = [&](float px, float py) {
    const Ray r = primary_ray(rays, px, py);
    const glm::dvec3 o(r.origin), d(r.direction);
    if (!(d.y < 0.0)) return false;
    const glm::dvec3 on_blocker = o + d * ((1.0 - o.y) / d.y);
    if (std::abs(on_blocker.x) <= 0.5 && std::abs(on_blocker.z) <= 0.5) return false;  // the blocker
    const glm::dvec3 on_floor = o + d * (-o.y / d.y);
    if (std::abs(on_floor.x) > 3.0 || std::abs(on_floor.z) > 3.0) return false;  // background
    return std::abs(on_floor.x - 1.0) <= 0.5 && std::abs(on_floor.z) <= 0.5;
  };
  size_t expected_dark = 0, band = 0, wrong = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
      const bool centre = in_shadow(cx, cy);
      bool ambiguous = false;
      for (float dy : {-1.0f, 0.0f, 1.0f})
        for (float dx : {-1.0f, 0.0f, 1.0f}) ambiguous |= in_shadow(cx + dx, cy + dy) != centre;
      if (ambiguous) {
        band++;
        continue;
      }
      expected_dark += centre;
      const bool is_dark = shadowed->color.at(x, y) != lit->color.at(x, y);
      if (is_dark != centre) {
        wrong++;
        MESSAGE("pixel (" << x << ", " << y << "): " << (is_dark ? "dark" : "lit") << ", analytic "
                          << (centre ? "shadow" : "lit"));
      }
    }
  MESSAGE("analytic shadow: " << expected_dark << " px inside, " << band << " px in the border band");
  CHECK(expected_dark > 20);
  CHECK(band < 200);
  CHECK(wrong == 0);
}
