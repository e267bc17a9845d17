// The latency model (core/rlab/latency): the predictors against analytic motion, the
// motion-to-photon pipeline against hand-computed schedules, the VWG's stale snapshots,
// prediction's gain on smooth traces and its overshoot at quick stops, the CSV trace reader.
#include "test_support.h"

#include <rlab/latency/head_trace.h>
#include <rlab/latency/pipeline.h>
#include <rlab/latency/predict.h>

#include <cmath>
#include <fstream>
#include <iterator>

using namespace rlab;
using namespace rlab::latency;

namespace {

TimedOrientation sample_of(const HeadTrace& trace, double t) { return {t, trace.orientation(t)}; }

// q(t) = exp(omega t) q0: a constant angular velocity about a tilted axis.
HeadTrace tilted_constant_rotation(DVec3 omega, DQuat q0) {
  HeadTrace trace;
  trace.name = "tilted";
  trace.analytic = [=](double t) { return HeadSample{t, glm::normalize(from_rotation_vector(omega * t) * q0)}; };
  trace.end_s = 1e30;
  return trace;
}

LatencySettings hand_case() {
  LatencySettings s;
  s.tracker.rate_hz = 1000;
  s.tracker.delay_ms = 2;
  s.render_ms = 5;
  s.display.refresh_hz = 90;
  s.display.vsync = true;
  s.display.photon_point = 0.5;
  s.vwg.synchronized = true;
  s.duration_s = 0.5;
  return s;
}

}  // namespace

TEST_CASE("rotation vectors, angles and slerp on quaternions") {
  const DVec3 r(0.3, -0.2, 0.5);
  const DVec3 back = rotation_vector(from_rotation_vector(r));
  CHECK(glm::length(back - r) < 1e-14);
  const DQuat a = glm::angleAxis(radians(10.0), DVec3(0, 1, 0)), b = glm::angleAxis(radians(50.0), DVec3(0, 1, 0));
  CHECK(angle_between_deg(a, b) == doctest::Approx(40.0).epsilon(1e-12));
  CHECK(angle_between_deg(a, -b) == doctest::Approx(40.0).epsilon(1e-12));  // q and -q: one rotation
  CHECK(angle_between_deg(slerp_shortest(a, b, 0.25), glm::angleAxis(radians(20.0), DVec3(0, 1, 0))) < 1e-10);
  CHECK(angle_between_deg(slerp_shortest(a, -b, 0.5), glm::angleAxis(radians(30.0), DVec3(0, 1, 0))) < 1e-10);
  // A tiny angle stays accurate (2 acos(|dot|) would give ~1e-6 deg of noise here).
  const DQuat c = glm::angleAxis(radians(1e-7), DVec3(1, 0, 0));
  CHECK(angle_between_deg(DQuat(1, 0, 0, 0), c) == doctest::Approx(1e-7).epsilon(1e-6));
  CHECK(yaw_deg(a) == doctest::Approx(10.0));
}

TEST_CASE("constant-velocity prediction is exact for a constant rotation rate, at any horizon") {
  const HeadTrace yaw = constant_yaw_rate_trace(150.0);
  const HeadTrace tilted = tilted_constant_rotation(DVec3(1, 2, -3) * 0.7, glm::angleAxis(0.4, glm::normalize(DVec3(1, 1, 0))));
  for (const HeadTrace* trace : {&yaw, &tilted})
    for (double h : {0.0, 0.001, 0.005, 0.02, 0.05, 0.2, 1.0, 3.0}) {
      const TimedOrientation a = sample_of(*trace, 0.5), b = sample_of(*trace, 0.501);
      CHECK(angle_between_deg(predict_constant_velocity(a, b, h), trace->orientation(0.501 + h)) < 1e-5);
      // The streaming predictor (and the acceleration one, whose acceleration is zero here) agree.
      Predictor v(PredictorKind::velocity), acc(PredictorKind::acceleration);
      for (double t : {0.499, 0.5, 0.501}) v.push(sample_of(*trace, t)), acc.push(sample_of(*trace, t));
      CHECK(angle_between_deg(v.predict(h), trace->orientation(0.501 + h)) < 1e-5);
      CHECK(angle_between_deg(acc.predict(h), trace->orientation(0.501 + h)) < 1e-5);
    }
  // No prediction is off by the rate times the horizon: 150 deg/s * 20 ms = 3 deg.
  Predictor none(PredictorKind::none);
  none.push(sample_of(yaw, 0.5));
  CHECK(angle_between_deg(none.predict(0.02), yaw.orientation(0.52)) == doctest::Approx(3.0).epsilon(1e-9));
}

