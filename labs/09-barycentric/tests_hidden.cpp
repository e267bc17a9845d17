// LAB09 hidden tests (staff only: scripts/make-handout.sh leaves this file out). Graded with
// `renderlab grade --tests all`; Gradescope shows them after the grades are published.
#include "lab09.h"
#include "lab09_tests.h"

#include <doctest/doctest.h>

#include <array>
#include <random>

namespace rlab::labs::lab09 {

TEST_SUITE("lab09 hidden") {

TEST_CASE("LAB09.1 2000 random triangles and points: the weights of exact edge functions" *
          doctest::description("points=10")) {
  const Table t = under_test();
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 100.0f), r(-0.3f, 1.3f);
  int wrong = 0, tested = 0;
  bool never_inside = true;  // (-1 -1 -1) every time: the skeleton, no mistake to name
  std::string first;
  for (int i = 0; tested < 2000 && i < 100000; ++i) {
    const Vec2 a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)};
    if (std::fabs(edge_function(a, b, c)) < 500.0f) continue;  // well-shaped (needles: README)
    const float r1 = r(rng), r2 = r(rng);
    const Vec2 p = a + r1 * (b - a) + r2 * (c - a);
    // The truth: edge functions in double (the weight of a is E(b, c, p) / E(a, b, c)).
    auto e = [](glm::dvec2 pa, glm::dvec2 pb, glm::dvec2 pp) {
      return (pb.x - pa.x) * (pp.y - pa.y) - (pb.y - pa.y) * (pp.x - pa.x);
    };
    const glm::dvec2 da(a), db(b), dc(c), dp(p);
    const double area = e(da, db, dc);
    const glm::dvec3 want(e(db, dc, dp) / area, e(dc, da, dp) / area, e(da, db, dp) / area);
    const Vec3 got = t.barycentric(p, a, b, c);
    ++tested;
    never_inside &= got == Vec3(-1.0f);
    // The dot-product formula in float is good to ~1e-3 on fair triangles (tests/test_raster.cpp).
    if (glm::length(glm::dvec3(got) - want) <= 1e-2) continue;
    if (!wrong++)
      first = "barycentric(" + text(p) + ", " + text(a) + ", " + text(b) + ", " + text(c) + ") returned " + text(got) +
              "; expected " + text(Vec3(want));
  }
  INFO(wrong << " of " << tested << " differ from the exact weights by more than 0.01" << (wrong ? "; first: " + first : std::string()));
  const std::string hint = wrong && !never_inside ? std::string(
      "classic mistake: the slide's labels or its order of the weights (README.md, \"The slide's labels\").") : std::string();
  INFO(hint);
  CHECK(tested == 2000);
  CHECK(wrong == 0);
}

TEST_CASE("LAB09.2 2000 random triangles across the border of a 64x48 image: the reference's boxes" *
          doctest::description("points=5")) {
  const Table t = under_test();
  std::mt19937 rng(10);
  std::uniform_real_distribution<float> u(-20.0f, 84.0f);
  int wrong = 0, nonempty = 0;
  std::string first;
  for (int i = 0; i < 2000; ++i) {
    // On the 24.8 grid, as the rasterizer snaps them; some are needles of width < 1.
    auto grid = [](float v) { return std::nearbyint(v * 256.0f) / 256.0f; };
    const float x = u(rng), y = u(rng);
    const Vec2 a{grid(x), grid(y)};
    const Vec2 b = i % 3 == 0 ? Vec2{grid(x + 0.6f * (u(rng) - 32.0f) / 52.0f), grid(u(rng))} : Vec2{grid(u(rng)), grid(u(rng))};
    const Vec2 c = i % 3 == 0 ? Vec2{grid(x + 0.3f), grid(u(rng))} : Vec2{grid(u(rng)), grid(u(rng))};
    const lab::PixelBox got = t.bounding_box(a, b, c, 64, 48), want = lab::reference_bounding_box(a, b, c, 64, 48);
    nonempty += !want.empty();
    if ((got.empty() && want.empty()) || got == want) continue;
    if (!wrong++)
      first = "bounding_box(" + text(a) + ", " + text(b) + ", " + text(c) + ", 64, 48) returned " + box_text(got) +
              "; expected " + box_text(want);
  }
  INFO(wrong << " of 2000 boxes differ" << (wrong ? "; first: " + first : std::string()));
  INFO("a box holds the pixels x whose centre x + 0.5 lies in [min, max], clipped to the image");
  CHECK(nonempty > 1000);
  CHECK(wrong == 0);
}

TEST_CASE("LAB09.3 a fan of 64 triangles around a pixel centre covers each pixel once" *
          doctest::description("points=5")) {
  const Table t = under_test();
  const Vec2 centre{32.5f, 32.5f};
  const float radius = 20.0f;
  std::vector<Fixed> fan;
  for (int i = 0; i < 64; ++i) {
    const float a0 = 2 * kPi * float(i) / 64, a1 = 2 * kPi * float(i + 1) / 64;
    fan.push_back(snap(centre, centre + radius * Vec2(std::cos(a0), std::sin(a0)),
                       centre + radius * Vec2(std::cos(a1), std::sin(a1))));
  }
  const Coverage cov = count_coverage(t.covers, fan, 64);
  int at_centre = 0;
  for (const Fixed& f : fan) at_centre += t.covers(f.x, f.y, 32, 32);
  INFO("64 triangles around the pixel centre (32.5 32.5): " << coverage_text(cov) << "; the centre pixel, a vertex of all 64, covered "
                                                            << at_centre << " times");
  INFO("expected every pixel of the disc once and the centre once");
  INFO(coverage_hint(cov));
  CHECK(cov.covered > 1000);
  CHECK(cov.twice == 0);
  CHECK(cov.holes == 0);
  CHECK(at_centre == 1);
}

TEST_CASE("LAB09 the lab scene with both inside tests: every pixel as the reference's" *
          doctest::description("points=10")) {
  const Table t = under_test();
  for (InsideTest inside : {InsideTest::edge_function, InsideTest::barycentric}) {
    const ImageComparison c = compare_with_reference(t, "showcase", 160, 90, inside, 1e-5f);
    // The lecture's formula may round differently from the reference's in another order of
    // operations: allow 0.1% of the pixels (edges) there; the edge functions are exact.
    const int allowed = inside == InsideTest::barycentric ? c.pixels / 1000 : 0;
    INFO("the built-in scene 'showcase' at 160x90, inside test "
         << std::string(inside == InsideTest::barycentric ? "barycentric (LAB09.1)" : "edge functions (LAB09.3)") << ": "
         << comparison_text(c) << "; expected at most " << allowed);
    INFO("see it: renderlab --lab 09 (view A yours, view B the reference, and their difference; the inside test in the "
         "pipeline panel)");
    const std::string hint = c.twice ? std::string("classic mistake: no top-left rule: pixel centres on shared edges are "
                                                   "inside both triangles (one more in the map view's 'coverage').")
                                     : std::string();
    INFO(hint);
    CHECK(c.different <= allowed);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab09
