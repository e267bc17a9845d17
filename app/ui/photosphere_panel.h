// The Photosphere section of the controls column: where the "photosphere" algorithm's
// panorama comes from (the scene captured by the spherical ray caster at a point, or a
// panorama file), and what it costs and misses: its re-sampling time against the other
// view's render time, and the parallax (the eye's distance from the capture point), which a
// panorama cannot show: move the camera away and the difference view grows.
#pragma once

#include "app_state.h"
#include "views_panel.h"

#include <string>

namespace rlab::ui {

class PhotospherePanel {
 public:
  PhotospherePanel(AppState& state, ViewsPanel& views) : state_(state), views_(views) {}
  void draw_section();
  // View A the scene (z-buffer), view B its photosphere, and their difference (--photosphere).
  void show_beside_scene();

 private:
  AppState& state_;
  ViewsPanel& views_;
  std::string path_box_;
};

}  // namespace rlab::ui