TEST_CASE("constant-acceleration prediction is exact for a constant angular acceleration") {
  const HeadTrace trace = constant_yaw_acceleration_trace(30.0, 400.0);  // yaw = 30 t + 200 t^2 deg
  const TimedOrientation a = sample_of(trace, 0.998), b = sample_of(trace, 0.999), c = sample_of(trace, 1.0);
  for (double h : {0.0, 0.005, 0.02, 0.05, 0.1}) {
    CHECK(angle_between_deg(predict_constant_acceleration(a, b, c, h), trace.orientation(1.0 + h)) < 1e-5);
    // Constant velocity misses by the acceleration term a h^2 / 2 (less half a sample's worth):
    // at 50 ms, 400 * 0.05^2 / 2 = 0.5 deg, give or take 400 * 0.0005 * 0.05 = 0.01 deg.
    if (h == 0.05) CHECK(angle_between_deg(predict_constant_velocity(b, c, h), trace.orientation(1.0 + h)) == doctest::Approx(0.51).epsilon(0.01));
  }
  // Unequal spacing too (the midpoint velocities carry the spacing).
  const TimedOrientation d = sample_of(trace, 0.990), e = sample_of(trace, 0.997);
  CHECK(angle_between_deg(predict_constant_acceleration(d, e, c, 0.03), trace.orientation(1.03)) < 1e-5);
}

TEST_CASE("the alpha-beta filter converges to a constant rate and then predicts it") {
  const HeadTrace trace = tilted_constant_rotation(DVec3(0.5, 2.0, 0.3), DQuat(1, 0, 0, 0));
  AlphaBetaFilter filter;
  for (int k = 0; k <= 3000; ++k) filter.update(sample_of(trace, k * 1e-3));
  CHECK(glm::length(filter.angular_velocity() - DVec3(0.5, 2.0, 0.3)) < 1e-6);
  CHECK(angle_between_deg(filter.predict(0.02), trace.orientation(3.02)) < 1e-5);
}

