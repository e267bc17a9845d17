// The display-path rotation warp (core/rlab/warp/display_warp.h) and its 8-bit source
// (core/rlab/image/srgb8.h), against the readable warp (rotation_warp.h, tested against fresh
// renders in test_warp) and image.h's encode_srgb8: the table encodes exactly as
// encode_srgb8; the identity and the overscan's centre crop return the source texels bit for
// bit; turned heads agree with the readable warp run on the encoded values within a code and
// with its linear colour, encoded, within 2 codes at 95 % of the pixels; holes agree; the
// result does not depend on the thread count or the image it is written into; bad input gets
// one-line errors.
#include "test_support.h"
#include "warp_support.h"

#include <rlab/image/srgb8.h>
#include <rlab/warp/display_warp.h>
#include <rlab/warp/rotation_warp.h>

#include <bit>
#include <cmath>
#include <cstdlib>

using namespace rlab;
using namespace rlab::warp;
using namespace rlab::test;

namespace {

// The frame's colour replaced by its sRGB codes / 255 as if they were linear: the readable
// warp then blends the encoded values, as the display warp does.
Frame encoded_as_linear(const Frame& f, const Rgba8Image& codes) {
  Frame g = f;
  for (size_t i = 0; i < codes.pixels.size(); ++i)
    g.color.pixels[i] = Vec3(rgba8_channel(codes.pixels[i], 0), rgba8_channel(codes.pixels[i], 1),
                             rgba8_channel(codes.pixels[i], 2)) /
                        255.0f;
  return g;
}

// Largest channel difference (in codes) between a display texel and an expected colour code.
int code_difference(uint32_t texel, Vec3 expected_codes) {
  int d = 0;
  for (int c = 0; c < 3; ++c)
    d = std::max(d, std::abs(int(rgba8_channel(texel, c)) - int(std::lround(expected_codes[c]))));
  return d;
}

struct Agreement {
  size_t pixels = 0, holes_display = 0, holes_readable = 0, hole_mismatch = 0;
  size_t encoded_off = 0;  // more than 1 code from the readable warp of the encoded values
  size_t linear_off = 0;   // more than 2 codes from the readable's linear colour, encoded
  int max_linear = 0;
};

Agreement compare(const Rgba8Image& display, const Frame& readable_encoded, const Frame& readable_linear,
                  uint32_t hole) {
  REQUIRE(display.width == readable_encoded.width);
  REQUIRE(display.height == readable_encoded.height);
  Agreement g;
  g.pixels = display.pixels.size();
  const DepthImage& holes = readable_encoded.maps.at("holes");
  for (size_t i = 0; i < g.pixels; ++i) {
    const bool rh = holes.pixels[i] != 0.0f, dh = display.pixels[i] == hole;
    g.holes_readable += rh;
    g.holes_display += dh;
    if (rh || dh) {
      g.hole_mismatch += rh != dh;
      continue;
    }
    g.encoded_off += code_difference(display.pixels[i], readable_encoded.color.pixels[i] * 255.0f) > 1;
    const Vec3 l = readable_linear.color.pixels[i];
    const int d = code_difference(display.pixels[i], Vec3(encode_srgb8(l.x), encode_srgb8(l.y), encode_srgb8(l.z)));
    g.linear_off += d > 2;
    g.max_linear = std::max(g.max_linear, d);
  }
  return g;
}

uint32_t magenta() { return pack_rgba8(255, 0, 255); }

}  // namespace

