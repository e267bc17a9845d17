// LAB08 visible tests: what `renderlab grade --lab 08` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. Unorm values are chosen so
// that d (2^b - 1) is exact in float: the rounding is the only question.
#include "lab08.h"
#include "lab08_tests.h"

#include <doctest/doctest.h>

#include <cmath>

namespace rlab::labs::lab08 {

TEST_SUITE("lab08 visible") {

TEST_CASE("LAB08.1 clear_depth: float32 clears to 1 and unorm24 to 2^24 - 1 and unorm16 to 2^16 - 1" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const float f = t.clear_depth(DepthFormat::float32), u24 = t.clear_depth(DepthFormat::unorm24),
              u16 = t.clear_depth(DepthFormat::unorm16);
  INFO("clear_depth(float32) returned " << text(f) << ", clear_depth(unorm24) " << text(u24)
                                        << ", clear_depth(unorm16) " << text(u16));
  INFO("expected 1, 16777215 and 65535: the far end of each format's range, as stored");
  std::string hint;
  if (f == 0.0f || u24 == 0.0f || u16 == 0.0f)
    hint = "classic mistake: clearing the depth buffer to 0, the near end: no fragment is ever closer, nothing is drawn";
  else if (std::isinf(f) || std::isinf(u24) || std::isinf(u16))
    hint = "classic mistake: the pseudo-code's INFINITY; renderlab stores window depth, whose far end is 1 "
           "(2^b - 1 as a unorm), as the slide Depth-Buffer Algorithm says";
  else if (u24 == 1.0f || u16 == 1.0f)
    hint = "classic mistake: a unorm format stores d (2^b - 1), so its far end is 2^b - 1, not 1";
  INFO(hint);
  CHECK(f == 1.0f);
  CHECK(u24 == 16777215.0f);
  CHECK(u16 == 65535.0f);
}

TEST_CASE("LAB08.1 clear_depth: reversed-Z clears to 0 where float32 clears to 1" * doctest::description("points=5")) {
  const Table t = under_test();
  const float r = t.clear_depth(DepthFormat::float32_reversed), f = t.clear_depth(DepthFormat::float32);
  INFO("clear_depth(float32_reversed) returned " << text(r) << ", clear_depth(float32) " << text(f));
  INFO("expected 0 and 1: reversed-Z puts near at 1 and far at 0");
  const std::string hint = r == 1.0f ? std::string("classic mistake: reversed-Z cleared to 1, its near end: nothing is closer than that")
                                     : std::string();
  INFO(hint);
  CHECK(r == 0.0f);
  CHECK(f == 1.0f);
}

TEST_CASE("LAB08.2 depth_passes: a nearer fragment passes and a farther one fails" * doctest::description("points=10")) {
  const Table t = under_test();
  const bool nearer = t.depth_passes(0.3f, 0.5f, DepthFormat::float32);
  const bool farther = t.depth_passes(0.7f, 0.5f, DepthFormat::float32);
  const bool nearer16 = t.depth_passes(1000.0f, 65535.0f, DepthFormat::unorm16);
  INFO("depth_passes(0.3, stored 0.5, float32) returned " << nearer << "; depth_passes(0.7, stored 0.5, float32) "
                                                          << farther << "; depth_passes(1000, stored 65535, unorm16) " << nearer16);
  INFO("expected true (nearer), false (farther), true (nearer than the cleared far end)");
  const std::string hint = (!nearer && farther) ? std::string("classic mistake: the test is the wrong way round: window depth grows "
                                                              "away from the eye, so nearer is smaller (z < stored)")
                                                : std::string();
  INFO(hint);
  CHECK(nearer);
  CHECK(!farther);
  CHECK(nearer16);
}

TEST_CASE("LAB08.2 depth_passes: a fragment at exactly the stored depth fails so the first triangle stays" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const bool tie = t.depth_passes(0.5f, 0.5f, DepthFormat::float32);
  const bool tie16 = t.depth_passes(32768.0f, 32768.0f, DepthFormat::unorm16);
  const bool nearer = t.depth_passes(0.25f, 0.5f, DepthFormat::float32);
  INFO("depth_passes(0.5, stored 0.5, float32) returned " << tie << "; depth_passes(32768, stored 32768, unorm16) "
                                                          << tie16 << "; depth_passes(0.25, stored 0.5, float32) " << nearer);
  INFO("expected false, false (a tie keeps the triangle drawn first) and true");
  const std::string hint = (tie || tie16) ? std::string("classic mistake: comparing with <= lets the later of two coplanar "
                                                        "triangles win; the slide's test is strict: z < depthBuff(x, y)")
                                          : std::string();
  INFO(hint);
  CHECK(!tie);
  CHECK(!tie16);
  CHECK(nearer);
}

TEST_CASE("LAB08.3 store_depth: unorm16 stores round(d 65535)" * doctest::description("points=10")) {
  const Table t = under_test();
  const float half = t.store_depth(0.5f, DepthFormat::unorm16), quarter = t.store_depth(0.25f, DepthFormat::unorm16);
  const float one = t.store_depth(1.0f, DepthFormat::unorm16), zero = t.store_depth(0.0f, DepthFormat::unorm16);
  INFO("store_depth(d, unorm16) returned " << text(half) << " for d = 0.5, " << text(quarter) << " for 0.25, "
                                           << text(one) << " for 1, " << text(zero) << " for 0");
  INFO("expected 32768 (32767.5 rounded), 16384 (16383.75 rounded), 65535 and 0");
  std::string hint;
  if (half == 32767.0f || quarter == 16383.0f)
    hint = "classic mistake: truncating d (2^b - 1) instead of rounding it (std::nearbyint or std::round)";
  else if (near_equal(half, 0.5f))
    hint = "classic mistake: d stored as is; unorm16 stores the integer round(d (2^16 - 1))";
  INFO(hint);
  CHECK(half == 32768.0f);
  CHECK(quarter == 16384.0f);
  CHECK(one == 65535.0f);
  CHECK(zero == 0.0f);
}

TEST_CASE("LAB08.3 store_depth: unorm24 stores round(d (2^24 - 1)) and the float formats store d" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const float half = t.store_depth(0.5f, DepthFormat::unorm24), eighth = t.store_depth(0.125f, DepthFormat::unorm24);
  const float f = t.store_depth(0.3f, DepthFormat::float32), r = t.store_depth(0.3f, DepthFormat::float32_reversed);
  INFO("store_depth(0.5, unorm24) returned " << text(half) << ", store_depth(0.125, unorm24) " << text(eighth)
                                             << ", store_depth(0.3, float32) " << text(f) << ", store_depth(0.3, float32_reversed) " << text(r));
  INFO("expected 8388608 (8388607.5 rounded), 2097152 (2097151.875 rounded), and 0.3 twice (float32 and reversed-Z "
       "store window depth as it is; project_triangles already reversed it)");
  std::string hint;
  if (half == 8388607.0f || eighth == 2097151.0f)
    hint = "classic mistake: truncating d (2^b - 1) instead of rounding it (std::nearbyint or std::round)";
  else if (near_equal(r, 0.7f))
    hint = "classic mistake: reversing reversed-Z a second time: its window depth arrives reversed already";
  INFO(hint);
  CHECK(half == 8388608.0f);
  CHECK(eighth == 2097152.0f);
  CHECK(f == 0.3f);
  CHECK(r == 0.3f);
}

TEST_CASE("LAB08 the lab scene in every depth format: every pixel sees the reference's triangle at its depth" *
          doctest::description("points=10")) {
  const Table t = under_test();
  for (DepthFormat format : {DepthFormat::float32, DepthFormat::unorm24, DepthFormat::unorm16, DepthFormat::float32_reversed}) {
    const ImageComparison c = compare_with_reference(t, "zfight", format, 160, 90);
    INFO("rendered the built-in scene 'zfight' at 160x90 with the readable z-buffer, --depth " << std::string(to_string(format)) << ": "
                                                                                             << describe(c));
    INFO("see it: renderlab --lab 08 (view A yours, view B the reference, and their difference; switch the depth format)");
    CHECK(c.covered > 0);
    CHECK(c.different == 0);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab08
