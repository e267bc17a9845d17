// LAB14 hidden tests (staff only): random directions of random length, random (u v) far
// outside [0, 1], random lookups on a panorama whose texels all differ, and two whole views
// where the classic mistakes show: looking at the seam (+Z) and looking at the poles. Ground
// truth: core's equirect.h (the readable functions the app's view is tested against) and the
// reference's view.
#include "lab14.h"
#include "lab14_tests.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

namespace rlab::labs::lab14 {

TEST_SUITE("lab14 hidden") {

TEST_CASE("LAB14.1 direction_to_equirect: 2000 random directions of lengths 0.001 to 1000 equal core's (u v) within 1e-6" *
          doctest::description("points=8")) {
  const Table t = under_test();
  std::mt19937 rng(13001);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_real_distribution<float> exponent(-3.0f, 3.0f);
  int wrong = 0, outside = 0;
  std::string first;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 d = glm::normalize(Vec3(normal(rng), normal(rng), normal(rng))) * std::pow(10.0f, exponent(rng));
    const Vec2 got = t.direction_to_equirect(d), expected = pano::direction_to_equirect(d);
    const bool in_range = got.x >= 0.0f && got.x < 1.0f;
    outside += !in_range;
    if (in_range && u_distance(got.x, expected.x) <= 1e-6f && near(got.y, expected.y)) continue;
    if (!wrong++)
      first = "direction_to_equirect" + text(d) + " returned " + text(got) + ", expected " + text(expected);
  }
  INFO(wrong << " of 2000 directions wrong" << (wrong ? "; first: " + first : std::string()));
  INFO(outside << " of them with u outside [0, 1)");
  const std::string hint = outside && outside == wrong ? std::string("classic mistake: u outside [0, 1): atan2 / (2 pi) "
                                                                     "is in (-0.5, 0.5]; add 0.5 and wrap 1 to 0")
                                                       : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14.2 equirect_to_direction: 1000 random (u v) with u in -2 to 3 and v in -0.5 to 1.5 equal core's directions" *
          doctest::description("points=6")) {
  const Table t = under_test();
  std::mt19937 rng(13002);
  std::uniform_real_distribution<float> us(-2.0f, 3.0f), vs(-0.5f, 1.5f);
  int wrong = 0, wrong_outside_v = 0;
  std::string first;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 uv{us(rng), vs(rng)};
    const Vec3 got = t.equirect_to_direction(uv), expected = pano::equirect_to_direction(uv);
    if (near(got, expected, 1e-6f)) continue;
    wrong_outside_v += uv.y < 0.0f || uv.y > 1.0f;
    if (!wrong++) first = "equirect_to_direction" + text(uv) + " returned " + text(got) + ", expected " + text(expected);
  }
  INFO(wrong << " of 1000 directions wrong" << (wrong ? "; first: " + first : std::string()));
  const std::string hint = wrong && wrong == wrong_outside_v
                               ? std::string("classic mistake: v not clamped: only the (u v) with v outside [0, 1] are "
                                             "wrong; a v past a pole must stay at the pole")
                               : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14.3 sample_bilinear: 1000 random uv on a 6x3 panorama whose texels all differ equal core's lookup" *
          doctest::description("points=6")) {
  const Table t = under_test();
  ColorImage p(6, 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 6; ++i) p.at(i, j) = Vec3(0.1f + 0.15f * float(i), 0.2f + 0.3f * float(j), 0.05f * float(i * j + 1));
  std::mt19937 rng(13003);
  std::uniform_real_distribution<float> us(-1.0f, 2.0f), vs(-0.5f, 1.5f);
  int wrong = 0, wrong_seam = 0, wrong_pole = 0;
  std::string first;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 uv{us(rng), vs(rng)};
    const Vec3 got = t.sample_bilinear(p, uv), expected = pano::sample_equirect_bilinear(p, uv);
    if (near(got, expected, 1e-5f)) continue;
    const float x = uv.x * 6.0f - 0.5f, y = uv.y * 3.0f - 0.5f;
    const float fx = x - 6.0f * std::floor(x / 6.0f);  // x in [0, 6): beyond 5 is across the seam
    wrong_seam += fx > 5.0f;
    wrong_pole += y < 0.0f || y > 2.0f;
    if (!wrong++) first = "sample_bilinear(6x3, uv = " + text(uv) + ") returned " + text(got) + ", expected " + text(expected);
  }
  INFO(wrong << " of 1000 lookups wrong" << (wrong ? "; first: " + first : std::string()));
  std::string hint;
  if (wrong && wrong_seam == wrong)
    hint = "classic mistake: only lookups between the last and the first column are wrong: u must wrap across the seam";
  else if (wrong && wrong_pole == wrong)
    hint = "classic mistake: only lookups above the first or below the last row's centre are wrong: v must clamp at the poles";
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB14 the seam view: looking toward +Z on a 128x64 panorama every pixel has the reference's colour" *
          doctest::description("points=5")) {
  const Table t = under_test();
  const pano::Panorama p = make_pano(pattern_panorama(64));
  // Looking at the seam, level and a little up and down, at two sizes (magnified and minified).
  const Camera level = look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 60.0f);
  const Camera up = look_at({0, 0, 0}, {0.2f, 0.5f, 1}, {0, 1, 0}, 75.0f);
  for (auto [camera, w, h] : {std::tuple{level, 160, 90}, std::tuple{up, 64, 36}}) {
    const ViewComparison c = compare_view(t, p, camera, w, h);
    INFO("a 128x64 panorama (red the column, green the row, a blue checker) seen toward +Z, the seam, at " << w << "x"
                                                                                                         << h << ": "
                                                                                                         << describe(c));
    INFO("if the wrong pixels are a vertical line in the middle of the view, that is the seam: u must wrap in the lookup and be in [0, 1)");
    CHECK(c.different == 0);
  }
}

TEST_CASE("LAB14 the pole views: looking straight up and straight down every pixel has the reference's colour" *
          doctest::description("points=5")) {
  const Table t = under_test();
  const pano::Panorama p = make_pano(pattern_panorama(64));
  const Camera up = look_at({0, 0, 0}, {0, 1, 0}, {0, 0, -1}, 90.0f);
  const Camera down = look_at({0, 0, 0}, {0, -1, 0}, {0, 0, -1}, 90.0f);
  for (auto [camera, name] : {std::pair{up, "up (+Y)"}, std::pair{down, "down (-Y)"}}) {
    const ViewComparison c = compare_view(t, p, camera, 96, 96);
    INFO("a 128x64 panorama seen straight " << name << " at 96x96, fov 90: " << describe(c));
    INFO("around a pole every column meets: v must clamp (not wrap to the other pole), and v = acos(y / |d|) / pi");
    CHECK(c.different == 0);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab14
