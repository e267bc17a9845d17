// The motion-to-photon model: head tracker -> virtual-world generator (VWG) -> renderer ->
// display, simulated event by event over a head trace. Per displayed refresh: which head
// pose it shows, how old that pose is at photon time (split by stage), and the angle
// between the orientation shown and the true one at photon time.
//
// Sources: the lecture slides "Improving Latency and Frame Rates" (the stages, the display
// rates 60/72/90/120/240 Hz, vsync and scan-out, "a fresh VWG snapshot at each render
// request"); LaValle, "Virtual Reality", ch. 7.4 "Improving Latency and Frame Rates"
// (motion-to-photon latency, the 20 ms budget); LaValle et al., "Head tracking for the
// Oculus Rift", ICRA 2014 (prediction to the photon time).
//
// The model (all times in seconds from the trace's start t0; eps = 1e-9 period in every
// "at or before" comparison so that coinciding ticks, e.g. 30 and 90 Hz, count as equal):
//   tracker   sample k measures the orientation at t_k = t0 + k / tracker_hz (plus optional
//             Gaussian noise), available to the system at t_k + delay.
//   VWG       synchronised: at each render request it snapshots the newest available sample;
//             free-running: snapshot j at t0 + j / vwg_hz takes the newest available sample,
//             a render takes the newest snapshot at its request.
//   renderer  a render takes render_ms. The render uses the snapshot's orientation, or the
//             predictor's orientation at t_k + horizon (samples up to k).
//   display   vsync at t0 + m / refresh_hz; scan-out lasts one refresh; the photons of a
//             refresh are counted at photon_point (0.5: mid scan-out) of it: t0 + (m +
//             photon_point) / refresh_hz. With vsync (double buffering) a finished frame is
//             swapped in at the next vsync and the next render starts then (a frame that
//             misses a vsync leaves the previous frame on screen for another refresh);
//             without vsync renders run back to back and swap the moment they finish
//             (tearing): a refresh shows at its photon point the newest frame finished by then.
// Per refresh: latency = photon time - t_k = tracker_delay + vwg_wait + render + vsync_wait
// + scanout, where vwg_wait = render start - (t_k + delay), vsync_wait = the swap's vsync
// (or the swap, without vsync) - render end, scanout = photon time - max(vsync, swap).
//   warp      (optional; Mark, McMillan and Bishop 1997; the lecture's "Post-Rendering Image
//             Warp"; asynchronous time warp as VR runtimes do it) with vsync only: before
//             every refresh, warp_ms ahead of its vsync, the frame on screen is warped to the
//             newest tracker sample k' available then (repeated frames too), predicted to the
//             photon time by the same predictor (its own instance, fed up to k'; the horizon
//             photon time - t_k' with auto_horizon, else horizon_ms). The orientation shown is
//             the warp's target: a rotation warp re-maps any head rotation, so the model's
//             angular error is the same for the rotation and the depth warp (the depth warp
//             also fixes parallax, which is not an angular error, and costs more: its
//             warp_ms). Overscan is assumed to cover the turn (holes are not modelled).
//             Then latency = photon time - t_k' = tracker_delay + vwg_wait (the warp's start
//             - (t_k' + delay)) + warp + scanout, with render and vsync_wait 0; the rendered
//             frame's own age stays in render_latency_ms.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/latency/head_trace.h>
#include <rlab/latency/predict.h>

#include <vector>

