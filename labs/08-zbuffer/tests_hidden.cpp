// LAB08 hidden tests (staff only: scripts/make-handout.sh leaves this file out). Graded with
// `renderlab grade --tests all`; Gradescope shows them after the grades are published.
#include "lab08.h"
#include "lab08_tests.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

namespace rlab::labs::lab08 {

TEST_SUITE("lab08 hidden") {

TEST_CASE("LAB08.2 reversed-Z: the larger depth is nearer and passes and a tie fails" * doctest::description("points=10")) {
  const Table t = under_test();
  const DepthFormat r = DepthFormat::float32_reversed;
  const bool nearer = t.depth_passes(0.7f, 0.5f, r), farther = t.depth_passes(0.3f, 0.5f, r), tie = t.depth_passes(0.5f, 0.5f, r);
  INFO("depth_passes(z, stored 0.5, float32_reversed) returned " << nearer << " for z = 0.7, " << farther
                                                                  << " for z = 0.3, " << tie << " for z = 0.5");
  INFO("expected true (0.7 is nearer: reversed-Z puts near at 1), false, false (a tie keeps the first triangle)");
  std::string hint;
  if (!nearer && farther) hint = "classic mistake: reversed-Z compared with <; its near end is 1, so closer means z > stored";
  else if (tie) hint = "classic mistake: comparing with >= lets the later of two coplanar triangles win";
  INFO(hint);
  CHECK(nearer);
  CHECK(!farther);
  CHECK(!tie);
}

TEST_CASE("LAB08 two coplanar triangles: the one drawn first stays in every pixel and every format" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Scene scene = coplanar_scene();
  for (DepthFormat format : {DepthFormat::float32, DepthFormat::unorm16, DepthFormat::float32_reversed}) {
    Expected<Frame> f = render_with(t, scene, format, 64, 48);
    REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
    int first = 0, second = 0;
    for (uint32_t id : f->ids.pixels) first += id == 0u, second += id == 1u;
    INFO("two copies of a triangle at z = -3 (triangles 0 and 1, drawn in that order), --depth " << std::string(to_string(format))
                                                                                               << ": " << first << " pixels show triangle 0, " << second << " triangle 1");
    INFO("expected every covered pixel to show triangle 0 (the reference covers 600 or so)");
    const std::string hint = second > 0 ? std::string("classic mistake: a depth test with <= (>= for reversed-Z) lets the later "
                                                      "of two coplanar triangles win; a tie must keep the first")
                                        : std::string();
    INFO(hint);
    CHECK(first > 100);
    CHECK(second == 0);
  }
}

TEST_CASE("LAB08.3 store_depth: 1000 random depths in unorm24 and unorm16 are rounded to the nearest step" *
          doctest::description("points=5")) {
  const Table t = under_test();
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int wrong = 0;
  std::string first;
  for (int i = 0; i < 1000; ++i) {
    const float d = u(rng);
    const DepthFormat format = i % 2 ? DepthFormat::unorm16 : DepthFormat::unorm24;
    const float scale = i % 2 ? 65535.0f : 16777215.0f;
    const float got = t.store_depth(d, format);
    // Ties (d (2^b - 1) exactly k + 0.5) may go either way: std::nearbyint or std::round.
    if (got == std::nearbyint(d * scale) || got == std::round(d * scale)) continue;
    if (!wrong++)
      first = "store_depth(" + text(d) + ", " + to_string(format) + ") returned " + text(got) + ", expected " +
              text(std::nearbyint(d * scale));
  }
  INFO(wrong << " of 1000 depths stored wrongly" << (wrong ? "; first: " + first : std::string()));
  CHECK(wrong == 0);
}

TEST_CASE("LAB08 two triangles that pierce each other in every depth format: the reference's pixels and depths" *
          doctest::description("points=10")) {
  const Table t = under_test();
  for (DepthFormat format : {DepthFormat::float32, DepthFormat::unorm24, DepthFormat::unorm16, DepthFormat::float32_reversed}) {
    const ImageComparison c = compare_with_reference(t, "intersect", format, 160, 90);
    INFO("the built-in scene 'intersect' at 160x90, --depth " << std::string(to_string(format)) << ": " << describe(c));
    CHECK(c.covered > 0);
    CHECK(c.different == 0);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab08
