// LAB13 visible tests: what `renderlab grade --lab 13` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. Expected values come from the
// projection of a known direction through each camera, a yaw worked out by hand, an exact
// bilinear sample, the angle between two rays on one row (a tangent formula) or the slide's
// rates.
#include "lab13.h"
#include "lab13_tests.h"

#include <rlab/base/render.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/warp/warp_error.h>

#include <doctest/doctest.h>

#include <cmath>

namespace rlab::labs::lab13 {

TEST_SUITE("lab13 visible") {

TEST_CASE("LAB13.1 warp_homography: a pure yaw moves the centre by f tan(yaw); in the overscanned source too" *
          doctest::description("points=8")) {
  const Table t = under_test();
  // B turned left by 10 degrees from A (about +Y): B's centre ray is A's direction
  // (-sin 10, 0, -cos 10), which A sees at u = W_a/2 - f tan 10, v = H_a/2.
  const View b = make_view(200, 100, 60.0f, axis_angle({0, 1, 0}, 10.0f));
  const View a_same = make_view(200, 100, 60.0f);
  Expected<warp::Overscan> over = warp::overscan_view(a_same, 0.25f);
  REQUIRE(over.ok());
  const double f = 50.0 / std::tan(rad(30.0));
  for (const View& a : {a_same, over->view}) {
    const DMat3 got = t.warp_homography(a, b);
    const Mapped m = map_point(got, 100.0, 50.0);
    const double want_u = 0.5 * a.width - f * std::tan(rad(10.0)), want_v = 0.5 * a.height;
    INFO("warp_homography(a " << a.width << "x" << a.height << " fov " << a.camera.fov_y_degrees
                              << ", b 200x100 fov 60 yawed 10 deg left) maps b's centre (100, 50) to "
                              << std::string(m.front ? "" : "(behind: the third component <= 0) ") << "(" << text(m.u) << ", "
                              << text(m.v) << "), expected (" << text(want_u) << ", " << text(want_v) << ")");
    INFO(homography_hint(got, a, b));
    CHECK(m.front);
    CHECK(std::abs(m.u - want_u) < 1e-4);  // the cameras' quaternions are floats: 1e-7 rad
    CHECK(std::abs(m.v - want_v) < 1e-4);
  }
}

TEST_CASE("LAB13.1 warp_homography: a direction's pixel in B goes to its pixel in A (a turned; nodded; rolled head)" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Quat start = axis_angle({0, 1, 0}, 30.0f) * axis_angle({1, 0, 0}, -25.0f);  // looking down and to the left
  const View a_target = make_view(160, 90, 50.0f, start);
  Expected<warp::Overscan> over = warp::overscan_view(a_target, 0.2f);
  REQUIRE(over.ok());
  const View a = over->view;
  // The head turned 6 degrees about the world's up, nodded 3 and rolled 2 about its own axes.
  View b = a_target;
  b.camera.orientation = glm::normalize(axis_angle({0, 1, 0}, 6.0f) * start * axis_angle({1, 0, 0}, 3.0f) *
                                        axis_angle({0, 0, 1}, 2.0f));
  const DMat3 got = t.warp_homography(a, b);
  const std::string hint = homography_hint(got, a, b);
  for (double sx : {-0.4, 0.0, 0.35})
    for (double sy : {-0.3, 0.1, 0.3}) {
      // A world direction, the ground truth: where b and a each see it.
      const DVec3 d = warp::rotation(b.camera) * glm::normalize(DVec3(sx, sy, -1.0));
      double ub, vb, ua, va;
      REQUIRE(pixel_of_world(b, d, ub, vb));
      REQUIRE(pixel_of_world(a, d, ua, va));
      const Mapped m = map_point(got, ub, vb);
      INFO("warp_homography(a, b) maps b's pixel position (" << text(ub) << ", " << text(vb) << ") to "
                                                            << std::string(m.front ? "" : "(behind) ") << "(" << text(m.u) << ", "
                                                            << text(m.v) << "); the same world direction is at ("
                                                            << text(ua) << ", " << text(va) << ") in a");
      INFO(hint);
      CHECK(m.front);
      CHECK(std::abs(m.u - ua) < 1e-6);
      CHECK(std::abs(m.v - va) < 1e-6);
    }
}

TEST_CASE("LAB13.2 warp_pixel: the identity reads each pixel; a shift blends its neighbours; a scaled matrix is the same map" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const ColorImage im = test_image(8, 6);
  struct Case {
    DMat3 m;
    const char* what;
  };
  DMat3 shift(1.0);
  shift[2][0] = 0.25;  // u = x + 0.75
  shift[2][1] = -0.5;  // v = y
  DMat3 shift_scaled = shift * 2.0;  // the same projective map: (2 p) / (2 p.z)
  const Case cases[] = {{DMat3(1.0), "the identity"},
                        {DMat3(1.0) * 3.0, "3 times the identity (the same projective map)"},
                        {shift, "a shift by (+0.25, -0.5) pixel"},
                        {shift_scaled, "twice the shift matrix"}};
  for (const Case& k : cases)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 7; ++x) {
        const WarpedPixel got = t.warp_pixel(im, k.m, x, y);
        const DVec3 p = k.m * DVec3(x + 0.5, y + 0.5, 1.0);
        const double u = p.x / p.z, v = p.y / p.z;
        const Vec3 want = bilinear_truth(im, u, v);
        INFO("warp_pixel(an 8x6 image, " << k.what << ", " << x << ", " << y << ") returned " << text(got)
                                         << ", expected the colour " << text(want) << " at (" << text(u) << ", "
                                         << text(v) << ")");
        INFO(warp_pixel_hint(got, im, k.m, x, y));
        REQUIRE_FALSE(got.hole);
        REQUIRE(max_diff(got.color, want) < 2e-4f);
      }
}

TEST_CASE("LAB13.2 warp_pixel: holes outside the image and behind the camera; the edges are inside" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const ColorImage im = test_image(8, 6);
  struct Case {
    DMat3 m;
    int x, y;
    bool hole;
    const char* what;
  };
  DMat3 right(1.0), down(1.0), left(1.0);
  right[2][0] = 0.5;  // u = x + 1: column 7 -> u = 8 = W (inside), column 8 -> 9 (outside)
  down[2][1] = 0.5;   // v = y + 1: row 5 -> v = 6 = H (inside)
  left[2][0] = -0.5;  // u = x: column 0 -> u = 0 (inside)
  const Case cases[] = {
      {right, 7, 2, false, "u = W exactly: the right edge, inside (reads the edge pixel)"},
      {right, 8, 2, true, "u = W + 1: outside"},
      {down, 3, 5, false, "v = H exactly: the bottom edge, inside"},
      {down, 3, 6, true, "v = H + 1: outside"},
      {left, 0, 3, false, "u = 0 exactly: the left edge, inside"},
      {left, -1, 3, true, "u = -1: outside"},
      {DMat3(1.0) * -1.0, 3, 2, true, "minus the identity: p.z = -1 < 0, the ray is behind the camera although "
                                      "p / p.z = (3.5, 2.5) is in the image"},
      {DMat3(1.0), 2, 2, false, "the identity: inside"},
  };
  for (const Case& k : cases) {
    const WarpedPixel got = t.warp_pixel(im, k.m, k.x, k.y);
    INFO("warp_pixel(an 8x6 image, matrix for: " << k.what << ", " << k.x << ", " << k.y << ") returned " << text(got)
                                                 << ", expected " << (k.hole ? "a hole" : "a colour"));
    INFO(warp_pixel_hint(got, im, k.m, k.x, k.y));
    CHECK(got.hole == k.hole);
    if (!k.hole && !got.hole) {
      const DVec3 p = k.m * DVec3(k.x + 0.5, k.y + 0.5, 1.0);
      CHECK(max_diff(got.color, bilinear_truth(im, p.x / p.z, p.y / p.z)) < 2e-4f);
    }
  }
}

TEST_CASE("LAB13.3 eccentricity_deg: angles along the centre row; the gaze at the centre and off it" *
          doctest::description("points=8")) {
  const Table t = under_test();
  // Odd sizes: the centre row's pixel centres lie on the principal point's row (y + 0.5 = H/2),
  // where the angle between two rays is atan(|X1 - X2| / (1 + X1 X2)), X = (x - W/2) / f.
  const View v = make_view(301, 151, 90.0f);
  const int row = 75;
  struct Case {
    DVec2 gaze;
    int x;
  };
  const Case cases[] = {{{150.5, 75.5}, 200}, {{150.5, 75.5}, 10}, {{40.5, 75.5}, 40},
                        {{40.5, 75.5}, 290},  {{260.0, 75.5}, 100}, {{5.5, 75.5}, 300}};
  for (const Case& k : cases) {
    const double got = t.eccentricity_deg(v, k.gaze, k.x, row);
    const double want = row_angle_deg(v, k.x + 0.5, k.gaze.x);
    INFO("eccentricity_deg(301x151 view, fov 90, gaze (" << k.gaze.x << ", " << k.gaze.y << "), pixel (" << k.x << ", "
                                                         << row << ")) returned " << text(got) << ", expected "
                                                         << text(want) << " degrees");
    INFO(eccentricity_hint(got, v, k.gaze, k.x, row, want));
    CHECK(std::abs(got - want) < 1e-9);
  }
  // Off the row: the angle is symmetric about the gaze ray through the principal point.
  const double up = t.eccentricity_deg(v, {150.5, 75.5}, 150, 20), down = t.eccentricity_deg(v, {150.5, 75.5}, 150, 130);
  const double f = 75.5;
  INFO("pixels (150, 20) and (150, 130), 55 rows above and below the centre, returned " << text(up) << " and "
                                                                                      << text(down) << ", expected "
                                                                                      << text(deg(std::atan(55 / f))));
  CHECK(std::abs(up - deg(std::atan(55 / f))) < 1e-9);
  CHECK(std::abs(down - deg(std::atan(55 / f))) < 1e-9);
}

TEST_CASE("LAB13.3 eccentricity_deg: the gaze pixel itself is 0 and tiny angles stay exact" *
          doctest::description("points=4")) {
  const Table t = under_test();
  const View v = make_view(301, 151, 90.0f);
  for (int x : {150, 17, 283}) {
    const DVec2 g(x + 0.5, 75.5);
    const double got = t.eccentricity_deg(v, g, x, 75);
    INFO("eccentricity_deg(gaze at pixel (" << x << ", 75)'s own centre) returned " << text(got) << ", expected 0");
    INFO(eccentricity_hint(got, v, g, x, 75, 0.0));
    CHECK(std::abs(got) < 1e-9);
  }
  for (double off : {1e-3, 1e-5}) {
    const DVec2 g(200.5 + off, 75.5);
    const double got = t.eccentricity_deg(v, g, 200, 75);
    const double want = row_angle_deg(v, 200.5, 200.5 + off);
    INFO("eccentricity_deg(gaze " << off << " pixel right of pixel (200, 75)'s centre) returned " << text(got)
                                  << ", expected " << text(want) << " degrees to 1e-6 relative");
    INFO(eccentricity_hint(got, v, g, 200, 75, want));
    CHECK(std::abs(got - want) <= 1e-6 * want);
  }
}

TEST_CASE("LAB13.4 samples_for_eccentricity: 16 in the fovea; 4 in the ring; 1 beyond; each radius inside" *
          doctest::description("points=6")) {
  const Table t = under_test();
  struct Case {
    double e, fovea, ring;
    int want;
  };
  const Case cases[] = {{0, 5, 10, 16},    {2.5, 5, 10, 16},   {5, 5, 10, 16},  {5.001, 5, 10, 4}, {7, 5, 10, 4},
                        {10, 5, 10, 4},    {10.001, 5, 10, 1}, {45, 5, 10, 1},  {180, 5, 10, 1},   {1, 2, 3, 16},
                        {2.5, 2, 3, 4},    {3, 2, 3, 4},       {3.5, 2, 3, 1}};
  for (const Case& k : cases) {
    const int got = t.samples_for_eccentricity(k.e, k.fovea, k.ring);
    INFO("samples_for_eccentricity(" << k.e << ", fovea " << k.fovea << ", ring " << k.ring << ") returned " << got
                                     << ", expected " << k.want);
    INFO(samples_hint(got, k.e, k.fovea, k.ring, k.want));
    CHECK(got == k.want);
  }
}

TEST_CASE("LAB13.1-2 the slide's point: a turned head's warped frame is within a fifth of the unwarped error; no holes" *
          doctest::description("points=8")) {
  // The showcase rendered at pose A (overscanned 15 %), the head turned by 4 degrees of yaw
  // and 2 of pitch; the warp (your LAB13.1 and LAB13.2) against a fresh render at B, and the
  // frame shown without a warp (A's, not overscanned) against the same fresh render.
  const Table t = only_warp();
  Expected<Scene> scene = make_builtin_scene("showcase");
  REQUIRE(scene.ok());
  RenderSettings s;
  s.width = 192;
  s.height = 108;
  Expected<lab::WarpViews> v = lab::warp_views(*scene->camera, s);
  REQUIRE(v.ok());
  auto render_at = [&](const View& view) {
    RenderSettings r = s;
    r.width = view.width;
    r.height = view.height;
    Expected<Frame> f = render(*scene, view.camera, r);
    REQUIRE(f.ok());
    return std::move(*f);
  };
  View a_plain = v->b;
  a_plain.camera = v->a.camera;
  a_plain.camera.fov_y_degrees = v->b.camera.fov_y_degrees;
  const Frame source = render_at(v->a), fresh = render_at(v->b), unwarped = render_at(a_plain);
  Expected<Frame> warped = lab::warp_readable(source, v->a, v->b, t);
  REQUIRE_MESSAGE(warped.ok(), (warped.ok() ? "" : warped.error()));
  Expected<warp::WarpError> ew = warp::warp_error(*warped, fresh), eu = warp::warp_error(unwarped, fresh);
  REQUIRE(ew.ok());
  REQUIRE(eu.ok());
  const DMat3 got = t.warp_homography(v->a, v->b);
  INFO("the warped frame's RMSE against a fresh render at B is " << ew->rmse << " with " << warped->extra["holes"]
                                                                 << " holes; the unwarped frame's " << eu->rmse
                                                                 << "; expected the warp at most a fifth of it, "
                                                                 << eu->rmse / 5 << ", and no holes");
  INFO(homography_hint(got, v->a, v->b));
  CHECK(warped->extra["holes"] == 0.0);
  CHECK(ew->rmse <= eu->rmse / 5.0);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab13