TEST_CASE("pipeline latency on a hand-computed schedule: 1000 Hz tracker, 2 ms delay, 5 ms render, 90 Hz vsync") {
  // Vsync n at n P, P = 1/90 s. The first sample (t = 0) is available at 2 ms, so the first
  // render starts at vsync 1. Render n starts at n P with the newest sample k = floor(n P - 2 ms)
  // (in ms), ends 5 ms later (< P), is swapped in at vsync n + 1 and seen at mid scan-out,
  // (n + 1.5) P. Latency = (n + 1.5) P - floor(n P - 2 ms).
  auto r = simulate(constant_yaw_rate_trace(100.0), hand_case());
  REQUIRE(r.ok());
  const double P = 1000.0 / 90.0;  // ms
  REQUIRE(r->frames.size() >= 40);
  for (const FrameRecord& f : r->frames) {
    const int n = f.frame + 1;
    CHECK(f.refresh == n + 1);
    const double k = std::floor(n * P - 2.0);
    CHECK(f.sample_s * 1e3 == doctest::Approx(k).epsilon(1e-9));
    CHECK(f.latency_ms == doctest::Approx((n + 1.5) * P - k).epsilon(1e-9));
    CHECK(f.tracker_delay_ms == doctest::Approx(2.0));
    CHECK(f.vwg_wait_ms == doctest::Approx(n * P - (k + 2.0)).epsilon(1e-9));
    CHECK(f.render_ms == doctest::Approx(5.0));
    CHECK(f.vsync_wait_ms == doctest::Approx(P - 5.0).epsilon(1e-9));
    CHECK(f.scanout_ms == doctest::Approx(P / 2).epsilon(1e-9));
    CHECK(!f.repeated);
    // Without prediction the error is the rate times the latency: 100 deg/s.
    CHECK(f.error_deg == doctest::Approx(0.1 * f.latency_ms).epsilon(1e-9));
  }
  // Three values written out: n = 1: 27.778 - 9; n = 2: 38.889 - 20; n = 9: 116.667 - 98.
  CHECK(r->frames[0].latency_ms == doctest::Approx(18.7778).epsilon(1e-5));
  CHECK(r->frames[1].latency_ms == doctest::Approx(18.8889).epsilon(1e-5));
  CHECK(r->frames[8].latency_ms == doctest::Approx(18.6667).epsilon(1e-5));
  CHECK(r->summary.repeated_frames == 0);
  CHECK(r->summary.stale_snapshots == 0);

  // With constant-velocity prediction to the expected photon time, the error vanishes.
  LatencySettings s = hand_case();
  s.prediction.predictor = PredictorKind::velocity;
  auto p = simulate(constant_yaw_rate_trace(100.0), s);
  REQUIRE(p.ok());
  CHECK(p->summary.error_deg.max < 1e-6);
  CHECK(p->frames[0].horizon_ms == doctest::Approx(18.7778).epsilon(1e-5));
}

TEST_CASE("a last-moment warp on the hand-computed schedule: the sample 1 ms + 2 ms before each vsync") {
  // Refresh m (vsync m P) is warped 1 ms before its vsync to the newest sample then,
  // k' = floor(m P - 1 ms - 2 ms) (in ms), seen at (m + 0.5) P: latency = (m + 0.5) P - k'
  // = 2 (tracker) + (m P - 1 - (k' + 2)) (wait) + 1 (warp) + P / 2 (scan-out).
  LatencySettings s = hand_case();
  s.warp.kind = WarpKind::rotation;
  s.warp.warp_ms = 1.0;
  auto plain = simulate(constant_yaw_rate_trace(100.0), hand_case());
  auto r = simulate(constant_yaw_rate_trace(100.0), s);
  REQUIRE(plain.ok());
  REQUIRE(r.ok());
  REQUIRE(r->frames.size() == plain->frames.size());
  const double P = 1000.0 / 90.0;
  for (size_t i = 0; i < r->frames.size(); ++i) {
    const FrameRecord& f = r->frames[i];
    const FrameRecord& g = plain->frames[i];
    const int m = f.refresh;
    const double k = std::floor(m * P - 3.0);
    CHECK(f.warped);
    CHECK(f.frame == g.frame);  // the same renders on the same refreshes
    CHECK(f.warp_sample_s * 1e3 == doctest::Approx(k).epsilon(1e-9));
    CHECK(f.latency_ms == doctest::Approx((m + 0.5) * P - k).epsilon(1e-9));
    CHECK(f.tracker_delay_ms + f.vwg_wait_ms + f.render_ms + f.warp_ms + f.vsync_wait_ms + f.scanout_ms ==
          doctest::Approx(f.latency_ms).epsilon(1e-9));
    CHECK(f.warp_ms == 1.0);
    CHECK(f.render_latency_ms == doctest::Approx(g.latency_ms).epsilon(1e-12));
    CHECK(f.render_error_deg == doctest::Approx(g.error_deg).epsilon(1e-12));
    CHECK(f.error_deg == doctest::Approx(0.1 * f.latency_ms).epsilon(1e-9));  // 100 deg/s
  }
  // n = 1 on refresh 2: k' = floor(22.222 - 3) = 19, latency 27.778 - 19 = 8.778 ms (18.778 unwarped).
  CHECK(r->frames[0].latency_ms == doctest::Approx(8.7778).epsilon(1e-5));
  CHECK(r->summary.error_deg.mean < 0.5 * plain->summary.error_deg.mean);

  // The depth warp has the rotation warp's angular error; prediction to the photons removes it.
  s.warp.kind = WarpKind::depth;
  auto d = simulate(constant_yaw_rate_trace(100.0), s);
  REQUIRE(d.ok());
  CHECK(d->summary.error_deg.mean == doctest::Approx(r->summary.error_deg.mean).epsilon(1e-12));
  s.prediction.predictor = PredictorKind::velocity;
  auto p = simulate(constant_yaw_rate_trace(100.0), s);
  REQUIRE(p.ok());
  CHECK(p->summary.error_deg.max < 1e-6);
  CHECK(p->frames[0].warp_horizon_ms == doctest::Approx(8.7778).epsilon(1e-5));

  // Checked: a warp needs vsync and a time within one refresh.
  s.display.vsync = false;
  CHECK(validate(s).error() == "warp: needs vsync (it runs warp_ms before each vsync)");
  s.display.vsync = true;
  s.warp.warp_ms = 12;
  CHECK(validate(s).error() == "warp time: 12 ms is not in (0, one refresh: 11.1111 ms)");
  CHECK(parse_warp_kind("depth").value() == WarpKind::depth);
  CHECK(parse_warp_kind("sideways").error() == "warp: unknown kind 'sideways' (expected none|rotation|depth)");
}

