// LAB09 visible tests: what `renderlab grade --lab 09` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which.
#include "lab09.h"
#include "lab09_tests.h"

#include <doctest/doctest.h>

namespace rlab::labs::lab09 {

namespace {

bool near(Vec3 a, Vec3 b, float tolerance = 1e-5f) {
  return std::fabs(a.x - b.x) <= tolerance && std::fabs(a.y - b.y) <= tolerance && std::fabs(a.z - b.z) <= tolerance;
}

// The classic mistake behind a wrong weight triple, if one explains it.
std::string weights_hint(Vec3 got, Vec3 want) {
  if (near(got, Vec3(want.y, want.z, want.x)))
    return "classic mistake: the weights in the slide's order. With e1 = p2 - p1, e2 = p3 - p1, e3 = p - p1 the "
           "slide's alpha1 is the weight of p2, alpha2 that of p3 and alpha3 = 1 - alpha1 - alpha2 that of p1: return "
           "(alpha3, alpha1, alpha2).";
  if (!near(got, Vec3(-1.0f)))
    return "classic mistake (if you followed the slide's labels): e1 = p3 - p, e2 = p2 - p, e3 = p1 - p do not fit the "
           "formula; it needs e1 = p2 - p1, e2 = p3 - p1, e3 = p - p1 (LaValle's book).";
  return "";
}

}  // namespace

TEST_SUITE("lab09 visible") {

TEST_CASE("LAB09.1 the weights of the vertices and of a point inside" * doctest::description("points=15")) {
  const Table t = under_test();
  const Vec2 p1(0.0f, 0.0f), p2(4.0f, 0.0f), p3(0.0f, 4.0f);
  struct Case {
    Vec2 p;
    Vec3 want;
  };
  // p = w1 p1 + w2 p2 + w3 p3: here w2 = x / 4, w3 = y / 4, w1 = 1 - w2 - w3.
  const Case cases[] = {{p1, {1, 0, 0}}, {p2, {0, 1, 0}}, {p3, {0, 0, 1}}, {{1.0f, 2.0f}, {0.25f, 0.25f, 0.5f}},
                        {{4.0f / 3.0f, 4.0f / 3.0f}, {1.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f}}};
  int wrong = 0;
  std::string hint;
  for (const Case& c : cases) {
    const Vec3 got = t.barycentric(c.p, p1, p2, p3);
    if (near(got, c.want)) continue;
    ++wrong;
    if (hint.empty()) hint = weights_hint(got, c.want);
    INFO("barycentric(p = " << text(c.p) << ", p1 = (0 0), p2 = (4 0), p3 = (0 4)) returned " << text(got) << "; expected "
                            << text(c.want) << " (the weights of p1, p2, p3; hand-computed: w2 = x / 4, w3 = y / 4)");
    CHECK(near(got, c.want));
  }
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB09.1 a point outside has a negative weight and a point on an edge a zero one" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Vec2 p1(0.0f, 0.0f), p2(4.0f, 0.0f), p3(0.0f, 4.0f);
  const Vec3 beyond = t.barycentric({5.0f, 1.0f}, p1, p2, p3), left = t.barycentric({-1.0f, 1.0f}, p1, p2, p3),
             edge = t.barycentric({2.0f, 2.0f}, p1, p2, p3);
  INFO("p1 = (0 0), p2 = (4 0), p3 = (0 4): p = (5 1) gave " << text(beyond) << " (expected (-0.5 1.25 0.25)); p = (-1 1) gave "
       << text(left) << " (expected (1 -0.25 0.25)); p = (2 2), on the edge p2 p3, gave " << text(edge)
       << " (expected (0 0.5 0.5), exactly 0 for p1)");
  INFO(weights_hint(edge, Vec3(0.0f, 0.5f, 0.5f)));
  CHECK(near(beyond, Vec3(-0.5f, 1.25f, 0.25f)));
  CHECK(near(left, Vec3(1.0f, -0.25f, 0.25f)));
  CHECK(edge.x == 0.0f);
  CHECK(near(edge, Vec3(0.0f, 0.5f, 0.5f)));
}

TEST_CASE("LAB09.2 the pixel box of a triangle inside and across the image border" * doctest::description("points=15")) {
  const Table t = under_test();
  struct Case {
    Vec2 a, b, c;
    lab::PixelBox want;
    std::string why;
  };
  const Case cases[] = {
      {{2.2f, 3.7f}, {10.6f, 4.1f}, {5.0f, 9.5f}, {2, 4, 10, 9},
       "centres x + 0.5 in [2.2, 10.6]: x = 2..10; y + 0.5 in [3.7, 9.5]: y = 4..9 (9.5 itself counts)"},
      {{-3.2f, -1.0f}, {6.7f, 2.0f}, {1.0f, 30.0f}, {0, 0, 6, 19}, "clipped to the 20x20 image: x = 0..6, y = 0..19"},
  };
  int wrong = 0;
  bool half = false;
  for (const Case& c : cases) {
    const lab::PixelBox got = t.bounding_box(c.a, c.b, c.c, 20, 20);
    if (got == c.want) continue;
    ++wrong;
    half |= got.x0 == c.want.x0 + 1 || got.y0 == c.want.y0 + 1 || got.x1 == c.want.x1 + 1;
    INFO("bounding_box(" << text(c.a) << ", " << text(c.b) << ", " << text(c.c) << ", 20, 20) returned " << box_text(got)
                         << "; expected " << box_text(c.want) << ": " << c.why);
    CHECK(got == c.want);
  }
  const lab::PixelBox off = t.bounding_box({25.0f, 1.0f}, {30.0f, 2.0f}, {27.0f, 8.0f}, 20, 20);
  INFO("a triangle right of the 20x20 image, x in [25, 30]: " << box_text(off) << " (expected an empty box)");
  CHECK(off.empty());
  const std::string hint = half ? std::string(
      "classic mistake: the box of the corners, not of the pixel centres. Pixel x is a candidate when x + 0.5 lies in "
      "[min, max]: x from ceil(min - 0.5) to floor(max - 0.5).") : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB09.2 a needle triangle thinner than a pixel keeps its column" * doctest::description("points=10")) {
  const Table t = under_test();
  const Vec2 a(3.3f, 1.2f), b(3.7f, 1.4f), c(3.52f, 9.1f);
  const lab::PixelBox got = t.bounding_box(a, b, c, 20, 20);
  const lab::PixelBox want{3, 1, 3, 8};
  INFO("bounding_box(" << text(a) << ", " << text(b) << ", " << text(c) << ", 20, 20) returned " << box_text(got)
                       << "; expected " << box_text(want)
                       << ": the centre 3.5 of column 3 lies in [3.3, 3.7], the row centres 1.5..8.5 in [1.2, 9.1]");
  const std::string hint = got.x0 > got.x1 && got.y0 <= got.y1 ? std::string(
      "classic mistake: the box from ceil(min) to floor(max): for the needle x in [3.3, 3.7] that is 4..3, empty, and "
      "the triangle vanishes although the centre of column 3 is inside it.") : std::string();
  INFO(hint);
  CHECK(got == want);
}

TEST_CASE("LAB09.3 pixel centres inside the triangle are covered and those outside are not" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Fixed f = snap({2.2f, 3.7f}, {10.6f, 4.1f}, {5.0f, 9.5f});
  struct Case {
    int x, y;
    bool inside;
  };
  const Case cases[] = {{5, 5, true}, {7, 5, true}, {4, 7, true}, {1, 1, false}, {15, 5, false}, {9, 8, false}, {2, 4, false}};
  int wrong = 0;
  for (const Case& c : cases) {
    const bool got = t.covers(f.x, f.y, c.x, c.y);
    if (got == c.inside) continue;
    ++wrong;
    INFO("covers(the triangle (2.2 3.7) (10.6 4.1) (5 9.5) in 24.8 fixed point, pixel " << c.x << ", " << c.y
                                                                                        << ") returned " << got
                                                                                        << "; expected " << c.inside);
    CHECK(got == c.inside);
  }
  CHECK(wrong == 0);
}

TEST_CASE("LAB09.3 two triangles tiling a square cover each pixel exactly once" * doctest::description("points=10")) {
  const Table t = under_test();
  // Corners on pixel centres, so the sides and the diagonal pass exactly through centres.
  const Vec2 a{10.5f, 10.5f}, b{40.5f, 10.5f}, c{40.5f, 40.5f}, d{10.5f, 40.5f};
  for (bool flip : {false, true}) {
    const std::vector<Fixed> tris = flip ? std::vector<Fixed>{snap(a, b, d), snap(b, c, d)}
                                         : std::vector<Fixed>{snap(a, b, c), snap(a, c, d)};
    const Coverage cov = count_coverage(t.covers, tris, 64);
    INFO("the square (10.5 10.5)-(40.5 40.5) split along its " << std::string(flip ? "other " : "") << "diagonal: "
                                                              << coverage_text(cov));
    INFO("expected 900 pixels (columns and rows 10..39: the top and left sides are in, bottom and right out), each once");
    INFO(coverage_hint(cov));
    CHECK(cov.covered == 900);
    CHECK(cov.twice == 0);
    CHECK(cov.holes == 0);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab09
