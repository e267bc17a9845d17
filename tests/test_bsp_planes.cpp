// The BSP step-through's geometry (core/rlab/painter/plane_outline.h, bsp.h BspLayout and
// plan_bsp_traced) against ground truth: hand-computed plane/box polygons, a second
// plane/box algorithm (edge intersections), hand-projected points, the rasterizer's own
// snapped vertices, and the traversal rule checked piece by piece against the geometry.
#include "test_support.h"

#include <rlab/base/render.h>
#include <rlab/painter/bsp.h>
#include <rlab/painter/plane_outline.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

using namespace rlab;
using namespace rlab::painter;

namespace {

const Aabb kUnitBox{Vec3(0.0f), Vec3(1.0f)};

Plane plane(glm::dvec3 n, double d) { return {n, d}; }

// Every corner on the plane and on the box's boundary (within rounding of doubles), and the
// polygon counter-clockwise about the plane's normal.
void check_on_plane_and_boundary(const std::vector<glm::dvec3>& poly, const Plane& p, const Aabb& box) {
  const double tol = 1e-12 * (1.0 + glm::length(glm::dvec3(box.hi - box.lo)));
  const glm::dvec3 lo(box.lo), hi(box.hi);
  for (const glm::dvec3& v : poly) {
    CHECK(std::abs(glm::dot(p.n, v) - p.d) / glm::length(p.n) <= tol);
    double to_face = 1e300;
    for (int k = 0; k < 3; ++k) {
      CHECK(v[k] >= lo[k] - tol);
      CHECK(v[k] <= hi[k] + tol);
      to_face = std::min({to_face, std::abs(v[k] - lo[k]), std::abs(v[k] - hi[k])});
    }
    CHECK(to_face <= tol);
  }
  glm::dvec3 sum(0.0);
  for (size_t i = 1; i + 1 < poly.size(); ++i) sum += glm::cross(poly[i] - poly[0], poly[i + 1] - poly[0]);
  CHECK(glm::dot(sum, p.n) > 0.0);
}

// A second algorithm (Ericson 5.2.3 style): the plane's crossings of the box's 12 edges,
// sorted by angle about their mean, and the area of that convex polygon.
double edge_crossing_area(const Plane& p, const Aabb& box, size_t* corners) {
  std::vector<glm::dvec3> pts;
  for (int e = 0; e < 12; ++e) {
    const int axis = e / 4, a = (axis + 1) % 3, b = (axis + 2) % 3;
    glm::dvec3 u(box.lo), v(box.lo);
    u[a] = v[a] = (e & 1) ? box.hi[a] : box.lo[a];
    u[b] = v[b] = (e & 2) ? box.hi[b] : box.lo[b];
    v[axis] = box.hi[axis];
    const double su = glm::dot(p.n, u) - p.d, sv = glm::dot(p.n, v) - p.d;
    if ((su < 0) != (sv < 0)) pts.push_back(u + (v - u) * (su / (su - sv)));
  }
  *corners = pts.size();
  if (pts.size() < 3) return 0.0;
  glm::dvec3 c(0.0);
  for (const glm::dvec3& q : pts) c += q / double(pts.size());
  const glm::dvec3 n = glm::normalize(p.n);
  const glm::dvec3 e1 = glm::normalize(pts[0] - c), e2 = glm::cross(n, e1);
  std::sort(pts.begin(), pts.end(), [&](const glm::dvec3& x, const glm::dvec3& y) {
    return std::atan2(glm::dot(x - c, e2), glm::dot(x - c, e1)) < std::atan2(glm::dot(y - c, e2), glm::dot(y - c, e1));
  });
  return polygon_area(pts);
}

struct BuiltScene {
  Scene scene;
  WorldGeometry world;
  Camera camera;
  RenderSettings settings;
};

BuiltScene built(const std::string& name) {
  Expected<Scene> s = make_builtin_scene(name);
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error()));
  BuiltScene b{std::move(*s), {}, {}, {}};
  b.world = flatten(b.scene);
  b.settings.algorithm = "painter-bsp";
  b.settings.width = 320;
  b.settings.height = 180;
  b.camera = effective_camera(*b.scene.camera, b.settings);
  return b;
}

