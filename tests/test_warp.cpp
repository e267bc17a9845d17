// Post-rendering warps (core/rlab/warp): the identity returns the source, the rotation
// homography maps directions at infinity where the projection matrices put them, a rotation
// warp of a turned head comes close to a fresh render (issue 16's target: at most a fifth
// of the unwarped frame's RMSE, no holes inside the overscan), and depth reprojection beats
// it under translation, with disocclusion holes behind the occluders.
#include "test_support.h"
#include "warp_support.h"

#include <rlab/base/render.h>
#include <rlab/image/metrics.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/warp/depth_warp.h>
#include <rlab/warp/rotation_warp.h>
#include <rlab/warp/view.h>
#include <rlab/warp/warp_error.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <limits>

using namespace rlab;
using namespace rlab::warp;
using namespace rlab::test;

TEST_CASE("identity warps return the source") {
  const View a = base_view(160, 90);
  const Frame src = render_view(a);
  SUBCASE("rotation warp: bit for bit") {
    auto out = warp_rotation(src, a, DepthConvention::standard, a);
    REQUIRE(out);
    CHECK(out->extra.at("holes") == 0.0);
    CHECK(same_bits(out->color.pixels.data(), src.color.pixels.data(), src.color.pixels.size() * sizeof(Vec3)));
    CHECK(same_bits(out->depth.pixels.data(), src.depth.pixels.data(), src.depth.pixels.size() * sizeof(float)));
    CHECK(out->ids.pixels == src.ids.pixels);
  }
  SUBCASE("rotation warp from an overscan render: its centre crop, bit for bit") {
    auto over = overscan_view(a, 0.1f);
    REQUIRE(over);
    CHECK(over->margin_x == 16);
    CHECK(over->margin_y == 9);
    CHECK(over->view.width == 192);
    CHECK(over->view.height == 108);
    const Frame big = render_view(over->view);
    auto out = warp_rotation(big, over->view, DepthConvention::standard, a);
    REQUIRE(out);
    size_t differing = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        const Vec3 c = out->color.at(x, y), s = big.color.at(x + 16, y + 9);
        differing += !(c == s) || out->ids.at(x, y) != big.ids.at(x + 16, y + 9);
      }
    CHECK(differing == 0);
  }
  SUBCASE("depth warp: the same colours and ids, depth to float precision") {
    auto out = warp_depth(src, a, DepthConvention::standard, a);
    REQUIRE(out);
    CHECK(out->extra.at("holes") == 0.0);
    CHECK(out->ids.pixels == src.ids.pixels);
    size_t differing = 0;
    float depth_error = 0.0f;
    for (size_t i = 0; i < src.color.pixels.size(); ++i) {
      differing += !(out->color.pixels[i] == src.color.pixels[i]);
      depth_error = std::max(depth_error, std::abs(out->depth.pixels[i] - src.depth.pixels[i]));
    }
    CHECK(differing == 0);
    CHECK(depth_error < 1e-5f);
  }
}

TEST_CASE("the rotation homography maps a direction at infinity where the projection puts it") {
  const View a = base_view(320, 180);
  const View b = turned(a, 7.0f);
  const DMat3 hm = rotation_homography(a, b);
  // Ground truth by the other path: clip = P V (d, 0) (a point at infinity), then the viewport.
  auto pixel = [](const View& v, Vec3 d) {
    const Vec4 clip = projection_matrix(v.camera, float(v.width) / float(v.height), DepthConvention::standard) *
                      view_matrix(v.camera) * Vec4(d, 0.0f);
    return ndc_to_window(Vec2(clip) / clip.w, v.width, v.height);
  };
  for (Vec3 d : {Vec3(0.1f, -0.2f, -1.0f), Vec3(-0.3f, 0.05f, -1.0f), Vec3(0.2f, 0.1f, -0.9f)}) {
    d = glm::normalize(d);
    const Vec2 pa = pixel(a, d), pb = pixel(b, d);
    const DVec3 q = hm * DVec3(pa.x, pa.y, 1.0);
    CHECK(q.x / q.z == doctest::Approx(pb.x).epsilon(1e-5));
    CHECK(q.y / q.z == doctest::Approx(pb.y).epsilon(1e-5));
    // And the intrinsics alone (view.h) agree with projection_matrix + ndc_to_window.
    double u, v;
    const DVec3 cam = glm::transpose(rotation(a.camera)) * DVec3(d);
    REQUIRE(pixel_of_direction(a, cam, u, v));
    CHECK(u == doctest::Approx(pa.x).epsilon(1e-5));
    CHECK(v == doctest::Approx(pa.y).epsilon(1e-5));
  }
  // The identity homography for one view.
  const DMat3 id = rotation_homography(a, a);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) CHECK(id[c][r] == doctest::Approx(c == r ? 1.0 : 0.0).epsilon(1e-9).scale(1.0));
}

