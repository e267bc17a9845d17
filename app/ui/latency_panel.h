// The Latency section of the controls column: a head trace (built-in, a CSV file, or the
// mouse as the head) played through the motion-to-photon model (core/rlab/latency/
// pipeline.h), with the tracker, the VWG, the render cost (set, or view A's measured frame
// time), the display and the predictor as widgets. It shows the stages of the frames on
// screen as a timeline, the latency and the angular error live, and in the views the shown
// view beside the true one: while it plays it turns the camera of view A to the orientation
// the pipeline shows at the playback time, and view B to the true one at that refresh's
// photon time (both about the scene camera's position), with the difference view.
//
// With a warp (none | rotation | depth, the model's last-moment warp: pipeline.h) view A is
// what a warping display shows: the frame rendered at the render's pose (the predicted or
// stale one) with an overscan margin, on the section's own render worker, then warped on the
// UI thread to the pose the warp targets (core's warp_rotation_fast or warp_depth); view B
// stays the truth, the difference view between them. The warp's cost in the model is set,
// or the app's own warp time: for rotation the display warp's (display_warp.h, on the 8-bit
// eye buffer of the same source, timed beside the float warp the view shows).
//
// Sources: the lecture slides "Improving Latency and Frame Rates" and "Post-Rendering Image
// Warp"; LaValle, "Virtual Reality", ch. 7.4. The numbers are core's simulate() (no model of
// its own here).
#pragma once

#include "app_state.h"
#include "render_worker.h"
#include "views_panel.h"

#include <rlab/image/srgb8.h>
#include <rlab/latency/pipeline.h>
#include <rlab/warp/view.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rlab::ui {

class LatencyPanel {
 public:
  LatencyPanel(AppState& state, ViewsPanel& views) : state_(state), views_(views) {}
  // --latency TRACE (a built-in name, a .csv path, or "mouse"): open with the panel playing;
  // TRACE@SECONDS: paused at that playback time.
  // warp: "" or none|rotation|depth; predict: "" or a predictor name (--latency-warp,
  // --latency-predict).
  Status start(const std::string& spec, const std::string& warp = "", const std::string& predict = "");
  // Once per UI frame before the renders are scheduled: advance the playback, re-run the
  // model when an input changed, set the slots' head orientations.
  void update(double dt_s);
  void draw_section();
  // Stop moving (the window is about to save its screenshot and quit).
  void freeze() { frozen_ = true; }
  bool active() const { return active_; }
  void print_summary() const;  // one line for the window's summary on stdout

 private:
  enum class Source { builtin, file, mouse };
  Status load(Source source, const std::string& name);
  void stop();
  void resimulate();
  void update_mouse_trace(double now_s);
  const latency::FrameRecord* current() const;  // the refresh on screen at the playback time
  void draw_timeline(const latency::FrameRecord* now_rec);
  void draw_numbers(const latency::FrameRecord* now_rec);
  void draw_warp_settings();
  // View A with the warp: the source render at rec's render pose, warped to rec's shown pose.
  void update_warp(const latency::FrameRecord& rec);
  void release_view_a();  // view A back to its own worker

  AppState& state_;
  ViewsPanel& views_;

  bool active_ = false, playing_ = true, frozen_ = false;
  Source source_ = Source::builtin;
  std::string trace_name_ = "fast-yaw";
  std::string path_box_;
  std::string error_;
  latency::HeadTrace trace_;
  latency::LatencySettings settings_;
  bool measured_cost_ = false;  // the render cost is view A's measured frame time
  float speed_ = 1.0f;
  double t_ = 0;                // playback time from the trace's start, s
  double loop_s_ = 10;          // playback wraps after this long
  std::optional<latency::LatencyResult> result_;
  std::string simulated_key_;   // the inputs result_ was computed for

  // The warp's view A.
  float overscan_ = 0.15f;        // margin on each side, a fraction of the width and height
  bool measured_warp_ = false;    // the model's warp cost = the app's last warp time
  std::unique_ptr<RenderWorker> source_worker_;
  bool source_gpu_ = false;       // source_worker_ has the GPU backend
  uint64_t source_jobs_ = 0;      // jobs submitted (the job's generation field counts them)
  std::string source_key_;        // the inputs of the newest submitted job
  std::shared_ptr<const Frame> src_frame_;  // the newest finished source frame and its job
  RenderJob source_job_;
  std::string warped_key_;        // the inputs of view A's current warped frame
  double last_warp_ms_ = 0;       // the model's measured cost: the display warp (rotation) or the depth warp
  // Rotation: view A shows warp_rotation_fast's float frame (ids and depth for the difference
  // view and the inspector); what a display runs, the display warp on the 8-bit eye buffer
  // (display_warp.h), is timed beside it on the same source and target, and its time is the
  // cost shown and given to the model. The eye buffer is converted once a source frame.
  Rgba8Image eye_buffer_, display_out_;
  uint64_t eye_buffer_generation_ = ~uint64_t(0);  // source_job_.generation it was converted from
  double fast_warp_ms_ = 0, eye_buffer_ms_ = 0;

  // Mouse as the head: the head's orientation each UI frame, the last few seconds.
  double mouse_clock_ = 0;
  std::vector<latency::HeadSample> mouse_samples_;
};

}  // namespace rlab::ui
