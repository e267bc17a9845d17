// LAB01 hidden tests (staff only: scripts/make-handout.sh leaves this file out). Graded with
// `renderlab grade --tests all`; Gradescope shows them after the grades are published.
#include "lab01.h"
#include "lab01_tests.h"

#include <doctest/doctest.h>

#include <random>

namespace rlab::labs::lab01 {

TEST_SUITE("lab01 hidden") {

TEST_CASE("LAB01.1 two triangles hit at exactly the same t: the lower id wins" *
          doctest::description("points=10")) {
  const Table t = under_test();
  // The same triangle twice: both are hit at exactly the same t.
  const std::vector<rc::TrianglePoints> tris{facing_triangle(4.0f), facing_triangle(4.0f)};
  const rc::Hit hit = t.closest_hit(tris, ray_down_z(), t.intersect);
  INFO("closest_hit({two copies of a triangle at t = 4}) returned " << describe(hit));
  INFO("expected triangle 0 (ray.h's tie rule: the lower id, so that every algorithm agrees)");
  const std::string hint = (hit.triangle == 1u) ? std::string("classic mistake: comparing with <= lets the later triangle win a tie") : std::string();
  INFO(hint);
  CHECK(hit.triangle == 0u);
}

TEST_CASE("LAB01.1 a triangle beyond ray.tmax is not hit and one before it is" *
          doctest::description("points=10")) {
  const Table t = under_test();
  rc::Ray ray = ray_down_z();
  ray.tmax = 5.0f;
  const rc::Hit far = t.closest_hit({facing_triangle(8.0f)}, ray, t.intersect);
  const rc::Hit near = t.closest_hit({facing_triangle(8.0f), facing_triangle(4.0f)}, ray, t.intersect);
  INFO("ray along -z with tmax = 5: a triangle at t = 8 gave " << describe(far)
                                                               << "; triangles at t = 8 and t = 4 gave " << describe(near));
  INFO("expected a miss, then triangle 1 at t = 4");
  const std::string hint = (far.valid()) ? std::string("classic mistake: tclosest starts at infinity instead of ray.tmax (the far plane)") : std::string();
  INFO(hint);
  CHECK(!far.valid());
  CHECK(near.triangle == 1u);
}

TEST_CASE("LAB01.1 2000 random rays through a soup of 60 triangles: the reference's hits" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Table r = reference();
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<rc::TrianglePoints> soup;
  for (int i = 0; i < 60; ++i) {
    const Vec3 c(u(rng), u(rng), -3.0f + u(rng));
    soup.push_back({c + 0.5f * Vec3(u(rng), u(rng), u(rng)), c + 0.5f * Vec3(u(rng), u(rng), u(rng)),
                    c + 0.5f * Vec3(u(rng), u(rng), u(rng))});
  }
  int wrong = 0;
  std::string first;
  for (int i = 0; i < 2000; ++i) {
    rc::Ray ray;
    ray.direction = glm::normalize(Vec3(0.4f * u(rng), 0.4f * u(rng), -1.0f));
    ray.tmin = 0.1f;
    ray.tmax = 100.0f;
    const rc::Hit got = t.closest_hit(soup, ray, t.intersect), want = r.closest_hit(soup, ray, r.intersect);
    if (got.triangle != want.triangle || got.t != want.t) {
      if (!wrong++) first = "ray " + std::to_string(i) + ": yours " + describe(got) + ", the reference's " + describe(want);
    }
  }
  INFO(wrong << " of 2000 rays differ from the reference" << (wrong ? "; first: " + first : std::string()));
  CHECK(wrong == 0);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab01
