// The object-order pipeline: inside tests, fill rule, depth buffer, formats, interpolation,
// clipping, determinism. Ground truth: hand-computed values and analytic geometry.
#include "raster_support.h"
#include "test_support.h"

#include <rlab/raster/barycentric.h>
#include <rlab/raster/zbuffer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace rlab;

namespace {

raster::RasterOptions with_writes(DepthImage* writes) {
  raster::RasterOptions o;
  o.writes = writes;
  o.threads = 1;
  return o;
}

Vec3 edge_barycentrics(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  float area = edge_function(a, b, c);
  return Vec3(edge_function(b, c, p), edge_function(c, a, p), edge_function(a, b, p)) / area;
}

}  // namespace

TEST_CASE("lab09.1 the lecture's barycentric formula matches edge functions on random triangles") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 100.0f);
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec2 a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)};
    float area = std::abs(edge_function(a, b, c));
    if (area < 100.0f) continue;  // well-shaped only here; needles below
    float r1 = u(rng) / 100.0f, r2 = u(rng) / 100.0f;
    if (r1 + r2 > 1.0f) r1 = 1.0f - r1, r2 = 1.0f - r2;
    Vec2 p = a + r1 * (b - a) + r2 * (c - a);  // a point inside
    Vec3 lecture = barycentric_lecture(p, a, b, c);
    Vec3 edge = edge_barycentrics(p, a, b, c);
    worst = std::max(worst, double(glm::length(lecture - edge)));
    CHECK(lecture.x + lecture.y + lecture.z == doctest::Approx(1.0f).epsilon(1e-5));
  }
  MESSAGE("worst |lecture - edge| on well-shaped triangles: " << worst);
  CHECK(worst < 1e-2);  // float dot products: ~1e-3 even on fair triangles
  // The book's weights: p1 itself gets (1, 0, 0), the centroid (1/3, 1/3, 1/3).
  Vec3 at_p1 = barycentric_lecture({0, 0}, {0, 0}, {4, 0}, {0, 4});
  CHECK(at_p1.x == doctest::Approx(1.0f));
  Vec3 centroid = barycentric_lecture({4.0f / 3, 4.0f / 3}, {0, 0}, {4, 0}, {0, 4});
  CHECK(centroid.y == doctest::Approx(1.0f / 3));
  CHECK(centroid.z == doctest::Approx(1.0f / 3));
}

TEST_CASE("lab09.1 the lecture's formula loses precision on needle triangles (reported)") {
  // A needle: 1000 px long, 1e-3 px wide; compare with double-precision edge functions.
  double worst_lecture = 0, worst_edge = 0;
  for (int k = 1; k < 100; ++k) {
    Vec2 a{100.0f, 100.0f}, b{1100.0f, 100.001f}, c{1100.0f, 100.002f};
    Vec2 p{100.0f + 10.0f * float(k), 100.0f + 1e-5f * float(k)};
    auto exact = [&](glm::dvec2 pa, glm::dvec2 pb, glm::dvec2 pp) {
      return (pb.x - pa.x) * (pp.y - pa.y) - (pb.y - pa.y) * (pp.x - pa.x);
    };
    glm::dvec2 da(a), db(b), dc(c), dp(p);
    double area = exact(da, db, dc);
    glm::dvec3 truth(exact(db, dc, dp) / area, exact(dc, da, dp) / area, exact(da, db, dp) / area);
    Vec3 lecture = barycentric_lecture(p, a, b, c);
    Vec3 edge = edge_barycentrics(p, a, b, c);
    worst_lecture = std::max(worst_lecture, glm::length(glm::dvec3(lecture) - truth));
    worst_edge = std::max(worst_edge, glm::length(glm::dvec3(edge) - truth));
  }
  MESSAGE("needle triangle, worst error vs double: lecture formula " << worst_lecture
                                                                     << ", float edge functions " << worst_edge);
  CHECK(worst_lecture > 10 * worst_edge);  // the dot-product form cancels catastrophically
}