// 60 random triangles in [-1, 1]^3 (fixed seed): a deeper tree, with axis-plane nodes
// (the heuristic adds them from 8 triangles on) that hold no pieces of their own.
BuiltScene soup() {
  uint64_t state = 77;
  auto in = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return float(double(state >> 11) / double(1ull << 53)) * 2.0f - 1.0f;
  };
  BuiltScene b;
  b.scene.name = "soup";
  b.scene.materials.push_back(Material{});
  for (int i = 0; i < 60; ++i) {
    Vec3 c(in(), in(), in());
    b.scene.meshes.push_back(make_triangle(c + 0.4f * Vec3(in(), in(), in()), c + 0.4f * Vec3(in(), in(), in()),
                                           c + 0.4f * Vec3(in(), in(), in())));
  }
  b.scene.camera = look_at({0.3f, 0.4f, 4.0f}, {0, 0, 0}, {0, 1, 0}, 45.0f, 0.5f, 10.0f);
  b.world = flatten(b.scene);
  b.settings.algorithm = "painter-bsp";
  b.settings.width = 320;
  b.settings.height = 180;
  b.camera = *b.scene.camera;
  return b;
}

// Distance of p outside the convex polygon (<= 0: inside or on it), either winding.
float outside_convex(const std::vector<Vec2>& poly, Vec2 p) {
  double area2 = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    area2 += double(a.x) * b.y - double(b.x) * a.y;
  }
  const float sign = area2 >= 0 ? 1.0f : -1.0f;
  float worst = -1e30f;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const Vec2 e = b - a;
    const float left = sign * (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / glm::length(e);
    worst = std::max(worst, -left);
  }
  return worst;
}

}  // namespace

