// BVH, 4-wide BVH and kd-tree against brute force (ground truth: the lecture's loop over every
// triangle): exactly the same closest hit (triangle and t, bit for bit) on a million
// random rays, including rays through vertices and along edges; degenerate input builds
// and traverses without infinite loops or NaN boxes.
#include <rlab/raycast/raycast.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>
#include "test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <random>

using namespace rlab;
using namespace rlab::rc;

namespace {

void append(std::vector<TrianglePoints>& out, const Mesh& m, const Mat4& model) {
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = Vec3(model * Vec4(m.positions[m.indices[i + size_t(k)]], 1.0f));
    out.push_back({p[0], p[1], p[2]});
  }
}

// A few hundred triangles: spheres, boxes, an axis-aligned plane, overlapping copies.
std::vector<TrianglePoints> test_triangles() {
  std::vector<TrianglePoints> t;
  append(t, make_uv_sphere(1.0f, 16, 8), Mat4(1.0f));
  append(t, make_uv_sphere(0.6f, 12, 6), glm::translate(Mat4(1.0f), Vec3(1.2f, 0.3f, -0.4f)));
  append(t, make_box({1, 2, 0.5f}), glm::rotate(glm::translate(Mat4(1.0f), Vec3(-1.5f, 0, 0.5f)), 0.7f, Vec3(0, 1, 0)));
  append(t, make_box({1, 1, 1}), glm::translate(Mat4(1.0f), Vec3(0, -1.5f, 0)));  // axis-aligned
  append(t, make_plane({6, 6}, {1, 1}, 6), glm::translate(Mat4(1.0f), Vec3(0, -2.0f, 0)));
  append(t, make_box({1, 1, 1}), glm::translate(Mat4(1.0f), Vec3(0, -1.5f, 0)));  // coincident copy
  return t;
}

struct Mismatch {
  size_t rays = 0, hits = 0, bvh_bad = 0, kd_bad = 0, bvh4_bad = 0;
  size_t along_edge_bad = 0;  // of those, on rays aimed at vertices or edges (kinds 1-3)
};

bool same(const Hit& a, const Hit& b) {
  if (a.triangle != b.triangle) return false;
  if (!a.valid()) return true;
  return std::memcmp(&a.t, &b.t, sizeof(float)) == 0 && a.b1 == b.b1 && a.b2 == b.b2;
}

template <IntersectTest Test>
Mismatch compare(const std::vector<TrianglePoints>& tris, const std::vector<Ray>& rays) {
  const Bvh bvh = build_bvh(tris);
  const KdTree kd = build_kdtree(tris);
  const Bvh4 bvh4 = collapse_bvh4(bvh);
  Mismatch m;
  m.rays = rays.size();
  size_t hits = 0, bvh_bad = 0, kd_bad = 0, bvh4_bad = 0, edge_bad = 0;
#pragma omp parallel for reduction(+ : hits, bvh_bad, kd_bad, bvh4_bad, edge_bad) schedule(dynamic, 1024)
  for (int64_t i = 0; i < int64_t(rays.size()); ++i) {
    const RayData rd = make_ray_data(rays[size_t(i)]);
    RayStats s;
    Hit ref = brute_closest<Test>(tris, rd, s);
    hits += ref.valid();
    Hit hb = bvh_closest<Test>(bvh, rd, s);
    if (!same(ref, hb) && bvh_bad < 3 && Test == IntersectTest::watertight) {
#pragma omp critical
      MESSAGE("mismatch on ray " << i << " (kind " << i % 4 << "): brute " << ref.triangle << " at t - 1 = "
                                 << ref.t - 1.0f << ", BVH " << hb.triangle << " at t - 1 = " << hb.t - 1.0f);
    }
    bvh_bad += !same(ref, hb);
    edge_bad += (i % 4 != 0) && !same(ref, hb);
    Hit hk = kd_closest<Test>(kd, rd, s);
    kd_bad += !same(ref, hk);
    edge_bad += (i % 4 != 0) && !same(ref, hk);
    // Any hit agrees with the closest hit's existence.
    bool any_ref = ref.valid();
    const bool any_bad_bvh = bvh_any<Test>(bvh, rd, s) != any_ref, any_bad_kd = kd_any<Test>(kd, rd, s) != any_ref;
    bvh_bad += any_bad_bvh;
    kd_bad += any_bad_kd;
    edge_bad += (i % 4 != 0) * (size_t(any_bad_bvh) + size_t(any_bad_kd));
    // The 4-wide BVH: the same closest hit and the same any hit.
    const Hit h4 = bvh4_closest<Test>(bvh4, rd, s);
    const bool bad4 = !same(ref, h4) || bvh4_any<Test>(bvh4, rd, s) != any_ref;
    if (bad4 && bvh4_bad < 3 && Test == IntersectTest::watertight) {
#pragma omp critical
      MESSAGE("4-wide mismatch on ray " << i << " (kind " << i % 4 << "): brute " << ref.triangle << ", BVH4 "
                                        << h4.triangle);
    }
    bvh4_bad += bad4;
    edge_bad += (i % 4 != 0) && bad4;
  }
  m.hits = hits;
  m.bvh_bad = bvh_bad;
  m.kd_bad = kd_bad;
  m.bvh4_bad = bvh4_bad;
  m.along_edge_bad = edge_bad;
  return m;
}

