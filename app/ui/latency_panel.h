// The Latency section of the controls column: a head trace (built-in, a CSV file, or the
// mouse as the head) played through the motion-to-photon model (core/rlab/latency/
// pipeline.h), with the tracker, the VWG, the render cost (set, or view A's measured frame
// time), the display and the predictor as widgets. It shows the stages of the frames on
// screen as a timeline, the latency and the angular error live, and in the views the shown
// view beside the true one: while it plays it turns the camera of view A to the orientation
// the pipeline shows at the playback time, and view B to the true one at that refresh's
// photon time (both about the scene camera's position), with the difference view.
//
// Sources: the lecture slides "Improving Latency and Frame Rates"; LaValle, "Virtual
// Reality", ch. 7.4. The numbers are core's simulate() (no model of its own here).
#pragma once

#include "app_state.h"
#include "views_panel.h"

#include <rlab/latency/pipeline.h>

#include <optional>
#include <string>
#include <vector>

namespace rlab::ui {

class LatencyPanel {
 public:
  LatencyPanel(AppState& state, ViewsPanel& views) : state_(state), views_(views) {}
  // --latency TRACE (a built-in name, a .csv path, or "mouse"): open with the panel playing;
  // TRACE@SECONDS: paused at that playback time.
  Status start(const std::string& spec);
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

  // Mouse as the head: the head's orientation each UI frame, the last few seconds.
  double mouse_clock_ = 0;
  std::vector<latency::HeadSample> mouse_samples_;
};

}  // namespace rlab::ui