namespace rlab::latency {

struct TrackerModel {
  double rate_hz = 1000;
  double delay_ms = 2;      // from the measured instant to the sample being available
  double noise_deg = 0;     // std-dev of the measurement's rotation error per axis
  unsigned seed = 1;        // of the noise
};

struct VwgModel {
  bool synchronized = true;  // a fresh snapshot at each render request
  double rate_hz = 60;       // free-running rate when not synchronised
};

struct DisplayModel {
  double refresh_hz = 90;
  bool vsync = true;
  double photon_point = 0.5;  // fraction of the scan-out at which photons are counted
};

struct PredictionSettings {
  PredictorKind predictor = PredictorKind::none;
  bool auto_horizon = true;   // horizon = the expected photon time - t_k of each frame
  double horizon_ms = 0;      // used when !auto_horizon
  FilterGains gains;
};

enum class WarpKind { none, rotation, depth };
const char* warp_kind_name(WarpKind k);                        // "none" | "rotation" | "depth"
Expected<WarpKind> parse_warp_kind(const std::string& name);  // one line naming the bad name

struct WarpModel {
  WarpKind kind = WarpKind::none;
  double warp_ms = 1.0;  // the warp's cost (renderlab bench warp measures it; the app its own)
};

struct LatencySettings {
  TrackerModel tracker;
  VwgModel vwg;
  double render_ms = 5;       // the renderer's frame time
  DisplayModel display;
  PredictionSettings prediction;
  WarpModel warp;
  double duration_s = 10;     // simulated time from the trace's start (at most its end)
};

// The lecture's display rates, and the settings' own checks (one line each, naming the
// setting): rates > 0, render_ms > 0, photon_point in [0, 1], duration > 0, a warp only with
// vsync and warp_ms in (0, one refresh), ...
inline constexpr double kDisplayRates[] = {60, 72, 90, 120, 240};
Status validate(const LatencySettings& settings);

struct FrameRecord {
  int refresh = 0;            // display refresh index m
  int frame = 0;              // the render shown (index in LatencyResult::renders order)
  bool repeated = false;      // the same render as the previous refresh showed
  double photon_s = 0;
  double sample_s = 0;        // t_k: the tracker sample the render used
  double snapshot_s = 0;      // when the VWG took that sample into its snapshot
  double render_start_s = 0, render_end_s = 0;
  double horizon_ms = 0;      // the prediction horizon the render used (0 without prediction)
  // Stages (ms), summing to latency_ms.
  double tracker_delay_ms = 0, vwg_wait_ms = 0, render_ms = 0, vsync_wait_ms = 0, scanout_ms = 0;
  double latency_ms = 0;      // photon_s - sample_s
  double error_deg = 0;       // angle between shown and truth
  DQuat shown{1, 0, 0, 0};    // the orientation on screen: the render's, or the warp's target
  DQuat truth{1, 0, 0, 0};    // the trace at photon_s
  // The warp (settings.warp.kind != none): the render's orientation (= shown without a
  // warp), the warp's sample time t_k' and prediction horizon, its cost (a stage of
  // latency_ms), and the age of the render's own sample at photon time.
  bool warped = false;
  DQuat rendered{1, 0, 0, 0};
  double warp_sample_s = 0, warp_horizon_ms = 0, warp_ms = 0;
  double render_latency_ms = 0;  // photon_s - t_k of the render (= latency_ms without a warp)
  double render_error_deg = 0;   // angle between rendered and truth (= error_deg without a warp)
};

struct Stats {
  double mean = 0, p50 = 0, p99 = 0, max = 0;  // percentiles interpolated between order statistics
};
Stats stats_of(std::vector<double> values);

struct LatencySummary {
  Stats latency_ms, error_deg;
  int refreshes = 0;          // records
  int renders = 0;            // frames rendered
  int repeated_frames = 0;    // refreshes showing the previous refresh's render again
  int dropped_frames = 0;     // renders never shown (without vsync, overtaken before the photon point)
  int stale_snapshots = 0;    // renders whose snapshot held an older sample than the newest available at the request
  int repeated_snapshots = 0; // renders using the same VWG snapshot as the previous render
  int skipped_snapshots = 0;  // VWG snapshots no render used
  double judder_deg = 0;      // std-dev over refreshes of (shown step - true step), degrees
  double mean_true_step_deg = 0;  // mean true frame-to-frame rotation, for scale
};

struct LatencyResult {
  LatencySettings settings;
  std::string trace;
  std::vector<FrameRecord> frames;  // one per refresh
  LatencySummary summary;
};

// Runs the model over trace. Errors: invalid settings, or a trace too short for one
// displayed frame.
Expected<LatencyResult> simulate(const HeadTrace& trace, const LatencySettings& settings);

// Mean error (deg) of settings with a fixed horizon, for each horizon (ms).
Expected<std::vector<double>> error_against_horizon(const HeadTrace& trace, LatencySettings settings,
                                                    const std::vector<double>& horizons_ms);

}  // namespace rlab::latency
