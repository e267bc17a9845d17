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
  // While a moviesphere plays: advance its clock by dt seconds; when the frame changes, show
  // it and put the scene (view A) in the same instant of the animation.
  void advance(float dt);
  bool playing() const { return playing_; }
  // Captures the moviesphere at the camera (movie_frames_box_ frames) and plays it.
  void start_movie(pano::MovieMethod method);

 private:
  AppState& state_;
  ViewsPanel& views_;
  void draw_movie();
  void show_scene_at(int frame);
  std::string path_box_;
  bool playing_ = false;
  double movie_time_ = 0.0;
  int movie_frames_box_ = 24;
  int method_box_ = 1;  // MovieMethod: raycast, rig, turned
};

}  // namespace rlab::ui
