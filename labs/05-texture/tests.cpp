// LAB05 visible tests: what `renderlab grade --lab 05` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. The expected values are
// hand-computed on tiny grey textures (lab05_tests.h: row4 = 0.1 0.2 0.4 0.8, square2 = 0.1
// 0.3 / 0.5 0.9), at uv points where every product is a short decimal.
#include "lab05.h"
#include "lab05_tests.h"

#include <doctest/doctest.h>

#include <cmath>

namespace rlab::labs::lab05 {

TEST_SUITE("lab05 visible") {

TEST_CASE("LAB05.1 nearest: a point inside a texel's square reads that texel and not the one at the nearest corner" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const ColorImage row = row4(), square = square2();
  struct Probe {
    const ColorImage* texture;
    std::string name;
    Vec2 uv;
    float expected, rounded;  // floor(u W) and, for the hint, round(u W)
  };
  const Probe probes[] = {{&row, "4x1 (0.1 0.2 0.4 0.8)", {0.2f, 0.5f}, 0.1f, 0.2f},
                          {&row, "4x1 (0.1 0.2 0.4 0.8)", {0.45f, 0.5f}, 0.2f, 0.4f},
                          {&row, "4x1 (0.1 0.2 0.4 0.8)", {0.7f, 0.5f}, 0.4f, 0.8f},
                          {&row, "4x1 (0.1 0.2 0.4 0.8)", {0.99f, 0.5f}, 0.8f, 0.1f},
                          {&square, "2x2 (0.1 0.3 / 0.5 0.9)", {0.7f, 0.2f}, 0.3f, 0.3f},
                          {&square, "2x2 (0.1 0.3 / 0.5 0.9)", {0.3f, 0.9f}, 0.5f, 0.3f}};
  int wrong = 0, as_rounded = 0;
  for (const Probe& p : probes) {
    const Vec3 got = t.sample_nearest(*p.texture, p.uv, Wrap::repeat);
    INFO("sample_nearest(" << p.name << ", uv = " << text(p.uv) << ", repeat) returned " << text(got) << ", expected grey "
                           << text(p.expected) << " (texel floor(u W), floor(v H))");
    wrong += !near_grey(got, p.expected);
    as_rounded += near_grey(got, p.rounded) && p.rounded != p.expected;
    CHECK(near_grey(got, p.expected));
  }
  const std::string hint = as_rounded >= 3 ? std::string("classic mistake: nearest by rounding, round(u W), instead of "
                                                         "floor(u W): texel i covers [i / W, (i + 1) / W), so rounding "
                                                         "reads the next texel on the right half of each")
                                           : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB05.1 nearest: u and v below 0 and above 1 with repeat and with clamp" * doctest::description("points=8")) {
  const Table t = under_test();
  const ColorImage row = row4(), square = square2();
  struct Probe {
    const ColorImage* texture;
    std::string name;
    Vec2 uv;
    Wrap wrap;
    float expected;
  };
  // repeat: u = -0.1 is texel floor(-0.4) = -1, the last one; u = 1.3 texel 5 = 1 (mod 4);
  // u = -1.6 texel floor(-6.4) = -7 = 1 (mod 4). clamp: the border texel.
  // u = 1.2 (texel 4 = 0) tells floor from rounding on the positive side.
  const Probe probes[] = {{&row, "4x1 (0.1 0.2 0.4 0.8)", {-0.1f, 0.5f}, Wrap::repeat, 0.8f},
                          {&row, "4x1 (0.1 0.2 0.4 0.8)", {1.3f, 0.5f}, Wrap::repeat, 0.2f},
                          {&row, "4x1 (0.1 0.2 0.4 0.8)", {-1.6f, 0.5f}, Wrap::repeat, 0.2f},
                          {&square, "2x2 (0.1 0.3 / 0.5 0.9)", {0.25f, -0.25f}, Wrap::repeat, 0.5f},
                          {&row, "4x1 (0.1 0.2 0.4 0.8)", {-0.1f, 0.5f}, Wrap::clamp, 0.1f},
                          {&row, "4x1 (0.1 0.2 0.4 0.8)", {1.3f, 0.5f}, Wrap::clamp, 0.8f},
                          {&row, "4x1 (0.1 0.2 0.4 0.8)", {-1.6f, 0.5f}, Wrap::clamp, 0.1f},
                          {&square, "2x2 (0.1 0.3 / 0.5 0.9)", {0.25f, -0.25f}, Wrap::clamp, 0.1f},
                          {&row, "4x1 (0.1 0.2 0.4 0.8)", {1.2f, 0.5f}, Wrap::repeat, 0.1f}};
  constexpr int kProbes = int(sizeof probes / sizeof probes[0]);
  Vec3 got[kProbes];
  int wrong = 0;
  for (int k = 0; k < kProbes; ++k) {
    const Probe& p = probes[k];
    got[k] = t.sample_nearest(*p.texture, p.uv, p.wrap);
    INFO("sample_nearest(" << p.name << ", uv = " << text(p.uv) << ", " << text(p.wrap) << ") returned " << text(got[k])
                           << ", expected grey " << text(p.expected));
    wrong += !near_grey(got[k], p.expected);
    CHECK(near_grey(got[k], p.expected));
  }
  std::string hint;
  if (near_grey(got[8], 0.1f) && (near_grey(got[0], 0.1f) || near_grey(got[2], 0.4f) || near_grey(got[3], 0.1f)))
    hint = "classic mistake: int(u W) truncates toward zero, so int(-0.4) = 0 reads texel 0 instead of texel -1 (the "
           "last one with repeat): use std::floor";
  else if (near_grey(got[5], 0.2f) || near_grey(got[4], 0.8f))
    hint = "classic mistake: the wrap mode ignored: clamp must read the border texel outside [0, 1), not repeat the image";
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB05.2 bilinear: at a texel centre the texel itself and halfway between two centres their mean" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const ColorImage row = row4();
  // Centres at u = 0.125, 0.375, 0.625, 0.875: x = u W - 0.5 is 1, 1.5, 2 and 1.25 below.
  const float us[] = {0.375f, 0.5f, 0.625f, 0.4375f};
  const float expected[] = {0.2f, 0.3f, 0.4f, 0.25f};
  const float no_half[] = {0.3f, 0.4f, 0.6f, 0.35f};  // x = u W: the picture shifted by half a texel
  int wrong = 0, shifted = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec3 got = t.sample_bilinear(row, {us[k], 0.5f}, Wrap::repeat);
    INFO("sample_bilinear(4x1 (0.1 0.2 0.4 0.8), uv = (" << text(us[k]) << " 0.5), repeat) returned " << text(got)
                                                         << ", expected grey " << text(expected[k]));
    wrong += !near_grey(got, expected[k]);
    shifted += near_grey(got, no_half[k]);
    CHECK(near_grey(got, expected[k]));
  }
  const std::string hint = shifted >= 2 ? std::string("classic mistake: no half-texel offset: x = u W instead of u W - 0.5 "
                                                      "treats the texels' corners as their centres and shifts the image "
                                                      "by half a texel")
                                        : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB05.2 bilinear: on a 2x2 texture the mean of the four at the centre and the weighted blend at (0.6 0.4)" *
          doctest::description("points=7")) {
  const Table t = under_test();
  const ColorImage square = square2();
  const Vec3 centre = t.sample_bilinear(square, {0.5f, 0.5f}, Wrap::repeat);
  const Vec3 off = t.sample_bilinear(square, {0.6f, 0.4f}, Wrap::repeat);
  INFO("sample_bilinear(2x2 (0.1 0.3 / 0.5 0.9), uv = (0.5 0.5), repeat) returned " << text(centre)
                                                                                   << ", expected grey 0.45 (the mean)");
  INFO("sample_bilinear(2x2 (0.1 0.3 / 0.5 0.9), uv = (0.6 0.4), repeat) returned "
       << text(off) << ", expected grey 0.402: x = 0.7, y = 0.3, top mix(0.1, 0.3, 0.7) = 0.24, bottom mix(0.5, 0.9, 0.7) = "
                       "0.78, mix(0.24, 0.78, 0.3)");
  std::string hint;
  if (near_grey(centre, 0.9f) || near_grey(off, 0.708f))
    hint = "classic mistake: no half-texel offset: x = u W instead of u W - 0.5 shifts the image by half a texel";
  else if (near_grey(off, 0.482f))
    hint = "classic mistake: rows and columns swapped: texture.at(i, j) takes the column i first, then the row j";
  INFO(hint);
  CHECK(near_grey(centre, 0.45f));
  CHECK(near_grey(off, 0.402f));
}

TEST_CASE("LAB05.2 bilinear: at u = 0 and u = -0.3 repeat blends across the border and clamp keeps the border texel" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const ColorImage row = row4();
  struct Probe {
    float u;
    Wrap wrap;
    float expected;
  };
  // repeat: u = 0 lies halfway between the centres of texels -1 (= 3, 0.8) and 0 (0.1);
  // u = -0.3: x = -1.7, texels -2 (= 2, 0.4) and -1 (= 3, 0.8) with weight 0.3 on the second.
  const Probe probes[] = {{0.0f, Wrap::repeat, 0.45f}, {1.0f, Wrap::repeat, 0.45f}, {-0.3f, Wrap::repeat, 0.52f},
                          {0.0f, Wrap::clamp, 0.1f},   {1.0f, Wrap::clamp, 0.8f},   {-0.3f, Wrap::clamp, 0.1f}};
  int wrong = 0, outside = 0, black = 0;
  Vec3 got[6];
  for (int k = 0; k < 6; ++k) {
    const Probe& p = probes[k];
    got[k] = t.sample_bilinear(row, {p.u, 0.5f}, p.wrap);
    INFO("sample_bilinear(4x1 (0.1 0.2 0.4 0.8), uv = (" << text(p.u) << " 0.5), " << text(p.wrap) << ") returned "
                                                         << text(got[k]) << ", expected grey " << text(p.expected));
    wrong += !near_grey(got[k], p.expected);
    outside += !(got[k].x >= 0.1f - 1e-5f && got[k].x <= 0.8f + 1e-5f);
    black += got[k] == Vec3(0.0f);
    CHECK(near_grey(got[k], p.expected));
  }
  std::string hint;
  if (outside && black < 6)  // (not the skeleton's black)
    hint = "classic mistake: int(x) truncates toward zero, so for x = -0.5 the left texel is 0 instead of -1 and the "
           "weight x - i0 is negative: a blend outside the texels' values; use std::floor";
  else if (near_grey(got[3], 0.45f) || near_grey(got[4], 0.45f))
    hint = "classic mistake: the wrap mode ignored: clamp must not blend in the texel on the other side of the image";
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB05.3 mip_lambda: a footprint of 2 texels per pixel gives lambda = 1 and of 8 texels gives 3" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const float two = t.mip_lambda({2.0f / 256.0f, 0.0f}, {0.0f, 2.0f / 256.0f}, 256, 256);
  const float eight = t.mip_lambda({8.0f / 256.0f, 0.0f}, {0.0f, 1.0f / 256.0f}, 256, 256);
  INFO("mip_lambda(duv_dx = (2/256 0), duv_dy = (0 2/256), 256, 256) returned " << text(two)
                                                                                << ", expected 1 (rho = 2 texels)");
  INFO("mip_lambda(duv_dx = (8/256 0), duv_dy = (0 1/256), 256, 256) returned "
       << text(eight) << ", expected 3 (rho = max(8, 1) = 8 texels)");
  std::string hint;
  if (near(two, 1.0f) && near(eight, 0.0f))
    hint = "classic mistake: the shorter footprint vector (min) instead of the longer (max): a level too sharp, which aliases";
  else if (near(two, 1.0f) && near(eight, std::log2(9.0f)))
    hint = "classic mistake: the sum of the two footprint lengths instead of the longer one (max)";
  else if (near(two, std::log(2.0f)) || near(eight, std::log(8.0f)))
    hint = "classic mistake: the natural logarithm std::log instead of std::log2: each mip level halves the texture";
  else if (near(two, 2.0f) && near(eight, 8.0f))
    hint = "classic mistake: rho itself instead of lambda = log2(rho)";
  INFO(hint);
  CHECK(near(two, 1.0f));
  CHECK(near(eight, 3.0f));
}

TEST_CASE("LAB05.4 trilinear: lambda = 0.5 gives the mean of the bilinear samples of levels 0 and 1" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const Table r = reference();
  const MippedTexture tex = mipped(square2());  // level 1: 1 x 1, the mean 0.45
  const Vec2 uv{0.25f, 0.25f};                  // level 0 reads texel (0, 0) = 0.1 there
  const Vec3 half = t.sample_trilinear(tex.view(), uv, 0.5f, r.sample_bilinear);
  const Vec3 quarter = t.sample_trilinear(tex.view(), uv, 0.25f, r.sample_bilinear);
  INFO("sample_trilinear(2x2 (0.1 0.3 / 0.5 0.9) with its 1x1 level 0.45, uv = (0.25 0.25), lambda = 0.5) returned "
       << text(half) << ", expected grey 0.275 (the mean of 0.1 and 0.45)");
  INFO("the same with lambda = 0.25 returned " << text(quarter) << ", expected grey 0.1875 (0.75 0.1 + 0.25 0.45)");
  const std::string hint =
      (near_grey(half, 0.1f) || near_grey(half, 0.45f)) && (near_grey(quarter, 0.1f) || near_grey(quarter, 0.45f))
          ? std::string("classic mistake: only one mip level read (floor or round of lambda): blend levels floor(lambda) "
                        "and floor(lambda) + 1 by the fraction of lambda, or the level changes are visible as seams")
          : std::string();
  INFO(hint);
  CHECK(near_grey(half, 0.275f));
  CHECK(near_grey(quarter, 0.1875f));
}

TEST_CASE("LAB05 the checker scene with each of the three filters: every pixel has the reference's colour" *
          doctest::description("points=5")) {
  const Table t = under_test();
  for (TextureFilter filter : {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::trilinear}) {
    const ImageComparison c = compare_with_reference(t, "checker", filter, 160, 90);
    INFO("the built-in scene 'checker' at 160x90, --filter " << std::string(to_string(filter)) << ": " << describe(c));
    INFO("the tests of the function the filter uses (nearest LAB05.1; bilinear LAB05.2; trilinear LAB05.2-4) say more");
    CHECK(c.covered > 0);
    CHECK(c.different == 0);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab05
