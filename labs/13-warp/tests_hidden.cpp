// LAB13 hidden tests (staff only): more poses, sizes and margins, homographies with a real
// perspective row, the gaze in a corner of a wide view, radii that meet, and the lab's whole
// path against core's fast algorithms (warp::warp_rotation, render_foveated).
#include "lab13.h"
#include "lab13_tests.h"

#include <rlab/base/render.h>
#include <rlab/sampling/foveated.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/warp/rotation_warp.h>

#include <doctest/doctest.h>

#include <cmath>

namespace rlab::labs::lab13 {

TEST_SUITE("lab13 hidden") {

TEST_CASE("LAB13.1 warp_homography: large turns; rolls and margins; any sizes" * doctest::description("points=8")) {
  const Table t = under_test();
  struct Pose {
    Quat start, turn_world, turn_local;
    int w, h;
    float fov, margin;
  };
  const Pose poses[] = {
      {axis_angle({0, 1, 0}, -70.0f), axis_angle({0, 1, 0}, 25.0f), axis_angle({0, 0, 1}, 15.0f), 120, 200, 70.0f, 0.5f},
      {axis_angle({1, 0, 0}, 40.0f), axis_angle({1, 1, 0}, 12.0f), axis_angle({1, 0, 0}, -8.0f), 333, 111, 30.0f, 0.1f},
      {axis_angle({1, 2, 3}, 100.0f), axis_angle({0, 1, 0}, -3.0f), axis_angle({0, 1, 1}, 4.0f), 64, 64, 100.0f, 0.0f},
  };
  for (const Pose& p : poses) {
    const View a_target = make_view(p.w, p.h, p.fov, p.start);
    Expected<warp::Overscan> over = warp::overscan_view(a_target, p.margin);
    REQUIRE(over.ok());
    const View a = over->view;
    View b = a_target;
    b.camera.orientation = glm::normalize(p.turn_world * p.start * p.turn_local);
    const DMat3 got = t.warp_homography(a, b);
    const std::string hint = homography_hint(got, a, b);
    for (double sx : {-0.2, 0.0, 0.25})
      for (double sy : {-0.15, 0.2}) {
        const DVec3 d = warp::rotation(b.camera) * glm::normalize(DVec3(sx, sy, -1.0));
        double ub, vb, ua, va;
        REQUIRE(pixel_of_world(b, d, ub, vb));
        if (!pixel_of_world(a, d, ua, va)) continue;
        const Mapped m = map_point(got, ub, vb);
        INFO("a " << a.width << "x" << a.height << " fov " << a.camera.fov_y_degrees << ", b " << b.width << "x"
                  << b.height << " fov " << b.camera.fov_y_degrees << ": warp_homography(a, b) maps b's ("
                  << text(ub) << ", " << text(vb) << ") to " << std::string(m.front ? "" : "(behind) ") << "(" << text(m.u)
                  << ", " << text(m.v) << "); the direction is at (" << text(ua) << ", " << text(va) << ") in a");
        INFO(hint);
        CHECK(m.front);
        CHECK(std::abs(m.u - ua) < 1e-6 * std::max(1.0, std::abs(ua)));
        CHECK(std::abs(m.v - va) < 1e-6 * std::max(1.0, std::abs(va)));
      }
  }
}

TEST_CASE("LAB13.2 warp_pixel: perspective homographies; every pixel against the exact bilinear sample" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const ColorImage im = test_image(23, 17);
  // Real warps between views of that size (a perspective third row), and one by hand.
  const View a = make_view(23, 17, 60.0f);
  DMat3 by_hand(1.0);
  by_hand[0][2] = 0.02;   // w = 0.02 x - 0.01 y + 1.1
  by_hand[1][2] = -0.01;
  by_hand[2][2] = 1.1;
  by_hand[0][1] = 0.1;    // a shear
  std::vector<std::pair<DMat3, std::string>> ms = {{by_hand, "a perspective matrix by hand"}};
  for (float yaw : {5.0f, -12.0f, 40.0f}) {
    View b = a;
    b.camera.orientation = glm::normalize(axis_angle({0, 1, 0}, yaw) * axis_angle({1, 0, 0}, 0.3f * yaw));
    ms.push_back({reference().warp_homography(a, b), "the warp of a " + text(yaw) + " degree turn"});
  }
  for (const auto& [m, what] : ms)
    for (int y = -2; y < 19; ++y)
      for (int x = -2; x < 25; ++x) {
        const WarpedPixel got = t.warp_pixel(im, m, x, y);
        const DVec3 p = m * DVec3(x + 0.5, y + 0.5, 1.0);
        const bool hole = !(p.z > 0) || !inside(im, p.x / p.z, p.y / p.z);
        // Positions within rounding of the border may go either way.
        const double u = p.x / p.z, v = p.y / p.z;
        const bool edge = std::min({std::abs(u), std::abs(v), std::abs(u - im.width), std::abs(v - im.height)}) < 1e-9;
        if (edge) continue;
        const Vec3 want = hole ? Vec3(0.0f) : bilinear_truth(im, u, v);
        INFO("warp_pixel(a 23x17 image, " << what << ", " << x << ", " << y << ") returned " << text(got)
                                          << ", expected " << (hole ? std::string("a hole") : "the colour " + text(want))
                                          << " (the pixel centre maps to (" << text(u) << ", " << text(v) << "), w "
                                          << text(p.z) << ")");
        INFO(warp_pixel_hint(got, im, m, x, y));
        REQUIRE(got.hole == hole);
        if (!hole) REQUIRE(max_diff(got.color, want) < 2e-4f);
      }
}

TEST_CASE("LAB13.3 eccentricity_deg: the gaze in a corner of a wide view; along the diagonal and across" *
          doctest::description("points=6")) {
  const Table t = under_test();
  const View v = make_view(400, 200, 120.0f);
  const double f = 100.0 / std::tan(rad(60.0));
  auto ray = [&](double px, double py) { return DVec3((px - 200.0) / f, -(py - 100.0) / f, -1.0); };
  struct Case {
    DVec2 gaze;
    int x, y;
  };
  const Case cases[] = {{{3.0, 4.0}, 396, 195}, {{3.0, 4.0}, 100, 50}, {{397.5, 2.5}, 2, 197},
                        {{200.0, 100.0}, 0, 0},  {{50.25, 180.75}, 300, 20}, {{3.0, 4.0}, 3, 4}};
  for (const Case& k : cases) {
    // The truth in long double: the angle by atan2 of |d x g| and d . g.
    const DVec3 d = ray(k.x + 0.5, k.y + 0.5), g = ray(k.gaze.x, k.gaze.y);
    const long double cx = (long double)d.y * g.z - (long double)d.z * g.y;
    const long double cy = (long double)d.z * g.x - (long double)d.x * g.z;
    const long double cz = (long double)d.x * g.y - (long double)d.y * g.x;
    const long double dot = (long double)d.x * g.x + (long double)d.y * g.y + (long double)d.z * g.z;
    const double want = double(std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * 180.0L / 3.14159265358979323846L);
    const double got = t.eccentricity_deg(v, k.gaze, k.x, k.y);
    INFO("eccentricity_deg(400x200 view, fov 120, gaze (" << k.gaze.x << ", " << k.gaze.y << "), pixel (" << k.x << ", "
                                                          << k.y << ")) returned " << text(got) << ", expected "
                                                          << text(want) << " degrees");
    INFO(eccentricity_hint(got, v, k.gaze, k.x, k.y, want));
    CHECK(std::abs(got - want) < 1e-9 * std::max(1.0, want));
  }
}

TEST_CASE("LAB13.4 samples_for_eccentricity: radii that meet; a zero fovea; NaN-free boundaries" *
          doctest::description("points=6")) {
  const Table t = under_test();
  struct Case {
    double e, fovea, ring;
    int want;
  };
  const Case cases[] = {{4, 4, 4, 16},  {4.0000001, 4, 4, 1}, {0, 0, 2, 16}, {1e-9, 0, 2, 4}, {2, 0, 2, 4},
                        {0, 0, 0, 16},  {1e-12, 0, 0, 1},     {20, 20, 30, 16}, {30, 20, 30, 4}, {179.9, 90, 179.9, 4}};
  for (const Case& k : cases) {
    const int got = t.samples_for_eccentricity(k.e, k.fovea, k.ring);
    INFO("samples_for_eccentricity(" << text(k.e) << ", fovea " << k.fovea << ", ring " << k.ring << ") returned "
                                     << got << ", expected " << k.want);
    INFO(samples_hint(got, k.e, k.fovea, k.ring, k.want));
    CHECK(got == k.want);
  }
}

TEST_CASE("LAB13.1-2 the lab's warp equals core's warp_rotation; holes included" * doctest::description("points=6")) {
  Expected<Scene> scene = make_builtin_scene("showcase");
  REQUIRE(scene.ok());
  RenderSettings s;
  s.width = 128;
  s.height = 72;
  for (float turn : {4.0f, 14.0f}) {  // 14 degrees leaves the 15 % overscan: holes
    lab::WarpView wv;
    wv.yaw_deg = turn;
    wv.pitch_deg = turn / 2;
    Expected<lab::WarpViews> v = lab::warp_views(*scene->camera, s, wv);
    REQUIRE(v.ok());
    RenderSettings r = s;
    r.width = v->a.width;
    r.height = v->a.height;
    Expected<Frame> source = render(*scene, v->a.camera, r);
    REQUIRE(source.ok());
    Expected<Frame> core = warp::warp_rotation(*source, v->a, DepthConvention::standard, v->b);
    REQUIRE(core.ok());
    Expected<Frame> got = lab::warp_readable(*source, v->a, v->b, only_warp());
    REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
    size_t hole_diff = 0, colour_diff = 0;
    float worst = 0;
    for (size_t i = 0; i < got->color.pixels.size(); ++i) {
      const bool h1 = got->maps["holes"].pixels[i] != 0, h2 = core->maps["holes"].pixels[i] != 0;
      hole_diff += h1 != h2;
      if (!h1 && !h2) {
        const float d = max_diff(got->color.pixels[i], core->color.pixels[i]);
        worst = std::max(worst, d);
        colour_diff += d > 2e-4f;
      }
    }
    const DMat3 m = only_warp().warp_homography(v->a, v->b);
    INFO("a " << turn << " degree turn, 128x72 from the 15 % overscan: " << hole_diff << " pixels are holes in one "
              << "warp and not the other (core: " << core->extra["holes"] << " holes, yours " << got->extra["holes"]
              << "), " << colour_diff << " colours differ by more than 2e-4 (the worst by " << worst << ")");
    INFO(homography_hint(m, v->a, v->b));
    CHECK(hole_diff <= 2);
    CHECK(colour_diff == 0);
  }
}

TEST_CASE("LAB13.3-4 the lab's foveated rates equal core's foveated_rate on every pixel" * doctest::description("points=6")) {
  // Core's rate by the cosine of the angle (sampling/foveated.h) against the lab's path's
  // rate from your LAB13.3 and LAB13.4, pixel by pixel of the overscanned source (no render:
  // with equal rates the lab's colour is core's bit for bit, tests/test_lab_paths.cpp).
  const Table t = only_foveation();
  Expected<Scene> scene = make_builtin_scene("showcase");
  REQUIRE(scene.ok());
  RenderSettings s;
  s.width = 320;
  s.height = 180;
  s.fovea_degrees = 4.0f;
  s.fovea_ring_degrees = 9.0f;
  for (Vec2 gaze : {Vec2(160.0f, 90.0f), Vec2(20.5f, 160.0f)}) {
    s.gaze = gaze;
    Expected<lab::WarpViews> v = lab::warp_views(*scene->camera, s);
    REQUIRE(v.ok());
    RenderSettings r = s;
    r.width = v->a.width;
    r.height = v->a.height;
    r.gaze = Vec2(float(v->gaze_a.x), float(v->gaze_a.y));
    size_t differ = 0, fovea = 0, ring = 0;
    std::string first;
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x) {
        const int want = foveated_rate(v->a.camera, r, x, y);
        const double e = t.eccentricity_deg(v->a, v->gaze_a, x, y);
        const int got = t.samples_for_eccentricity(e, s.fovea_degrees, s.fovea_ring_degrees);
        fovea += want == 16;
        ring += want == 4;
        if (got != want && differ++ == 0)
          first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): eccentricity_deg returned " + text(e) +
                  ", samples_for_eccentricity " + std::to_string(got) + "; core gives " + std::to_string(want);
      }
    INFO("gaze (" << gaze.x << ", " << gaze.y << ") of 320x180 (" << v->gaze_a.x << ", " << v->gaze_a.y << ") of the "
                  << r.width << "x" << r.height << " source, fovea 4 degrees, ring 9 (core: " << fovea
                  << " fovea pixels, " << ring << " ring pixels): " << differ << " pixels differ; the first: " << first);
    CHECK(fovea > 0);
    CHECK(differ <= 2);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab13
