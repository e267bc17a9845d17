// LAB12 visible tests: what `renderlab grade --lab 12` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. Expected values come from
// rotations built from an axis and an angle (a known rotation has a known angle and, turning
// steadily, a known future) or are worked out by hand in the comments.
#include "lab12.h"
#include "lab12_tests.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

namespace rlab::labs::lab12 {

TEST_SUITE("lab12 visible") {

TEST_CASE("LAB12.1 predict_constant_velocity: a steady yaw at 100 and 300 deg/s is carried on exactly" *
          doctest::description("points=8")) {
  const Table t = under_test();
  const DVec3 up(0, 1, 0);
  for (double rate : {100.0, -300.0})
    for (double h : {0.005, 0.02, 0.05}) {
      // Samples 1 ms apart at t = 0.4 s; the head keeps turning at `rate` about +Y.
      const TimedOrientation a{0.400, rotation(up, rate * 0.400)}, b{0.401, rotation(up, rate * 0.401)};
      const DQuat want = rotation(up, rate * (0.401 + h));
      const DQuat got = t.predict_constant_velocity(a, b, h);
      INFO("predict_constant_velocity(yaw " << rate * 0.4 << " deg at 0.400 s, yaw " << rate * 0.401
                                            << " deg at 0.401 s, horizon " << h << " s) returned " << text(got)
                                            << ", expected the yaw " << rate * (0.401 + h) << " deg " << text(want)
                                            << ": off by " << off_deg(got, want) << " deg");
      INFO(prediction_hint(got, a, b, h));
      CHECK(unit(got));
      CHECK(off_deg(got, want) < 1e-7);
    }
}

TEST_CASE("LAB12.1 predict_constant_velocity: a tilted head turning about a tilted axis" *
          doctest::description("points=8")) {
  // The head pitched 50 degrees and rolled 20, turning at 200 deg/s about the world axis
  // (0.3, 1, 0.6): q(t) = exp(axis 200 t) q(0), exact for constant angular velocity.
  const Table t = under_test();
  const DQuat start = rotation({1, 0, 0}, 50) * rotation({0, 0, 1}, 20);
  const latency::HeadTrace trace = steady_turn({0.3, 1, 0.6}, 200, start);
  for (double h : {0.01, 0.02, 0.04}) {
    const TimedOrientation a{0.100, trace.orientation(0.100)}, b{0.101, trace.orientation(0.101)};
    const DQuat want = trace.orientation(0.101 + h);
    const DQuat got = t.predict_constant_velocity(a, b, h);
    INFO("predict_constant_velocity(" << text(a.q) << " at 0.100 s, " << text(b.q) << " at 0.101 s, horizon " << h
                                      << " s) returned " << text(got) << ", expected " << text(want) << ": off by "
                                      << off_deg(got, want) << " deg (the head turns " << 200 * h << " deg in that time)");
    INFO(prediction_hint(got, a, b, h));
    CHECK(unit(got));
    CHECK(off_deg(got, want) < 1e-7);
  }
}

TEST_CASE("LAB12.2 angle_between_deg: known rotations and q against -q" * doctest::description("points=8")) {
  const Table t = under_test();
  struct Case {
    DQuat a, b;
    double want;
    std::string what;
  };
  const DQuat tilted = rotation({1, 2, 3}, 37);
  const Case cases[] = {
      {DQuat(1, 0, 0, 0), rotation({1, 0, 0}, 90), 90, "identity to 90 degrees about +X"},
      {tilted, rotation({0, 1, 1}, 45) * tilted, 45, "a tilted pose to 45 degrees more about (0 1 1)"},
      {rotation({0, 1, 0}, 30), rotation({0, 1, 0}, 30 + 180), 180, "a half turn about +Y"},
      {tilted, -tilted, 0, "q against -q: the same orientation"},
      {rotation({0, 1, 0}, 10), -rotation({0, 1, 0}, 40), 30, "yaw 10 against the negated quaternion of yaw 40"},
      {rotation({0, 0, 1}, -170), rotation({0, 0, 1}, 170), 20, "roll -170 against roll 170: 20 degrees across"},
  };
  for (const Case& k : cases) {
    const double got = t.angle_between_deg(k.a, k.b);
    INFO("angle_between_deg(" << text(k.a) << ", " << text(k.b) << ") [" << k.what << "] returned " << text(got)
                              << ", expected " << k.want << " degrees");
    std::string hint;
    if (std::abs(got - (360.0 - k.want)) < 1e-6 && k.want < 180)
      hint = "classic mistake: no absolute value: q and -q are the same orientation, and 2 acos(a . b) without |.| "
             "measures the long way round (360 - angle)";
    else if (std::abs(got - k.want / 2) < 1e-6 && k.want > 0)
      hint = "the half angle: the quaternion holds cos and sin of angle / 2, so the angle is twice atan2(|v|, |w|)";
    else if (std::abs(got - k.want * kPi / 180) < 1e-6 && k.want > 0)
      hint = "radians: the contract is degrees";
    INFO(hint);
    CHECK(std::abs(got - k.want) < 1e-9);
  }
}

TEST_CASE("LAB12.2 angle_between_deg: tiny angles stay exact and a dot a hair above 1 is not NaN" *
          doctest::description("points=6")) {
  const Table t = under_test();
  const DQuat a = glm::normalize(DQuat(0.8, 0.1, -0.5, 0.3));
  for (double deg : {1e-3, 1e-5, 1e-6}) {
    const DQuat b = rotation({0.2, 1, -0.4}, deg) * a;
    const double got = t.angle_between_deg(a, b);
    INFO("angle_between_deg(a, a turned by " << deg << " deg) returned " << text(got) << ", expected " << deg
                                             << " to 1e-3 relative");
    INFO(std::string(std::isnan(got) || std::abs(got - deg) > 1e-3 * deg
              ? "classic mistake: 2 acos(|a . b|): near 1 acos loses half the digits (a dot of 1 - 4e-17 rounds to 1: "
                "0 degrees); use 2 atan2(|v|, |w|) of a^-1 b"
              : ""));
    CHECK(std::abs(got - deg) <= 1e-3 * deg);
  }
  // Unit quaternions whose dot with themselves rounds above 1 (found by search, so the case is real).
  int found = 0;
  for (int i = 1; i < 4000 && found < 5; ++i) {
    const DQuat q = rotation({std::sin(i * 1.3), std::cos(i * 0.7), std::sin(i * 0.37)}, double(i % 179) + 0.5);
    if (glm::dot(q, q) <= 1.0) continue;
    ++found;
    const double got = t.angle_between_deg(q, q);
    INFO("angle_between_deg(q, q) with q " << text(q) << " (q . q = 1 + " << (glm::dot(q, q) - 1.0) << ") returned "
                                           << text(got) << ", expected 0");
    INFO(std::string(std::isnan(got) ? "classic mistake: acos of a dot slightly above 1 is NaN: rounding makes a . a exceed 1 "
                            "for unit quaternions; clamp, or better use atan2"
                          : ""));
    CHECK(std::abs(got) < 1e-6);
  }
  REQUIRE(found > 0);
}

TEST_CASE("LAB12.3 snapshot_time: synchronised a fresh snapshot and free-running the newest tick at or before" *
          doctest::description("points=8")) {
  const Table t = under_test();
  struct Case {
    VwgModel vwg;
    double t0, request, want;
    std::string why;
  };
  const Case cases[] = {
      {{true, 60}, 0.0, 0.0123, 0.0123, "synchronised: the snapshot is taken at the request"},
      {{true, 60}, 2.5, 2.6, 2.6, "synchronised, t0 = 2.5"},
      {{false, 60}, 0.0, 0.0200, 1.0 / 60, "60 Hz ticks at 0, 16.7, 33.3 ms: 20 ms takes 16.7"},
      {{false, 60}, 0.0, 0.0330, 1.0 / 60, "33.0 ms is just before the tick at 33.3: still 16.7"},
      {{false, 30}, 1.0, 1.05, 1.0 + 1.0 / 30, "30 Hz from t0 = 1: ticks 1.000, 1.033, 1.067"},
      {{false, 90}, 0.0, 0.0001, 0.0, "before the first tick after t0: the tick at t0"},
  };
  for (const Case& k : cases) {
    const double got = t.snapshot_time(k.vwg, k.t0, k.request);
    INFO("snapshot_time(" << std::string(k.vwg.synchronized ? "synchronised" : "free-running at ") << (k.vwg.synchronized ? "" : text(k.vwg.rate_hz) + " Hz")
                          << ", t0 " << k.t0 << ", request " << k.request << ") returned " << text(got) << ", expected "
                          << text(k.want) << " (" << k.why << ")");
    std::string hint;
    if (k.vwg.synchronized && got < k.request - 1e-12)
      hint = "classic mistake: stale snapshot: a synchronised VWG snapshots at the render request, not at its last "
             "free-running tick";
    else if (got > k.request + 1e-12)
      hint = "classic mistake: the nearest tick (round) instead of the newest at or before the request (floor): a "
             "snapshot from after the request, the future";
    INFO(hint);
    CHECK(std::abs(got - k.want) < 1e-12);
  }
}

TEST_CASE("LAB12.3 snapshot_time: a request on a tick up to rounding takes that tick" * doctest::description("points=5")) {
  // request = t0 + j / rate in floating point can land a hair below the tick: (request - t0)
  // rate = j - 1e-15. The 1e-9 slack counts it as the tick at the request.
  const Table t = under_test();
  const VwgModel vwg{false, 90};
  const double t0 = 0.3;
  int found = 0;
  for (int j = 1; j < 2000 && found < 4; ++j) {
    const double request = t0 + double(j) / 90.0;
    if (std::floor((request - t0) * 90.0) == double(j)) continue;  // lands exactly: not this case
    ++found;
    const double want = t0 + double(j) / 90.0;
    const double got = t.snapshot_time(vwg, t0, request);
    INFO("snapshot_time(90 Hz, t0 0.3, request " << text(request) << " = the tick " << j << ") returned " << text(got)
                                                << ", expected the tick itself " << text(want)
                                                << std::string(got < want - 1e-6 ? " (floor without the 1e-9 slack gives the tick before)" : ""));
    CHECK(std::abs(got - want) < 1e-12);
  }
  REQUIRE(found > 0);
  // And between ticks the newest before: 0.3 + 10.5 / 90 takes tick 10.
  const double got = t.snapshot_time(vwg, t0, t0 + 10.5 / 90.0);
  INFO("snapshot_time(90 Hz, t0 0.3, request 0.3 + 10.5/90) returned " << text(got) << ", expected 0.3 + 10/90");
  INFO(std::string(got > t0 + 10.5 / 90.0 ? "classic mistake: the nearest tick (round) instead of the newest at or before (floor)" : ""));
  CHECK(std::abs(got - (t0 + 10.0 / 90.0)) < 1e-12);
}

TEST_CASE("LAB12.4 swap_time: a finished frame waits for the next vsync; without vsync it swaps at once" *
          doctest::description("points=8")) {
  const Table t = under_test();
  struct Case {
    DisplayModel display;
    double t0, end, want;
    std::string why;
  };
  const Case cases[] = {
      {{90, true, 0.5}, 0.0, 0.005, 1.0 / 90, "90 Hz vsyncs at 0, 11.1, 22.2 ms: a render ending at 5 ms waits for 11.1"},
      {{90, true, 0.5}, 0.0, 0.0112, 2.0 / 90, "11.2 ms just missed the vsync at 11.1: the next, 22.2"},
      {{60, true, 0.5}, 0.5, 0.501, 0.5 + 1.0 / 60, "60 Hz from t0 = 0.5: the vsync at 0.5167"},
      {{60, true, 0.5}, 0.0, 0.040, 3.0 / 60, "a 40 ms render at 60 Hz: the vsync at 50 ms"},
      {{90, false, 0.5}, 0.0, 0.0123, 0.0123, "without vsync the frame swaps when it is done (tearing)"},
  };
  for (const Case& k : cases) {
    const double got = t.swap_time(k.display, k.t0, k.end);
    INFO("swap_time(" << k.display.refresh_hz << " Hz, vsync " << std::string(k.display.vsync ? "on" : "off") << ", t0 " << k.t0
                      << ", render end " << k.end << ") returned " << text(got) << ", expected " << text(k.want) << " ("
                      << k.why << ")");
    std::string hint;
    if (got < k.end)
      hint = "classic mistake: shown at the vsync the render missed (floor instead of ceil): the frame goes on "
             "screen before it is finished";
    else if (k.display.vsync && std::abs(got - k.end) < 1e-12)
      hint = "the render's end: that is the swap without vsync; with vsync it waits for the next vsync";
    INFO(hint);
    CHECK(std::abs(got - k.want) < 1e-12);
  }
}

TEST_CASE("LAB12.4 swap_time: a render ending on a vsync up to rounding makes that vsync" *
          doctest::description("points=5")) {
  // start = a vsync, end = start + a whole number of refreshes: in floating point (end - t0)
  // / period can be m + 1e-15, and ceil alone then waits a whole refresh more.
  const Table t = under_test();
  const DisplayModel display{90, true, 0.5};
  const double period = 1.0 / 90, t0 = 0.25;
  int found = 0;
  for (int m = 1; m < 3000 && found < 4; ++m) {
    const double end = (t0 + double(m - 1) * period) + period;
    if (std::ceil((end - t0) / period) == double(m)) continue;
    ++found;
    const double want = t0 + double(m) * period;
    const double got = t.swap_time(display, t0, end);
    INFO("swap_time(90 Hz vsync, t0 0.25, render end " << text(end) << " = vsync " << m << " up to rounding) returned "
                                                       << text(got) << ", expected " << text(want));
    INFO(std::string(got > want + 1e-6 ? "classic mistake: ceil without the 1e-9 slack: a render ending on a vsync waits a whole "
                              "refresh for the next"
                            : ""));
    CHECK(std::abs(got - want) < 1e-12);
  }
  REQUIRE(found > 0);
  // And one that does not end on a vsync: 4.3 refreshes after t0 waits for the fifth vsync.
  const double got = t.swap_time(display, t0, t0 + 4.3 * period);
  INFO("swap_time(90 Hz vsync, t0 0.25, render end t0 + 4.3 periods) returned " << text(got) << ", expected t0 + 5 periods "
                                                                               << text(t0 + 5 * period));
  CHECK(std::abs(got - (t0 + 5 * period)) < 1e-12);
}

TEST_CASE("LAB12.4 the pipeline with your swap_time: the latency of every refresh is core's" *
          doctest::description("points=7")) {
  // fast-yaw through a 90 Hz display, 5 ms renders and a 60 Hz one with 20 ms renders (each
  // frame misses a vsync): photon time, stages and latency against core's simulate().
  const Table t = only_swap();
  Expected<latency::HeadTrace> trace = latency::builtin_trace("fast-yaw");
  REQUIRE(trace.ok());
  for (auto [hz, render_ms] : {std::pair{90.0, 5.0}, std::pair{60.0, 20.0}}) {
    latency::LatencySettings s;
    s.display.refresh_hz = hz;
    s.render_ms = render_ms;
    s.duration_s = 1.0;
    const double probe = t.swap_time(s.display, 0.0, 0.005);
    const BothRuns r = run_both(*trace, s, t,
                                probe < 0.005 ? "classic mistake: shown at the vsync the render missed (floor): on screen "
                                                "before it is finished"
                                              : "");
    int wrong = 0;
    for (size_t i = 0; i < r.core.frames.size(); ++i) {
      const latency::FrameRecord &g = r.lab.frames[i], &w = r.core.frames[i];
      const bool ok = std::abs(g.latency_ms - w.latency_ms) < 1e-9 && std::abs(g.vsync_wait_ms - w.vsync_wait_ms) < 1e-9 &&
                      g.frame == w.frame;
      if (!ok && wrong++ < 3) {
        INFO(hz << " Hz, " << render_ms << " ms renders: refresh " << w.refresh << " shows render " << g.frame
                << " with latency " << g.latency_ms << " ms (vsync wait " << g.vsync_wait_ms << "), expected render "
                << w.frame << " with " << w.latency_ms << " ms (vsync wait " << w.vsync_wait_ms << ")");
        CHECK(ok);
      }
    }
    INFO(hz << " Hz: " << wrong << " of " << r.core.frames.size() << " refreshes differ");
    CHECK(wrong == 0);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab12
