// The motion-to-photon simulation. Sources and the model: see pipeline.h (the lecture's
// "Improving Latency and Frame Rates"; LaValle, "Virtual Reality", ch. 7.4).
#include <rlab/latency/pipeline.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace rlab::latency {

namespace {

constexpr double kEps = 1e-9;  // in periods: ticks that coincide on paper count as equal

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// The tracker's samples, measured lazily in order (the noise is one seeded sequence).
class Tracker {
 public:
  Tracker(const HeadTrace& trace, const TrackerModel& m, double t0)
      : trace_(trace), t0_(t0), period_(1.0 / m.rate_hz), delay_(m.delay_ms * 1e-3),
        sigma_(radians(m.noise_deg)), rng_(m.seed) {}

  double time(long k) const { return t0_ + double(k) * period_; }
  // The newest sample available at time x (-1: none yet).
  long newest_at(double x) const {
    const double k = std::floor((x - t0_ - delay_) / period_ + kEps);
    return k < 0 ? -1 : long(k);
  }
  const TimedOrientation& sample(long k) {
    while (long(samples_.size()) <= k) {
      const long i = long(samples_.size());
      DQuat q = trace_.orientation(time(i));
      if (sigma_ > 0) q = glm::normalize(from_rotation_vector(DVec3(gauss(), gauss(), gauss()) * sigma_) * q);
      samples_.push_back({time(i), q});
    }
    return samples_[size_t(k)];
  }

 private:
  // Box-Muller on the 64-bit Mersenne Twister: the same numbers on every platform.
  double gauss() {
    if (has_spare_) return has_spare_ = false, spare_;
    const double u1 = (double(rng_() >> 11) + 0.5) * 0x1.0p-53, u2 = double(rng_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPiD * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * kPiD * u2);
  }

  const HeadTrace& trace_;
  double t0_, period_, delay_, sigma_;
  std::mt19937_64 rng_;
  bool has_spare_ = false;
  double spare_ = 0;
  std::vector<TimedOrientation> samples_;
};

struct Render {
  double start = 0, end = 0, visible = 0;  // visible: swap time (vsync, or the end without vsync)
  long k = 0;                              // tracker sample used
  double snapshot_s = 0;
  double horizon_s = 0;
  DQuat shown{1, 0, 0, 0};
  bool displayed = false;
};

}  // namespace

const char* warp_kind_name(WarpKind k) {
  return k == WarpKind::none ? "none" : k == WarpKind::rotation ? "rotation" : "depth";
}

Expected<WarpKind> parse_warp_kind(const std::string& name) {
  for (WarpKind k : {WarpKind::none, WarpKind::rotation, WarpKind::depth})
    if (name == warp_kind_name(k)) return k;
  return make_error("warp: unknown kind '" + name + "' (expected none|rotation|depth)");
}

Status validate(const LatencySettings& s) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  if (!positive(s.tracker.rate_hz) || s.tracker.rate_hz > 100000)
    return make_error("tracker rate: " + num(s.tracker.rate_hz) + " Hz is not in (0, 100000]");
  if (!std::isfinite(s.tracker.delay_ms) || s.tracker.delay_ms < 0 || s.tracker.delay_ms > 1000)
    return make_error("tracker delay: " + num(s.tracker.delay_ms) + " ms is not in [0, 1000]");
  if (!std::isfinite(s.tracker.noise_deg) || s.tracker.noise_deg < 0 || s.tracker.noise_deg > 10)
    return make_error("tracker noise: " + num(s.tracker.noise_deg) + " deg is not in [0, 10]");
  if (!s.vwg.synchronized && (!positive(s.vwg.rate_hz) || s.vwg.rate_hz > 10000))
    return make_error("VWG rate: " + num(s.vwg.rate_hz) + " Hz is not in (0, 10000]");
  // At least 1 us: the render loop advances by render_ms, and below about 1e-9 refreshes the
  // step vanishes against the absolute time (found by fuzz_trace's review; the CLI's bound).
  if (!std::isfinite(s.render_ms) || s.render_ms < 0.001 || s.render_ms > 10000)
    return make_error("render time: " + num(s.render_ms) + " ms is not in [0.001, 10000]");
  if (!positive(s.display.refresh_hz) || s.display.refresh_hz > 1000)
    return make_error("display refresh: " + num(s.display.refresh_hz) + " Hz is not in (0, 1000]");
  if (!(s.display.photon_point >= 0 && s.display.photon_point <= 1))
    return make_error("photon point: " + num(s.display.photon_point) + " is not in [0, 1] (a fraction of the scan-out)");
  if (!s.prediction.auto_horizon && (!std::isfinite(s.prediction.horizon_ms) || std::abs(s.prediction.horizon_ms) > 1000))
    return make_error("prediction horizon: " + num(s.prediction.horizon_ms) + " ms is not in [-1000, 1000]");
  const FilterGains& g = s.prediction.gains;
  if (!(g.alpha > 0 && g.alpha <= 1) || !(g.beta >= 0 && g.beta < 2))
    return make_error("filter gains: alpha " + num(g.alpha) + " must be in (0, 1], beta " + num(g.beta) + " in [0, 2)");
  if (s.warp.kind != WarpKind::none) {
    if (!s.display.vsync) return make_error("warp: needs vsync (it runs warp_ms before each vsync)");
    if (!positive(s.warp.warp_ms) || s.warp.warp_ms >= 1e3 / s.display.refresh_hz)
      return make_error("warp time: " + num(s.warp.warp_ms) + " ms is not in (0, one refresh: " +
                        num(1e3 / s.display.refresh_hz) + " ms)");
  }
  if (!positive(s.duration_s) || s.duration_s > 3600)
    return make_error("duration: " + num(s.duration_s) + " s is not in (0, 3600]");
  return ok_status();
}

