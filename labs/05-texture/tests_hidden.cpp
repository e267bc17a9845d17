// LAB05 hidden tests (staff only): the ends of the mip chain, a three-level chain, footprints
// on a non-square texture, random uv on a texture whose sides are not powers of two, a linear
// ramp, and two more whole frames. Ground truth: hand-computed values, an analytic ramp, and
// core's texture.h samplers (the fast shading pass's own).
#include "lab05.h"
#include "lab05_tests.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

namespace rlab::labs::lab05 {

namespace {

// 5 x 3 texels of distinct colours, so that every index mistake shows.
ColorImage odd_texture() {
  ColorImage t(5, 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i) t.at(i, j) = Vec3(0.1f + 0.15f * float(i), 0.2f + 0.3f * float(j), 0.05f * float(i + j));
  return t;
}

// 4 x 4 texels, each a different grey, for a chain of three levels (4x4, 2x2, 1x1).
ColorImage grey4x4() {
  ColorImage t(4, 4);
  for (int k = 0; k < 16; ++k) t.pixels[size_t(k)] = Vec3(float((k * 7) % 16) / 16.0f);
  return t;
}

}  // namespace

TEST_SUITE("lab05 hidden") {

TEST_CASE("LAB05.4 trilinear: lambda at or below 0 reads level 0 and lambda at or beyond the last level reads the last" *
          doctest::description("points=6")) {
  const Table t = under_test();
  const Table r = reference();
  const MippedTexture tex = mipped(square2());  // two levels: 2x2 and the 1x1 mean 0.45
  const Vec2 uv{0.25f, 0.25f};
  const float inf = std::numeric_limits<float>::infinity();
  const float lambdas[] = {-3.0f, 0.0f, -inf, 1.0f, 6.0f, inf};
  const float expected[] = {0.1f, 0.1f, 0.1f, 0.45f, 0.45f, 0.45f};
  for (int k = 0; k < 6; ++k) {
    const Vec3 got = t.sample_trilinear(tex.view(), uv, lambdas[k], r.sample_bilinear);
    INFO("sample_trilinear(2x2 (0.1 0.3 / 0.5 0.9) with its 1x1 level 0.45, uv = (0.25 0.25), lambda = "
         << text(lambdas[k]) << ") returned " << text(got) << ", expected grey " << text(expected[k])
         << std::string(k < 3 ? " (magnification: level 0)" : " (the last level: there is no level 2)"));
    CHECK(near_grey(got, expected[k]));
  }
}

TEST_CASE("LAB05.4 trilinear: a 4x4 texture with three levels at lambda 1.25 and at 300 random lambdas equals GL_LINEAR_MIPMAP_LINEAR" *
          doctest::description("points=6")) {
  const Table t = under_test();
  const Table r = reference();
  for (Wrap wrap : {Wrap::repeat, Wrap::clamp}) {
    const MippedTexture tex = mipped(grey4x4(), wrap);
    const TextureView view = tex.view();
    const Vec2 uv{0.3f, 0.8f};
    const Vec3 a = sample_bilinear(view.level(1), uv, wrap), b = sample_bilinear(view.level(2), uv, wrap);
    const Vec3 expected = 0.75f * a + 0.25f * b;
    const Vec3 got = t.sample_trilinear(view, uv, 1.25f, r.sample_bilinear);
    INFO("sample_trilinear(4x4 with levels 2x2 and 1x1, uv = (0.3 0.8), lambda = 1.25, " << text(wrap) << ") returned "
                                                                                       << text(got) << ", expected "
                                                                                       << text(expected)
                                                                                       << " = 0.75 level 1 + 0.25 level 2");
    const std::string hint = near(got, a) || near(got, b) ? std::string("classic mistake: only one mip level read: blend "
                                                                        "levels floor(lambda) and floor(lambda) + 1")
                                                          : std::string();
    INFO(hint);
    CHECK(near(got, expected));
    std::mt19937 rng(2026052);
    std::uniform_real_distribution<float> u(-1.5f, 2.5f), l(-1.0f, 3.0f);
    int wrong = 0;
    std::string first;
    for (int i = 0; i < 300; ++i) {
      const Vec2 p{u(rng), u(rng)};
      const float lambda = l(rng);
      const Vec3 g = t.sample_trilinear(view, p, lambda, r.sample_bilinear), e = sample_trilinear(view, p, lambda);
      if (near(g, e)) continue;
      if (!wrong++)
        first = "uv = " + text(p) + ", lambda = " + text(lambda) + ": returned " + text(g) + ", expected " + text(e);
    }
    INFO(wrong << " of 300 random samples (" << text(wrap) << ") differ from GL_LINEAR_MIPMAP_LINEAR"
               << (wrong ? "; first: " + first : std::string()));
    CHECK(wrong == 0);
  }
}

TEST_CASE("LAB05.3 mip_lambda: on a 64x16 texture the footprint is counted in texels of each axis and the longer vector decides" *
          doctest::description("points=6")) {
  const Table t = under_test();
  // duv_dx (3/64, 4/16) is (3, 4) texels, 5 long; duv_dy (1/64, 0) one texel: rho = 5.
  const float a = t.mip_lambda({3.0f / 64.0f, 4.0f / 16.0f}, {1.0f / 64.0f, 0.0f}, 64, 16);
  // The other way round: duv_dy (6/64, 8/16) is (6, 8) texels, 10 long: rho = 10.
  const float b = t.mip_lambda({0.0f, 1.0f / 16.0f}, {6.0f / 64.0f, 8.0f / 16.0f}, 64, 16);
  // No footprint at all: log2(0).
  const float zero = t.mip_lambda({0.0f, 0.0f}, {0.0f, 0.0f}, 64, 16);
  INFO("mip_lambda(duv_dx = (3/64 4/16), duv_dy = (1/64 0), 64, 16) returned " << text(a) << ", expected log2(5) = "
                                                                               << text(std::log2(5.0f)));
  INFO("mip_lambda(duv_dx = (0 1/16), duv_dy = (6/64 8/16), 64, 16) returned " << text(b) << ", expected log2(10) = "
                                                                               << text(std::log2(10.0f)));
  INFO("mip_lambda(duv_dx = (0 0), duv_dy = (0 0), 64, 16) returned " << text(zero) << ", expected -infinity");
  std::string hint;
  if ((near(a, 0.0f) || near(b, 0.0f)) && std::isinf(zero))
    hint = "classic mistake: the shorter footprint vector (min) instead of the longer (max)";
  else if (near(a, std::log2(6.0f)) || near(b, std::log2(11.0f)))
    hint = "classic mistake: the sum of the two footprint lengths instead of the longer one (max)";
  else if (near(a, std::log(5.0f)) || near(b, std::log(10.0f)))
    hint = "classic mistake: the natural logarithm std::log instead of std::log2";
  INFO(hint);
  CHECK(near(a, std::log2(5.0f)));
  CHECK(near(b, std::log2(10.0f)));
  CHECK((std::isinf(zero) && zero < 0.0f));
}

TEST_CASE("LAB05.1 nearest: 1000 random uv in -3 to 3 on a 5x3 texture with repeat and clamp equal GL_NEAREST" *
          doctest::description("points=5")) {
  const Table t = under_test();
  const ColorImage tex = odd_texture();
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  int wrong = 0, wrong_negative = 0;
  std::string first;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 uv{u(rng), u(rng)};
    const Wrap wrap = i % 2 ? Wrap::clamp : Wrap::repeat;
    const Vec3 got = t.sample_nearest(tex, uv, wrap), expected = sample_nearest(tex, uv, wrap);
    if (got == expected) continue;
    wrong_negative += uv.x < 0.0f || uv.y < 0.0f;
    if (!wrong++)
      first = "sample_nearest(5x3, uv = " + text(uv) + ", " + text(wrap) + ") returned " + text(got) + ", expected " +
              text(expected);
  }
  INFO(wrong << " of 1000 samples differ from GL_NEAREST" << (wrong ? "; first: " + first : std::string()));
  const std::string hint = wrong && wrong == wrong_negative
                               ? std::string("classic mistake: only negative coordinates are wrong: int() truncates "
                                             "toward zero, floor does not")
                               : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB05.2 bilinear: 1000 random uv in -3 to 3 on a 5x3 texture with repeat and clamp equal GL_LINEAR" *
          doctest::description("points=6")) {
  const Table t = under_test();
  const ColorImage tex = odd_texture();
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  int wrong = 0, wrong_negative = 0;
  std::string first;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 uv{u(rng), u(rng)};
    const Wrap wrap = i % 2 ? Wrap::clamp : Wrap::repeat;
    const Vec3 got = t.sample_bilinear(tex, uv, wrap), expected = sample_bilinear(tex, uv, wrap);
    if (near(got, expected)) continue;
    wrong_negative += uv.x * 5.0f - 0.5f < 0.0f || uv.y * 3.0f - 0.5f < 0.0f;
    if (!wrong++)
      first = "sample_bilinear(5x3, uv = " + text(uv) + ", " + text(wrap) + ") returned " + text(got) + ", expected " +
              text(expected);
  }
  INFO(wrong << " of 1000 samples differ from GL_LINEAR" << (wrong ? "; first: " + first : std::string()));
  const std::string hint = wrong && wrong == wrong_negative
                               ? std::string("classic mistake: only points left of or above the first texel centre are "
                                             "wrong: int() truncates toward zero, floor does not")
                               : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB05.2 bilinear: a texture that ramps linearly is sampled exactly linearly between its texel centres" *
          doctest::description("points=5")) {
  const Table t = under_test();
  // 8 x 1, texel i = i / 8: between the first and the last centre the bilinear value at u is
  // (u W - 0.5) / 8 = u - 1/16, a straight line through the centres.
  ColorImage ramp(8, 1);
  for (int i = 0; i < 8; ++i) ramp.at(i, 0) = Vec3(float(i) / 8.0f);
  int wrong = 0, shifted = 0;
  std::string first;
  for (int k = 0; k <= 48; ++k) {
    const float u = 1.0f / 16.0f + float(k) * (14.0f / 16.0f) / 48.0f;
    const Vec3 got = t.sample_bilinear(ramp, {u, 0.5f}, Wrap::clamp);
    const float expected = u - 1.0f / 16.0f;
    if (near_grey(got, expected)) continue;
    shifted += near_grey(got, std::min(u, 7.0f / 8.0f), 2e-5f);
    if (!wrong++)
      first = "sample_bilinear(8x1 ramp i / 8, uv = (" + text(u) + " 0.5), clamp) returned " + text(got) +
              ", expected grey " + text(expected);
  }
  INFO(wrong << " of 49 points off the line u - 1/16" << (wrong ? "; first: " + first : std::string()));
  const std::string hint = shifted * 2 > wrong && wrong
                               ? std::string("classic mistake: no half-texel offset: the ramp is shifted by half a texel")
                               : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB05 the showcase scene and the checker scene at 200x120: every pixel has the reference's colour" *
          doctest::description("points=6")) {
  const Table t = under_test();
  struct Case {
    std::string scene;
    TextureFilter filter;
  };
  for (const Case& f : {Case{"showcase", TextureFilter::trilinear}, Case{"showcase", TextureFilter::nearest},
                         Case{"checker", TextureFilter::trilinear}, Case{"checker", TextureFilter::bilinear}}) {
    const ImageComparison c = compare_with_reference(t, f.scene.c_str(), f.filter, 200, 120);
    INFO("the built-in scene '" << f.scene << "' at 200x120, --filter " << std::string(to_string(f.filter)) << ": " << describe(c));
    CHECK(c.covered > 0);
    CHECK(c.different == 0);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab05
