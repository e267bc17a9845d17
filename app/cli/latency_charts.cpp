#include "latency_charts.h"

#include <rlab/image/plot.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace rlab::cli {

using namespace rlab::latency;

namespace {

std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

// Pitch of the view direction (deg), for the timeline of nodding traces.
double pitch_deg(const DQuat& q) {
  const DVec3 f = q * DVec3(0, 0, -1);
  return degrees(std::asin(std::clamp(f.y, -1.0, 1.0)));
}

// Unwraps a heading series so a full turn does not jump by 360 degrees.
void unwrap(std::vector<double>& a) {
  for (size_t i = 1; i < a.size(); ++i) {
    while (a[i] - a[i - 1] > 180) a[i] -= 360;
    while (a[i] - a[i - 1] < -180) a[i] += 360;
  }
}

}  // namespace

Expected<HorizonSweep> sweep_horizons(const HeadTrace& trace, const LatencySettings& settings,
                                      const std::vector<double>& horizons_ms) {
  HorizonSweep sweep;
  sweep.horizons_ms = horizons_ms;
  for (PredictorKind p : all_predictors()) {
    LatencySettings s = settings;
    s.prediction.predictor = p;
    Expected<std::vector<double>> e = error_against_horizon(trace, s, horizons_ms);
    if (!e.ok()) return make_error(e.error());
    sweep.mean_error_deg.push_back(*e);
  }
  return sweep;
}

Expected<std::vector<FileContent>> latency_charts(const HeadTrace& trace, const LatencyResult& result,
                                                  const HorizonSweep& sweep, const std::string& dir) {
  namespace fs = std::filesystem;
  const LatencySettings& s = result.settings;
  const std::string name = fs::path(trace.name).filename().string();  // a CSV's file name, not its path
  const std::string setup = fixed(s.display.refresh_hz, 0) + " Hz, render " + fixed(s.render_ms, 1) + " ms, tracker " +
                            fixed(s.tracker.rate_hz, 0) + " Hz + " + fixed(s.tracker.delay_ms, 1) + " ms" +
                            (s.vwg.synchronized ? "" : ", VWG " + fixed(s.vwg.rate_hz, 0) + " Hz");
  std::vector<plot::Canvas> charts;
  std::vector<std::string> names;

  // Error against the horizon, one line per predictor.
  {
    plot::LineChart c;
    c.title = name + ": mean error vs horizon (latency " + fixed(result.summary.latency_ms.mean, 1) + " ms)";
    c.x_label = "prediction horizon (ms)";
    c.y_label = "mean angular error (deg)";
    std::vector<PredictorKind> kinds = all_predictors();
    for (size_t p = 0; p < kinds.size() && p < sweep.mean_error_deg.size(); ++p)
      c.series.push_back({predictor_name(kinds[p]), sweep.horizons_ms, sweep.mean_error_deg[p], plot::palette(int(p)), 3});
    c.x_min = sweep.horizons_ms.front();
    c.x_max = sweep.horizons_ms.back();
    charts.push_back(plot::draw_line_chart(c));
    names.push_back("error_vs_horizon.png");
  }
  // Latency stacked by stage, the first frames.
  {
    plot::StackedBars b;
    b.title = "latency by stage (" + setup + ")";
    b.x_label = "displayed refresh";
    b.y_label = "ms";
    b.stages = {"tracker delay", "waiting for VWG", "render", "waiting for vsync", "scan-out to photons"};
    const size_t n = std::min<size_t>(result.frames.size(), 40);
    for (size_t i = 0; i < n; ++i) {
      const FrameRecord& f = result.frames[i];
      b.bars.push_back({f.tracker_delay_ms, f.vwg_wait_ms, f.render_ms, f.vsync_wait_ms, f.scanout_ms});
    }
    b.first_x = n ? result.frames.front().refresh : 0;
    b.reference_lines = {20.0};  // the lecture's 20 ms budget
    charts.push_back(plot::draw_stacked_bars(b));
    names.push_back("latency_stages.png");
  }
  // The timeline: true and shown heading (or pitch, when the trace mostly nods).
  std::vector<double> t, truth_yaw, shown_yaw, truth_pitch, shown_pitch, err;
  const double t_show = result.frames.front().photon_s + 3.0;
  for (const FrameRecord& f : result.frames) {
    if (f.photon_s > t_show) break;
    t.push_back(f.photon_s);
    truth_yaw.push_back(yaw_deg(f.truth));
    shown_yaw.push_back(yaw_deg(f.shown));
    truth_pitch.push_back(pitch_deg(f.truth));
    shown_pitch.push_back(pitch_deg(f.shown));
    err.push_back(f.error_deg);
  }
  unwrap(truth_yaw);
  unwrap(shown_yaw);
  auto range = [](const std::vector<double>& v) {
    auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return v.empty() ? 0.0 : *hi - *lo;
  };
  const bool use_pitch = range(truth_pitch) > range(truth_yaw);
  const std::string pred = std::string(predictor_name(s.prediction.predictor)) +
                           (s.prediction.predictor == PredictorKind::none ? ""
                            : s.prediction.auto_horizon                   ? ", auto horizon"
                                                                          : ", " + fixed(s.prediction.horizon_ms, 1) + " ms");
  {
    plot::LineChart c;
    c.title = name + ": true and shown " + (use_pitch ? "pitch" : "yaw") + ", predict " + pred;
    c.x_label = "time (s)";
    c.y_label = use_pitch ? "pitch (deg)" : "yaw (deg)";
    c.series.push_back({"true", t, use_pitch ? truth_pitch : truth_yaw, {40, 40, 40}, 2});
    c.series.push_back({"shown", t, use_pitch ? shown_pitch : shown_yaw, plot::palette(1), 2});
    charts.push_back(plot::draw_line_chart(c));
    names.push_back("timeline.png");
  }
  {
    plot::LineChart c;
    c.title = name + ": error at photon time, predict " + pred;
    c.x_label = "time (s)";
    c.y_label = "error (deg)";
    c.series.push_back({"error", t, err, plot::palette(0), 2});
    charts.push_back(plot::draw_line_chart(c));
    names.push_back("error_timeline.png");
  }
  std::vector<FileContent> files;
  for (size_t i = 0; i < charts.size(); ++i) {
    Expected<Bytes> png = charts[i].encode_png();
    if (!png.ok()) return make_error(png.error());
    files.push_back({(fs::path(dir) / names[i]).string(), std::move(*png)});
  }
  return files;
}

}  // namespace rlab::cli