TEST_CASE("lab09.3 top-left rule: two triangles tiling a square cover every pixel once") {
  // Corners on pixel centres, so the diagonal and the sides pass exactly through centres.
  const Vec2 a{10.5f, 10.5f}, b{40.5f, 10.5f}, c{40.5f, 40.5f}, d{10.5f, 40.5f};
  for (bool flip_diagonal : {false, true}) {
    auto g = flip_diagonal ? test::window_triangles({{{a, b, d}}, {{b, c, d}}}, 64, 64)
                           : test::window_triangles({{{a, b, c}}, {{a, c, d}}}, 64, 64);
    DepthImage writes;
    Frame frame;
    raster::rasterize(g, with_writes(&writes), frame);
    int covered = 0, twice = 0;
    for (float w : writes.pixels) {
      covered += w > 0;
      twice += w > 1;
    }
    // Top and left sides are in, bottom and right are out: columns and rows 10..39.
    CHECK(covered == 30 * 30);
    CHECK(twice == 0);
    CHECK(writes.at(10, 10) == 1);
    CHECK(writes.at(39, 39) == 1);
    CHECK(writes.at(40, 20) == 0);
    CHECK(writes.at(20, 40) == 0);
  }
}

TEST_CASE("lab09.3 a fan of 64 triangles around a pixel centre covers each pixel once") {
  const Vec2 centre{32.5f, 32.5f};
  std::vector<std::array<Vec2, 3>> fan;
  const float r = 20.0f;
  for (int i = 0; i < 64; ++i) {
    float a0 = 2 * kPi * float(i) / 64, a1 = 2 * kPi * float(i + 1) / 64;
    fan.push_back({centre, centre + r * Vec2(std::cos(a0), std::sin(a0)),
                   centre + r * Vec2(std::cos(a1), std::sin(a1))});
  }
  auto g = test::window_triangles(fan, 64, 64);
  DepthImage writes;
  Frame frame;
  raster::rasterize(g, with_writes(&writes), frame);
  int twice = 0, holes = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      twice += writes.at(x, y) > 1;
      float dist = glm::length(Vec2(x + 0.5f, y + 0.5f) - centre);
      holes += dist < r * std::cos(kPi / 64) - 0.01f && writes.at(x, y) == 0;
    }
  CHECK(writes.at(32, 32) == 1);  // the shared vertex, on every triangle's edges
  CHECK(twice == 0);
  CHECK(holes == 0);
}

