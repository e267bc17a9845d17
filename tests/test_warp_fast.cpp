// The fast rotation warp (core/rlab/warp/rotation_warp_fast.h) against the readable one
// (rotation_warp.h, itself tested against fresh renders and the projection in test_warp):
// the identity is the source bit for bit, turned heads (both depth conventions, another
// target size) agree within the header's tolerances, the result does not depend on the
// thread count or on the frame it is written into, and bad input gets the readable's errors.
#include "test_support.h"
#include "warp_support.h"

#include <rlab/base/render.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/warp/rotation_warp.h>
#include <rlab/warp/rotation_warp_fast.h>
#include <rlab/warp/view.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstring>

using namespace rlab;
using namespace rlab::warp;
using namespace rlab::test;

namespace {

// The fast warp's result against the readable one's, by the header's contract.
struct Agreement {
  size_t pixels = 0, color_far = 0, ids_off = 0, depth_far = 0;
  float max_depth_error = 0;  // over the pixels whose ids agree and depths are within 1e-5
};

Agreement compare(const Frame& fast, const Frame& readable) {
  REQUIRE(fast.width == readable.width);
  REQUIRE(fast.height == readable.height);
  Agreement g;
  g.pixels = fast.color.pixels.size();
  for (size_t i = 0; i < g.pixels; ++i) {
    const Vec3 d = glm::abs(fast.color.pixels[i] - readable.color.pixels[i]);
    g.color_far += !(std::max({d.x, d.y, d.z}) <= 1e-4f);
    if (fast.ids.pixels[i] != readable.ids.pixels[i]) {
      ++g.ids_off;
      continue;
    }
    const float e = std::abs(fast.depth.pixels[i] - readable.depth.pixels[i]);
    g.depth_far += !(e <= 1e-5f);
    if (e <= 1e-5f) g.max_depth_error = std::max(g.max_depth_error, e);
  }
  return g;
}

}  // namespace

TEST_CASE("fast rotation warp: the identity and the overscan's centre crop, bit for bit") {
  const View a = base_view(160, 90);
  const Frame src = render_view(a);
  auto out = warp_rotation_fast(src, a, DepthConvention::standard, a);
  REQUIRE(out);
  CHECK(out->extra.at("holes") == 0.0);
  CHECK(same_bits(out->color.pixels.data(), src.color.pixels.data(), src.color.pixels.size() * sizeof(Vec3)));
  CHECK(same_bits(out->depth.pixels.data(), src.depth.pixels.data(), src.depth.pixels.size() * sizeof(float)));
  CHECK(out->ids.pixels == src.ids.pixels);
  CHECK(out->bary.empty());  // not carried (the header says why)

  auto over = overscan_view(a, 0.1f);
  REQUIRE(over);
  const Frame big = render_view(over->view);
  auto crop = warp_rotation_fast(big, over->view, DepthConvention::standard, a);
  REQUIRE(crop);
  size_t differing = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const int sx = x + over->margin_x, sy = y + over->margin_y;
      differing += !(crop->color.at(x, y) == big.color.at(sx, sy)) || crop->ids.at(x, y) != big.ids.at(sx, sy) ||
                   !(crop->depth.at(x, y) == big.depth.at(sx, sy));
    }
  CHECK(differing == 0);
}