TEST_CASE("bsp planes: plane through the box, hand-computed polygons") {
  SUBCASE("axis plane through the centre of the unit box: the unit square") {
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 n(0.0);
      n[k] = 1.0;
      auto poly = plane_box_polygon(plane(n, 0.5), kUnitBox);
      REQUIRE(poly.size() == 4);
      CHECK(polygon_area(poly) == doctest::Approx(1.0).epsilon(1e-12));
      check_on_plane_and_boundary(poly, plane(n, 0.5), kUnitBox);
      for (const glm::dvec3& v : poly) CHECK(v[k] == 0.5);
    }
  }
  SUBCASE("a normal that is not unit: 2x = 1 is x = 0.5") {
    auto poly = plane_box_polygon(plane({2, 0, 0}, 1.0), kUnitBox);
    REQUIRE(poly.size() == 4);
    CHECK(polygon_area(poly) == doctest::Approx(1.0).epsilon(1e-12));
  }
  SUBCASE("x + y = 1: the diagonal rectangle, sqrt(2) by 1") {
    auto poly = plane_box_polygon(plane({1, 1, 0}, 1.0), kUnitBox);
    REQUIRE(poly.size() == 4);
    CHECK(polygon_area(poly) == doctest::Approx(std::sqrt(2.0)).epsilon(1e-12));
    check_on_plane_and_boundary(poly, plane({1, 1, 0}, 1.0), kUnitBox);
  }
  SUBCASE("x + y + z = 1.5: the regular hexagon of side sqrt(2)/2, area 3 sqrt(3) / 4") {
    auto poly = plane_box_polygon(plane({1, 1, 1}, 1.5), kUnitBox);
    REQUIRE(poly.size() == 6);
    CHECK(polygon_area(poly) == doctest::Approx(3.0 * std::sqrt(3.0) / 4.0).epsilon(1e-12));
    for (size_t i = 0; i < 6; ++i) CHECK(glm::length(poly[i] - poly[(i + 1) % 6]) == doctest::Approx(std::sqrt(0.5)));
    check_on_plane_and_boundary(poly, plane({1, 1, 1}, 1.5), kUnitBox);
  }
  SUBCASE("x + y + z = 0.5: the corner triangle of side sqrt(2)/2, area sqrt(3) / 8") {
    auto poly = plane_box_polygon(plane({1, 1, 1}, 0.5), kUnitBox);
    REQUIRE(poly.size() == 3);
    CHECK(polygon_area(poly) == doctest::Approx(std::sqrt(3.0) / 8.0).epsilon(1e-12));
    check_on_plane_and_boundary(poly, plane({1, 1, 1}, 0.5), kUnitBox);
  }
  SUBCASE("a face's own plane gives the face") {
    auto poly = plane_box_polygon(plane({0, 0, -1}, 0.0), kUnitBox);  // z = 0, normal -z
    REQUIRE(poly.size() == 4);
    CHECK(polygon_area(poly) == doctest::Approx(1.0).epsilon(1e-12));
    check_on_plane_and_boundary(poly, plane({0, 0, -1}, 0.0), kUnitBox);
  }
  SUBCASE("an off-centre box: y = 1 through [-1, 3] x [0, 2] x [5, 6] is 4 x 1") {
    const Aabb box{Vec3(-1, 0, 5), Vec3(3, 2, 6)};
    auto poly = plane_box_polygon(plane({0, 1, 0}, 1.0), box);
    REQUIRE(poly.size() == 4);
    CHECK(polygon_area(poly) == doctest::Approx(4.0).epsilon(1e-12));
    check_on_plane_and_boundary(poly, plane({0, 1, 0}, 1.0), box);
  }
  SUBCASE("planes that miss or only touch the box give nothing") {
    CHECK(plane_box_polygon(plane({1, 0, 0}, 2.0), kUnitBox).empty());   // misses
    CHECK(plane_box_polygon(plane({1, 1, 1}, -0.1), kUnitBox).empty());  // misses
    CHECK(plane_box_polygon(plane({1, 1, 1}, 0.0), kUnitBox).empty());   // a corner
    CHECK(plane_box_polygon(plane({1, 1, 0}, 0.0), kUnitBox).empty());   // an edge
    CHECK(plane_box_polygon(plane({0, 0, 0}, 0.0), kUnitBox).empty());   // no plane
    CHECK(plane_box_polygon(plane({1, 0, 0}, 0.5), Aabb{}).empty());     // empty box
  }
}

TEST_CASE("bsp planes: plane through the box agrees with the edge-crossing polygon") {
  // 200 planes with random normals through random points of a box (fixed LCG seed).
  uint64_t state = 12345;
  auto uniform = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 53);
  };
  const Aabb box{Vec3(-2, 0.5f, -1), Vec3(1, 1.5f, 3)};
  int hexagons = 0;
  for (int i = 0; i < 200; ++i) {
    glm::dvec3 n(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
    glm::dvec3 q(glm::dvec3(box.lo) + glm::dvec3(uniform(), uniform(), uniform()) * glm::dvec3(box.hi - box.lo));
    Plane p = plane(n, glm::dot(n, q));
    auto poly = plane_box_polygon(p, box);
    size_t corners = 0;
    const double expected = edge_crossing_area(p, box, &corners);
    CAPTURE(i);
    CHECK(poly.size() == corners);
    CHECK(polygon_area(poly) == doctest::Approx(expected).epsilon(1e-9));
    check_on_plane_and_boundary(poly, p, box);
    hexagons += poly.size() == 6;
  }
  CHECK(hexagons > 0);
}