TEST_CASE("degenerate triangles are skipped without division by zero") {
  Scene scene = test::triangle_scene({{0, 0, 0}, {1, 1, 0}, {2, 2, 0},     // collinear
                                      {0, 0, 0}, {0, 0, 0}, {0, 0, 0},     // a point
                                      {-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}); // a real one
  Camera camera = look_at({0, 0, 5}, {0, 0, 0});
  RenderSettings s;
  s.width = 64;
  s.height = 64;
  auto frame = render(scene, camera, s);
  REQUIRE(frame);
  CHECK(frame->counters.triangles_degenerate == 2);
  CHECK(frame->counters.triangles_rasterized == 1);
  for (const Vec3& c : frame->color.pixels) CHECK(is_finite(c));
  for (uint32_t id : frame->ids.pixels) CHECK((id == 2 || id == kBackgroundId));
}

TEST_CASE("depth buffer: cleared to 1, nearest wins in either order, ties keep the first") {
  // Two screen-filling triangles at depths 0.3 and 0.6, drawn in both orders.
  std::array<Vec2, 3> big{Vec2{-10, -10}, Vec2{200, -10}, Vec2{-10, 200}};
  for (bool near_first : {true, false}) {
    raster::ScreenGeometry g = test::window_triangles({big}, 16, 16, 0.3f);
    raster::ScreenGeometry far = test::window_triangles({big}, 16, 16, 0.6f);
    g.triangles[0].id = 0;
    far.triangles[0].id = 1;
    if (near_first) g.triangles.push_back(far.triangles[0]);
    else g.triangles.insert(g.triangles.begin(), far.triangles[0]);
    Frame frame;
    raster::RasterOptions o;
    raster::rasterize(g, o, frame);
    CHECK(frame.ids.at(3, 3) == 0);
    CHECK(frame.depth.at(3, 3) == doctest::Approx(0.3f));
    CHECK(frame.counters.depth_passed == (near_first ? 16u * 16u : 2u * 16u * 16u));
    CHECK(frame.counters.depth_failed == (near_first ? 16u * 16u : 0u));
  }
  // Empty frame: depth 1, background ids.
  raster::ScreenGeometry empty;
  empty.width = 8;
  empty.height = 8;
  Frame frame;
  raster::rasterize(empty, {}, frame);
  for (float d : frame.depth.pixels) CHECK(d == 1.0f);
  for (uint32_t id : frame.ids.pixels) CHECK(id == kBackgroundId);
  // Equal depth: z < depth is strict, the first drawn stays.
  raster::ScreenGeometry tie = test::window_triangles({big, big}, 8, 8, 0.5f);
  raster::rasterize(tie, {}, frame);
  CHECK(frame.ids.at(2, 2) == 0);
}

TEST_CASE("each depth format quantises as specified") {
  // A plane facing the camera at eye distance 7, near 1, far 11.
  Scene scene = test::triangle_scene({{-50, -50, -7}, {50, -50, -7}, {0, 50, -7}});
  Camera camera = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0f, 1.0f, 11.0f);
  const double n = 1, f = 11, w = 7;
  const double standard = f * (w - n) / (w * (f - n));  // 0.942857...
  const double reversed = n * (f - w) / (w * (f - n));  // 0.057142...
  RenderSettings s;
  s.width = 8;
  s.height = 8;
  struct Case {
    DepthFormat format;
    double expected;
    double tolerance;
  } cases[] = {{DepthFormat::float32, standard, 1e-6},
               {DepthFormat::unorm24, std::nearbyint(standard * 16777215.0) / 16777215.0, 1e-7},
               {DepthFormat::unorm16, std::nearbyint(standard * 65535.0) / 65535.0, 1e-7},
               {DepthFormat::float32_reversed, reversed, 1e-6}};
  for (const Case& c : cases) {
    s.depth = c.format;
    auto frame = render(scene, camera, s);
    REQUIRE(frame);
    CAPTURE(to_string(c.format));
    CHECK(std::abs(frame->depth.at(4, 4) - c.expected) < c.tolerance);
    CHECK(frame->depth_clear == (c.format == DepthFormat::float32_reversed ? 0.0f : 1.0f));
  }
  // unorm16 really is coarser: its step at this depth is 1/65535.
  s.depth = DepthFormat::unorm16;
  auto q = render(scene, camera, s);
  REQUIRE(q);
  CHECK(std::abs(q->depth.at(4, 4) - standard) > 1e-7);
  CHECK(std::abs(q->depth.at(4, 4) - standard) <= 0.5 / 65535.0 + 1e-9);
}

TEST_CASE("perspective-correct interpolation against affine on a receding quad") {
  // A floor quad from z = -1 to z = -50 under a camera at height 1: at each pixel the true
  // barycentrics come from intersecting the pixel's ray with the floor.
  Scene scene = test::triangle_scene({{-5, 0, -1}, {5, 0, -1}, {5, 0, -50}});
  Camera camera = look_at({0, 1, 0}, {0, 0.6f, -5}, {0, 1, 0}, 60.0f, 0.5f, 100.0f);
  RenderSettings s;
  s.width = 160;
  s.height = 120;
  const Mat4 inverse_vp = glm::inverse(projection_matrix(camera, 160.0f / 120.0f, DepthConvention::standard) *
                                       view_matrix(camera));
  const Vec3 p0{-5, 0, -1}, p1{5, 0, -1}, p2{5, 0, -50};
  double worst[2] = {0, 0};
  int covered = 0;
  for (Interpolation mode : {Interpolation::perspective, Interpolation::affine}) {
    s.interpolation = mode;
    auto frame = render(scene, camera, s);
    REQUIRE(frame);
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        if (frame->ids.at(x, y) != 0) continue;
        covered += mode == Interpolation::perspective;
        Vec2 ndc{2.0f * (x + 0.5f) / s.width - 1.0f, 1.0f - 2.0f * (y + 0.5f) / s.height};
        Vec4 far_point = inverse_vp * Vec4(ndc, 1.0f, 1.0f);
        glm::dvec3 dir = glm::normalize(glm::dvec3(Vec3(far_point) / far_point.w) - glm::dvec3(camera.position));
        double t = -double(camera.position.y) / dir.y;
        glm::dvec3 hit = glm::dvec3(camera.position) + t * dir;
        // Barycentrics of hit in the floor triangle (x-z plane).
        auto area = [](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
          return (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
        };
        double total = area(p0, p1, p2);
        double b1 = area(p0, hit, p2) / total, b2 = area(p0, p1, hit) / total;
        Vec2 got = frame->bary.at(x, y);
        worst[mode == Interpolation::affine] =
            std::max(worst[mode == Interpolation::affine], std::max(std::abs(got.x - b1), std::abs(got.y - b2)));
      }
  }
  MESSAGE("receding quad: worst barycentric error perspective " << worst[0] << ", affine " << worst[1]
                                                                << " over " << covered << " pixels");
  CHECK(covered > 1000);
  CHECK(worst[0] < 2e-3);  // float pixel-centre rounding along a 50:1 depth ratio
  CHECK(worst[1] > 0.05);
}

