// LAB04 hidden tests (staff only: scripts/make-handout.sh leaves this file out). Graded with
// `renderlab grade --tests all`; Gradescope shows them after the grades are published.
// shade() is given the reference's pieces, so only LAB04.5 is tested in its tests.
#include "lab04.h"
#include "lab04_tests.h"

#include <doctest/doctest.h>

#include <random>

namespace rlab::labs::lab04 {

namespace {

// The point of the visible shade() test: p = 0, n = v = +z, d = (0.5 0.25 1), s = 0.5, x = 2.
lab::ShadePoint test_point() {
  lab::ShadePoint q;
  q.p = Vec3(0.0f), q.n = Vec3(0.0f, 0.0f, 1.0f), q.v = Vec3(0.0f, 0.0f, 1.0f);
  q.d = Vec3(0.5f, 0.25f, 1.0f), q.s = Vec3(0.5f), q.x = 2.0f;
  return q;
}

}  // namespace

TEST_SUITE("lab04 hidden") {

TEST_CASE("LAB04.5 the ambient term is added as is and not multiplied by d" * doctest::description("points=10")) {
  const Table t = under_test();
  const lab::ShadePoint q = test_point();
  const Vec3 ambient(0.1f, 0.2f, 0.3f);
  const Vec3 alone = t.shade(q, ambient, {}, lab::reference_terms());
  const Vec3 lit = t.shade(q, ambient, {point_light_at(Vec3(0.0f, 4.0f, 3.0f), Vec3(1.0f, 2.0f, 0.5f))},
                           lab::reference_terms());
  INFO("shade(d = (0.5 0.25 1), L_a = (0.1 0.2 0.3), no lights) returned " << text(alone)
                                                                        << "; with the visible test's light: " << text(lit));
  INFO("expected (0.1 0.2 0.3) = L_a, and (0.8 1.3 0.8) = L_a + (0.7 1.1 0.5)");
  const std::string hint = near(alone, q.d * ambient) ? std::string("classic mistake: the ambient term is multiplied by d; "
                                                                    "the slide adds L_a as is: L = L_a + sum_i ...")
                                                      : std::string();
  INFO(hint);
  CHECK(near(alone, ambient));
  CHECK(near(lit, Vec3(0.8f, 1.3f, 0.8f)));
}

TEST_CASE("LAB04.5 three lights add up: red from above and green from the front and blue from below" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const std::vector<Light> lights{point_light_at(Vec3(0.0f, 4.0f, 3.0f), Vec3(1.0f, 0.0f, 0.0f)),
                                  directional_light(Vec3(0.0f, 0.0f, -1.0f), Vec3(0.0f, 1.0f, 0.0f)),
                                  point_light_at(Vec3(0.0f, -4.0f, 3.0f), Vec3(0.0f, 0.0f, 1.0f))};
  const Vec3 got = t.shade(test_point(), Vec3(0.0f), lights, lab::reference_terms());
  INFO("shade(d = (0.5 0.25 1), s = 0.5, x = 2, n = v = (0 0 1), no ambient, a red point light at (0 4 3), a green "
       "directional light along (0 0 -1), a blue point light at (0 -4 3)) returned " << text(got));
  INFO("expected (0.7 0.75 1): red 0.3 + 0.4, green 0.25 + 0.5, blue 0.6 + 0.4 (each light's diffuse + specular)");
  std::string hint;
  if (near(got, Vec3(0.7f, 0.0f, 0.0f))) hint = "classic mistake: only the first light is used; the lights add up (sum over i)";
  else if (near(got, Vec3(0.0f, 0.0f, 1.0f))) hint = "classic mistake: only the last light counts: add each light's terms to the sum, do not assign";
  INFO(hint);
  CHECK(near(got, Vec3(0.7f, 0.75f, 1.0f)));
}

TEST_CASE("LAB04.2 halfway: l = -v gives the zero vector and not NaN" * doctest::description("points=5")) {
  const Table t = under_test();
  const Vec3 opposite = t.halfway(Vec3(0.0f, 0.0f, 1.0f), Vec3(0.0f, 0.0f, -1.0f));
  const Vec3 same = t.halfway(Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, 1.0f, 0.0f));
  INFO("halfway(l = (0 0 1), v = (0 0 -1)) returned " << text(opposite) << "; halfway(l = v = (0 1 0)) returned "
                                                      << text(same));
  INFO("expected (0 0 0): l + v = 0 has no direction, and the specular term must vanish there; and (0 1 0)");
  const bool nan = std::isnan(opposite.x) || std::isnan(opposite.y) || std::isnan(opposite.z);
  const std::string hint = nan ? std::string("classic mistake: dividing by |l + v| = 0 gives NaN, which turns the whole pixel "
                                             "NaN; return the zero vector when l + v is zero")
                               : std::string();
  INFO(hint);
  CHECK(opposite == Vec3(0.0f));
  CHECK(near(same, Vec3(0.0f, 1.0f, 0.0f)));
}

TEST_CASE("LAB04.5 point lights have no distance falloff: as bright at distance 10 as at 2" *
          doctest::description("points=5")) {
  const Table t = under_test();
  lab::ShadePoint q = test_point();
  q.s = Vec3(0.0f);
  const Vec3 at2 = t.shade(q, Vec3(0.0f), {point_light_at(Vec3(0.0f, 0.0f, 2.0f))}, lab::reference_terms());
  const Vec3 at10 = t.shade(q, Vec3(0.0f), {point_light_at(Vec3(0.0f, 0.0f, 10.0f))}, lab::reference_terms());
  INFO("shade(d = (0.5 0.25 1), s = 0, a white point light along the normal at distance 2) returned "
       << text(at2) << "; at distance 10: " << text(at10));
  INFO("expected (0.5 0.25 1) both times: d I max(0, n . l) with n . l = 1");
  const std::string hint = (at10.z < at2.z * 0.5f && at2.z > 0.0f)
                               ? std::string("classic mistake: a distance falloff (1 / r^2); the lecture's lights have none")
                               : std::string();
  INFO(hint);
  CHECK(near(at2, Vec3(0.5f, 0.25f, 1.0f)));
  CHECK(near(at10, Vec3(0.5f, 0.25f, 1.0f)));
}

TEST_CASE("LAB04.5 2000 random points under 1 to 4 random lights: the reference's colours" *
          doctest::description("points=5")) {
  const Table t = under_test();
  const Table r = reference();
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(0.0f, 1.0f);
  const auto unit = [&] {
    Vec3 v;
    do v = Vec3(u(rng), u(rng), u(rng));
    while (glm::dot(v, v) < 0.01f || glm::dot(v, v) > 1.0f);
    return glm::normalize(v);
  };
  int wrong = 0;
  std::string first;
  for (int i = 0; i < 2000; ++i) {
    lab::ShadePoint q;
    q.p = 3.0f * Vec3(u(rng), u(rng), u(rng));
    q.n = unit(), q.v = unit();
    q.d = Vec3(pos(rng), pos(rng), pos(rng)), q.s = Vec3(pos(rng), pos(rng), pos(rng));
    q.x = 1.0f + 99.0f * pos(rng);
    const Vec3 ambient = 0.1f * Vec3(pos(rng), pos(rng), pos(rng));
    std::vector<Light> lights(size_t(1 + i % 4));
    for (Light& l : lights)
      l = pos(rng) < 0.7f ? point_light_at(5.0f * Vec3(u(rng), u(rng), u(rng)), Vec3(pos(rng), pos(rng), pos(rng)))
                          : directional_light(unit(), Vec3(pos(rng), pos(rng), pos(rng)));
    const Vec3 got = t.shade(q, ambient, lights, lab::reference_terms());
    const Vec3 want = r.shade(q, ambient, lights, lab::reference_terms());
    if (!near(got, want, 1e-4f) && !wrong++)
      first = "point " + std::to_string(i) + " (" + std::to_string(lights.size()) + " lights): yours " + text(got) +
              ", the reference's " + text(want);
  }
  INFO(wrong << " of 2000 points differ from the reference by more than 1e-4" << (wrong ? "; first: " + first : std::string()));
  CHECK(wrong == 0);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab04
