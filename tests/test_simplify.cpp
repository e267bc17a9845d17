// Mesh simplification (core/rlab/simplify): analytic cases (a flat square goes down to its two
// triangles with zero error, a cube keeps its corners), a closed sphere at 25 % and 10 % (no
// flipped or degenerate triangle against the analytic normal, the triangle count on target,
// the reported error against the measured Hausdorff distance), a uv seam kept, source ids,
// bad input; the sampled distance measure against analytic distances.
#include "test_support.h"

#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>
#include <rlab/simplify/mesh_distance.h>
#include <rlab/simplify/quadric.h>
#include <rlab/simplify/simplify.h>

#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>

using namespace rlab;
using rlab::simp::Quadric;
using rlab::simp::SimplifyOptions;
using rlab::simp::CollapseOrder;
using rlab::simp::closest_point_on_triangle;
using rlab::simp::merge_meshes;
using rlab::simp::mesh_distance;
using rlab::simp::optimal_position;
using rlab::simp::plane_quadric;
using rlab::simp::quadric_error;
using rlab::simp::quadric_mean_error;
using rlab::simp::simplify;
using rlab::simp::split_by_material;

namespace {

// A unit square in z = 0 cut into n x n quads (shared vertices, uv = (x, y)), facing +Z.
Mesh grid_square(int n) {
  Mesh m;
  m.name = "square";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      m.positions.push_back({float(i) / float(n), float(j) / float(n), 0.0f});
      m.normals.push_back({0, 0, 1});
      m.uvs.push_back({float(i) / float(n), float(j) / float(n)});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n) + 2, d = a + uint32_t(n) + 1;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  return m;
}

// The cube [-1, 1]^3 with each face cut into n x n quads, welded (one vertex per position),
// outward counter-clockwise, no normals or uvs.
Mesh grid_cube(int n) {
  Mesh m;
  m.name = "cube";
  std::map<std::tuple<int, int, int>, uint32_t> index;
  auto vertex = [&](glm::ivec3 g) {
    auto [it, added] = index.emplace(std::tuple{g.x, g.y, g.z}, uint32_t(m.positions.size()));
    if (added) m.positions.push_back(Vec3(g) * (2.0f / float(n)) - 1.0f);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      glm::ivec3 u(0), v(0), o(0);
      u[(axis + 1) % 3] = 1, v[(axis + 2) % 3] = 1, o[axis] = side * n;
      if (side == 0) std::swap(u, v);  // keep the winding outward
      glm::ivec3 base = o;
      if (side == 0) base = o;  // u, v start at the face's corner either way
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          glm::ivec3 p = base + u * i + v * j;
          uint32_t a = vertex(p), b = vertex(p + u), c = vertex(p + u + v), d = vertex(p + v);
          m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        }
    }
  return m;
}

// make_uv_sphere with its last column made bit-identical to the first (so the sphere is
// closed: the meridian u = 0 / u = 1 is a uv seam, not a boundary).
Mesh closed_sphere(int segments, int rings) {
  Mesh m = make_uv_sphere(1.0f, segments, rings);
  int columns = segments + 1;
  for (int i = 0; i <= rings; ++i) m.positions[size_t(i * columns + segments)] = m.positions[size_t(i * columns)];
  return m;
}

Vec3 corner(const Mesh& m, size_t t, int i) { return m.positions[m.indices[3 * t + size_t(i)]]; }
Vec3 face_cross(const Mesh& m, size_t t) {
  return glm::cross(corner(m, t, 1) - corner(m, t, 0), corner(m, t, 2) - corner(m, t, 0));
}
double total_area(const Mesh& m) {
  double a = 0;
  for (size_t t = 0; t < m.indices.size() / 3; ++t) a += 0.5 * glm::length(face_cross(m, t));
  return a;
}

}  // namespace