TEST_CASE("a turned head: the rotation warp is within a fifth of the unwarped error, no holes") {
  const View a = base_view(320, 180);
  auto over = overscan_view(a, 0.15f);
  REQUIRE(over);
  const Frame big = render_view(over->view);
  const Frame unwarped = render_view(a);  // what a display without the warp shows
  for (float degrees : {1.0f, 3.0f, 5.0f}) {
    CAPTURE(degrees);
    const View b = turned(a, degrees);
    const Frame fresh = render_view(b);
    auto out = warp_rotation(big, over->view, DepthConvention::standard, b);
    REQUIRE(out);
    auto warped = warp_error(*out, fresh);
    auto stale = warp_error(unwarped, fresh);
    REQUIRE(warped);
    REQUIRE(stale);
    MESSAGE("rotation " << degrees << " deg: warp RMSE " << warped->rmse << ", unwarped " << stale->rmse
                        << ", pixels off " << warped->pixels_off << " vs " << stale->pixels_off);
    CHECK(warped->holes == 0);
    CHECK(warped->rmse <= stale->rmse / 5.0);
    CHECK(warped->pixels_off < stale->pixels_off);
  }
  // Beyond the margin, the uncovered pixels are holes in the hole colour.
  const View far = turned(a, 20.0f);
  auto out = warp_rotation(big, over->view, DepthConvention::standard, far);
  REQUIRE(out);
  CHECK(out->extra.at("holes") > 0.0);
  size_t magenta = 0;
  for (size_t i = 0; i < out->color.pixels.size(); ++i)
    if (out->maps.at("holes").pixels[i] != 0.0f) magenta += out->color.pixels[i] == Vec3(1.0f, 0.0f, 1.0f);
  CHECK(double(magenta) == out->extra.at("holes"));
}

TEST_CASE("a translated head: depth reprojection beats rotation only, with disocclusion holes") {
  const View a = base_view(320, 180);
  auto over = overscan_view(a, 0.15f);
  REQUIRE(over);
  const Frame big = render_view(over->view);
  View b = a;
  b.camera.position += 0.4f * camera_right(a.camera);  // a step sideways: parallax
  const Frame fresh = render_view(b);
  auto rot = warp_rotation(big, over->view, DepthConvention::standard, b);
  auto dep = warp_depth(big, over->view, DepthConvention::standard, b);
  REQUIRE(rot);
  REQUIRE(dep);
  auto er = warp_error(*rot, fresh), ed = warp_error(*dep, fresh);
  REQUIRE(er);
  REQUIRE(ed);
  MESSAGE("translation 0.4 m: rotation RMSE " << er->rmse << " (off " << er->pixels_off << "), depth RMSE "
                                              << ed->rmse << " (off " << ed->pixels_off << ", holes " << ed->holes << ")");
  CHECK(ed->rmse < er->rmse);
  CHECK(ed->pixels_off < er->pixels_off);
  CHECK(ed->holes > 0);  // behind the spheres and the cube
  // The fill option closes them, counting them all the same.
  WarpOptions fill;
  fill.fill_holes = true;
  auto filled = warp_depth(big, over->view, DepthConvention::standard, b, fill);
  REQUIRE(filled);
  CHECK(filled->extra.at("holes") == ed->holes);
  auto ef = warp_error(*filled, fresh);
  REQUIRE(ef);
  CHECK(ef->rmse < ed->rmse);
}