TEST_CASE("sRGB8 source: the table encodes exactly as encode_srgb8") {
  size_t checked = 0, wrong = 0;
  // Every code's threshold: the float just below and just above each step of encode_srgb8.
  uint32_t lo = 0;
  for (int c = 0; c < 255; ++c) {
    uint32_t hi = std::bit_cast<uint32_t>(1.0f);
    while (hi - lo > 1) {
      const uint32_t mid = lo + (hi - lo) / 2;
      (encode_srgb8(std::bit_cast<float>(mid)) > c ? hi : lo) = mid;
    }
    for (uint32_t b = hi - 2; b <= hi + 1; ++b) {
      const float l = std::bit_cast<float>(b);
      wrong += encode_srgb8_table(l) != encode_srgb8(l);
      ++checked;
    }
  }
  // A dense sweep of the floats in [0, 1] (every 997th bit pattern, about a million values).
  for (uint32_t b = 0; b <= std::bit_cast<uint32_t>(1.0f); b += 997) {
    const float l = std::bit_cast<float>(b);
    wrong += encode_srgb8_table(l) != encode_srgb8(l);
    ++checked;
  }
  CHECK(wrong == 0);
  CHECK(checked > 1000000);
  // Out of range: clamped; NaN: 0 (the bucket index must not be NaN).
  CHECK(encode_srgb8_table(-1.0f) == 0);
  CHECK(encode_srgb8_table(7.0f) == 255);
  CHECK(encode_srgb8_table(std::nanf("")) == 0);
  CHECK(encode_srgb8_table(0.5f) == 188);  // image.h's own example
  // The image: each channel the table's code, alpha 255; decode then encode is the identity.
  ColorImage img(256, 1);
  for (int i = 0; i < 256; ++i) img.pixels[i] = Vec3(srgb_to_linear(float(i) / 255.0f), 0.25f, float(i) / 255.0f);
  const Rgba8Image e = encode_srgb8_image(img, 3);
  for (int i = 0; i < 256; ++i) {
    CHECK(rgba8_channel(e.pixels[i], 0) == i);
    CHECK(rgba8_channel(e.pixels[i], 1) == encode_srgb8(0.25f));
    CHECK(rgba8_channel(e.pixels[i], 2) == encode_srgb8(float(i) / 255.0f));
    CHECK(rgba8_channel(e.pixels[i], 3) == 255);
  }
  const Rgba8Image again = encode_srgb8_image(decode_srgb8_image(e));
  CHECK(again.pixels == e.pixels);
}

TEST_CASE("display warp: the identity and the overscan's centre crop, bit for bit") {
  const View a = base_view(160, 90);
  const Rgba8Image src = encode_srgb8_image(render_view(a).color);
  Rgba8Image out;
  auto holes = warp_rotation_display(src, a, a, out);
  REQUIRE(holes);
  CHECK(*holes == 0);
  CHECK(out.pixels == src.pixels);

  auto over = overscan_view(a, 0.1f);
  REQUIRE(over);
  const Rgba8Image big = encode_srgb8_image(render_view(over->view).color);
  REQUIRE(warp_rotation_display(big, over->view, a, out));
  size_t differing = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) differing += out.at(x, y) != big.at(x + over->margin_x, y + over->margin_y);
  CHECK(differing == 0);

  // A one-column source (no pair of columns to read): its identity too.
  View thin = a;
  thin.width = 1;
  Rgba8Image column(1, a.height);
  for (int y = 0; y < a.height; ++y) column.pixels[y] = src.at(80, y);
  REQUIRE(warp_rotation_display(column, thin, thin, out));
  CHECK(out.pixels == column.pixels);
}

TEST_CASE("display warp: turned heads agree with the readable warp") {
  const View a = base_view(320, 180);
  auto over = overscan_view(a, 0.15f);
  REQUIRE(over);
  const Frame big = render_view(over->view);
  const Rgba8Image src = encode_srgb8_image(big.color);
  const Frame big_encoded = encoded_as_linear(big, src);
  for (float degrees : {0.0f, 1.0f, 3.0f, 5.0f, 20.0f, -60.0f}) {
    CAPTURE(degrees);
    const View b = turned(a, degrees);
    auto readable = warp_rotation(big, over->view, DepthConvention::standard, b);
    auto readable_encoded = warp_rotation(big_encoded, over->view, DepthConvention::standard, b);
    Rgba8Image out;
    auto holes = warp_rotation_display(src, over->view, b, out);
    REQUIRE(readable);
    REQUIRE(readable_encoded);
    REQUIRE(holes);
    const Agreement g = compare(out, *readable_encoded, *readable, magenta());
    CHECK(double(*holes) == doctest::Approx(readable->extra.at("holes")).epsilon(0.001));
    CHECK(g.holes_display == *holes);  // no blended pixel comes out magenta here
    CHECK(g.hole_mismatch <= g.pixels / 1000);
    if (degrees >= 20.0f || degrees < 0.0f) CHECK(*holes > 0);  // beyond the margin
    CHECK(g.encoded_off <= g.pixels / 1000);  // within rounding of a texel edge: another pair
    CHECK(g.linear_off <= g.pixels / 20);     // the encoded blend at hard edges (3.4 % here)
    CHECK(g.max_linear <= 75);                // the widest gap of the two blends (74: black and white 3:1) + 1
    MESSAGE("more than 1 code from the encoded readable ", g.encoded_off, ", more than 2 from the linear one ",
            g.linear_off, " of ", g.pixels, ", at most ", g.max_linear, " codes");
  }
}