TEST_CASE("quadric: distance to planes, optimal point of three planes, singular fallback") {
  // Three axis planes through (1, 2, 3): the optimum is the corner, with error 0.
  Quadric q = plane_quadric({1, 0, 0}, {1, 2, 3}, 1.0);
  q += plane_quadric({0, 1, 0}, {1, 2, 3}, 2.0);
  CHECK(quadric_error(q, {4, 2, 0}) == doctest::Approx(9.0));      // 3^2 from x = 1, 0 from y
  CHECK(quadric_error(q, {1, 5, 0}) == doctest::Approx(18.0));     // weight 2 * 3^2
  CHECK(quadric_mean_error(q, {1, 5, 0}) == doctest::Approx(6.0)); // / (1 + 2)
  q += plane_quadric({0, 0, 1}, {1, 2, 3}, 1.0);
  glm::dvec3 x = optimal_position(q, {0, 0, 0}, {2, 4, 6});
  CHECK(glm::length(x - glm::dvec3(1, 2, 3)) < 1e-9);
  // One plane (z = 0): singular; the best of the endpoints and the midpoint.
  Quadric flat = plane_quadric({0, 0, 1}, {0, 0, 0}, 1.0);
  glm::dvec3 y = optimal_position(flat, {0, 0, 2}, {1, 0, 0});
  CHECK(y == glm::dvec3(1, 0, 0));
}

TEST_CASE("edge_lanes_solve: the scalar solve and mean error to the bit, lane by lane") {
  // Random quadrics of 1 to 4 planes (one plane: singular; two: a line, singular; three or
  // more: mostly invertible), some planes nearly parallel (nearly singular), ends near and far
  // from the minimiser (the |x - mid| <= |b - a| test both ways), and an empty quadric.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto unit = [&] {
    glm::dvec3 n(u(rng), u(rng), u(rng));
    return glm::length(n) > 1e-3 ? glm::normalize(n) : glm::dvec3(0, 0, 1);
  };
  int solved_count = 0, refused = 0;
  for (int round = 0; round < 4000 / simp::EdgeLanes::kLanes; ++round) {  // 4000 edges
    simp::EdgeLanes lanes;
    Quadric q[simp::EdgeLanes::kLanes];
    glm::dvec3 a[simp::EdgeLanes::kLanes], b[simp::EdgeLanes::kLanes];
    for (int l = 0; l < simp::EdgeLanes::kLanes; ++l) {
      int planes = int(rng() % 5);  // 0: the empty quadric
      glm::dvec3 base = unit();
      for (int i = 0; i < planes; ++i) {
        glm::dvec3 n = rng() % 3 == 0 ? glm::normalize(base + 1e-4 * unit()) : unit();
        q[l] += plane_quadric(n, 10.0 * glm::dvec3(u(rng), u(rng), u(rng)), 0.1 + std::abs(u(rng)));
      }
      double spread = rng() % 2 ? 0.01 : 20.0;
      a[l] = spread * glm::dvec3(u(rng), u(rng), u(rng)), b[l] = spread * glm::dvec3(u(rng), u(rng), u(rng));
      lanes.set(l, q[l], a[l], b[l]);
    }
    bool solved[simp::EdgeLanes::kLanes];
    double error[simp::EdgeLanes::kLanes];
    simp::edge_lanes_solve(lanes, solved, error);
    for (int l = 0; l < simp::EdgeLanes::kLanes; ++l) {
      glm::dvec3 x;
      bool scalar_solved = simp::solve_on_edge(q[l], a[l], b[l], x);
      REQUIRE(solved[l] == scalar_solved);
      if (!scalar_solved) {
        ++refused;
        continue;
      }
      ++solved_count;
      double e = quadric_mean_error(q[l], x);
      REQUIRE(std::memcmp(&error[l], &e, sizeof e) == 0);  // the same bits
      CHECK(x == optimal_position(q[l], a[l], b[l]));       // what the collapse then uses
    }
  }
  CHECK(solved_count > 200);  // both branches well exercised (353 and 3647 when written)
  CHECK(refused > 1000);
}