TEST_CASE("bsp planes: near-plane clip and projection, by hand") {
  // Eye at the origin looking down -Z, 90 degree fov, 100 x 100: x_win = 50 (1 + x / -z),
  // y_win = 50 (1 - y / -z).
  const Camera cam = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0f, 1.0f, 10.0f);
  RenderSettings s;
  s.width = s.height = 100;
  // A floor strip y = -1, x in [-1, 1], z from 0 to -3: the near plane (z = -1) cuts it.
  const std::vector<glm::dvec3> strip{{-1, -1, 0}, {1, -1, 0}, {1, -1, -3}, {-1, -1, -3}};
  auto clip = clip_to_near(strip, cam, s);
  REQUIRE(clip.size() == 4);
  for (const glm::dvec4& c : clip) CHECK(c.w >= 1.0 - 1e-9);
  const std::vector<Vec2> win = to_window(clip, s);
  const Vec2 expected[4] = {{0, 100}, {100, 100}, {100.0f * 2 / 3, 100.0f * 2 / 3}, {100.0f / 3, 100.0f * 2 / 3}};
  for (const Vec2& e : expected) {
    bool found = false;
    for (const Vec2& w : win) found |= glm::length(w - e) < 1e-3f;
    CHECK_MESSAGE(found, "missing (" << e.x << ", " << e.y << ")");
  }
  // Wholly nearer than the near plane: nothing.
  CHECK(clip_to_near({{-1, -1, -0.5}, {1, -1, -0.5}, {0, 1, -0.2}}, cam, s).empty());
  // A guard band of 4: a strip far to the right ends at x_ndc = 4, x_win = 250.
  const std::vector<glm::dvec3> wide{{0, -1, -2}, {40, -1, -2}, {40, 1, -2}, {0, 1, -2}};
  auto guarded = to_window(clip_to_near(wide, cam, s, 4.0), s);
  REQUIRE(guarded.size() == 4);
  float max_x = 0;
  for (const Vec2& w : guarded) max_x = std::max(max_x, w.x);
  CHECK(max_x == doctest::Approx(250.0f));
  // The subpixel offset shifts every point by minus itself (the rasterizer's convention).
  s.subpixel_offset = {0.25f, -0.125f};
  const std::vector<Vec2> shifted = to_window(clip, s);
  for (size_t i = 0; i < win.size(); ++i) CHECK(glm::length(shifted[i] - (win[i] - s.subpixel_offset)) < 1e-4f);
}

TEST_CASE("bsp planes: projected pieces land on the rasterizer's snapped vertices, inside their plane's outline") {
  for (const char* name : {"cycle", "intersect", "soup"}) {
    BuiltScene b = std::string(name) == "soup" ? soup() : built(name);
    Expected<BspPlan> traced = plan_bsp_traced(b.world, b.camera, b.settings);
    REQUIRE(traced.ok());
    const auto& tris = traced->plan.geometry.triangles;
    REQUIRE(!tris.empty());
    REQUIRE(traced->piece_of_triangle.size() == tris.size());
    const BspLayout layout = bsp_layout(traced->tree);
    for (size_t i = 0; i < tris.size(); ++i) {
      const Piece& piece = traced->tree.pieces[traced->piece_of_triangle[i]];
      CHECK(tris[i].id == piece.source);
      // The outline of the piece's node's plane (what the app draws) holds the piece.
      const BspNode& node = traced->tree.nodes[size_t(layout.node_of_piece[traced->piece_of_triangle[i]])];
      const std::vector<Vec2> outline =
          to_window(clip_to_near(plane_box_polygon(node.plane, traced->bounds), b.camera, b.settings), b.settings);
      REQUIRE(outline.size() >= 3);
      for (int j = 0; j < 3; ++j)
        CHECK(outside_convex(outline, Vec2(float(tris[i].x[j]), float(tris[i].y[j])) / 256.0f) <= 1.0f / 128.0f);
      std::vector<glm::dvec3> poly{glm::dvec3(piece.p[0]), glm::dvec3(piece.p[1]), glm::dvec3(piece.p[2])};
      auto clip = clip_to_near(poly, b.camera, b.settings);
      if (clip.size() != 3) continue;  // cut by the near plane: other vertices
      for (const Vec2& w : to_window(clip, b.settings)) {
        float best = 1e30f;
        for (int j = 0; j < 3; ++j)
          best = std::min(best, glm::length(w - Vec2(float(tris[i].x[j]), float(tris[i].y[j])) / 256.0f));
        CAPTURE(name);
        CHECK(best <= 1.0f / 128.0f);  // snapping moves a vertex by at most 1/512 px per axis
      }
    }
  }
}

