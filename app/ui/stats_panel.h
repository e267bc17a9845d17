// The right column: the pixel inspector, then frame times per stage, counters, and frame
// rates against the lecture's table (LaValle, Virtual Reality, fig. 6.17), with a line at
// 90 FPS, the rate of modern VR headsets.
#pragma once

#include "app_state.h"
#include "inspector_panel.h"
#include "views_panel.h"

#include <deque>

namespace rlab::ui {

class StatsPanel {
 public:
  StatsPanel(const AppState& state, const ViewsPanel& views, InspectorPanel& inspector)
      : state_(state), views_(views), inspector_(inspector) {}
  void record_frame(float seconds);  // the UI loop's last frame time
  // The rate of the last (up to) 240 UI frames taken together, and how many they are.
  double recent_fps() const;
  size_t recent_frames() const { return ui_fps_history_.size(); }
  void draw();

 private:
  void draw_frame_rates();
  void draw_frame_stats();
  void draw_slot_stats(const Slot& slot);
  void draw_cpu_times(const Slot& slot);
  void draw_fps_plot(const char* label, const std::deque<float>& history, float height);

  const AppState& state_;
  const ViewsPanel& views_;
  InspectorPanel& inspector_;
  std::deque<float> ui_fps_history_;
};

}  // namespace rlab::ui