TEST_CASE("barycentrics follow the scene vertex order: both windings, clipped or not, z-buffer and painter") {
  // Setup turns every screen triangle counter-clockwise, swapping two corners of one winding;
  // the barycentrics must still be those of the scene triangle's own vertex order. The floor
  // triangle in both windings, in front of the camera (not clipped: the corners map directly)
  // and reaching behind it (cut by the near plane: the general sum), against the analytic
  // barycentrics of each pixel ray's hit on the floor.
  const Camera camera = look_at({0, 1, 0}, {0, 0.6f, -5}, {0, 1, 0}, 60.0f, 0.5f, 100.0f);
  const Mat4 inverse_vp = glm::inverse(projection_matrix(camera, 160.0f / 120.0f, DepthConvention::standard) *
                                       view_matrix(camera));
  const std::vector<std::vector<Vec3>> floors = {{{-5, 0, -1}, {5, 0, -1}, {5, 0, -50}},
                                                 {{-5, 0, -1}, {5, 0, -50}, {5, 0, -1}},
                                                 {{-5, 0, 5}, {5, 0, -1}, {5, 0, -50}},
                                                 {{-5, 0, 5}, {5, 0, -50}, {5, 0, -1}}};
  for (const std::string algorithm : {"zbuffer", "painter"})
    for (size_t f = 0; f < floors.size(); ++f) {
      CAPTURE(algorithm);
      CAPTURE(f);
      const std::vector<Vec3>& p = floors[f];
      RenderSettings s;
      s.width = 160;
      s.height = 120;
      s.algorithm = algorithm;
      auto frame = render(test::triangle_scene(p), camera, s);
      REQUIRE(frame);
      auto area = [](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
        return (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
      };
      double worst = 0;
      int covered = 0;
      for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
          if (frame->ids.at(x, y) != 0) continue;
          covered++;
          Vec2 ndc{2.0f * (x + 0.5f) / s.width - 1.0f, 1.0f - 2.0f * (y + 0.5f) / s.height};
          Vec4 far_point = inverse_vp * Vec4(ndc, 1.0f, 1.0f);
          glm::dvec3 dir = glm::normalize(glm::dvec3(Vec3(far_point) / far_point.w) - glm::dvec3(camera.position));
          glm::dvec3 hit = glm::dvec3(camera.position) + (-double(camera.position.y) / dir.y) * dir;
          const glm::dvec3 a(p[0]), b(p[1]), c(p[2]);
          double total = area(a, b, c);
          Vec2 got = frame->bary.at(x, y);
          worst = std::max({worst, std::abs(got.x - area(a, hit, c) / total),
                            std::abs(got.y - area(a, b, hit) / total)});
        }
      CHECK(frame->counters.triangles_clipped == (f >= 2 ? 1u : 0u));
      CHECK(covered > 1000);
      CHECK(worst < 2e-3);  // as the receding quad above
    }
}

TEST_CASE("near-plane clipping keeps the part in front and never wraps") {
  // A floor triangle that extends behind the camera: without clipping its vertices behind
  // the eye would project above the horizon (wrap-around).
  Scene scene = test::triangle_scene({{-20, 0, 10}, {20, 0, 10}, {0, 0, -40}});
  Camera camera = look_at({0, 1, 0}, {0, 1, -1}, {0, 1, 0}, 90.0f, 0.1f, 100.0f);
  RenderSettings s;
  s.width = 100;
  s.height = 100;
  auto frame = render(scene, camera, s);
  REQUIRE(frame);
  CHECK(frame->counters.triangles_clipped == 1);
  int above_horizon = 0, below = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      bool hit = frame->ids.at(x, y) != kBackgroundId;
      if (y < 50) above_horizon += hit;
      else below += hit;
    }
  CHECK(above_horizon == 0);
  CHECK(below > 2000);
  // Every visible sample is at or beyond the near plane.
  for (size_t i = 0; i < frame->depth.pixels.size(); ++i)
    if (frame->ids.pixels[i] != kBackgroundId)
      CHECK(eye_depth_from_window(frame->depth.pixels[i], camera, DepthConvention::standard) >= 0.0999f);
}

