// LAB14 visible tests: what `renderlab grade --lab 14` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. Expected values are computed by
// hand (README.md shows how) or are the reference's view of the same panorama.
#include "lab14.h"
#include "lab14_tests.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

namespace rlab::labs::lab14 {

TEST_SUITE("lab14 visible") {

TEST_CASE("LAB14.1 direction_to_equirect: the six axes land where the convention puts them and +Z on u = 0" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Vec2 minus_z = t.direction_to_equirect({0.0f, 0.0f, -1.0f}), plus_x = t.direction_to_equirect({1.0f, 0.0f, 0.0f}),
             minus_x = t.direction_to_equirect({-1.0f, 0.0f, 0.0f}), plus_z = t.direction_to_equirect({0.0f, 0.0f, 1.0f}),
             plus_y = t.direction_to_equirect({0.0f, 1.0f, 0.0f}), minus_y = t.direction_to_equirect({0.0f, -1.0f, 0.0f});
  INFO("direction_to_equirect(0 0 -1) returned " << text(minus_z) << ", expected (0.5 0.5): -Z is the image centre");
  INFO("direction_to_equirect(1 0 0) returned " << text(plus_x) << ", expected (0.75 0.5): u grows toward +X");
  INFO("direction_to_equirect(-1 0 0) returned " << text(minus_x) << ", expected (0.25 0.5)");
  INFO("direction_to_equirect(0 0 1) returned " << text(plus_z)
                                                << ", expected (0 0.5): +Z is the seam, and u is in [0, 1), so 0, not 1");
  INFO("direction_to_equirect(0 1 0) returned " << text(plus_y) << ", expected v = 0 (+Y is the top row; any u)");
  INFO("direction_to_equirect(0 -1 0) returned " << text(minus_y) << ", expected v = 1 (-Y is the bottom row; any u)");
  std::string hint;
  const bool centre_at_seam = u_distance(minus_z.x, 0.0f) < 1e-6f;
  if (centre_at_seam && near(plus_x.x, 0.25f))
    hint = "classic mistake: u = atan2(x, -z) / (2 pi) without the + 0.5: u runs over (-0.5, 0.5], -Z lands on the seam "
           "and the whole view is turned half around";
  else if (centre_at_seam && near(plus_x.x, 0.75f))
    hint = "classic mistake: atan2(x, z) instead of atan2(x, -z): the camera looks down -Z, which must be the image "
           "centre; the panorama comes out mirrored front to back";
  else if (near(plus_z.x, 1.0f))
    hint = "classic mistake: +Z gives u = 1: atan2 returns +pi there, and u = 1 must wrap to 0 (u is in [0, 1))";
  else if (near(plus_x, Vec2(0.5f, 0.75f)))
    hint = "classic mistake: u and v swapped: u is the longitude (atan2), v the angle from +Y (acos)";
  INFO(hint);
  CHECK(near(minus_z, {0.5f, 0.5f}));
  CHECK(near(plus_x, {0.75f, 0.5f}));
  CHECK(near(minus_x, {0.25f, 0.5f}));
  CHECK(near(plus_z, {0.0f, 0.5f}));
  CHECK(plus_z.x >= 0.0f);
  CHECK(plus_z.x < 1.0f);
  CHECK(near(plus_y.y, 0.0f));
  CHECK(near(minus_y.y, 1.0f));
}

TEST_CASE("LAB14.1 direction_to_equirect: directions of any length and the latitudes between the poles" *
          doctest::description("points=8")) {
  const Table t = under_test();
  struct Case {
    Vec3 d;
    Vec2 expected;
    std::string why;
  };
  // v = acos(y / |d|) / pi: 45 degrees above the horizon is v = 0.25, 60 degrees below v = 5/6.
  const float s = std::sqrt(0.5f), c = std::sqrt(3.0f) / 2.0f;
  const Case cases[] = {
      {{0.0f, 3.0f, 0.0f}, {0.0f, 0.0f}, "(straight up, length 3: v = 0; u = 0 by atan2(0, -0) = pi wrapped)"},
      {{0.0f, -0.2f, 0.0f}, {0.0f, 1.0f}, "(straight down, length 0.2: v = 1)"},
      {{0.0f, 2.0f, -2.0f}, {0.5f, 0.25f}, "(45 degrees up, straight ahead, length 2.83)"},
      {{5.0f * s, 0.0f, 0.0f} , {0.75f, 0.5f}, "(+X, length 3.5)"},
      {{-4.0f * 0.5f, -4.0f * c, 0.0f}, {0.25f, 5.0f / 6.0f}, "(60 degrees below the horizon toward -X, length 4)"},
      {{0.3f, 0.3f, 0.0f}, {0.75f, 0.25f}, "(45 degrees up toward +X, length 0.42)"},
  };
  int wrong = 0, unnormalised = 0;
  for (const Case& k : cases) {
    const Vec2 got = t.direction_to_equirect(k.d);
    const bool ok = u_distance(got.x, k.expected.x) <= 1e-6f && near(got.y, k.expected.y) && got.x >= 0.0f && got.x < 1.0f;
    const float y_raw = std::clamp(k.d.y, -1.0f, 1.0f);
    unnormalised += !ok && (near(got.y, float(std::acos(y_raw) / kPi), 1e-5f) || std::isnan(got.y));
    wrong += !ok;
    INFO("direction_to_equirect" << text(k.d) << " returned " << text(got) << ", expected " << text(k.expected) << " " << k.why);
    CHECK(ok);
  }
  const std::string hint = unnormalised && unnormalised == wrong
                               ? std::string("classic mistake: v = acos(d.y) / pi with d.y not divided by |d|: the "
                                             "pixels' rays are not unit length, so every latitude is wrong")
                               : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14.2 equirect_to_direction: the image centre the quarters the seam and the poles give the axes of unit length" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const float s = std::sqrt(0.5f);
  struct Case {
    Vec2 uv;
    Vec3 expected;
  };
  const Case cases[] = {
      {{0.5f, 0.5f}, {0.0f, 0.0f, -1.0f}}, {{0.75f, 0.5f}, {1.0f, 0.0f, 0.0f}},  {{0.25f, 0.5f}, {-1.0f, 0.0f, 0.0f}},
      {{0.0f, 0.5f}, {0.0f, 0.0f, 1.0f}},  {{0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}},   {{0.5f, 1.0f}, {0.0f, -1.0f, 0.0f}},
      {{0.5f, 0.25f}, {0.0f, s, -s}},      {{0.625f, 0.5f}, {s, 0.0f, -s}},
  };
  int wrong = 0, latitude = 0;
  for (const Case& k : cases) {
    const Vec3 got = t.equirect_to_direction(k.uv);
    const bool ok = near(got, k.expected, 1e-6f);
    wrong += !ok;
    latitude += !ok && near(got.y, float(std::sin(kPi * k.uv.y)), 1e-5f);
    INFO("equirect_to_direction" << text(k.uv) << " returned " << text(got) << " (length " << text(glm::length(got))
                                 << "), expected " << text(k.expected));
    CHECK(ok);
  }
  const std::string hint = wrong && latitude == wrong
                               ? std::string("classic mistake: y = sin(pi v): theta = pi v is the angle from +Y (v = 0 "
                                             "is straight up), so y = cos theta")
                               : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14.2 equirect_to_direction: u wraps around and v stops at the poles" * doctest::description("points=6")) {
  const Table t = under_test();
  struct Case {
    Vec2 uv;
    Vec3 expected;
    std::string why;
  };
  const Case cases[] = {
      {{1.75f, 0.5f}, {1.0f, 0.0f, 0.0f}, "(u = 1.75 is u = 0.75: +X)"},
      {{-0.25f, 0.5f}, {1.0f, 0.0f, 0.0f}, "(u = -0.25 is u = 0.75: +X)"},
      {{1.0f, 0.5f}, {0.0f, 0.0f, 1.0f}, "(u = 1 is the seam, +Z, like u = 0)"},
      {{0.3f, -0.2f}, {0.0f, 1.0f, 0.0f}, "(v below 0 is clamped to the north pole)"},
      {{0.7f, 1.4f}, {0.0f, -1.0f, 0.0f}, "(v beyond 1 is clamped to the south pole)"},
  };
  int wrong = 0, over_pole = 0;
  for (const Case& k : cases) {
    const Vec3 got = t.equirect_to_direction(k.uv);
    const bool ok = near(got, k.expected, 1e-6f);
    wrong += !ok;
    over_pole += !ok && (k.uv.y < 0.0f || k.uv.y > 1.0f);
    INFO("equirect_to_direction" << text(k.uv) << " returned " << text(got) << ", expected " << text(k.expected) << " " << k.why);
    CHECK(ok);
  }
  const std::string hint = wrong && over_pole == wrong
                               ? std::string("classic mistake: v not clamped to [0, 1]: a v past a pole walks over it "
                                             "and comes down on the other side of the sphere")
                               : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14.2 round trips: 1000 random directions to (u v) and back and 1000 random (u v) to directions and back within 1e-5" *
          doctest::description("points=8")) {
  const Table t = under_test();
  std::mt19937 rng(1322);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int wrong_d = 0, wrong_uv = 0;
  std::string first_d, first_uv;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 d = glm::normalize(Vec3(normal(rng), normal(rng), normal(rng)));
    const Vec2 uv = t.direction_to_equirect(d);
    const Vec3 back = t.equirect_to_direction(uv);
    if (!near(back, d, 1e-5f) && !wrong_d++)
      first_d = "direction_to_equirect" + text(d) + " = " + text(uv) + ", equirect_to_direction of it = " + text(back);
    // Away from the poles, where u is undefined (every u is the same direction).
    const Vec2 p{unit(rng), 0.01f + 0.98f * unit(rng)};
    const Vec3 dp = t.equirect_to_direction(p);
    const Vec2 p_back = t.direction_to_equirect(dp);
    if (!(u_distance(p_back.x, p.x) <= 1e-5f && near(p_back.y, p.y, 1e-5f)) && !wrong_uv++)
      first_uv = "equirect_to_direction" + text(p) + " = " + text(dp) + ", direction_to_equirect of it = " + text(p_back);
  }
  INFO(wrong_d << " of 1000 unit directions d do not come back from equirect_to_direction(direction_to_equirect(d))"
               << (wrong_d ? "; first: " + first_d : std::string()));
  INFO(wrong_uv << " of 1000 (u v) do not come back from direction_to_equirect(equirect_to_direction(u v))"
                << (wrong_uv ? "; first: " + first_uv : std::string()));
  INFO("the two functions must be each other's inverse: the capture stores the ray of direction equirect_to_direction(u v) "
       "at (u v), the view reads it back at direction_to_equirect(d)");
  CHECK(wrong_d == 0);
  CHECK(wrong_uv == 0);
}

TEST_CASE("LAB14.3 sample_bilinear: a 4x2 panorama at its texel centres and halfway between them" *
          doctest::description("points=6")) {
  const Table t = under_test();
  const ColorImage p = pano4x2();
  struct Case {
    Vec2 uv;
    float expected;
    std::string why;
  };
  const Case cases[] = {
      {{0.375f, 0.25f}, 0.2f, "(the centre of texel (1, 0))"},
      {{0.875f, 0.75f}, 4.0f, "(the centre of texel (3, 1))"},
      {{0.5f, 0.25f}, 0.3f, "(halfway between the centres of 0.2 and 0.4)"},
      {{0.375f, 0.5f}, 1.1f, "(halfway between the centres of 0.2 and 2.0)"},
      {{0.5f, 0.5f}, 1.4f, "(the mean of 0.2 0.4 2.0 3.0)"},
      {{0.6875f, 0.25f}, 0.5f, "(a quarter of the way from 0.4 to 0.8)"},
  };
  int wrong = 0, shifted = 0;
  for (const Case& k : cases) {
    const Vec3 got = t.sample_bilinear(p, k.uv);
    const bool ok = near_grey(got, k.expected);
    wrong += !ok;
    shifted += !ok && near(got, pano::sample_equirect_bilinear(p, k.uv + Vec2(0.125f, 0.25f)), 1e-5f);
    INFO("sample_bilinear(4x2 (0.1 0.2 0.4 0.8 / 1 2 3 4), uv = " << text(k.uv) << ") returned " << text(got)
                                                                   << ", expected grey " << text(k.expected) << " " << k.why);
    CHECK(ok);
  }
  const std::string hint = wrong && shifted == wrong
                               ? std::string("classic mistake: no half-texel offset: x = u W instead of u W - 0.5; texel "
                                             "centres are at (i + 0.5) / W, so the panorama shifts by half a texel")
                               : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14.3 sample_bilinear: across the seam u = 0 = 1 the last and the first column are blended" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const ColorImage p = pano4x2();
  struct Case {
    Vec2 uv;
    float expected;
    std::string why;
  };
  // Texel 3's centre is at u = 0.875, i.e. at -0.125 left of the seam; texel 0's at 0.125.
  const Case cases[] = {
      {{0.0f, 0.25f}, 0.45f, "(u = 0: halfway between 0.8 (the last column) and 0.1 (the first))"},
      {{1.0f, 0.25f}, 0.45f, "(u = 1 is u = 0)"},
      {{0.0625f, 0.25f}, 0.275f, "(0.25 of 0.8 + 0.75 of 0.1)"},
      {{0.96875f, 0.25f}, 0.5375f, "(0.625 of 0.8 + 0.375 of 0.1)"},
      {{0.0f, 0.75f}, 2.5f, "(the bottom row: halfway between 4 and 1)"},
      {{-0.125f, 0.25f}, 0.8f, "(u = -0.125 is u = 0.875, the centre of the last column)"},
  };
  int wrong = 0, clamped = 0;
  for (const Case& k : cases) {
    const Vec3 got = t.sample_bilinear(p, k.uv);
    const bool ok = near_grey(got, k.expected);
    wrong += !ok;
    const float row = k.uv.y < 0.5f ? 0.0f : 1.0f;
    clamped += !ok && (near(got, p.at(0, int(row)), 1e-5f) || near(got, p.at(3, int(row)), 1e-5f));
    INFO("sample_bilinear(4x2 (0.1 0.2 0.4 0.8 / 1 2 3 4), uv = " << text(k.uv) << ") returned " << text(got)
                                                                   << ", expected grey " << text(k.expected) << " " << k.why);
    CHECK(ok);
  }
  const std::string hint = wrong && clamped == wrong
                               ? std::string("classic mistake: u clamped instead of wrapped: the first and the last "
                                             "column are neighbours across the seam (+Z); clamping draws a line there")
                               : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14.3 sample_bilinear: beyond the first and the last row's centres v stops at the poles" *
          doctest::description("points=6")) {
  const Table t = under_test();
  const ColorImage p = pano4x2();
  struct Case {
    Vec2 uv;
    float expected;
    std::string why;
  };
  const Case cases[] = {
      {{0.375f, 0.0f}, 0.2f, "(v = 0, the north pole: the top row alone)"},
      {{0.375f, 0.1f}, 0.2f, "(v = 0.1, above the top row's centre at 0.25: still the top row)"},
      {{0.625f, 1.0f}, 3.0f, "(v = 1, the south pole: the bottom row alone)"},
      {{0.625f, 0.9f}, 3.0f, "(v = 0.9, below the bottom row's centre at 0.75)"},
      {{0.0f, 0.0f}, 0.45f, "(the pole at the seam: 0.8 and 0.1 of the top row)"},
  };
  int wrong = 0, wrapped = 0;
  for (const Case& k : cases) {
    const Vec3 got = t.sample_bilinear(p, k.uv);
    const bool ok = near_grey(got, k.expected);
    wrong += !ok;
    wrapped += !ok && (k.uv.y < 0.25f || k.uv.y > 0.75f);
    INFO("sample_bilinear(4x2 (0.1 0.2 0.4 0.8 / 1 2 3 4), uv = " << text(k.uv) << ") returned " << text(got)
                                                                   << ", expected grey " << text(k.expected) << " " << k.why);
    CHECK(ok);
  }
  std::string hint;
  const Vec3 pole = t.sample_bilinear(p, {0.375f, 0.0f}), corner = t.sample_bilinear(p, {0.0f, 0.0f});
  if (wrong && wrapped == wrong && near_grey(pole, 1.1f))
    hint = "classic mistake: v wrapped like u: above the top row is the pole, not the bottom row (the other pole); "
           "clamp the rows";
  else if (wrong == 1 && !near_grey(corner, 0.45f) && (near_grey(corner, 0.1f) || near_grey(corner, 0.8f)))
    hint = "classic mistake: u clamped instead of wrapped (at the pole too): the first and the last column are "
           "neighbours across the seam";
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14.4 mip_lambda: one texel per pixel is level 0 and each doubling one level more" *
          doctest::description("points=5")) {
  const Table t = under_test();
  struct Case {
    float angle;
    int height;
    float expected;
  };
  const float texel512 = float(kPi / 512.0), texel64 = float(kPi / 64.0);
  const Case cases[] = {{texel512, 512, 0.0f},        {2.0f * texel512, 512, 1.0f}, {8.0f * texel512, 512, 3.0f},
                        {0.5f * texel512, 512, -1.0f}, {4.0f * texel64, 64, 2.0f},   {texel512, 64, -3.0f}};
  int wrong = 0, inverted = 0, natural = 0;
  for (const Case& k : cases) {
    const float got = t.mip_lambda(k.angle, k.height);
    const bool ok = near(got, k.expected, 1e-5f);
    wrong += !ok;
    inverted += !ok && near(got, -k.expected, 1e-5f);
    natural += !ok && near(got, k.expected * std::log(2.0f), 1e-5f);
    INFO("mip_lambda(pixel_angle = " << text(k.angle) << " rad, height = " << k.height << ") returned " << text(got)
                                     << ", expected " << text(k.expected) << " (the texel angle is pi / "
                                     << k.height << " = " << text(float(kPi / k.height)) << ")");
    CHECK(ok);
  }
  std::string hint;
  if (wrong && inverted == wrong)
    hint = "classic mistake: the ratio upside down, log2(texel angle / pixel angle): the sharpest level where the view "
           "shrinks the panorama (aliasing) and a blurred one where it enlarges it";
  else if (wrong && natural == wrong)
    hint = "classic mistake: the natural logarithm std::log instead of std::log2: each mip level doubles the texel";
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14 the showcase photosphere seen from its camera: every pixel has the reference's colour" *
          doctest::description("points=5")) {
  const Table t = under_test();
  Camera camera;
  const pano::Panorama p = captured_pano("showcase", 128, &camera);
  const ViewComparison c = compare_view(t, p, camera, 160, 90);
  INFO("the built-in scene 'showcase' captured 256x128 from its camera, seen at 160x90: " << describe(c));
  INFO("the tests of LAB14.1 (where the view looks), LAB14.3 (the lookup) and LAB14.4 (the level) say more");
  CHECK(c.different == 0);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab14