TEST_CASE("a render longer than a refresh misses every other vsync: each frame is shown twice") {
  LatencySettings s = hand_case();
  s.render_ms = 15;  // > P = 11.1 ms: render at vsync m ends at m P + 15 ms, swapped at vsync m + 2
  auto r = simulate(constant_yaw_rate_trace(100.0), s);
  REQUIRE(r.ok());
  const double P = 1000.0 / 90.0;
  for (size_t i = 0; i < r->frames.size(); ++i) {
    const FrameRecord& f = r->frames[i];
    CHECK(f.frame == int(i / 2));
    CHECK(f.repeated == (i % 2 == 1));
    // Render n starts at vsync 1 + 2n; first seen at vsync 3 + 2n, again at 4 + 2n.
    const int n = f.frame, start = 1 + 2 * n;
    CHECK(f.refresh == start + 2 + int(i % 2));
    const double k = std::floor(start * P - 2.0);
    CHECK(f.latency_ms == doctest::Approx((f.refresh + 0.5) * P - k).epsilon(1e-9));
    CHECK(f.vsync_wait_ms == doctest::Approx((f.refresh - start) * P - 15.0).epsilon(1e-9));
  }
  CHECK(r->summary.repeated_frames == int(r->frames.size() / 2));
  CHECK(r->summary.judder_deg > 0.4);  // steps alternate 0 and 2 x 1.11 deg against a true 1.11
}