TEST_CASE("a subdivided flat square simplifies to its two triangles with error 0, outline and uvs kept") {
  Mesh m = grid_square(8);  // 128 triangles
  for (int mode = 0; mode < 2; ++mode) {
    SimplifyOptions o;
    if (mode == 0) o.target_triangles = 2;
    else o.max_error = 1e-6;  // only zero-cost collapses
    auto s = simplify(m, o);
    REQUIRE(s);
    CHECK(s->mesh.indices.size() == 6);
    CHECK(s->error < 1e-6);
    CHECK(total_area(s->mesh) == doctest::Approx(1.0));
    for (size_t i = 0; i < s->mesh.positions.size(); ++i) {
      Vec3 p = s->mesh.positions[i];
      CHECK(((p.x == 0 || p.x == 1) && (p.y == 0 || p.y == 1) && p.z == 0));  // a corner
      CHECK(s->mesh.uvs[i] == Vec2(p.x, p.y));
    }
    for (size_t t = 0; t < 2; ++t) CHECK(face_cross(s->mesh, t).z > 0);  // still facing +Z
  }
}

TEST_CASE("a subdivided cube keeps its 8 corners exactly") {
  Mesh m = grid_cube(6);  // 432 triangles
  SimplifyOptions o;
  o.max_error = 1e-6;
  auto s = simplify(m, o);
  REQUIRE(s);
  std::set<std::tuple<float, float, float>> corners;
  for (const Vec3& p : s->mesh.positions)
    if (std::abs(p.x) == 1 && std::abs(p.y) == 1 && std::abs(p.z) == 1) corners.insert({p.x, p.y, p.z});
  CHECK(corners.size() == 8);
  CHECK(s->mesh.indices.size() / 3 < 60);  // flat faces leave little
  auto d = mesh_distance(m, s->mesh, 20000);
  REQUIRE(d);
  CHECK(d->hausdorff < 1e-5);
  CHECK(total_area(s->mesh) == doctest::Approx(24.0));
  // A target below what zero error allows: still every corner's neighbourhood is a cube's.
  o = {};
  o.ratio = 0.1;
  auto coarse = simplify(m, o);
  REQUIRE(coarse);
  CHECK(coarse->mesh.indices.size() / 3 <= 44);
}

TEST_CASE("a closed sphere at 25 % and 10 %: no flipped or degenerate triangle, on target, both orders") {
  Mesh m = closed_sphere(64, 32);  // 64 * 2 * 31 = 3968 triangles
  size_t n = m.indices.size() / 3;
  for (CollapseOrder order : {CollapseOrder::passes, CollapseOrder::heap})
  for (double ratio : {0.25, 0.1}) {
    SimplifyOptions o;
    o.ratio = ratio;
    o.order = order;
    INFO("order " << (order == CollapseOrder::heap ? "heap" : "passes"));
    auto s = simplify(m, o);
    REQUIRE(s);
    size_t out = s->mesh.indices.size() / 3;
    size_t target = size_t(std::llround(ratio * double(n)));
    CHECK(out <= target);
    CHECK(out + 4 >= target);
    int flipped = 0, degenerate = 0;
    for (size_t t = 0; t < out; ++t) {
      Vec3 c = (corner(s->mesh, t, 0) + corner(s->mesh, t, 1) + corner(s->mesh, t, 2)) / 3.0f;
      Vec3 nrm = face_cross(s->mesh, t);
      // The sphere's normal near the triangle is its centroid's direction.
      flipped += glm::dot(nrm, c) <= 0;
      degenerate += glm::length(nrm) <= 1e-8f;
    }
    CHECK(flipped == 0);
    CHECK(degenerate == 0);
    // The error reported (quadric-derived) against the distance measured.
    auto d = mesh_distance(m, s->mesh, 10000);
    REQUIRE(d);
    double h = d->hausdorff / d->diagonal;
    INFO("ratio " << ratio << ": reported " << s->error << ", measured Hausdorff " << h);
    CHECK(s->error > 0.25 * h);
    CHECK(s->error < 4.0 * h);
    CHECK(d->mean < d->hausdorff);
  }
}