TEST_CASE("display warp: another target size maps through the intrinsics as the readable one") {
  const View a = base_view(200, 120);
  const Frame f = render_view(a);
  const Rgba8Image src = encode_srgb8_image(f.color);
  View b = turned(a, 2.0f);
  b.width = 137;
  b.height = 64;
  auto readable = warp_rotation(f, a, DepthConvention::standard, b);
  auto readable_encoded = warp_rotation(encoded_as_linear(f, src), a, DepthConvention::standard, b);
  Rgba8Image out;
  REQUIRE(readable);
  REQUIRE(readable_encoded);
  REQUIRE(warp_rotation_display(src, a, b, out));
  const Agreement g = compare(out, *readable_encoded, *readable, magenta());
  CHECK(g.hole_mismatch <= g.pixels / 1000 + 1);
  CHECK(g.encoded_off <= g.pixels / 1000 + 1);
  CHECK(g.linear_off <= g.pixels / 20 + 1);
  CHECK(g.max_linear <= 75);
}

TEST_CASE("display warp: a target whose rows are not a multiple of the fetch's 4 pixels, inside the margin") {
  // Rows inside the source take the interior path; their last 1 to 3 pixels the one-pixel
  // kernel, which must see them as no holes.
  const View a = base_view(320, 180);
  auto over = overscan_view(a, 0.15f);
  REQUIRE(over);
  const Frame big = render_view(over->view);
  const Rgba8Image src = encode_srgb8_image(big.color);
  for (int width : {317, 318, 319}) {
    CAPTURE(width);
    View b = turned(a, 2.0f);
    b.width = width;
    b.height = 177;
    auto readable = warp_rotation(big, over->view, DepthConvention::standard, b);
    auto readable_encoded = warp_rotation(encoded_as_linear(big, src), over->view, DepthConvention::standard, b);
    Rgba8Image out;
    auto holes = warp_rotation_display(src, over->view, b, out);
    REQUIRE(readable);
    REQUIRE(readable_encoded);
    REQUIRE(holes);
    CHECK(*holes == 0);
    const Agreement g = compare(out, *readable_encoded, *readable, magenta());
    CHECK(g.holes_display == 0);
    CHECK(g.encoded_off <= g.pixels / 1000);
  }
}

TEST_CASE("display warp: the same bits for any thread count and into any image") {
  const View a = base_view(240, 136);
  auto over = overscan_view(a, 0.1f);
  REQUIRE(over);
  const Rgba8Image src = encode_srgb8_image(render_view(over->view).color);
  const View b = turned(a, 3.0f);
  WarpOptions one, three;
  one.threads = 1;
  three.threads = 3;
  Rgba8Image x;
  auto hx = warp_rotation_display(src, over->view, b, x, one);
  REQUIRE(hx);
  Rgba8Image reused;
  REQUIRE(warp_rotation_display(src, over->view, base_view(50, 30), reused, three));
  for (int k = 0; k < 2; ++k) {
    auto h = warp_rotation_display(src, over->view, b, reused, three);
    REQUIRE(h);
    CHECK(*h == *hx);
    CHECK(reused.width == b.width);
    CHECK(reused.pixels == x.pixels);
  }
  // Another hole colour: encoded as the readable's hole colour would be.
  WarpOptions green;
  green.hole_color = Vec3(0.0f, 1.0f, 0.0f);
  REQUIRE(warp_rotation_display(src, over->view, turned(a, 40.0f), reused, green));
  size_t green_pixels = 0;
  for (uint32_t p : reused.pixels) green_pixels += p == pack_rgba8(0, 255, 0);
  CHECK(green_pixels > 0);
}

TEST_CASE("display warp: bad input gets one-line errors") {
  const View a = base_view(64, 36);
  const Frame f = render_view(a);
  const Rgba8Image src = encode_srgb8_image(f.color);
  Rgba8Image out;
  View wrong = a;
  wrong.width = 65;
  auto w = warp_rotation_display(src, wrong, a, out);
  REQUIRE_FALSE(w);
  CHECK(w.error() == "display warp source image: it is not 65x36 as its camera's view says");
  View nan = a;
  nan.camera.orientation.x = std::nanf("");
  auto rn = warp_rotation(f, a, DepthConvention::standard, nan);
  auto dn = warp_rotation_display(src, a, nan, out);
  REQUIRE_FALSE(rn);
  REQUIRE_FALSE(dn);
  CHECK(dn.error() == rn.error());
  CHECK(dn.error().find('\n') == std::string::npos);
}
