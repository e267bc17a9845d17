// LAB12's readable path; see latency_lab.h. Lecture, "Improving Latency and Frame Rates";
// LaValle, "Virtual Reality", ch. 7.4. The loop is core's simulate() (latency/pipeline.cpp)
// line for line, with the table's functions where the lab's four steps are.
#include <rlab/lab/latency_lab.h>

#include <rlab/base/render.h>
#include <rlab/base/timing.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace rlab::lab {

using namespace rlab::latency;

namespace {

constexpr double kEps = 1e-9;  // in periods, as in pipeline.cpp

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

// The tracker: sample k measures the trace at t0 + k / rate (plus the seeded noise, the same
// sequence as core's), available delay_ms later.
class Tracker {
 public:
  Tracker(const HeadTrace& trace, const TrackerModel& m, double t0)
      : trace_(trace), t0_(t0), period_(1.0 / m.rate_hz), delay_(m.delay_ms * 1e-3),
        sigma_(radians(m.noise_deg)), rng_(m.seed) {}

  double time(long k) const { return t0_ + double(k) * period_; }
  long newest_at(double x) const {  // the newest sample available at time x (-1: none)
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
  double gauss() {  // Box-Muller on the 64-bit Mersenne Twister, as core's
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
  double start = 0, end = 0, visible = 0;
  long k = 0;
  double snapshot_s = 0, horizon_s = 0;
  DQuat shown{1, 0, 0, 0};
  bool displayed = false;
};

// The pose a render shows: the table's constant velocity (LAB12.1) on the last two samples,
// the last sample without prediction, core's Predictor for the other models.
class Prediction {
 public:
  Prediction(const PredictionSettings& p, const LatencyLab& table)
      : kind_(p.predictor), table_(table), core_(p.predictor, p.gains) {}
  void push(const TimedOrientation& s) {
    last_[0] = last_[1];
    last_[1] = s;
    ++count_;
    core_.push(s);
  }
  DQuat predict(double horizon_s) const {
    if (kind_ == PredictorKind::none) return last_[1].q;
    if (kind_ == PredictorKind::velocity)
      return count_ >= 2 ? table_.predict_constant_velocity(last_[0], last_[1], horizon_s) : last_[1].q;
    return core_.predict(horizon_s);
  }

 private:
  PredictorKind kind_;
  const LatencyLab& table_;
  Predictor core_;
  TimedOrientation last_[2];
  long count_ = 0;
};

}  // namespace

Expected<LatencyResult> simulate_readable(const HeadTrace& trace, const LatencySettings& s, const LatencyLab& table) {
  if (!table.predict_constant_velocity || !table.angle_between_deg || !table.snapshot_time || !table.swap_time)
    return make_error("lab 12: the table has an empty entry");
  if (Status st = validate(s); !st.ok()) return make_error(st.error());
  const double t0 = trace.start_s;
  const double t_end = t0 + std::min(s.duration_s, trace.end_s - t0);
  const double P = 1.0 / s.display.refresh_hz, R = s.render_ms * 1e-3, d = s.tracker.delay_ms * 1e-3;
  const double f = s.display.photon_point;
  Tracker tracker(trace, s.tracker, t0);
  Prediction predictor(s.prediction, table);
  long fed = -1;

  LatencyResult result;
  result.settings = s;
  result.trace = trace.name;
  LatencySummary& sum = result.summary;

  // The renders: each one requested when the previous one is swapped in (vsync) or ends.
  std::vector<Render> renders;
  long prev_snapshot = -1;
  double start = s.display.vsync ? t0 + std::ceil(d / P - kEps) * P : t0 + d;
  while (start <= t_end) {
    Render r;
    r.start = start;
    r.end = start + R;
    // LAB12.3: the VWG snapshot, and the newest tracker sample it holds.
    r.snapshot_s = table.snapshot_time(s.vwg, t0, start);
    if (!std::isfinite(r.snapshot_s))
      return make_error("LAB12.3 snapshot_time(request " + num(start) + ") returned " + num(r.snapshot_s));
    r.k = std::max(0L, tracker.newest_at(r.snapshot_s));
    if (!s.vwg.synchronized) {
      const long snapshot = long(std::llround((r.snapshot_s - t0) * s.vwg.rate_hz));
      if (prev_snapshot >= 0 && snapshot == prev_snapshot) ++sum.repeated_snapshots;
      if (prev_snapshot >= 0 && snapshot > prev_snapshot + 1) sum.skipped_snapshots += int(snapshot - prev_snapshot - 1);
      prev_snapshot = snapshot;
    }
    if (r.k < tracker.newest_at(start)) ++sum.stale_snapshots;
    // LAB12.4: when the frame goes on screen, and the photon time the prediction aims at.
    r.visible = table.swap_time(s.display, t0, r.end);
    if (!(r.visible >= r.end))
      return make_error("LAB12.4 swap_time(render end " + num(r.end) + ") returned " + num(r.visible) +
                        ": a frame cannot go on screen before its render ends");
    const double m_photon = std::ceil((r.visible - t0) / P - f - kEps);
    const double expected_photon = t0 + (m_photon + f) * P;
    const double t_k = tracker.time(r.k);
    r.horizon_s = s.prediction.predictor == PredictorKind::none ? 0.0
                  : s.prediction.auto_horizon                   ? expected_photon - t_k
                                                                : s.prediction.horizon_ms * 1e-3;
    // LAB12.1: the pose, predicted to the horizon from the samples up to k.
    while (fed < r.k) predictor.push(tracker.sample(++fed));
    r.shown = predictor.predict(r.horizon_s);
    renders.push_back(r);
    start = s.display.vsync ? r.visible : r.end;
  }
  sum.renders = int(renders.size());

  // The refreshes: each shows the newest render swapped in by its vsync (or photon point).
  size_t next = 0;
  long shown = -1;
  for (long m = 0;; ++m) {
    const double vsync = t0 + double(m) * P, photon = t0 + (double(m) + f) * P;
    if (photon > t_end + kEps * P) break;
    const double cutoff = (s.display.vsync ? vsync : photon) + kEps * P;
    while (next < renders.size() && renders[next].visible <= cutoff) ++next;
    if (next == 0) continue;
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
    rec.shown = r.shown;
    rec.truth = trace.orientation(photon);
    rec.error_deg = table.angle_between_deg(rec.shown, rec.truth);  // LAB12.2
    result.frames.push_back(rec);
  }
  if (result.frames.empty())
    return make_error(trace.name + ": " + num(t_end - t0) + " s of trace is too short for one displayed frame");

  // The summary, as core's.
  std::vector<double> lat, err, judder;
  double true_steps = 0;
  for (size_t i = 0; i < result.frames.size(); ++i) {
    const FrameRecord& r = result.frames[i];
    lat.push_back(r.latency_ms);
    err.push_back(r.error_deg);
    sum.repeated_frames += r.repeated;
    if (i > 0 && result.frames[i - 1].refresh + 1 == r.refresh) {
      const FrameRecord& p = result.frames[i - 1];
      const double shown_step = table.angle_between_deg(p.shown, r.shown);
      const double true_step = table.angle_between_deg(p.truth, r.truth);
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

LatencyView::LatencyView() {
  settings.prediction.predictor = PredictorKind::velocity;
  settings.duration_s = 1.0;
}

Expected<Frame> render_latency_view(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                    const LatencyLab& table, const LatencyView& view) {
  const auto start = Clock::now();
  Expected<HeadTrace> trace = builtin_trace(view.trace_name);
  if (!trace) return make_error(trace.error());
  Expected<LatencyResult> sim = simulate_readable(*trace, view.settings, table);
  if (!sim) return make_error(sim.error());
  const FrameRecord* rec = &sim->frames.front();
  for (const FrameRecord& r : sim->frames)
    if (r.photon_s <= trace->start_s + view.show_s) rec = &r;
  const double sim_ms = ms_since(start);
  Camera turned = camera;
  const DQuat& q = rec->shown;
  turned.orientation = glm::normalize(camera.orientation * Quat(float(q.w), float(q.x), float(q.y), float(q.z)));
  RenderSettings rs = settings;
  rs.algorithm = "zbuffer";
  Expected<Frame> frame = render(scene, turned, rs);
  if (!frame) return frame;
  frame->extra["error_deg"] = rec->error_deg;
  frame->extra["latency_ms"] = rec->latency_ms;
  frame->extra["photon_s"] = rec->photon_s;
  frame->extra["simulate_ms"] = sim_ms;
  return frame;
}

}  // namespace rlab::lab