TEST_CASE("renders are identical for any thread count") {
  std::vector<Vec3> corners;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  for (int i = 0; i < 3000; ++i) corners.push_back({u(rng), u(rng), u(rng)});
  Scene scene = test::triangle_scene(corners);
  Camera camera = look_at({0, 0, 6}, {0, 0, 0});
  RenderSettings s;
  s.width = 320;
  s.height = 200;
  s.threads = 1;
  auto one = render(scene, camera, s);
  REQUIRE(one);
  for (int threads : {2, 3, 7}) {
    s.threads = threads;
    auto many = render(scene, camera, s);
    REQUIRE(many);
    CHECK(many->ids.pixels == one->ids.pixels);
    CHECK(many->depth.pixels == one->depth.pixels);
    CHECK(std::memcmp(many->color.pixels.data(), one->color.pixels.data(),
                      one->color.pixels.size() * sizeof(Vec3)) == 0);
    CHECK(many->counters.depth_passed == one->counters.depth_passed);
  }
}

TEST_CASE("triangle setup in a given order: the same screen triangles, permuted, pieces together") {
  // Random triangles around a camera placed among them, so that some are clipped by the
  // near plane into several pieces; set up in scene order and in a shuffled order.
  std::vector<Vec3> corners;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  for (int i = 0; i < 1500; ++i) corners.push_back({u(rng), u(rng), u(rng)});
  const Scene scene = test::triangle_scene(corners);
  const WorldGeometry world = flatten(scene);
  const Camera camera = look_at({0, 0, 1}, {0, 0, -1}, {0, 1, 0}, 70.0f, 0.05f, 20.0f);
  RenderSettings s;
  s.width = 200;
  s.height = 150;
  const raster::ScreenGeometry plain = raster::project_triangles(world, camera, s);
  std::vector<uint32_t> order(world.triangles.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  const raster::ScreenGeometry ordered = raster::project_triangles(world, camera, s, &order);
  REQUIRE(plain.counters.triangles_clipped > 10);
  CHECK(ordered.counters.triangles_clipped == plain.counters.triangles_clipped);
  REQUIRE(ordered.triangles.size() == plain.triangles.size());
  // The pieces of scene triangle t, in setup order, from each geometry.
  std::vector<std::vector<const raster::ScreenTriangle*>> by_id(world.triangles.size());
  for (const raster::ScreenTriangle& t : plain.triangles) by_id[t.id].push_back(&t);
  auto same = test::same_screen_triangle;
  size_t k = 0, differing = 0, out_of_order = 0;
  for (uint32_t id : order)
    for (const raster::ScreenTriangle* piece : by_id[id]) {
      out_of_order += ordered.triangles[k].id != id;
      differing += !same(ordered.triangles[k], *piece);
      ++k;
    }
  CHECK(k == ordered.triangles.size());
  CHECK(out_of_order == 0);
  CHECK(differing == 0);
}

TEST_CASE("back-face culling removes clockwise triangles only when asked") {
  Scene scene = test::triangle_scene({{-1, -1, 0}, {1, -1, 0}, {0, 1, 0},    // counter-clockwise: front
                                      {-1, -1, -1}, {0, 1, -1}, {1, -1, -1}}); // clockwise: back
  Camera camera = look_at({0, 0, 5}, {0, 0, 0});
  RenderSettings s;
  s.width = 32;
  s.height = 32;
  auto both = render(scene, camera, s);
  s.cull_backfaces = true;
  auto culled = render(scene, camera, s);
  REQUIRE(both);
  REQUIRE(culled);
  CHECK(both->counters.triangles_culled == 0);
  CHECK(culled->counters.triangles_culled == 1);
  CHECK(culled->ids.at(16, 16) == 0);
  // The back triangle is behind the front one, so both show triangle 0 in the middle,
  // but the rasterizer did draw it without culling.
  CHECK(both->counters.depth_passed + both->counters.depth_failed >
        culled->counters.depth_passed + culled->counters.depth_failed);
}