TEST_CASE("VWG: synchronised has no stale snapshots; free-running at 60 Hz under 90 Hz rendering has the counted ones") {
  LatencySettings s = hand_case();
  auto sync = simulate(builtin_trace("fast-yaw").value(), s);
  REQUIRE(sync.ok());
  CHECK(sync->summary.stale_snapshots == 0);
  CHECK(sync->summary.repeated_snapshots == 0);

  // Render n (n = 1..N) requests at n/90 s; the newest 60 Hz snapshot is j = floor(2n/3),
  // taken at j/60 s: it equals the request time when 3 divides n, otherwise it is older and
  // holds an older tracker sample (the gap is at least 1/270 s > 1 ms): stale for n % 3 != 0.
  // Two renders share a snapshot when floor(2n/3) == floor(2(n-1)/3): n % 3 == 1 (n >= 2).
  s.vwg.synchronized = false;
  s.vwg.rate_hz = 60;
  auto free60 = simulate(builtin_trace("fast-yaw").value(), s);
  REQUIRE(free60.ok());
  const int N = free60->summary.renders;
  REQUIRE(N == 45);  // renders start at vsyncs 1..45 (<= 0.5 s)
  int stale = 0, repeated = 0;
  for (int n = 1; n <= N; ++n) stale += n % 3 != 0, repeated += n >= 2 && n % 3 == 1;
  CHECK(free60->summary.stale_snapshots == stale);
  CHECK(free60->summary.repeated_snapshots == repeated);
  CHECK(free60->summary.skipped_snapshots == 0);
  CHECK(free60->summary.latency_ms.mean > sync->summary.latency_ms.mean + 3.0);  // stale poses are older
  CHECK(free60->summary.judder_deg > 2 * sync->summary.judder_deg);

  // At 120 Hz the snapshot is j = floor(4n/3): one snapshot in four is never rendered
  // (j jumps by 2 when n % 3 == 0), and none is shared.
  s.vwg.rate_hz = 120;
  auto free120 = simulate(builtin_trace("fast-yaw").value(), s);
  REQUIRE(free120.ok());
  int skipped = 0;
  for (int n = 2; n <= N; ++n) skipped += (4 * n) / 3 - (4 * (n - 1)) / 3 - 1;
  CHECK(free120->summary.skipped_snapshots == skipped);
  CHECK(free120->summary.repeated_snapshots == 0);
}

TEST_CASE("prediction at a 20 ms horizon cuts the mean error of the smooth traces by at least 3x") {
  // The pipeline's latency here is 18.7 to 19.6 ms (the hand-computed case), so 20 ms is
  // the lecture's round figure, not the exact latency.
  for (const char* name : {"slow-pan", "fast-yaw", "nod"}) {
    CAPTURE(name);
    LatencySettings s = hand_case();
    s.duration_s = 5;
    const HeadTrace trace = builtin_trace(name).value();
    auto none = simulate(trace, s);
    s.prediction.predictor = PredictorKind::velocity;
    s.prediction.auto_horizon = false;
    s.prediction.horizon_ms = 20;
    auto predicted = simulate(trace, s);
    REQUIRE(none.ok());
    REQUIRE(predicted.ok());
    CHECK(none->summary.error_deg.mean >= 3.0 * predicted->summary.error_deg.mean);
  }
}

TEST_CASE("quick-turns: prediction overshoots at an abrupt stop, where it is worse than no prediction") {
  // The first turn ends at t = 0.4 s at yaw 50 deg (the speed falls from 250 deg/s to 0 in
  // the last 60 ms). Frames seen in the 25 ms after the stop were rendered from poses still
  // decelerating: no prediction lags behind 50 deg, constant velocity runs past it.
  LatencySettings s = hand_case();
  const HeadTrace trace = builtin_trace("quick-turns").value();
  auto none = simulate(trace, s);
  s.prediction.predictor = PredictorKind::velocity;
  auto vel = simulate(trace, s);
  REQUIRE(none.ok());
  REQUIRE(vel.ok());
  REQUIRE(none->frames.size() == vel->frames.size());
  double none_max_yaw = -1e9, vel_max_yaw = -1e9, none_err = 0, vel_err = 0;
  int window = 0;
  for (size_t i = 0; i < none->frames.size(); ++i) {
    const double t = none->frames[i].photon_s;
    if (t < 0.3 || t > 0.5) continue;
    none_max_yaw = std::max(none_max_yaw, yaw_deg(none->frames[i].shown));
    vel_max_yaw = std::max(vel_max_yaw, yaw_deg(vel->frames[i].shown));
    if (t >= 0.39 && t <= 0.415) none_err += none->frames[i].error_deg, vel_err += vel->frames[i].error_deg, ++window;
  }
  REQUIRE(window >= 2);
  CHECK(none_max_yaw <= 50.0 + 1e-9);  // lags: never past the stop
  CHECK(vel_max_yaw > 50.5);           // overshoots the stop by more than half a degree
  CHECK(vel_err > 1.3 * none_err);     // and is worse there than not predicting
  // ... while over the whole trace prediction still helps.
  CHECK(vel->summary.error_deg.mean < 0.5 * none->summary.error_deg.mean);
}

