// LAB12 latency: the lab's table (constant-angular-velocity prediction on quaternions, the
// angle between two orientations, the VWG snapshot a render uses, the vsync a finished frame
// is swapped in at) and the readable path: the motion-to-photon simulation of
// core/rlab/latency/pipeline.h, event by event, calling the table.
//
// Sources: the lecture slides "Improving Latency and Frame Rates" (the stages, vsync, "a
// fresh VWG snapshot at each render request"); LaValle, "Virtual Reality", ch. 7.4 and ch. 9.1;
// LaValle, Yershova, Katsev, Antonov, "Head tracking for the Oculus Rift", ICRA 2014.
//
// The slide's loop, per render request at time s:
//   snapshot  = the VWG's state at s (synchronised) or its newest tick at or before s
//   sample k  = the newest tracker sample available at the snapshot
//   pose      = predict(samples .. k, horizon = expected photon time - t_k)
//   render    takes render_ms; the frame is swapped in at the first vsync at or after its end
//   photons   at photon_point of the refresh that shows it; error = angle(pose, truth(photons))
//
// Numeric contract: with the reference table, simulate_readable() equals core's simulate()
// bit for bit (every FrameRecord field and the summary), for the predictors none and
// velocity (the table's LAB12.1); acceleration and filter use core's Predictor, the rest of
// the loop still the table's. Tested in tests/test_lab_paths.cpp.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/latency/pipeline.h>
#include <rlab/scene/scene.h>

namespace rlab::lab {

using latency::DQuat;
using latency::DVec3;
using latency::DisplayModel;
using latency::TimedOrientation;
using latency::VwgModel;

struct LatencyLab {
  // LAB12.1 The orientation at b.t + horizon_s under constant angular velocity: omega is the
  // world-frame rotation vector of the step a -> b, log(b.q a.q^-1), divided by (b.t - a.t);
  // the prediction is exp(omega horizon_s) b.q, unit length. a.t < b.t.
  DQuat (*predict_constant_velocity)(const TimedOrientation& a, const TimedOrientation& b, double horizon_s);
  // LAB12.2 The angle in degrees (0..180) of the rotation between orientations a and b (unit
  // quaternions; q and -q are the same orientation): 2 atan2(|v|, |w|) of a^-1 b, accurate
  // for tiny angles (1e-6 degrees to 1e-3 relative), never NaN for unit inputs.
  double (*angle_between_deg)(const DQuat& a, const DQuat& b);
  // LAB12.3 The time of the VWG snapshot a render requested at request_s uses: synchronised,
  // a fresh one at the request (request_s itself); free-running (ticks at t0 + j / rate_hz),
  // the newest tick at or before the request: j = floor((request_s - t0) rate_hz + 1e-9)
  // (a tick within 1e-9 periods counts as at the request).
  double (*snapshot_time)(const VwgModel& vwg, double t0, double request_s);
  // LAB12.4 When a frame whose render ends at render_end_s goes on screen: with vsync, the
  // first vsync (t0 + m / refresh_hz) at or after the end, m = ceil((end - t0) refresh_hz -
  // 1e-9); without vsync, the end itself (the swap tears into the scan-out).
  double (*swap_time)(const DisplayModel& display, double t0, double render_end_s);
};

// The motion-to-photon simulation calling `table` (see the header comment). Errors: the
// settings' (latency::validate), a trace too short for one displayed frame, or a table
// function that breaks the loop (a frame swapped in before its render ended, a snapshot
// after its request), naming the function and its arguments.
Expected<latency::LatencyResult> simulate_readable(const latency::HeadTrace& trace,
                                                   const latency::LatencySettings& settings, const LatencyLab& table);

// The lab's picture: the refresh on screen at show_s of `trace_name` through the settings;
// the scene rendered by the z-buffer with the camera turned by the orientation the pipeline
// shows (camera.orientation * shown, about its position). Frame::extra: "error_deg",
// "latency_ms", "photon_s".
struct LatencyView {
  std::string trace_name = "fast-yaw";
  double show_s = 0.562;  // mid-sweep (about 280 deg/s); the render shown started between two 60 Hz VWG ticks
  latency::LatencySettings settings;  // the lab's defaults: velocity prediction, 90 Hz, 5 ms
  LatencyView();
};
Expected<Frame> render_latency_view(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                    const LatencyLab& table, const LatencyView& view = LatencyView());

}  // namespace rlab::lab