Stats stats_of(std::vector<double> v) {
  Stats st;
  if (v.empty()) return st;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  st.mean = sum / double(v.size());
  auto pct = [&](double p) {
    const double idx = p * double(v.size() - 1);
    const size_t i = size_t(std::floor(idx));
    const size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (v[j] - v[i]) * (idx - double(i));
  };
  st.p50 = pct(0.5);
  st.p99 = pct(0.99);
  st.max = v.back();
  return st;
}

Expected<LatencyResult> simulate(const HeadTrace& trace, const LatencySettings& s) {
  if (Status st = validate(s); !st.ok()) return make_error(st.error());
  const double t0 = trace.start_s;
  const double t_end = t0 + std::min(s.duration_s, trace.end_s - t0);
  const double P = 1.0 / s.display.refresh_hz, R = s.render_ms * 1e-3, d = s.tracker.delay_ms * 1e-3;
  const double f = s.display.photon_point;
  Tracker tracker(trace, s.tracker, t0);
  Predictor predictor(s.prediction.predictor, s.prediction.gains);
  long fed = -1;  // the newest sample given to the predictor

  LatencyResult result;
  result.settings = s;
  result.trace = trace.name;
  LatencySummary& sum = result.summary;

  // Renders, in order.
  std::vector<Render> renders;
  long prev_snapshot = -1;
  auto start_render = [&](double start) {
    Render r;
    r.start = start;
    r.end = start + R;
    long snapshot = -1;
    if (s.vwg.synchronized) {
      r.k = tracker.newest_at(start);
      r.snapshot_s = start;
    } else {
      // The newest free-running snapshot j at the request, holding the newest sample at t_j.
      snapshot = long(std::floor((start - t0) * s.vwg.rate_hz + kEps));
      r.snapshot_s = t0 + double(snapshot) / s.vwg.rate_hz;
      r.k = tracker.newest_at(r.snapshot_s);
      if (r.k < 0) r.k = 0;  // the first snapshots before any sample show the first one
      if (prev_snapshot >= 0 && snapshot == prev_snapshot) ++sum.repeated_snapshots;
      if (prev_snapshot >= 0 && snapshot > prev_snapshot + 1) sum.skipped_snapshots += int(snapshot - prev_snapshot - 1);
      prev_snapshot = snapshot;
    }
    if (r.k < tracker.newest_at(start)) ++sum.stale_snapshots;
    // When the frame will show: the vsync after its end, or (no vsync) its end.
    if (s.display.vsync) {
      const double m_swap = std::ceil((r.end - t0) / P - kEps);
      r.visible = t0 + m_swap * P;
    } else {
      r.visible = r.end;
    }
    const double m_photon = std::ceil((r.visible - t0) / P - f - kEps);
    const double expected_photon = t0 + (m_photon + f) * P;
    const double t_k = tracker.time(r.k);
    r.horizon_s = s.prediction.predictor == PredictorKind::none ? 0.0
                  : s.prediction.auto_horizon                   ? expected_photon - t_k
                                                                : s.prediction.horizon_ms * 1e-3;
    while (fed < r.k) predictor.push(tracker.sample(++fed));
    r.shown = predictor.predict(r.horizon_s);
    renders.push_back(r);
  };
  // The first render: at the first vsync (or instant) a tracker sample is available.
  double start = s.display.vsync ? t0 + std::ceil(d / P - kEps) * P : t0 + d;
  while (start <= t_end) {
    start_render(start);
    start = s.display.vsync ? renders.back().visible : renders.back().end;
  }
  sum.renders = int(renders.size());

  // Refreshes: each shows the newest render swapped in by its vsync (or by its photon point).
  const bool warping = s.warp.kind != WarpKind::none;
  Predictor warp_predictor(s.prediction.predictor, s.prediction.gains);
  long warp_fed = -1;
  size_t next = 0;
  long shown = -1;
  for (long m = 0;; ++m) {
    const double vsync = t0 + double(m) * P, photon = t0 + (double(m) + f) * P;
    if (photon > t_end + kEps * P) break;
    const double cutoff = (s.display.vsync ? vsync : photon) + kEps * P;
    while (next < renders.size() && renders[next].visible <= cutoff) ++next;
    if (next == 0) continue;  // nothing rendered yet
    const long idx = long(next) - 1;
    Render& r = renders[size_t(idx)];
    FrameRecord rec;
    rec.refresh = int(m);
    rec.frame = int(idx);
    rec.repeated = idx == shown;
    shown = idx;
    r.displayed = true;
    rec.photon_s = photon;
    rec.sample_s = tracker.time(r.k);
    rec.snapshot_s = r.snapshot_s;
    rec.render_start_s = r.start;
    rec.render_end_s = r.end;
    rec.horizon_ms = r.horizon_s * 1e3;
    const double on_screen = s.display.vsync ? vsync : std::max(vsync, r.end);
    rec.tracker_delay_ms = d * 1e3;
    rec.vwg_wait_ms = (r.start - (rec.sample_s + d)) * 1e3;
    rec.render_ms = (r.end - r.start) * 1e3;
    rec.vsync_wait_ms = (on_screen - r.end) * 1e3;
    rec.scanout_ms = (photon - on_screen) * 1e3;
    rec.latency_ms = (photon - rec.sample_s) * 1e3;
    rec.shown = rec.rendered = r.shown;
    rec.truth = trace.orientation(photon);
    rec.error_deg = rec.render_error_deg = angle_between_deg(rec.shown, rec.truth);
    rec.render_latency_ms = rec.latency_ms;
    if (warping) {
      // The warp: warp_ms before this vsync, to the newest sample then (validate: vsync on).
      const double warp_start = vsync - s.warp.warp_ms * 1e-3;
      const long k = std::max(tracker.newest_at(warp_start), r.k);
      while (warp_fed < k) warp_predictor.push(tracker.sample(++warp_fed));
      const double t_k = tracker.time(k);
      const double horizon = s.prediction.predictor == PredictorKind::none ? 0.0
                             : s.prediction.auto_horizon                   ? photon - t_k
                                                                           : s.prediction.horizon_ms * 1e-3;
      rec.warped = true;
      rec.warp_sample_s = t_k;
      rec.warp_horizon_ms = horizon * 1e3;
      rec.warp_ms = s.warp.warp_ms;
      rec.shown = warp_predictor.predict(horizon);
      rec.error_deg = angle_between_deg(rec.shown, rec.truth);
      rec.latency_ms = (photon - t_k) * 1e3;
      rec.vwg_wait_ms = (warp_start - (t_k + d)) * 1e3;
      rec.render_ms = 0;
      rec.vsync_wait_ms = 0;
    }
    result.frames.push_back(rec);
  }
  if (result.frames.empty())
    return make_error(trace.name + ": " + num(t_end - t0) + " s of trace is too short for one displayed frame");

  // The summary.
  std::vector<double> lat, err, judder;
  double true_steps = 0;
  for (size_t i = 0; i < result.frames.size(); ++i) {
    const FrameRecord& r = result.frames[i];
    lat.push_back(r.latency_ms);
    err.push_back(r.error_deg);
    sum.repeated_frames += r.repeated;
    if (i > 0 && result.frames[i - 1].refresh + 1 == r.refresh) {
      const FrameRecord& p = result.frames[i - 1];
      const double shown_step = angle_between_deg(p.shown, r.shown), true_step = angle_between_deg(p.truth, r.truth);
      judder.push_back(shown_step - true_step);
      true_steps += true_step;
    }
  }
  for (const Render& r : renders) sum.dropped_frames += !r.displayed && r.visible <= result.frames.back().photon_s;
  sum.refreshes = int(result.frames.size());
  sum.latency_ms = stats_of(lat);
  sum.error_deg = stats_of(err);
  if (!judder.empty()) {
    double mean = 0, var = 0;
    for (double x : judder) mean += x;
    mean /= double(judder.size());
    for (double x : judder) var += (x - mean) * (x - mean);
    sum.judder_deg = std::sqrt(var / double(judder.size()));
    sum.mean_true_step_deg = true_steps / double(judder.size());
  }
  return result;
}

Expected<std::vector<double>> error_against_horizon(const HeadTrace& trace, LatencySettings settings,
                                                    const std::vector<double>& horizons_ms) {
  std::vector<double> errors;
  settings.prediction.auto_horizon = false;
  for (double h : horizons_ms) {
    settings.prediction.horizon_ms = h;
    Expected<LatencyResult> r = simulate(trace, settings);
    if (!r.ok()) return make_error(r.error());
    errors.push_back(r->summary.error_deg.mean);
  }
  return errors;
}

}  // namespace rlab::latency
