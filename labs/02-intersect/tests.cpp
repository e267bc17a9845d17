// LAB02 visible tests: what `renderlab grade --lab 02` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which.
#include "lab02.h"
#include "lab02_tests.h"

#include <doctest/doctest.h>

namespace rlab::labs::lab02 {

TEST_SUITE("lab02 visible") {

TEST_CASE("LAB02.1 a ray through a triangle hits it at t = 3 with barycentrics (0.25 0.5)" *
          doctest::description("points=15")) {
  const Table t = under_test();
  const rc::TrianglePoints tri = facing_triangle(3.0f);
  const rc::Ray ray = ray_down_z();
  rc::Ray longer = ray;
  longer.direction = Vec3(0.0f, 0.0f, -2.0f);
  const Result hit = call(t.intersect, ray, tri, ray.tmax);
  const Result half = call(t.intersect, longer, tri, longer.tmax);
  INFO("intersect(" << ray_text(ray) << ", " << tri_text(tri) << ") returned " << result_text(hit));
  INFO("expected true with t = 3, b1 = 0.25, b2 = 0.5 (hand-computed: (0 0) = (-1 -1) + 0.25 (2 0) + 0.5 (1 2))");
  INFO("with the direction (0 0 -2) it returned " << result_text(half)
                                                  << "; expected t = 1.5 (t counts in units of ray.direction)");
  REQUIRE(hit.hit);
  CHECK(hit.t == doctest::Approx(3.0f));
  CHECK(hit.b1 == doctest::Approx(0.25f));
  CHECK(hit.b2 == doctest::Approx(0.5f));
  REQUIRE(half.hit);
  CHECK(half.t == doctest::Approx(1.5f));
}

TEST_CASE("LAB02.1 rays just outside each of the three edges miss and rays inside hit" *
          doctest::description("points=15")) {
  const Table t = under_test();
  const rc::TrianglePoints tri = facing_triangle(3.0f);
  struct Case {
    float x, y;
    bool inside;
    const char* where;
  };
  // Points of the plane z = -3 (barycentrics from facing_triangle's formula).
  const Case cases[] = {
      {0.0f, 0.0f, true, "inside: b1 = 0.25, b2 = 0.5"},
      {0.3f, -0.5f, true, "inside: b1 = 0.525, b2 = 0.25"},
      {0.0f, -1.05f, false, "below the edge p0 p1: b2 = -0.025"},
      {-0.6f, 0.0f, false, "left of the edge p0 p2: b1 = -0.05"},
      {0.6f, 0.0f, false, "right of the edge p1 p2: b1 = 0.55, b2 = 0.5, b1 + b2 = 1.05"},
      {0.9f, 0.8f, false, "far right of the edge p1 p2: b1 = 0.5, b2 = 0.9, b1 + b2 = 1.4"},
  };
  int wrong = 0;
  bool parallelogram = false;
  for (const Case& c : cases) {
    const rc::Ray ray = ray_to(c.x, c.y, 3.0f);
    const Result r = call(t.intersect, ray, tri, ray.tmax);
    if (r.hit == c.inside) continue;
    ++wrong;
    parallelogram |= r.hit && c.x > 0.0f && c.y >= 0.0f;
    INFO("intersect(" << ray_text(ray) << ", " << tri_text(tri) << ") returned " << result_text(r) << "; expected "
                      << std::string(c.inside ? "a hit" : "a miss") << ", the point (" << c.x << " " << c.y << " -3) is "
                      << c.where);
    CHECK(r.hit == c.inside);
  }
  const std::string hint = parallelogram ? std::string(
      "classic mistake: b1 + b2 <= 1 is not checked (or b2 <= 1 instead), so the triangle becomes the parallelogram "
      "p0 + b1 e1 + b2 e2 with 0 <= b1, b2 <= 1.") : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB02.1 only hits with ray.tmin <= t <= tmax count" * doctest::description("points=10")) {
  const Table t = under_test();
  const rc::TrianglePoints tri = facing_triangle(3.0f);
  const rc::TrianglePoints behind = {Vec3(-1.0f, -1.0f, 3.0f), Vec3(1.0f, -1.0f, 3.0f), Vec3(0.0f, 1.0f, 3.0f)};
  rc::Ray window = ray_down_z();
  window.tmin = 2.5f;
  window.tmax = 3.5f;
  rc::Ray late = ray_down_z();
  late.tmin = 4.0f;
  const rc::Ray ray = ray_down_z();
  const Result in_window = call(t.intersect, window, tri, window.tmax);
  const Result before_tmin = call(t.intersect, late, tri, late.tmax);
  const Result behind_origin = call(t.intersect, ray, behind, ray.tmax);
  const Result beyond_tmax = call(t.intersect, ray, tri, 2.0f);
  INFO("the triangle at t = 3: with tmin = 2.5, tmax = 3.5: " << result_text(in_window) << " (expected a hit at t = 3)");
  INFO("with tmin = 4: " << result_text(before_tmin) << " (expected a miss)");
  INFO("with the argument tmax = 2 (ray.tmax = 100): " << result_text(beyond_tmax) << " (expected a miss)");
  INFO("a triangle behind the origin (at t = -3, tmin = 0): " << result_text(behind_origin) << " (expected a miss)");
  const std::string hint =
      (before_tmin.hit || behind_origin.hit)
          ? std::string("classic mistake: t is not checked against ray.tmin: hits behind the ray's origin count, so "
                        "what lies behind a surface point blocks its light.")
      : beyond_tmax.hit ? std::string("classic mistake: t is checked against ray.tmax (or not at all) instead of the "
                                      "tmax argument, the closest hit found so far.")
                        : std::string();
  INFO(hint);
  REQUIRE(in_window.hit);
  CHECK(in_window.t == doctest::Approx(3.0f));
  CHECK(!before_tmin.hit);
  CHECK(!behind_origin.hit);
  CHECK(!beyond_tmax.hit);
}

TEST_CASE("LAB02.1 a triangle seen from its back is hit too" * doctest::description("points=10")) {
  const Table t = under_test();
  const rc::TrianglePoints front = facing_triangle(3.0f);
  const rc::TrianglePoints back = {front.p0, front.p2, front.p1};  // clockwise seen from the origin
  const rc::Ray ray = ray_down_z();
  const Result f = call(t.intersect, ray, front, ray.tmax);
  const Result b = call(t.intersect, ray, back, ray.tmax);
  INFO("the counter-clockwise " << tri_text(front) << ": " << result_text(f));
  INFO("the same triangle clockwise, " << tri_text(back) << ": " << result_text(b));
  INFO("expected both hit at t = 3; the clockwise one with b1 = 0.5, b2 = 0.25 (p1 and p2 swapped)");
  const std::string hint = (f.hit && !b.hit) ? std::string(
      "classic mistake: det < 0 is rejected (back-face culling). The ray caster draws both faces, and a shadow ray "
      "meets its blocker from behind as often as not.") : std::string();
  INFO(hint);
  REQUIRE(f.hit);
  REQUIRE(b.hit);
  CHECK(b.t == doctest::Approx(3.0f));
  CHECK(b.b1 == doctest::Approx(0.5f));
  CHECK(b.b2 == doctest::Approx(0.25f));
}

TEST_CASE("LAB02.2 shadow rays from the offset origin never hit their own triangle" *
          doctest::description("points=15")) {
  const Table t = under_test();
  // 20 triangles of size ~1 around (0.5 0.3 -2), tilted every way.
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<rc::TrianglePoints> tris;
  for (int i = 0; i < 20; ++i) {
    const Vec3 c(0.5f + 0.5f * u(rng), 0.3f + 0.5f * u(rng), -2.0f + 0.5f * u(rng));
    tris.push_back({c + Vec3(u(rng), u(rng), u(rng)), c + Vec3(u(rng), u(rng), u(rng)), c + Vec3(u(rng), u(rng), u(rng))});
  }
  const Acne a = count_acne(t.shadow_origin, tris, 100, 7u);
  INFO(acne_text(a));
  INFO("expected no self-hit, every origin on n's side, none moved more than 1e-4 * max(1, max |p_i|)");
  INFO(acne_hint(a));
  REQUIRE(a.rays > 5000);
  CHECK(a.self_hits + a.wrong_side + a.too_far == 0);
}

TEST_CASE("LAB02 the lab scene with shadows: every pixel as the reference's" * doctest::description("points=5")) {
  // Moller-Trumbore and the reference's watertight test round differently: a correct
  // solution may differ in a pixel or two exactly on an edge, nowhere else.
  const ImageComparison c = compare_with_reference(under_test(), "shadow", 160, 90, 0.02f);
  const int allowed = c.pixels / 1000;
  INFO("rendered the built-in scene 'shadow' at 160x90 with shadow rays: "
       << c.different << " of " << c.pixels << " pixels differ from the reference's (another triangle, or a colour off by "
       << "more than 0.02: lit where it is shadowed, or the reverse)"
       << (c.different ? " (first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) + ": yours " +
                             id_text(c.first_got) + " " + text(c.first_got_color) + ", the reference's " +
                             id_text(c.first_expected) + " " + text(c.first_expected_color) + ")"
                       : std::string()));
  INFO("expected at most " << allowed << " (0.1%: rounding exactly on an edge)");
  INFO("see it: renderlab --lab 02 (view A yours, view B the reference, and their difference)");
  CHECK(c.different <= allowed);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab02