// Rays of four kinds: random, through a vertex, through a point of an edge, along an edge.
std::vector<Ray> make_rays(const std::vector<TrianglePoints>& tris, size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), u01(0.0f, 1.0f);
  std::uniform_int_distribution<size_t> pick(0, tris.size() - 1);
  std::vector<Ray> rays(count);
  for (size_t i = 0; i < count; ++i) {
    Ray& r = rays[i];
    r.origin = Vec3(u(rng), u(rng), u(rng)) * 4.0f;
    const TrianglePoints& t = tris[pick(rng)];
    const Vec3* v[3] = {&t.p0, &t.p1, &t.p2};
    int k = int(rng() % 3);
    Vec3 target;
    switch (i % 4) {
      case 0: target = Vec3(u(rng), u(rng), u(rng)) * 3.0f; break;
      case 1: target = *v[k]; break;
      case 2: target = glm::mix(*v[k], *v[(k + 1) % 3], u01(rng)); break;
      default:  // along an edge: from a point on the edge's line, in the edge's direction
        r.origin = *v[k] - 2.0f * (*v[(k + 1) % 3] - *v[k]);
        target = *v[k];
        break;
    }
    r.direction = target - r.origin;
    if (glm::dot(r.direction, r.direction) == 0.0f) r.direction = Vec3(0, 0, -1);
    r.tmin = 0.0f;
    r.tmax = kInfinity;
  }
  return rays;
}

bool finite_boxes(const Bvh& bvh) {
  for (const BvhNode& n : bvh.nodes)
    if (!is_finite(n.lo) || !is_finite(n.hi) || n.lo.x > n.hi.x || n.lo.y > n.hi.y || n.lo.z > n.hi.z) return false;
  return true;
}

}  // namespace

TEST_CASE("raycast: BVH, 4-wide BVH and kd-tree return exactly the brute-force hit on 10^6 rays") {
  const auto tris = test_triangles();
  const auto rays = make_rays(tris, 1000000, 12345u);
  Mismatch w = compare<IntersectTest::watertight>(tris, rays);
  MESSAGE("watertight: " << w.rays << " rays over " << tris.size() << " triangles, " << w.hits
                         << " hits; BVH mismatches " << w.bvh_bad << ", kd-tree mismatches " << w.kd_bad
                         << ", 4-wide BVH mismatches " << w.bvh4_bad);
  CHECK(w.hits > w.rays / 4);
  CHECK(w.bvh_bad == 0);
  CHECK(w.kd_bad == 0);
  CHECK(w.bvh4_bad == 0);
  const auto rays_m = make_rays(tris, 200000, 777u);
  Mismatch m = compare<IntersectTest::moller>(tris, rays_m);
  // Moller-Trumbore on a ray along an edge (in the plane of the triangles sharing it) or
  // through a vertex (where some neighbours are seen edge-on): det is rounding noise, so
  // it reports "hits" anywhere on the ray, even outside the triangle's bounding box, where
  // no acceleration structure looks. On random rays: exact.
  MESSAGE("moller: " << m.rays << " rays, BVH mismatches " << m.bvh_bad << ", kd-tree " << m.kd_bad
                     << ", 4-wide BVH " << m.bvh4_bad << ", on random rays "
                     << m.bvh_bad + m.kd_bad + m.bvh4_bad - m.along_edge_bad);
  CHECK(m.bvh_bad + m.kd_bad + m.bvh4_bad == m.along_edge_bad);
}

TEST_CASE("raycast: BVH, 4-wide BVH and kd-tree match brute force on the bunny") {
  auto scene = load_scene_file(test::asset_model("stanford-bunny.glb"));
  REQUIRE(scene.ok());
  const auto tris = triangle_points(flatten(*scene));
  auto rays = make_rays(tris, 8000, 99u);
  // Move the random origins around the bunny's bounds.
  Aabb b;
  for (const auto& t : tris) b.extend(t.p0);
  for (Ray& r : rays) {
    Vec3 target = r.origin + r.direction;
    r.origin = b.center() + (r.origin / 4.0f) * glm::length(b.extent());
    r.direction = target - r.origin;
  }
  Mismatch w = compare<IntersectTest::watertight>(tris, rays);
  MESSAGE("bunny: " << w.rays << " rays, " << w.hits << " hits; BVH mismatches " << w.bvh_bad
                    << ", kd-tree " << w.kd_bad << ", 4-wide BVH " << w.bvh4_bad);
  CHECK(w.bvh_bad == 0);
  CHECK(w.kd_bad == 0);
  CHECK(w.bvh4_bad == 0);
}

