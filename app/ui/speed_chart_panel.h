// The "Speed vs accuracy" window (issue 15, item 7): for the current scene and camera, every
// alternative of view A's settings -- algorithm, anti-aliasing pattern and count, uniform LOD
// level where the scene has LOD -- as a point (median frame time, RMSE against the 16 x 16
// supersampled reference of the same view), measured by core's sweep
// (core/rlab/sampling/speed_sweep.h) on a background thread (speed_sweep_worker.h), drawn
// with ImGui's draw lists: frame time on a log axis with the 11.1 ms (90 FPS) line, error
// on a linear axis from 0, points coloured by family and shaped by pattern, the frontier
// (the points no other point beats in both), a legend. View A's current settings are
// ringed; hovering a point shows its settings and figures, clicking it applies them to
// view A (algorithm, pattern, count, LOD level). Opened from the anti-aliasing controls or
// with --speed-chart (which also starts the sweep).
#pragma once

#include "app_state.h"
#include "lod_panel.h"
#include "speed_sweep_worker.h"

#include <imgui.h>

#include <memory>
#include <optional>
#include <string>

namespace rlab::ui {

class SpeedChartPanel {
 public:
  // open: --speed-chart (the window open and its sweep started on the first update).
  SpeedChartPanel(AppState& state, LodPanel& lod, bool open) : state_(state), lod_(lod), open_(open), autostart_(open) {}
  void update();       // once per UI frame: start the first sweep, take a finished one
  void draw_button();  // in the anti-aliasing controls: opens the window
  void draw();         // the window, when open
  // Closed, or its sweep has finished or failed (a scripted run waits for it).
  bool settled() const;
  void print_summary() const;  // the summary lines of a scripted run

 private:
  SweepJob make_job() const;
  void start();
  bool stale() const;  // the sweep's view (scene, camera, size, shading) is no longer the current one
  int current_lod_level() const;
  int current_point() const;
  void apply(const SweepPoint& p);
  void draw_controls();
  void draw_chart(ImVec2 size);
  void draw_legend(ImDrawList* dl, ImVec2 at, float width);

  AppState& state_;
  LodPanel& lod_;
  bool open_ = false;
  bool autostart_ = false;
  std::unique_ptr<SpeedSweepWorker> worker_;
  uint64_t next_id_ = 1;
  std::optional<SweepJob> running_;          // submitted, not finished
  SweepJob job_;                             // the inputs of sweep_
  std::shared_ptr<const SpeedSweep> sweep_;
  std::string error_;
  int scale_index_ = 0;                      // sweep at 1, 1/2 or 1/4 of view A's size
  int rounds_ = 3;
  bool lod_on_ = false;                      // LOD levels even on a small scene
};

}  // namespace rlab::ui