TEST_CASE("fast rotation warp: turned heads agree with the readable warp") {
  const View a = base_view(320, 180);
  auto over = overscan_view(a, 0.15f);
  REQUIRE(over);
  for (DepthFormat format : {DepthFormat::float32, DepthFormat::float32_reversed}) {
    const DepthConvention conv = depth_is_reversed(format) ? DepthConvention::reversed : DepthConvention::standard;
    const Frame big = render_view(over->view, format);
    for (float degrees : {0.0f, 1.0f, 5.0f, 20.0f, -60.0f}) {
      CAPTURE(int(format));
      CAPTURE(degrees);
      const View b = turned(a, degrees);
      auto readable = warp_rotation(big, over->view, conv, b);
      auto fast = warp_rotation_fast(big, over->view, conv, b);
      REQUIRE(readable);
      REQUIRE(fast);
      CHECK(fast->depth_clear == readable->depth_clear);
      CHECK(fast->extra.at("holes") == doctest::Approx(readable->extra.at("holes")).epsilon(0.001));
      if (degrees >= 20.0f || degrees < 0.0f) CHECK(fast->extra.at("holes") > 0.0);  // beyond the margin
      const Agreement g = compare(*fast, *readable);
      CHECK(g.color_far <= g.pixels / 1000);  // within rounding of a texel edge: another pair
      CHECK(g.ids_off <= g.pixels / 1000);    // within rounding of a pixel edge: the neighbour
      CHECK(g.depth_far <= g.pixels / 1000);  // the same id through the neighbouring pixel
      MESSAGE("colour far ", g.color_far, ", ids off ", g.ids_off, ", max depth error ", g.max_depth_error);
    }
  }
}

TEST_CASE("fast rotation warp: another target size maps through the intrinsics as the readable one") {
  const View a = base_view(200, 120);
  const Frame src = render_view(a);
  View b = turned(a, 2.0f);
  b.width = 137;  // another size and aspect: the field of view is vertical, the focal length follows
  b.height = 64;
  auto readable = warp_rotation(src, a, DepthConvention::standard, b);
  auto fast = warp_rotation_fast(src, a, DepthConvention::standard, b);
  REQUIRE(readable);
  REQUIRE(fast);
  const Agreement g = compare(*fast, *readable);
  CHECK(g.color_far <= g.pixels / 1000 + 1);
  CHECK(g.ids_off <= g.pixels / 1000 + 1);
  CHECK(g.depth_far <= g.pixels / 1000 + 1);
}

TEST_CASE("fast rotation warp: the same bits for any thread count and into any frame") {
  const View a = base_view(240, 136);
  auto over = overscan_view(a, 0.1f);
  REQUIRE(over);
  const Frame big = render_view(over->view);
  const View b = turned(a, 3.0f);
  WarpOptions one, three;
  one.threads = 1;
  three.threads = 3;
  auto x = warp_rotation_fast(big, over->view, DepthConvention::standard, b, one);
  REQUIRE(x);
  // Into a frame that held another warp of another size, and then into the same frame again.
  Frame reused;
  REQUIRE(warp_rotation_fast(big, over->view, DepthConvention::standard, base_view(50, 30), reused, three));
  reused.maps["stale"] = DepthImage(1, 1, 0.0f);
  for (int k = 0; k < 2; ++k) {
    auto holes = warp_rotation_fast(big, over->view, DepthConvention::standard, b, reused, three);
    REQUIRE(holes);
    CHECK(double(*holes) == x->extra.at("holes"));
    CHECK(reused.width == b.width);
    CHECK(reused.maps.empty());
    CHECK(same_bits(reused.color.pixels.data(), x->color.pixels.data(), x->color.pixels.size() * sizeof(Vec3)));
    CHECK(same_bits(reused.depth.pixels.data(), x->depth.pixels.data(), x->depth.pixels.size() * sizeof(float)));
    CHECK(reused.ids.pixels == x->ids.pixels);
  }
}

TEST_CASE("fast rotation warp: bad input gets the readable warp's one-line errors") {
  const View a = base_view(64, 36);
  const Frame src = render_view(a);
  View wrong = a;
  wrong.width = 65;
  auto r = warp_rotation(src, wrong, DepthConvention::standard, a);
  auto f = warp_rotation_fast(src, wrong, DepthConvention::standard, a);
  REQUIRE_FALSE(r);
  REQUIRE_FALSE(f);
  CHECK(f.error() == r.error());
  View nan = a;
  nan.camera.orientation.x = std::nanf("");
  auto rn = warp_rotation(src, a, DepthConvention::standard, nan);
  auto fn = warp_rotation_fast(src, a, DepthConvention::standard, nan);
  REQUIRE_FALSE(rn);
  REQUIRE_FALSE(fn);
  CHECK(fn.error() == rn.error());
}