TEST_CASE("without vsync frames swap when done and are seen at the next photon point") {
  LatencySettings s = hand_case();
  s.display.vsync = false;
  s.render_ms = 4;  // renders back to back: 2, 6, 10, ... ms
  auto r = simulate(constant_yaw_rate_trace(100.0), s);
  REQUIRE(r.ok());
  const double P = 1000.0 / 90.0;
  for (const FrameRecord& f : r->frames) {
    // Refresh m's photons (m + 0.5) P show the newest render finished by then: render n ends
    // at 2 + 4 (n + 1) ms and used sample 4 n ms (start 2 + 4 n, delay 2).
    const double photon = (f.refresh + 0.5) * P;
    const int n = int(std::floor((photon - 6.0) / 4.0 + 1e-9));
    CHECK(f.frame == n);
    CHECK(f.latency_ms == doctest::Approx(photon - 4.0 * n).epsilon(1e-9));
    CHECK(f.vsync_wait_ms == doctest::Approx(0.0));
  }
  CHECK(r->summary.dropped_frames > 0);  // 4 ms renders under 11.1 ms refreshes: most never seen
}

TEST_CASE("stats: mean, interpolated percentiles, max") {
  Stats st = stats_of({4, 1, 3, 2, 5});
  CHECK(st.mean == 3.0);
  CHECK(st.p50 == 3.0);
  CHECK(st.p99 == doctest::Approx(4.96));  // index 0.99 * 4 = 3.96 between 4 and 5
  CHECK(st.max == 5.0);
}

TEST_CASE("settings are checked, one line naming the setting") {
  LatencySettings s;
  s.display.refresh_hz = 0;
  auto r = simulate(constant_yaw_rate_trace(1), s);
  REQUIRE(!r.ok());
  CHECK(r.error().find("display refresh") != std::string::npos);
  s = LatencySettings{};
  s.render_ms = std::nan("");
  CHECK(simulate(constant_yaw_rate_trace(1), s).error().find("render time") != std::string::npos);
  // A render time too small to advance the clock (it used to hang): refused, not looped on.
  s.render_ms = 1e-12;
  CHECK(simulate(constant_yaw_rate_trace(1), s).error() == "render time: 1e-12 ms is not in [0.001, 10000]");
  s.render_ms = 0.001;  // the smallest accepted
  CHECK(simulate(constant_yaw_rate_trace(1), s).ok());
}

TEST_CASE("CSV traces: a log in Unix seconds simulates exactly as the same log from 0") {
  // A 200 deg/s yaw sampled at 1 kHz for 0.3 s, once from t = 0 and once from 1.7e9 s: the
  // offset's sums (1.7e9 + 0.001 k) are exact at this resolution only after the rebase.
  std::string from_zero = "t,w,x,y,z\n", unix_time = "t,w,x,y,z\n";
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.001 * k, half = 0.5 * 200.0 * 3.14159265358979323846 / 180.0 * t;
    char line[160];
    std::snprintf(line, sizeof line, ",%.17g,0,%.17g,0\n", std::cos(half), std::sin(half));
    char t_zero[40], t_unix[40];
    std::snprintf(t_zero, sizeof t_zero, "%.17g", t);
    std::snprintf(t_unix, sizeof t_unix, "%.17g", 1.7e9 + 0.001 * k);
    from_zero += t_zero + std::string(line);
    unix_time += t_unix + std::string(line);
  }
  auto a = parse_trace_csv(from_zero, "zero.csv");
  auto b = parse_trace_csv(unix_time, "unix.csv");
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(b->start_s == 0.0);
  CHECK(std::abs(b->end_s - 0.3) < 3e-7);  // a double near 1.7e9 resolves 2.4e-7 s
  LatencySettings s;
  s.display.refresh_hz = 1000;
  s.tracker.rate_hz = 1000;
  s.duration_s = 0.25;
  auto ra = simulate(*a, s), rb = simulate(*b, s);
  REQUIRE(ra.ok());
  REQUIRE(rb.ok());
  CHECK(rb->summary.latency_ms.mean == doctest::Approx(ra->summary.latency_ms.mean).epsilon(1e-9));
  CHECK(rb->summary.error_deg.mean == doctest::Approx(ra->summary.error_deg.mean).epsilon(1e-6));
}