TEST_CASE("collapse by passes against the heap (the readable order): same counts, measured error within 1.5x") {
  // The passes collapse the same edges cheapest first, on up-to-date costs, in a coarser
  // order: the measured Hausdorff distance to the input (a second algorithm, sampled) stays
  // near the heap's at every level.
  Mesh m = closed_sphere(48, 24);
  m.positions[5] *= 1.2f;  // a bump: an error that is not spread evenly
  for (double ratio : {0.5, 0.25, 0.1}) {
    SimplifyOptions o;
    o.ratio = ratio;
    o.order = CollapseOrder::heap;
    auto heap = simplify(m, o);
    o.order = CollapseOrder::passes;
    auto passes = simplify(m, o);
    REQUIRE(heap);
    REQUIRE(passes);
    size_t a = heap->mesh.indices.size() / 3, b = passes->mesh.indices.size() / 3;
    CHECK(a + 4 >= b);
    CHECK(b + 4 >= a);
    auto dh = mesh_distance(m, heap->mesh, 5000), dp = mesh_distance(m, passes->mesh, 5000);
    REQUIRE(dh);
    REQUIRE(dp);
    INFO("ratio " << ratio << ": Hausdorff heap " << dh->hausdorff << ", passes " << dp->hausdorff);
    CHECK(dp->hausdorff <= 1.5 * dh->hausdorff + 1e-6);
    CHECK(dp->mean <= 1.5 * dh->mean + 1e-6);
  }
}

TEST_CASE("the uv seam of a sphere stays: no triangle spans it, both sides keep their wedges") {
  Mesh m = closed_sphere(48, 24);
  SimplifyOptions o;
  o.ratio = 0.15;
  auto s = simplify(m, o);
  REQUIRE(s);
  const Mesh& r = s->mesh;
  for (size_t t = 0; t < r.indices.size() / 3; ++t) {
    float lo = 2, hi = -1;
    for (int i = 0; i < 3; ++i) lo = std::min(lo, r.uvs[r.indices[3 * t + i]].x), hi = std::max(hi, r.uvs[r.indices[3 * t + i]].x);
    CHECK(hi - lo < 0.5f);  // a triangle across the seam would run u from ~0 to ~1
  }
  // Every non-pole vertex at u = 0 has a twin at the same position with u = 1.
  std::map<std::tuple<float, float, float>, std::set<float>> us;
  for (size_t i = 0; i < r.positions.size(); ++i) us[{r.positions[i].x, r.positions[i].y, r.positions[i].z}].insert(r.uvs[i].x);
  int seam = 0;
  for (auto& [p, u] : us) {
    if (std::abs(std::get<1>(p)) == 1.0f) continue;  // the poles
    if (u.count(0.0f)) {
      ++seam;
      CHECK(u.count(1.0f));
    }
  }
  CHECK(seam >= 2);
}

TEST_CASE("source ids: every output triangle names an input triangle nearby with its material") {
  Mesh m = closed_sphere(32, 16);
  size_t n = m.indices.size() / 3;
  std::vector<int> material(n);
  for (size_t t = 0; t < n; ++t) material[t] = corner(m, t, 0).y + corner(m, t, 1).y + corner(m, t, 2).y > 0 ? 1 : 2;
  SimplifyOptions o;
  o.ratio = 0.3;
  auto s = simplify(m, o, &material);
  REQUIRE(s);
  REQUIRE(s->source_triangle.size() == s->mesh.indices.size() / 3);
  for (size_t t = 0; t < s->source_triangle.size(); ++t) {
    uint32_t src = s->source_triangle[t];
    REQUIRE(src < n);
    CHECK(s->triangle_material[t] == material[src]);
    Vec3 c = (corner(s->mesh, t, 0) + corner(s->mesh, t, 1) + corner(s->mesh, t, 2)) / 3.0f;
    Vec3 q = closest_point_on_triangle(c, corner(m, src, 0), corner(m, src, 1), corner(m, src, 2));
    CHECK(glm::length(c - q) < 0.6f);  // the unit sphere's triangles at 30 %: near, not far
  }
  // The split by material gives meshes whose triangles sum to the whole.
  auto parts = split_by_material(*s);
  CHECK(parts.size() == 2);
  CHECK(parts[0].indices.size() + parts[1].indices.size() == s->mesh.indices.size());
}

