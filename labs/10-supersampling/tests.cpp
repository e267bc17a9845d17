// LAB10 visible tests: what `renderlab grade --lab 10` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. Expected values are computed by
// hand (README.md shows how) or are core's own (sample_positions, render with --aa).
#include "lab10.h"
#include "lab10_tests.h"

#include <doctest/doctest.h>

#include <cmath>

namespace rlab::labs::lab10 {

TEST_SUITE("lab10 visible") {

TEST_CASE("LAB10.1 grid_offsets: n = 1 2 4 at the cell centres and centred on the pixel" * doctest::description("points=10")) {
  const Table t = under_test();
  const std::vector<Vec2> want1{{0.0f, 0.0f}};
  const std::vector<Vec2> want2{{-0.25f, -0.25f}, {0.25f, -0.25f}, {-0.25f, 0.25f}, {0.25f, 0.25f}};
  std::vector<Vec2> want4;
  for (float y : {-0.375f, -0.125f, 0.125f, 0.375f})
    for (float x : {-0.375f, -0.125f, 0.125f, 0.375f}) want4.push_back({x, y});
  for (auto [n, want] : {std::pair{1, want1}, std::pair{2, want2}, std::pair{4, want4}}) {
    const std::vector<Vec2> got = t.grid_offsets(n);
    INFO("grid_offsets(" << n << ") returned " << text(got));
    INFO("expected " << text(want) << ": cell (i, j) at ((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5), row j outside, "
                     << "column i inside; their centroid " << text(centroid(want)) << " is the pixel centre (yours "
                     << text(centroid(got)) << ")");
    std::string hint;
    if (at_corners(got, n))
      hint = "classic mistake: the samples at the cells' corners i / n - 0.5 instead of their centres (i + 0.5) / n - 0.5: "
             "the pattern's centroid sits half a cell up and left of the pixel centre, so the whole image shifts by 0.5 / n pixel";
    else if (got.size() == want.size() && n > 1 && same(got[1], Vec2(want[1].y, want[1].x), 1e-6f))
      hint = "the offsets are transposed: index j n + i is row j, column i (x runs fastest)";
    INFO(hint);
    CHECK(same(got, want, 0.0f));
  }
}

TEST_CASE("LAB10.1 rotated_offsets: the four offsets of Direct3D's rotated grid" * doctest::description("points=10")) {
  const Table t = under_test();
  const std::vector<Vec2> want{{-0.125f, -0.375f}, {0.375f, -0.125f}, {-0.375f, 0.125f}, {0.125f, 0.375f}};
  const std::vector<Vec2> got = t.rotated_offsets();
  INFO("rotated_offsets() returned " << text(got));
  INFO("expected " << text(want) << ": the 2 x 2 grid turned by atan(1/2) = 26.57 degrees, so that the four samples "
                   << "take four different columns and four different rows of a 4 x 4 grid (-3/8, -1/8, 1/8, 3/8)");
  std::string hint;
  int on_axis = 0;
  for (Vec2 p : got) on_axis += std::abs(p.x) < 1e-6f || std::abs(p.y) < 1e-6f;
  if (got.size() == 4 && on_axis == 4)
    hint = "classic mistake: the 2 x 2 grid rotated by 45 degrees: two samples share x = 0 and two y = 0, so a near-vertical "
           "edge sees only 4 coverage levels (0, 1/4, 3/4, 1) instead of the rotated grid's 5";
  else if (got.size() == 4 && same(got[0], Vec2(0.125f, -0.375f), 1e-6f))
    hint = "the mirror image of the pattern (rotated the other way): a good pattern, but not Direct3D's, whose order and "
           "positions core and the GPU use";
  else if (got.size() == 4 && same(got[0], Vec2(-0.25f, -0.25f), 1e-6f))
    hint = "that is the ordered 2 x 2 grid, not rotated";
  INFO(hint);
  CHECK(same(got, want, 0.0f));
}

TEST_CASE("LAB10.1 jittered_offsets: every sample inside its own cell and equal to core's for seed 1" *
          doctest::description("points=10")) {
  const Table t = under_test();
  for (int n : {2, 4}) {
    const std::vector<Vec2> got = t.jittered_offsets(n, 1);
    const std::vector<Vec2> want = sample_positions(AntiAliasing::jittered, n * n, 1);
    const int outside = outside_own_cell(got, n);
    INFO("jittered_offsets(" << n << ", seed 1) returned " << text(got));
    INFO("expected " << text(want) << " (core's sample_positions(jittered, " << n * n << ", 1)): cell k = j n + i at "
                     << "((i + u) / n - 0.5, (j + v) / n - 0.5), u = jitter_unit(1, 2k), v = jitter_unit(1, 2k + 1)");
    INFO(outside << " of " << n * n << " samples lie outside their own cell [i / n, (i + 1) / n) x [j / n, (j + 1) / n) - 0.5");
    bool whole_pixel = got.size() == size_t(n * n);
    for (size_t k = 0; whole_pixel && k < got.size(); ++k)
      whole_pixel = same(got[k], Vec2(jitter_unit(1, uint32_t(2 * k)) - 0.5f, jitter_unit(1, uint32_t(2 * k + 1)) - 0.5f), 1e-6f);
    const std::string hint =
        whole_pixel ? std::string("classic mistake: each sample uniform over the whole pixel (u - 0.5, v - 0.5) instead of "
                                  "inside its own cell: random sampling, not stratified; samples clump and leave holes")
                    : std::string();
    INFO(hint);
    CHECK(outside == 0);
    CHECK(same(got, want, 1e-6f));
  }
}

TEST_CASE("LAB10.2 resolve_box: the linear mean of hand-made sample sets" * doctest::description("points=10")) {
  const Table t = under_test();
  struct Case {
    std::vector<Vec3> samples;
    Vec3 want;
    const char* what;
  };
  const Vec3 black(0.0f), white(1.0f);
  const std::vector<Case> cases = {
      {{black, white}, Vec3(0.5f), "a black and a white sample (an edge pixel at 50 % coverage)"},
      {{white, black, black, black}, Vec3(0.25f), "one white sample in four"},
      {{Vec3(1.0f, 0.0f, 0.0f), Vec3(0.0f, 0.0f, 1.0f)}, Vec3(0.5f, 0.0f, 0.5f), "red and blue"},
      {{Vec3(0.2f, 0.4f, 0.8f)}, Vec3(0.2f, 0.4f, 0.8f), "one sample"},
      {std::vector<Vec3>(16, Vec3(0.6f)), Vec3(0.6f), "16 equal samples"},
  };
  for (const Case& c : cases) {
    const Vec3 got = t.resolve_box(c.samples);
    INFO("resolve_box(" << c.what << ", " << c.samples.size() << " samples) returned " << text(got));
    INFO("expected " << text(c.want) << ": the mean of the samples' linear light");
    std::string hint;
    if (c.samples.size() == 2 && std::abs(got.x - srgb_to_linear(0.5f)) < 1e-3f)
      hint = "classic mistake: averaging sRGB-encoded values (the codes on screen): sRGB 0.5 is linear 0.214, code 128; "
             "light adds linearly, so half the light is linear 0.5, code 188";
    else if (c.samples.size() != 4 && std::abs(got.x * 4.0f / float(c.samples.size()) - c.want.x) < 1e-5f && c.want.x != 0.0f)
      hint = "classic mistake: dividing by a fixed 4 instead of the number of samples";
    INFO(hint);
    CHECK(std::abs(got.x - c.want.x) <= 1e-6f);
    CHECK(std::abs(got.y - c.want.y) <= 1e-6f);
    CHECK(std::abs(got.z - c.want.z) <= 1e-6f);
  }
  INFO("the 50 % pixel's linear 0.5 is shown as sRGB code " << int(encode_srgb8(0.5f)));
  CHECK(encode_srgb8(t.resolve_box({black, white}).x) == 188);
}

TEST_CASE("LAB10.2 resolve_srgb8: a black and a white sample resolve to code 188 not 128" * doctest::description("points=5")) {
  const Table t = under_test();
  struct Case {
    std::vector<uint8_t> codes;
    int want;
  };
  // By hand: 188 = round(255 (1.055 0.5^(1/2.4) - 0.055)); 137 the same for linear 0.25.
  for (const Case& c : {Case{{0, 255}, 188}, Case{{255, 0, 0, 0}, 137}, Case{{128, 128}, 128}, Case{{255}, 255}}) {
    const int got = t.resolve_srgb8(c.codes);
    std::string codes;
    for (uint8_t k : c.codes) codes += (codes.empty() ? "" : ", ") + std::to_string(k);
    INFO("resolve_srgb8({" << codes << "}) returned " << got << ", expected " << c.want
                           << ": decode each code to linear light, average, encode once");
    const std::string hint = got == 128 && c.want == 188
                                 ? std::string("classic mistake: averaging the sRGB codes (0 + 255) / 2 = 128: that is "
                                               "linear 0.214, far less than the half of the light the pixel receives")
                                 : std::string();
    INFO(hint);
    CHECK(got == c.want);
  }
}

TEST_CASE("LAB10.3 the sRGB curve: hand values on both pieces and not gamma 2.2" * doctest::description("points=10")) {
  const Table t = under_test();
  struct Case {
    const char* name;
    float (*f)(float);
    float in, want;
  };
  // By hand: 1.055 0.5^(1/2.4) - 0.055 = 0.735357; 12.92 0.001 = 0.01292 (the linear toe);
  // ((0.5 + 0.055) / 1.055)^2.4 = 0.214041; 0.04 / 12.92 = 0.00309598.
  const std::vector<Case> cases = {
      {"linear_to_srgb", t.linear_to_srgb, 0.5f, 0.735357f}, {"linear_to_srgb", t.linear_to_srgb, 0.001f, 0.01292f},
      {"linear_to_srgb", t.linear_to_srgb, 0.0f, 0.0f},      {"linear_to_srgb", t.linear_to_srgb, 1.0f, 1.0f},
      {"linear_to_srgb", t.linear_to_srgb, 2.0f, 1.0f},      {"srgb_to_linear", t.srgb_to_linear, 0.5f, 0.214041f},
      {"srgb_to_linear", t.srgb_to_linear, 0.04f, 0.00309598f}, {"srgb_to_linear", t.srgb_to_linear, 1.0f, 1.0f},
      {"srgb_to_linear", t.srgb_to_linear, -1.0f, 0.0f},
  };
  for (const Case& c : cases) {
    const float got = c.f(c.in);
    INFO(c.name << "(" << text(c.in) << ") returned " << text(got) << ", expected " << text(c.want)
                << " (IEC 61966-2-1, values clamped to [0, 1] first)");
    std::string hint;
    const bool encode = c.f == t.linear_to_srgb;
    const float gamma = std::pow(std::clamp(c.in, 0.0f, 1.0f), encode ? 1.0f / 2.2f : 2.2f);
    if (c.want != 0.0f && c.want != 1.0f && std::abs(got - gamma) < 1e-4f)
      hint = "classic mistake: gamma 2.2 (a pure power) instead of the sRGB curve: no linear toe near black and the "
             "wrong exponent; 0.001 encodes to 0.043 instead of 0.0129, linear 0.5 to code 186 instead of 188";
    else if (std::abs(c.in - 2.0f) < 1e-6f || c.in < 0.0f)
      hint = "clamp the value to [0, 1] first";
    INFO(hint);
    CHECK(std::abs(got - c.want) <= 2e-6f);
  }
}

TEST_CASE("LAB10.2 the edge scene: the column a white edge halves resolves to linear 0.5 or code 188" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Scene scene = edge_scene();
  for (auto [aa, samples] : {std::pair{AntiAliasing::grid, 4}, std::pair{AntiAliasing::rotated, 4},
                             std::pair{AntiAliasing::grid, 16}}) {
    const RenderSettings s = edge_settings(aa, samples);
    const Frame f = readable_frame(t, scene, s);
    // Rows 2..44 of the edge column: the rectangle alone (the triangle is further right).
    int wrong = 0;
    float first = 0.0f;
    for (int y = 2; y < kEdgeHeight - 4; ++y) {
      const float v = f.color.at(kEdgeColumn, y).x;
      if (!(std::abs(v - 0.5f) <= 1e-6f) && !wrong++) first = v;
    }
    INFO("rendered a white rectangle on black whose right edge runs down the middle of column " << kEdgeColumn << " ("
         << kEdgeWidth << "x" << kEdgeHeight << ", flat colour, " << pattern(s) << "): " << wrong << " of "
         << kEdgeHeight - 6 << " pixels of that column are not linear 0.5" << (wrong ? ", the first " + text(first) : ""));
    INFO("expected linear 0.5 in every row: as many of the pattern's samples lie left of the pixel centre as right of "
         "it, so half of them see white; the screen shows sRGB code " << int(encode_srgb8(0.5f)));
    std::string hint;
    if (wrong && std::abs(first - srgb_to_linear(0.5f)) < 1e-3f)
      hint = "classic mistake: averaging sRGB-encoded values: the pixel shows code 128 (linear 0.214), too dark; "
             "averaging linear light gives 0.5, code 188";
    else if (wrong && std::abs(first * 4.0f / float(samples) - 0.5f) < 1e-5f)
      hint = "classic mistake: dividing by a fixed 4 instead of the number of samples";
    else if (wrong)
      hint = "the sample offsets: with Direct3D's rotated grid or a centred grid exactly half of the samples are left of "
             "the centre (a sample exactly on the rectangle's right edge is outside it: the top-left rule)";
    INFO(hint);
    CHECK(wrong == 0);
    CHECK(f.color.at(kEdgeColumn - 1, kEdgeHeight / 2).x == 1.0f);
    CHECK(f.color.at(kEdgeColumn + 1, kEdgeHeight / 2).x == 0.0f);
  }
}

TEST_CASE("LAB10 whole frames: grid rotated and jittered equal renderlab render --aa" * doctest::description("points=10")) {
  const Table t = under_test();
  const Scene scene = edge_scene();
  struct Pattern {
    AntiAliasing aa;
    int samples;
    uint32_t seed;
  };
  for (const Pattern& p : {Pattern{AntiAliasing::grid, 4, 1}, Pattern{AntiAliasing::grid, 9, 1}, Pattern{AntiAliasing::grid, 16, 1},
                           Pattern{AntiAliasing::rotated, 4, 1}, Pattern{AntiAliasing::jittered, 4, 1},
                           Pattern{AntiAliasing::jittered, 16, 7}}) {
    const RenderSettings s = edge_settings(p.aa, p.samples, p.seed);
    const FrameComparison c = compare_color(readable_frame(t, scene, s), core_frame(scene, s), 1e-5f);
    INFO("rendered the edge scene at " << kEdgeWidth << "x" << kEdgeHeight << " with " << pattern(s)
                                       << " through the lab's supersampling (your offsets and resolve) and with core's "
                                       << "render (renderlab render " << pattern(s) << "): " << describe(c));
    INFO("expected no pixel to differ by more than 1e-5 in linear colour (the same samples averaged in another order "
         "round by 1e-7 at most); a wrong offset moves coverage along every edge, a wrong resolve changes every edge pixel");
    CHECK(c.beyond_tolerance == 0);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab10