TEST_CASE("raycast: the tie rule picks the lowest id among coincident triangles") {
  std::vector<TrianglePoints> tris(50, TrianglePoints{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}});
  Ray r;
  r.origin = {0.1f, 0.0f, 3.0f};
  r.direction = {0, 0, -1};
  RayStats s;
  RayData rd = make_ray_data(r);
  CHECK(brute_closest<IntersectTest::watertight>(tris, rd, s).triangle == 0u);
  CHECK(bvh_closest<IntersectTest::watertight>(build_bvh(tris), rd, s).triangle == 0u);
  CHECK(kd_closest<IntersectTest::watertight>(build_kdtree(tris), rd, s).triangle == 0u);
  CHECK(bvh4_closest<IntersectTest::watertight>(build_bvh4(tris), rd, s).triangle == 0u);
  CHECK(bvh4_closest<IntersectTest::moller>(build_bvh4(tris), rd, s).triangle == 0u);
  CHECK(bvh_closest<IntersectTest::watertight>(build_bvh(tris), rd, s).t == doctest::Approx(3.0f));
}

TEST_CASE("raycast: degenerate input builds and traverses") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  auto check_scene = [&](const char* name, const std::vector<TrianglePoints>& tris) {
    Bvh bvh = build_bvh(tris);
    KdTree kd = build_kdtree(tris);
    Bvh4 bvh4 = collapse_bvh4(bvh);
    CHECK_MESSAGE(finite_boxes(bvh), name);
    CHECK_MESSAGE(bvh.depth < 100, name);
    CHECK_MESSAGE(kd.depth <= 100, name);
    for (const BvhNode& n : bvh.nodes) CHECK_MESSAGE((n.count <= 8u), name);  // max_leaf
    size_t bad = 0, hits = 0;
    for (int i = 0; i < 2000; ++i) {
      Ray r;
      r.origin = Vec3(u(rng), u(rng), u(rng)) * 3.0f;
      const TrianglePoints& t = tris[size_t(i) % tris.size()];
      r.direction = (i % 2 ? t.p1 : Vec3(u(rng), u(rng), u(rng))) - r.origin;
      RayData rd = make_ray_data(r);
      RayStats s;
      Hit ref = brute_closest<IntersectTest::watertight>(tris, rd, s);
      hits += ref.valid();
      bad += !same(ref, bvh_closest<IntersectTest::watertight>(bvh, rd, s));
      bad += !same(ref, kd_closest<IntersectTest::watertight>(kd, rd, s));
      bad += !same(ref, bvh4_closest<IntersectTest::watertight>(bvh4, rd, s));
    }
    CHECK_MESSAGE(bad == 0, name);
    MESSAGE(std::string(name) << ": " << hits << " of 2000 rays hit (brute force)");
    return hits;
  };
  // bad == 0 alone would hold if every ray missed: the scenes with area must be hit.
  // All triangles at one point.
  check_scene("point", std::vector<TrianglePoints>(5000, TrianglePoints{{0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}}));
  // Coincident triangles.
  CHECK(check_scene("coincident", std::vector<TrianglePoints>(3000, TrianglePoints{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0.5f}})) > 100);
  // A flat axis-aligned scene: a 100 x 100 grid in z = 0 (zero extent on one axis).
  {
    std::vector<TrianglePoints> flat;
    append(flat, make_plane({2, 2}, {1, 1}, 100), glm::rotate(Mat4(1.0f), kPi / 2, Vec3(1, 0, 0)));
    CHECK(check_scene("flat", flat) > 100);
  }
  // Zero-area slivers along a line (zero extent on two axes).
  {
    std::vector<TrianglePoints> line;
    for (int i = 0; i < 2000; ++i) {
      float x = float(i) / 1000.0f - 1.0f;
      line.push_back({{x, 0, 0}, {x + 0.01f, 0, 0}, {x + 0.005f, 0, 0}});
    }
    check_scene("line", line);
  }
  // A single triangle, and none at all.
  CHECK(check_scene("single", {TrianglePoints{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}}) > 100);
  Bvh empty = build_bvh({});
  KdTree empty_kd = build_kdtree({});
  Ray r;
  RayStats s;
  CHECK_FALSE(bvh_closest<IntersectTest::watertight>(empty, make_ray_data(r), s).valid());
  CHECK_FALSE(kd_closest<IntersectTest::watertight>(empty_kd, make_ray_data(r), s).valid());
  CHECK_FALSE(bvh4_closest<IntersectTest::watertight>(collapse_bvh4(empty), make_ray_data(r), s).valid());
  CHECK_FALSE(bvh4_any<IntersectTest::watertight>(collapse_bvh4(empty), make_ray_data(r), s));
}
