// LAB10 hidden tests (staff only: not in the student hand-out; graded with --tests all):
// more pattern sizes and seeds against core, resolves of other sample counts, the whole sRGB
// curve, and the property supersampling exists for: the error against a 16 x 16 ground truth
// falls as the samples grow.
#include "lab10.h"
#include "lab10_tests.h"

#include <doctest/doctest.h>

#include <cmath>

namespace rlab::labs::lab10 {

TEST_SUITE("lab10 hidden") {

TEST_CASE("LAB10.1 grid and jittered offsets equal core's for n = 3 5 8 16 and several seeds" * doctest::description("points=6")) {
  const Table t = under_test();
  for (int n : {3, 5, 8, 16}) {
    const std::vector<Vec2> got = t.grid_offsets(n), want = sample_positions(AntiAliasing::grid, n * n, 1);
    INFO("grid_offsets(" << n << ") returned " << got.size() << " offsets, the first " << (got.empty() ? "none" : text(got[0]))
                         << "; core's sample_positions(grid, " << n * n << ") " << want.size() << ", the first " << text(want[0]));
    const std::string corners =
        at_corners(got, n) ? "classic mistake: the samples at the cells' corners i / n instead of their centres (i + 0.5) / n" : "";
    INFO(corners);
    CHECK(same(got, want, 1e-6f));
    CHECK(std::abs(centroid(got).x) <= 1e-6f);
    CHECK(std::abs(centroid(got).y) <= 1e-6f);
    for (uint32_t seed : {1u, 2u, 12345u}) {
      const std::vector<Vec2> j = t.jittered_offsets(n, seed), jwant = sample_positions(AntiAliasing::jittered, n * n, seed);
      const int outside = outside_own_cell(j, n);
      INFO("jittered_offsets(" << n << ", seed " << seed << "): " << outside << " of " << n * n
                               << " samples outside their own cell; equal to core's: " << same(j, jwant, 1e-6f));
      const std::string cell =
          outside > 0 ? "classic mistake: a jittered sample must stay inside its own cell of the n x n grid (stratified)" : "";
      INFO(cell);
      CHECK(outside == 0);
      CHECK(same(j, jwant, 1e-6f));
    }
  }
}

TEST_CASE("LAB10.2 resolve of 1 3 9 and 64 samples and of none" * doctest::description("points=5")) {
  const Table t = under_test();
  for (int count : {1, 3, 9, 64}) {
    std::vector<Vec3> samples;
    for (int k = 0; k < count; ++k) samples.push_back(k % 3 == 0 ? Vec3(1.0f, 0.5f, 0.0f) : Vec3(0.0f));
    const float white = float((count + 2) / 3);  // samples k = 0, 3, 6, ...
    const Vec3 want = Vec3(1.0f, 0.5f, 0.0f) * (white / float(count));
    const Vec3 got = t.resolve_box(samples);
    INFO("resolve_box(" << count << " samples, every third (1, 0.5, 0) and the rest black) returned " << text(got)
                        << ", expected " << text(want) << " (" << white << " / " << count << " of the light)");
    const bool by_four = std::abs(got.x - white / 4.0f) < 1e-5f && count != 4;
    const std::string four = by_four ? "classic mistake: dividing by a fixed 4 instead of the number of samples" : "";
    INFO(four);
    CHECK(std::abs(got.x - want.x) <= 1e-6f);
    CHECK(std::abs(got.y - want.y) <= 1e-6f);
    CHECK(got.z == 0.0f);
  }
  const std::vector<uint8_t> nine = {0, 0, 0, 255, 255, 255, 0, 0, 0};  // a third of the light: code 156
  const int got9 = t.resolve_srgb8(nine);
  INFO("resolve_srgb8(3 of 9 codes 255, the rest 0) returned " << got9 << ", expected " << int(encode_srgb8(1.0f / 3.0f)));
  CHECK(got9 == int(encode_srgb8(1.0f / 3.0f)));
  const Vec3 none = t.resolve_box({});
  INFO("resolve_box(no samples) returned " << text(none) << ", expected black; resolve_srgb8({}) " << int(t.resolve_srgb8({})));
  CHECK(none == Vec3(0.0f));
  CHECK(t.resolve_srgb8({}) == 0);
}

TEST_CASE("LAB10.3 the sRGB curve equals core's over the range and every 8-bit code round-trips" *
          doctest::description("points=5")) {
  const Table t = under_test();
  int worst = -1;
  float worst_error = 0.0f;
  for (int k = 0; k <= 1000; ++k) {
    const float c = float(k) / 1000.0f;
    const float e = std::max(std::abs(t.linear_to_srgb(c) - linear_to_srgb(c)), std::abs(t.srgb_to_linear(c) - srgb_to_linear(c)));
    if (!(e <= worst_error)) worst = k, worst_error = e;
  }
  INFO("over c = 0, 0.001, ..., 1 your linear_to_srgb and srgb_to_linear differ from core's (image.h) by at most "
       << text(worst_error) << (worst >= 0 ? " (at c = " + text(worst / 1000.0) + ")" : std::string()));
  const float gamma_low = std::pow(0.002f, 1.0f / 2.2f);
  const std::string gamma = std::abs(t.linear_to_srgb(0.002f) - gamma_low) < 1e-4f
                                ? "classic mistake: gamma 2.2 instead of the piecewise sRGB curve (no linear toe, another exponent)"
                                : "";
  INFO(gamma);
  CHECK(worst_error <= 2e-6f);
  int broken = 0, first = -1;
  for (int code = 0; code < 256; ++code) {
    const long back = std::lround(t.linear_to_srgb(t.srgb_to_linear(float(code) / 255.0f)) * 255.0f);
    if (back != code && !broken++) first = code;
  }
  INFO(broken << " of 256 codes do not come back from decode then encode" << (broken ? ", the first " + std::to_string(first) : ""));
  CHECK(broken == 0);
}

TEST_CASE("LAB10 the error against a 16 x 16 ground truth falls as the samples grow" * doctest::description("points=9")) {
  const Table t = under_test();
  const Scene scene = edge_scene();
  const ColorImage truth = core_frame(scene, edge_settings(AntiAliasing::grid, 256)).color;
  for (AntiAliasing aa : {AntiAliasing::grid, AntiAliasing::jittered}) {
    std::vector<double> errors;
    std::string list;
    for (int samples : {1, 4, 16, 64}) {
      errors.push_back(error_against_truth(t, scene, truth, aa, samples));
      list += (list.empty() ? "" : ", ") + std::to_string(samples) + ": " + text(errors.back());
    }
    INFO("RMSE (linear colour) on the edge scene of the lab's supersampling with --aa " << std::string(to_string(aa))
         << " against core's --aa grid --samples 256, by samples per pixel: " << list);
    INFO("expected every step to lower the error, and 64 samples to have less than half the error of 4 (the error of an "
         "edge pixel falls like 1 / samples for the grid and faster than 1 / sqrt(samples) for jittering)");
    std::string hint;
    if (errors[2] > errors[1] || errors[3] > errors[2])
      hint = "the error grows with the samples: is the sum divided by the sample count (classic mistake: a fixed 4)?";
    else if (errors[3] > 0.5 * errors[1])
      hint = "the error barely falls: averaging sRGB codes (classic mistake) leaves every edge pixel too dark however many "
             "samples; samples off their cells' centres or outside their cells converge slowly or to a shifted image";
    INFO(hint);
    CHECK(errors[1] < errors[0]);
    CHECK(errors[2] < errors[1]);
    CHECK(errors[3] < errors[2]);
    CHECK(errors[3] < 0.5 * errors[1]);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab10