TEST_CASE("warp inputs: another resolution maps through the intrinsics, bad cameras are refused") {
  const View a = base_view(64, 36);
  const Frame src = render_view(a);
  SUBCASE("half the resolution: each pixel is the mean of the 2 x 2 source pixels it covers") {
    View half = a;
    half.width = 32;
    half.height = 18;
    auto out = warp_rotation(src, a, DepthConvention::standard, half);
    REQUIRE(out);
    CHECK(out->extra.at("holes") == 0.0);
    for (int y = 0; y < 18; ++y)
      for (int x = 0; x < 32; ++x) {
        const Vec3 mean = 0.25f * (src.color.at(2 * x, 2 * y) + src.color.at(2 * x + 1, 2 * y) +
                                   src.color.at(2 * x, 2 * y + 1) + src.color.at(2 * x + 1, 2 * y + 1));
        const Vec3 got = out->color.at(x, y);
        REQUIRE(std::abs(got.x - mean.x) < 1e-6f);
        REQUIRE(std::abs(got.y - mean.y) < 1e-6f);
        REQUIRE(std::abs(got.z - mean.z) < 1e-6f);
      }
  }
  SUBCASE("a NaN camera") {
    View b = a;
    b.camera.orientation.x = std::numeric_limits<float>::quiet_NaN();
    auto out = warp_rotation(src, a, DepthConvention::standard, b);
    REQUIRE_FALSE(out);
    CHECK(out.error() == "warp target camera: orientation is NaN or infinite");
    View c = a;
    c.camera.position.y = std::numeric_limits<float>::quiet_NaN();
    auto out2 = warp_depth(src, c, DepthConvention::standard, a);
    REQUIRE_FALSE(out2);
    CHECK(out2.error() == "warp source camera: camera: position is NaN or infinite");
  }
  SUBCASE("a source whose size is not its view's") {
    View wrong = a;
    wrong.width = 65;
    auto out = warp_rotation(src, wrong, DepthConvention::standard, a);
    REQUIRE_FALSE(out);
    CHECK(out.error() == "warp source frame: its buffers are not 65x36 as its camera's view says");
  }
  SUBCASE("an absurd overscan") {
    CHECK_FALSE(overscan_view(a, -0.1f));
    CHECK_FALSE(overscan_view(a, std::numeric_limits<float>::quiet_NaN()));
    View wide = a;
    wide.camera.fov_y_degrees = 178.0f;
    CHECK_FALSE(overscan_view(wide, 1.0f));
  }
}

TEST_CASE("the fast colour-only rotation warp matches the readable one") {
  const View a = base_view(320, 180);
  auto over = overscan_view(a, 0.15f);
  REQUIRE(over);
  const Frame big = render_view(over->view);
  for (float degrees : {0.0f, 2.0f, 5.0f, 20.0f}) {
    CAPTURE(degrees);
    const View b = turned(a, degrees);
    auto readable = warp_rotation(big, over->view, DepthConvention::standard, b);
    REQUIRE(readable);
    ColorImage fast;
    auto holes = warp_rotation_color(big, over->view, b, fast);
    REQUIRE(holes);
    CHECK(double(*holes) == doctest::Approx(readable->extra.at("holes")).epsilon(0.001));
    size_t far = 0;
    for (size_t i = 0; i < fast.pixels.size(); ++i) {
      const Vec3 d = glm::abs(fast.pixels[i] - readable->color.pixels[i]);
      far += std::max({d.x, d.y, d.z}) > 1e-4f;
    }
    CHECK(far <= fast.pixels.size() / 1000);  // a position within rounding of a pixel edge may pick the other pair
  }
}