TEST_CASE("CSV traces: header, comments, positions, normalisation, slerp between samples") {
  auto trace = parse_trace_csv("t,w,x,y,z,px,py,pz\n# a comment line\n\n"
                               "0, 1,0,0,0, 0,0,0\n"
                               "0.5, 0.7071068,0,0.7071068,0, 1,2,3  # 90 deg about +Y\n"
                               "1.0, 0.0004,0,1.0004,0, 2,4,6\n",  // length 1.0004: normalised
                               "head.csv");
  REQUIRE(trace.ok());
  REQUIRE(trace->samples.size() == 3);
  CHECK(trace->has_positions());
  CHECK(trace->start_s == 0.0);
  CHECK(trace->end_s == 1.0);
  CHECK(yaw_deg(trace->orientation(0.25)) == doctest::Approx(45.0).epsilon(1e-5));
  // The third sample is 2 atan2(1.0004, 0.0004) = 179.954 deg about +Y; 0.75 s is halfway from 90.
  const double third = degrees(2 * std::atan2(1.0004, 0.0004));
  CHECK(angle_between_deg(trace->orientation(0.75), glm::angleAxis(radians(0.5 * (90.0 + third)), DVec3(0, 1, 0))) < 1e-5);
  CHECK(trace->at(0.25).position.y == doctest::Approx(1.0));
  CHECK(angle_between_deg(trace->orientation(-1.0), DQuat(1, 0, 0, 0)) == 0.0);  // held before the start
}

TEST_CASE("CSV traces: each error names the line and the problem") {
  auto err = [](const std::string& text) {
    auto t = parse_trace_csv(text, "head.csv");
    REQUIRE(!t.ok());
    CHECK(t.error().find('\n') == std::string::npos);
    return t.error();
  };
  CHECK(err("t,w,x,y,z\n0,1,0,0,0\n0.1,1,0,zz,0\n") == "head.csv: line 3: column 4 'zz' is not a number");
  CHECK(err("0,1,0,0,0\n0.1,1,0,0\n") == "head.csv: line 2: 4 columns, expected 5 (t,w,x,y,z) or 8 (t,w,x,y,z,px,py,pz)");
  CHECK(err("0,1,0,0,0\n# c\n0.1,1,0,0,0\n0.1,1,0,0,0\n") == "head.csv: line 4: time 0.1 s is not after the previous sample's 0.1 s");
  CHECK(err("0,1,0,0,0\n0.1,0.9,0,0,0\n") == "head.csv: line 2: the quaternion (w,x,y,z) has length 0.9, not 1 (within 1e-3)");
  CHECK(err("0,1,0,0,0\n0.1,0,0,0,0\n") == "head.csv: line 2: the quaternion (w,x,y,z) is zero, not a rotation");
  CHECK(err("0,1,0,0,0\n0.1,1,0,0,0,1,2,3\n") == "head.csv: line 2: 8 columns, but the first sample has 5");
  CHECK(err("0,1,0,0,0\n0.1,nan,0,0,0\n").find("line 2: column 2 'nan' is not finite") != std::string::npos);
  CHECK(err("t,w,x,y,z\n0,1,0,0,0\n") == "head.csv: 1 sample(s), a trace needs at least 2");
  CHECK(err("# log\nabc,1,0,0,0\n0.1,1,0,0,0\n") == "head.csv: line 2: column 1 'abc' is not a number");  // not a header
  CHECK(load_trace_csv("/nonexistent/head.csv").error() == "/nonexistent/head.csv: cannot open the trace file");
  CHECK(builtin_trace("spin").error().find("no built-in trace 'spin'") != std::string::npos);
}