TEST_CASE("bsp planes: every drawn piece lies on its node's plane, on the sides its ancestors' walk says") {
  for (const char* name : {"cycle", "intersect", "soup"}) {
    CAPTURE(name);
    BuiltScene b = std::string(name) == "soup" ? soup() : built(name);
    Expected<BspPlan> traced = plan_bsp_traced(b.world, b.camera, b.settings);
    REQUIRE(traced.ok());
    const BspTree& tree = traced->tree;
    const BspLayout layout = bsp_layout(tree);
    REQUIRE(tree.nodes.size() > 1);  // a real tree: the cycle's sticks are split
    const double eps = plane_epsilon(traced->bounds);

    // The layout: one node per piece, in that node's range; subtree sizes; depths.
    REQUIRE(layout.node_of_piece.size() == tree.pieces.size());
    CHECK(layout.subtree_pieces[0] == tree.pieces.size());
    CHECK(*std::max_element(layout.depth.begin(), layout.depth.end()) == tree.depth);
    for (size_t k = 0; k < tree.pieces.size(); ++k) {
      const BspNode& n = tree.nodes[size_t(layout.node_of_piece[k])];
      CHECK(k >= n.first);
      CHECK(k < n.first + n.count);
    }

    // The traced plan draws what plan_bsp draws, screen triangle for screen triangle.
    Expected<PainterPlan> plain = plan_bsp(b.world, b.camera, b.settings);
    REQUIRE(plain.ok());
    CHECK(plain->order == traced->plan.order);

    // From the scene's eye and from two others (the tree holds for any eye).
    for (Vec3 eye : {b.camera.position, -b.camera.position, Vec3(0.3f, 5.0f, -0.2f)}) {
      const std::vector<uint32_t> order = back_to_front(tree, eye);
      REQUIRE(order.size() == tree.pieces.size());
      std::vector<size_t> position(order.size());
      for (size_t j = 0; j < order.size(); ++j) position[order[j]] = j;
      for (uint32_t k : order) {
        const Piece& piece = tree.pieces[k];
        const std::vector<int32_t> path = bsp_path(layout, layout.node_of_piece[k]);
        REQUIRE(!path.empty());
        CHECK(path.front() == 0);
        CHECK(int(path.size()) == layout.depth[size_t(path.back())]);
        // Coplanar with its own node.
        for (const Vec3& v : piece.p) CHECK(std::abs(tree.nodes[size_t(path.back())].plane.distance(v)) <= eps);
        for (size_t a = 0; a + 1 < path.size(); ++a) {
          const BspNode& anc = tree.nodes[size_t(path[a])];
          const bool in_front_subtree = path[a + 1] == anc.front;
          CHECK((in_front_subtree || path[a + 1] == anc.back));
          // The geometry: the piece lies on that side of the ancestor's plane.
          for (const Vec3& v : piece.p) {
            if (in_front_subtree) CHECK(anc.plane.distance(v) >= -eps);
            else CHECK(anc.plane.distance(v) <= eps);
          }
          // The walk: on the eye's side -> after the ancestor's own pieces, else before.
          const bool eye_side = in_front_subtree == (anc.plane.distance(eye) >= 0.0);
          for (uint32_t q = anc.first; q < anc.first + anc.count; ++q)
            CHECK((position[k] > position[q]) == eye_side);
        }
      }
    }
  }
}