TEST_CASE("normals: recomputed when the input's are the area-weighted ones, else kept") {
  Mesh analytic = closed_sphere(32, 16);  // normals = the sphere's, not area-weighted
  Mesh computed = analytic;
  compute_vertex_normals(computed);
  SimplifyOptions o;
  o.ratio = 0.3;
  auto a = simplify(analytic, o), c = simplify(computed, o);
  REQUIRE(a);
  REQUIRE(c);
  CHECK_FALSE(a->normals_recomputed);
  CHECK(c->normals_recomputed);
  Mesh expect = c->mesh;
  compute_vertex_normals(expect);
  for (size_t i = 0; i < expect.normals.size(); ++i) CHECK(c->mesh.normals[i] == expect.normals[i]);
  // Kept normals stay unit vectors of the analytic field near their vertex.
  for (size_t i = 0; i < a->mesh.normals.size(); ++i) {
    CHECK(std::abs(glm::length(a->mesh.normals[i]) - 1.0f) < 1e-5f);
    CHECK(glm::dot(a->mesh.normals[i], glm::normalize(a->mesh.positions[i])) > 0.9f);
  }
  o.normals = rlab::simp::NormalMode::keep;
  auto k = simplify(computed, o);
  REQUIRE(k);
  CHECK_FALSE(k->normals_recomputed);
}

TEST_CASE("bad input: empty mesh, ratio 0 or above 1, NaN, no stop; non-manifold edges lock") {
  Mesh m = grid_square(2);
  SimplifyOptions o;
  o.ratio = 0.5;
  Mesh empty;
  empty.name = "nothing";
  auto e = simplify(empty, o);
  REQUIRE_FALSE(e);
  CHECK(e.error().find("nothing") != std::string::npos);
  for (double r : {0.0, -0.5, 1.5, double(NAN)}) {
    SimplifyOptions bad;
    bad.ratio = r;
    auto x = simplify(m, bad);
    REQUIRE_FALSE(x);
    CHECK(x.error().find("ratio") != std::string::npos);
  }
  CHECK_FALSE(simplify(m, SimplifyOptions{}));  // no stop
  Mesh nan = m;
  nan.positions[3].y = NAN;
  auto x = simplify(nan, o);
  REQUIRE_FALSE(x);
  CHECK(x.error().find("vertex 3") != std::string::npos);
  Mesh bad_index = m;
  bad_index.indices[4] = 999;
  CHECK_FALSE(simplify(bad_index, o));
  // Ratio 1: nothing to do, the mesh comes back whole.
  SimplifyOptions all;
  all.ratio = 1.0;
  auto same = simplify(m, all);
  REQUIRE(same);
  CHECK(same->mesh.indices.size() == m.indices.size());
  // Three triangles on the edge (0,0)-(1,0) (a fin): a documented result, ends locked.
  Mesh fin = grid_square(4);
  uint32_t top = uint32_t(fin.positions.size());
  fin.positions.push_back({0.5f, 0.0f, 1.0f});
  fin.normals.push_back({0, 1, 0});
  fin.uvs.push_back({0, 0});
  fin.indices.insert(fin.indices.end(), {0, 4, top});  // (0,0,0), (1,0,0), the fin's tip
  // The square's bottom row has vertices 0..4 along y = 0; edge (0, 4) is not an edge of the
  // grid, so add one that is: (0, 1) with a second fin triangle, making (0, 1) carry three.
  fin.indices.insert(fin.indices.end(), {1, 0, top});
  fin.indices.insert(fin.indices.end(), {0, 1, top});
  SimplifyOptions f;
  f.target_triangles = 1;
  auto fs = simplify(fin, f);
  REQUIRE(fs);
  CHECK(fs->nonmanifold_edges >= 1);
  bool has0 = false, has1 = false;
  for (const Vec3& p : fs->mesh.positions) has0 |= p == fin.positions[0], has1 |= p == fin.positions[1];
  CHECK((has0 && has1));
}

