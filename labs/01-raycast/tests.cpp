// LAB01 visible tests: what `renderlab grade --lab 01` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which.
#include "lab01.h"
#include "lab01_tests.h"

#include "../framework/labs.h"

#include <doctest/doctest.h>

namespace rlab::labs::lab01 {

TEST_SUITE("lab01 visible") {

TEST_CASE("LAB01.1 one triangle: a ray through it hits at t = 3 with barycentrics (0.25 0.5)" *
          doctest::description("points=15")) {
  const Table t = under_test();
  const std::vector<rc::TrianglePoints> tris{facing_triangle(3.0f)};
  const rc::Ray ray = ray_down_z();
  const rc::Hit hit = t.closest_hit(tris, ray, t.intersect);
  INFO("closest_hit({one triangle at z = -3}, ray from (0 0 0) along (0 0 -1)) returned " << describe(hit));
  INFO("expected triangle 0, t = 3, b1 = 0.25, b2 = 0.5 (hand-computed)");
  REQUIRE(hit.triangle == 0u);
  CHECK(hit.t == doctest::Approx(3.0f));
  CHECK(hit.b1 == doctest::Approx(0.25f));
  CHECK(hit.b2 == doctest::Approx(0.5f));
}

TEST_CASE("LAB01.1 a ray beside the triangle misses it and a ray through it does not" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const std::vector<rc::TrianglePoints> tris{facing_triangle(3.0f)};
  rc::Ray beside = ray_down_z();
  beside.origin = Vec3(5.0f, 0.0f, 0.0f);
  const rc::Hit miss = t.closest_hit(tris, beside, t.intersect);
  const rc::Hit none = t.closest_hit({}, ray_down_z(), t.intersect);
  const rc::Hit hit = t.closest_hit(tris, ray_down_z(), t.intersect);
  INFO("ray from (5 0 0): " << describe(miss) << "; no triangles at all: " << describe(none)
                            << "; ray from (0 0 0): " << describe(hit));
  INFO("expected: a miss (triangle 0xFFFFFFFF, t = infinity), a miss, and triangle 0 at t = 3");
  CHECK(!miss.valid());
  CHECK(miss.t == kInfinity);
  CHECK(!none.valid());
  CHECK(hit.triangle == 0u);
}

TEST_CASE("LAB01.1 two triangles with the nearer one first in the list: the nearer one wins" *
          doctest::description("points=20")) {
  const Table t = under_test();
  const std::vector<rc::TrianglePoints> tris{facing_triangle(2.0f), facing_triangle(6.0f)};
  const rc::Hit hit = t.closest_hit(tris, ray_down_z(), t.intersect);
  INFO("closest_hit({triangle 0 at t = 2, triangle 1 at t = 6}, ray along -z) returned " << describe(hit));
  INFO("expected triangle 0 at t = 2");
  const std::string hint = (hit.triangle == 1u) ? std::string("classic mistake: the last triangle hit wins. When a closer triangle is found, "
         "tclosest must become its t; the slide's loop (lines 008-009) never updates it.") : std::string();
  INFO(hint);
  CHECK(hit.triangle == 0u);
  CHECK(hit.t == doctest::Approx(2.0f));
}

TEST_CASE("LAB01.1 two triangles with the nearer one last in the list: the nearer one wins" *
          doctest::description("points=15")) {
  const Table t = under_test();
  const std::vector<rc::TrianglePoints> tris{facing_triangle(6.0f), facing_triangle(2.0f)};
  const rc::Hit hit = t.closest_hit(tris, ray_down_z(), t.intersect);
  INFO("closest_hit({triangle 0 at t = 6, triangle 1 at t = 2}, ray along -z) returned " << describe(hit));
  INFO("expected triangle 1 at t = 2");
  const std::string hint = (hit.triangle == 0u) ? std::string("classic mistake: returning the first triangle hit. Keep looking: a later triangle "
         "in the list may be closer.") : std::string();
  INFO(hint);
  CHECK(hit.triangle == 1u);
  CHECK(hit.t == doctest::Approx(2.0f));
}

TEST_CASE("LAB01.1 the lab scene: every pixel sees the reference's triangle" *
          doctest::description("points=10")) {
  const ImageComparison c = compare_with_reference(under_test(), "cycle", 160, 90);
  INFO("rendered the built-in scene 'cycle' at 160x90 with the readable ray caster: "
       << c.different << " of " << c.pixels << " pixels see another triangle than the reference's"
       << (c.different ? " (first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) +
                             ": yours " + id_text(c.first_got) + ", the reference's " + id_text(c.first_expected) + ")"
                       : std::string()));
  INFO("see it: renderlab --lab 01 (view A yours, view B the reference, and their difference)");
  CHECK(c.different == 0);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab01