TEST_CASE("CSV traces: the fuzz_trace findings get one line each") {
  auto read = [](const std::string& file) {
    const std::string path = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/trace/" + file;
    std::ifstream in(path, std::ios::binary);
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  };
  // A DEL byte in a number column was quoted back into the message (fuzz_trace's
  // printable-line check); control bytes show as '?', long fields are cut at 40 bytes.
  const std::string del = read("field_del_byte.csv");
  REQUIRE(del.size() == 24);
  CHECK(parse_trace_csv(del, "head.csv").error() == "head.csv: line 2: column 4 '?' is not a number");
  CHECK(parse_trace_csv("0,1,0,0,0\n0.1,1,0,0,a\x1b[2Jb\n", "head.csv").error() ==
        "head.csv: line 2: column 5 'a?[2Jb' is not a number");
  const std::string digits(5000, '7');
  CHECK(parse_trace_csv("0,1,0,0,0\n0.1,1,0,0," + digits + "x\n", "head.csv").error() ==
        "head.csv: line 2: column 5 '" + digits.substr(0, 40) + "...' is not a number");
  // Microsecond timestamps: t + 5 ms == t at 1.7e15 s, and `renderlab latency` never reached
  // the trace's end (found while fuzz_trace was written; its simulate step times out on it).
  CHECK(parse_trace_csv(read("microsecond_timestamps_hang.csv"), "head.csv").error() ==
        "head.csv: line 2: time 1700000000000000 s is beyond 1e10 s (times are seconds: a ms, us or ns timestamp needs converting)");
  // Unix time in seconds still loads and simulates.
  auto epoch = parse_trace_csv("1765000000,1,0,0,0\n1765000001,0.7071068,0,0.7071068,0\n", "head.csv");
  REQUIRE_MESSAGE(epoch.ok(), epoch.error());
  LatencySettings s;
  s.duration_s = 0.5;
  CHECK(simulate(*epoch, s).ok());
  // Finite samples whose slerp between them was not finite: a time gap of 3.4e308 s (NaN
  // orientations) and positions of +-1.7e308 m (an infinite position halfway).
  CHECK(parse_trace_csv(read("time_gap_overflow.csv"), "head.csv").error().rfind(
            "head.csv: line 1: time -1.7e308 s is beyond 1e10 s", 0) == 0);
  CHECK(parse_trace_csv(read("position_overflow.csv"), "head.csv").error() ==
        "head.csv: line 1: column 6 position -1.7e308 m is beyond 1e7 m");
  CHECK(parse_trace_csv("0,1,0,0,0,1e7,-1e7,0\n1,1,0,0,0,0,0,0\n", "head.csv").ok());  // the bounds themselves
  CHECK(parse_trace_csv("-1e10,1,0,0,0\n1e10,1,0,0,0\n", "head.csv").ok());
}

TEST_CASE("a built-in trace written to CSV and read back gives the same simulation") {
  const HeadTrace analytic = builtin_trace("fast-yaw").value();
  auto csv = parse_trace_csv(trace_to_csv(analytic, 1000.0, 2.0), "fast-yaw.csv");
  REQUIRE(csv.ok());
  CHECK(csv->samples.size() == 2001);
  LatencySettings s = hand_case();
  s.duration_s = 2.0;
  s.prediction.predictor = PredictorKind::acceleration;
  auto a = simulate(analytic, s), b = simulate(*csv, s);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(a->frames.size() == b->frames.size());
  for (size_t i = 0; i < a->frames.size(); ++i) {
    CHECK(a->frames[i].latency_ms == b->frames[i].latency_ms);
    // The tracker samples fall on the CSV's samples; the truth at photon time is slerped
    // between samples 1 ms apart: off by at most accel dt^2 / 8 ~ 3e-4 deg here.
    CHECK(std::abs(a->frames[i].error_deg - b->frames[i].error_deg) < 1e-3);
  }
  CHECK(b->summary.error_deg.mean == doctest::Approx(a->summary.error_deg.mean).epsilon(1e-2));
}