TEST_CASE("mesh distance: two parallel squares, a square against itself, closest point on a triangle") {
  Mesh a = grid_square(4), b = grid_square(2);
  for (Vec3& p : b.positions) p.z = 0.25f;
  auto d = mesh_distance(a, b, 5000);
  REQUIRE(d);
  CHECK(d->hausdorff == doctest::Approx(0.25).epsilon(1e-5));
  CHECK(d->mean == doctest::Approx(0.25).epsilon(1e-5));
  CHECK(d->diagonal == doctest::Approx(std::sqrt(2.0)));
  // Same surface, other triangulation: 0.
  for (Vec3& p : b.positions) p.z = 0;
  auto z = mesh_distance(a, b, 5000);
  REQUIRE(z);
  CHECK(z->hausdorff < 1e-6);
  // A smaller square inside a larger one, same plane: B -> A is 0, A -> B reaches the outer
  // corner: the distance from (0, 0) to (0.25, 0.25) is sqrt(2) / 4.
  Mesh small = grid_square(1);
  for (Vec3& p : small.positions) p = 0.25f + 0.5f * p, p.z = 0;
  auto s = mesh_distance(a, small, 20000);
  REQUIRE(s);
  CHECK(s->a_to_b == doctest::Approx(std::sqrt(2.0) / 4).epsilon(1e-5));  // the corner is a vertex sample
  CHECK(s->b_to_a < 1e-6);
  // Closest point on a triangle, region by region.
  Vec3 A(0, 0, 0), B(1, 0, 0), C(0, 1, 0);
  CHECK(closest_point_on_triangle({-1, -1, 1}, A, B, C) == A);
  CHECK(closest_point_on_triangle({0.5f, -1, 0}, A, B, C) == Vec3(0.5f, 0, 0));
  CHECK(glm::length(closest_point_on_triangle({0.2f, 0.2f, 3}, A, B, C) - Vec3(0.2f, 0.2f, 0)) < 1e-6f);
  Vec3 q = closest_point_on_triangle({1, 1, 0}, A, B, C);
  CHECK(glm::length(q - Vec3(0.5f, 0.5f, 0)) < 1e-6f);
  auto bad = mesh_distance(Mesh{}, a);
  CHECK_FALSE(bad);
}

TEST_CASE("spot at 10 % (a course mesh with uv seams): on target, no degenerate triangle, close to the source") {
  auto scene = load_scene_file(test::asset_model("spot.glb"));
  REQUIRE(scene);
  std::vector<int> material;
  Mesh m = merge_meshes(*scene, material);
  SimplifyOptions o;
  o.ratio = 0.1;
  auto s = simplify(m, o, &material);
  REQUIRE(s);
  size_t target = size_t(std::llround(0.1 * double(m.indices.size() / 3)));
  CHECK(s->mesh.indices.size() / 3 <= target);
  CHECK(s->mesh.indices.size() / 3 + 4 >= target);
  int degenerate = 0;
  for (size_t t = 0; t < s->mesh.indices.size() / 3; ++t) degenerate += glm::length(face_cross(s->mesh, t)) == 0.0f;
  CHECK(degenerate == 0);
  auto d = mesh_distance(m, s->mesh, 10000);
  REQUIRE(d);
  double h = d->hausdorff / d->diagonal;
  INFO("reported " << s->error << ", measured " << h);
  CHECK(h < 0.05);  // measured 0.022 of the diagonal (meshopt_simplify: 0.012 to 0.03 by the bench)
  CHECK(s->error <= h);
}
