// LAB04 visible tests: what `renderlab grade --lab 04` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. The expected values are
// hand-computed (3-4-5 triangles: every cosine is a short decimal).
#include "lab04.h"
#include "lab04_tests.h"

#include <doctest/doctest.h>

namespace rlab::labs::lab04 {

TEST_SUITE("lab04 visible") {

TEST_CASE("LAB04.1 lambert: 1 for a light along the normal and 0.5 at 60 degrees" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Vec3 n(0.0f, 0.0f, 1.0f), along(0.0f, 0.0f, 1.0f), at60(0.8660254f, 0.0f, 0.5f);
  const float a = t.lambert(n, along), b = t.lambert(n, at60);
  INFO("lambert(n = (0 0 1), l = (0 0 1)) returned " << text(a) << "; lambert(n = (0 0 1), l = (0.866 0 0.5)) returned "
                                                     << text(b));
  INFO("expected 1 and 0.5: max(0, n . l) = cos(angle between n and l)");
  CHECK(near(a, 1.0f));
  CHECK(near(b, 0.5f));
}

TEST_CASE("LAB04.1 lambert: a light behind the surface gives 0 and not a negative value" *
          doctest::description("points=5")) {
  const Table t = under_test();
  const Vec3 n(0.0f, 0.0f, 1.0f), behind(0.0f, 0.0f, -1.0f), lit(0.6f, 0.0f, 0.8f);
  const float a = t.lambert(n, behind), b = t.lambert(n, lit);
  INFO("lambert(n = (0 0 1), l = (0 0 -1)) returned " << text(a) << "; lambert(n = (0 0 1), l = (0.6 0 0.8)) returned "
                                                      << text(b));
  INFO("expected 0 (the light is behind the surface) and 0.8");
  const std::string hint = a < 0.0f ? std::string("classic mistake: max(0, n . l) forgotten: a light behind the surface "
                                                  "must add nothing, not subtract light")
                                    : std::string();
  INFO(hint);
  CHECK(a == 0.0f);
  CHECK(near(b, 0.8f));
}

TEST_CASE("LAB04.2 halfway: the unit vector halfway between l and v" * doctest::description("points=10")) {
  const Table t = under_test();
  const Vec3 a = t.halfway(Vec3(1.0f, 0.0f, 0.0f), Vec3(0.0f, 1.0f, 0.0f));
  const Vec3 b = t.halfway(Vec3(0.0f, 0.0f, 1.0f), Vec3(0.6f, 0.0f, 0.8f));
  INFO("halfway(l = (1 0 0), v = (0 1 0)) returned " << text(a) << "; halfway(l = (0 0 1), v = (0.6 0 0.8)) returned "
                                                     << text(b));
  INFO("expected (0.707107 0.707107 0) and (0.316228 0 0.948683): (l + v) / |l + v|, of length 1");
  std::string hint;
  if (near(a, Vec3(1.0f, 1.0f, 0.0f)) || near(b, Vec3(0.6f, 0.0f, 1.8f)))
    hint = "classic mistake: the halfway vector is not normalised: divide l + v by its length |l + v|";
  else if (near(a, Vec3(0.7071068f, -0.7071068f, 0.0f)) || near(a, Vec3(-0.7071068f, 0.7071068f, 0.0f)))
    hint = "classic mistake: l - v instead of l + v (both point away from the surface: to the light and to the eye)";
  INFO(hint);
  CHECK(near(a, Vec3(0.7071068f, 0.7071068f, 0.0f)));
  CHECK(near(b, Vec3(0.3162278f, 0.0f, 0.9486833f)));
}

TEST_CASE("LAB04.3 blinn_phong: max(0 n.b) to the power x and 0 when n.b is negative" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Vec3 n(0.0f, 0.0f, 1.0f);
  const float a = t.blinn_phong(n, Vec3(0.0f, 0.0f, 1.0f), 50.0f);
  const float b = t.blinn_phong(n, Vec3(0.8f, 0.0f, 0.6f), 2.0f);
  const float c = t.blinn_phong(n, Vec3(0.8f, 0.0f, -0.6f), 3.0f);
  INFO("blinn_phong(n = (0 0 1), b = (0 0 1), x = 50) returned " << text(a) << "; b = (0.8 0 0.6), x = 2: " << text(b)
                                                                 << "; b = (0.8 0 -0.6), x = 3: " << text(c));
  INFO("expected 1, 0.36 (0.6 squared) and 0 (n . b < 0: no highlight)");
  std::string hint;
  if (near(c, -0.216f)) hint = "classic mistake: max(0, n . b) forgotten: (-0.6)^3 is negative, and takes light away";
  else if (near(b, 1.2f) || near(b, 0.6f)) hint = "classic mistake: x is the exponent: (n . b)^x with std::pow, not (n . b) x";
  INFO(hint);
  CHECK(near(a, 1.0f));
  CHECK(near(b, 0.36f));
  CHECK(c == 0.0f);
}

TEST_CASE("LAB04.4 to_light: the unit direction from the point to a point light and to a directional light" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Vec3 p(0.0f, 1.0f, 0.0f);
  const Vec3 a = t.to_light(point_light_at(Vec3(3.0f, 5.0f, 0.0f)), p);
  const Vec3 b = t.to_light(directional_light(Vec3(0.0f, -2.0f, 0.0f)), p);
  INFO("to_light(point light at (3 5 0), p = (0 1 0)) returned " << text(a)
                                                                 << "; to_light(directional light with direction (0 -2 0), p) returned " << text(b));
  INFO("expected (0.6 0.8 0): normalize(position - p); and (0 1 0): the light travels down, so it is up");
  std::string hint;
  if (near(a, Vec3(-0.6f, -0.8f, 0.0f)) || near(b, Vec3(0.0f, -1.0f, 0.0f)))
    hint = "classic mistake: l points from the light to the surface; l is the direction from the surface TO the light "
           "(position - p; minus the direction a directional light travels)";
  else if (near(a, Vec3(3.0f, 4.0f, 0.0f)) || near(b, Vec3(0.0f, 2.0f, 0.0f)))
    hint = "classic mistake: l is not normalised: n . l is the cosine only for unit vectors";
  INFO(hint);
  CHECK(near(a, Vec3(0.6f, 0.8f, 0.0f)));
  CHECK(near(b, Vec3(0.0f, 1.0f, 0.0f)));
}

TEST_CASE("LAB04.5 shade: one light gives the hand-computed diffuse plus specular colour" *
          doctest::description("points=10")) {
  const Table t = under_test();
  lab::ShadePoint q;
  q.p = Vec3(0.0f), q.n = Vec3(0.0f, 0.0f, 1.0f), q.v = Vec3(0.0f, 0.0f, 1.0f);
  q.d = Vec3(0.5f, 0.25f, 1.0f), q.s = Vec3(0.5f), q.x = 2.0f;
  const std::vector<Light> lights{point_light_at(Vec3(0.0f, 4.0f, 3.0f), Vec3(1.0f, 2.0f, 0.5f))};
  const Vec3 got = t.shade(q, Vec3(0.0f), lights, lab::reference_terms());
  INFO("shade(p = (0 0 0), n = v = (0 0 1), d = (0.5 0.25 1), s = (0.5 0.5 0.5), x = 2, no ambient, "
       "one point light at (0 4 3) with I = (1 2 0.5)) returned " << text(got));
  INFO("expected (0.7 1.1 0.5): l = (0 0.8 0.6), n . l = 0.6, d I 0.6 = (0.3 0.3 0.3); b = (0 0.447 0.894), "
       "(n . b)^2 = 0.8, s I 0.8 = (0.4 0.8 0.2)");
  std::string hint;
  if (near(got, Vec3(0.3f))) hint = "classic mistake: the specular term s I max(0, n . b)^x is missing";
  else if (near(got, Vec3(0.4f, 0.8f, 0.2f))) hint = "classic mistake: the diffuse term d I max(0, n . l) is missing";
  INFO(hint);
  CHECK(near(got, Vec3(0.7f, 1.1f, 0.5f)));
}

TEST_CASE("LAB04.5 the lab scene: every pixel has the reference's colour" * doctest::description("points=10")) {
  const ImageComparison c = compare_with_reference(under_test(), "shading", 160, 90);
  INFO("rendered the built-in scene 'shading' at 160x90 with the readable shading path (all five of your functions): "
       << c.different << " of " << c.covered << " lit pixels differ from the reference's by more than 1e-4"
       << (c.different ? " (first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) +
                             ": yours " + text(c.first_got) + ", the reference's " + text(c.first_expected) + ")"
                       : std::string()));
  INFO("see it: renderlab --lab 04 (view A yours, view B the reference, and their difference)");
  CHECK(c.covered > 0);
  CHECK(c.different == 0);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab04
