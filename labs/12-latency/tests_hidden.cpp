// LAB12 hidden tests: graded, not shown to students before the deadline (the hand-out has no
// copy). The same form as tests.cpp: what was called, what came back, what was expected, and
// the classic mistake where one explains it.
#include "lab12.h"
#include "lab12_tests.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

namespace rlab::labs::lab12 {

TEST_SUITE("lab12 hidden") {

TEST_CASE("LAB12.1 predict_constant_velocity: a rolled head turning about its own up axis with uneven steps" *
          doctest::description("points=7")) {
  // q(t) = start exp(up 250 t): the head (rolled 70 degrees, pitched -30) turns about its own
  // +Y, which in the world is the fixed axis start * up, so constant velocity is exact here too.
  const Table t = under_test();
  const DQuat start = rotation({0, 0, 1}, 70) * rotation({1, 0, 0}, -30);
  auto q = [&](double time) { return glm::normalize(start * rotation({0, 1, 0}, 250 * time)); };
  for (double dt : {0.0113, 0.004})
    for (double h : {0.015, 0.03}) {
      const TimedOrientation a{0.2, q(0.2)}, b{0.2 + dt, q(0.2 + dt)};
      const DQuat want = q(0.2 + dt + h);
      const DQuat got = t.predict_constant_velocity(a, b, h);
      INFO("predict_constant_velocity(step " << dt << " s, horizon " << h << " s) returned " << text(got)
                                             << ", expected " << text(want) << ": off by " << off_deg(got, want) << " deg");
      INFO(prediction_hint(got, a, b, h));
      CHECK(unit(got));
      CHECK(off_deg(got, want) < 1e-7);
    }
}

TEST_CASE("LAB12.1 predict_constant_velocity: horizon 0 and one step back and a negated sample and a long step" *
          doctest::description("points=6")) {
  const Table t = under_test();
  const DQuat start = rotation({1, 1, 0}, 25);
  const latency::HeadTrace trace = steady_turn({0.2, 1, -0.3}, 120, start);
  const TimedOrientation a{0.5, trace.orientation(0.5)}, b{0.51, trace.orientation(0.51)};
  const DQuat at0 = t.predict_constant_velocity(a, b, 0.0), back = t.predict_constant_velocity(a, b, -0.01);
  INFO("horizon 0 returned " << text(at0) << ", expected b " << text(b.q));
  INFO("horizon -0.01 s (one step back) returned " << text(back) << ", expected a " << text(a.q));
  INFO(prediction_hint(back, a, b, -0.01));
  CHECK(off_deg(at0, b.q) < 1e-9);
  CHECK(off_deg(back, a.q) < 1e-7);
  // -b is the same orientation as b: the step a -> b is still 1.2 degrees, not 358.8.
  const TimedOrientation nb{b.t, -b.q};
  const DQuat want = trace.orientation(0.53);
  const DQuat got = t.predict_constant_velocity(a, nb, 0.02);
  INFO("with b given as -b: returned " << text(got) << ", expected " << text(want) << " (off by " << off_deg(got, want)
                                       << " deg)");
  INFO(std::string(off_deg(got, want) > 1 ? "the log of a quaternion with w < 0 must be taken of -q (the shorter way round), "
                                 "or the step is the long way round the sphere"
                               : ""));
  CHECK(off_deg(got, want) < 1e-7);
  // A long step (170 degrees in 0.1 s) predicted 0.05 s on: 255 degrees from b's predecessor.
  const latency::HeadTrace fast = steady_turn({0, 1, 0.5}, 1700, DQuat(1, 0, 0, 0));
  const TimedOrientation c{0.0, fast.orientation(0.0)}, d{0.1, fast.orientation(0.1)};
  const DQuat far = t.predict_constant_velocity(c, d, 0.05);
  INFO("a 170-degree step, horizon 0.05 s: returned " << text(far) << ", expected " << text(fast.orientation(0.15)));
  INFO(prediction_hint(far, c, d, 0.05));
  CHECK(off_deg(far, fast.orientation(0.15)) < 1e-7);
}

TEST_CASE("LAB12.2 angle_between_deg: random pairs of either sign in both orders" * doctest::description("points=5")) {
  const Table t = under_test();
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0), angle(0.01, 179.99);
  int wrong = 0;
  for (int i = 0; i < 300; ++i) {
    const DQuat a = rotation({u(rng), u(rng), u(rng) + 0.01}, 180 * u(rng));
    const double want = angle(rng);
    DQuat b = rotation({u(rng), u(rng) + 0.01, u(rng)}, want) * a;
    if (i % 2) b = -b;
    const double ab = t.angle_between_deg(a, b), ba = t.angle_between_deg(b, a);
    const bool ok = std::abs(ab - want) < 1e-7 && std::abs(ba - want) < 1e-7;
    if (!ok && wrong++ < 3) {
      INFO("angle_between_deg(" << text(a) << ", " << text(b) << ") returned " << text(ab) << " (swapped: " << text(ba)
                                << "), expected " << text(want) << std::string(i % 2 ? " (b negated)" : ""));
      INFO(std::string(std::abs(ab - (360 - want)) < 1e-6 ? "classic mistake: no absolute value: q and -q (the same orientation) "
                                                 "measured the long way round"
                                               : ""));
      CHECK(ok);
    }
  }
  INFO(wrong << " of 300 pairs wrong");
  CHECK(wrong == 0);
}

TEST_CASE("LAB12.3 the pipeline with your snapshot_time: synchronised never stale and free-running as core's" *
          doctest::description("points=9")) {
  const Table t = only_snapshot();
  Expected<latency::HeadTrace> trace = latency::builtin_trace("quick-turns");
  REQUIRE(trace.ok());
  for (bool sync : {true, false}) {
    latency::LatencySettings s;
    s.vwg.synchronized = sync;
    s.vwg.rate_hz = 60;
    s.duration_s = 1.0;
    s.prediction.predictor = latency::PredictorKind::velocity;
    const BothRuns r = run_both(*trace, s, t, "");
    INFO(std::string(sync ? "synchronised" : "free-running 60 Hz") << " VWG, 90 Hz display: stale snapshots " << r.lab.summary.stale_snapshots
                                                         << " (core " << r.core.summary.stale_snapshots << "), repeated "
                                                         << r.lab.summary.repeated_snapshots << " (core "
                                                         << r.core.summary.repeated_snapshots << ")");
    INFO(std::string(sync && r.lab.summary.stale_snapshots > 0
              ? "classic mistake: stale snapshot: synchronised, every render must take a fresh snapshot at its request"
              : ""));
    CHECK(r.lab.summary.stale_snapshots == r.core.summary.stale_snapshots);
    CHECK(r.lab.summary.repeated_snapshots == r.core.summary.repeated_snapshots);
    int wrong = 0;
    for (size_t i = 0; i < r.core.frames.size(); ++i) {
      const latency::FrameRecord &g = r.lab.frames[i], &w = r.core.frames[i];
      const bool ok = std::abs(g.snapshot_s - w.snapshot_s) < 1e-12 && g.sample_s == w.sample_s &&
                      std::abs(g.error_deg - w.error_deg) < 1e-9;
      if (!ok && wrong++ < 3) {
        INFO("refresh " << w.refresh << ": the render requested at " << text(g.render_start_s) << " used the snapshot at "
                        << text(g.snapshot_s) << " (sample " << text(g.sample_s) << "), expected " << text(w.snapshot_s)
                        << " (sample " << text(w.sample_s) << ")");
        INFO(std::string(g.snapshot_s > g.render_start_s + 1e-12
                  ? "classic mistake: the nearest tick instead of the newest at or before the request: from the future"
                  : (sync && g.snapshot_s < g.render_start_s - 1e-12 ? "classic mistake: stale snapshot: synchronised, "
                                                                       "the snapshot is taken at the request"
                                                                     : "")));
        CHECK(ok);
      }
    }
    CHECK(wrong == 0);
  }
}

TEST_CASE("LAB12.4 the pipeline with your swap_time: slow renders and a trace that starts at 5 s" *
          doctest::description("points=10")) {
  const Table t = only_swap();
  const latency::HeadTrace trace = steady_turn({0, 1, 0}, 150, DQuat(1, 0, 0, 0), 5.0);
  for (auto [hz, render_ms] : {std::pair{60.0, 25.0}, std::pair{120.0, 9.0}, std::pair{72.0, 13.9}}) {
    latency::LatencySettings s;
    s.display.refresh_hz = hz;
    s.render_ms = render_ms;
    s.duration_s = 0.8;
    const double probe = t.swap_time(s.display, 5.0, 5.003);
    const BothRuns r = run_both(trace, s, t,
                                probe < 5.003 ? "classic mistake: shown at the vsync the render missed (floor): on screen "
                                                "before it is finished"
                                              : "");
    int wrong = 0;
    for (size_t i = 0; i < r.core.frames.size(); ++i) {
      const latency::FrameRecord &g = r.lab.frames[i], &w = r.core.frames[i];
      const bool ok = g.photon_s == w.photon_s && std::abs(g.latency_ms - w.latency_ms) < 1e-9 && g.frame == w.frame &&
                      std::abs(g.render_start_s - w.render_start_s) < 1e-12;
      if (!ok && wrong++ < 3) {
        INFO(hz << " Hz, " << render_ms << " ms renders from t0 = 5 s: refresh " << w.refresh << " shows render "
                << g.frame << " started at " << text(g.render_start_s) << ", latency " << g.latency_ms
                << " ms; expected render " << w.frame << " started at " << text(w.render_start_s) << ", " << w.latency_ms
                << " ms");
        CHECK(ok);
      }
    }
    INFO(hz << " Hz: " << wrong << " of " << r.core.frames.size() << " refreshes differ");
    CHECK(wrong == 0);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab12
