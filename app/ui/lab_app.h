// The lab window's frame loop (see docs/app.md for what the user sees). LabApp owns the
// shared state (app_state.h: scene, camera, settings, the slots A and B, the generation)
// and the panels, each of which owns its own state and reads the shared one:
//   controls_panel.h    the left column (and the sections of the panels below it hosts)
//   views_panel.h       the middle column: the views, zoom/pan, their pictures and maps
//   stats_panel.h       the right column: inspector_panel.h (with sample_view_panel.h and
//                       ray_inspector.h), frame rates, frame stats
//   algorithm_tools.h   the painters' counters, cycles, overlay and step-through
//   reference_panel.h   the error against the reference
//   window_export.h     the window's PNG and the command line; key_queue.h the key events
//
// Data flow per UI frame:
//   1. poll GLFW events (mouse, keys, dropped files)
//   2. if a render input changed (scene, camera, settings, a slot's algorithm) bump the
//      generation; give every slot a visible view needs whose request is older a job (its
//      worker keeps only the newest)
//   3. take finished frames, update the reference, rebuild the pictures of what changed
//      (colour, depth map, difference)
//   4. build the ImGui panels (controls, views, inspector and stats) and draw them
#pragma once

#include "algorithm_tools.h"
#include "app.h"
#include "app_state.h"
#include "controls_panel.h"
#include "inspector_panel.h"
#include "key_queue.h"
#include "latency_panel.h"
#include "lod_panel.h"
#include "photosphere_panel.h"
#include "ray_inspector.h"
#include "reference_panel.h"
#include "sample_view_panel.h"
#include "speed_chart_panel.h"
#include "stats_panel.h"
#include "views_panel.h"
#include "window_export.h"

#include <chrono>
#include <mutex>
#include <string>
#include <vector>

struct GLFWwindow;

namespace rlab::ui {

class LabApp {
 public:
  LabApp(GLFWwindow* window, const AppLaunch& launch);
  ~LabApp();
  // Loads the launch scene; the error names the scene.
  Status init();
  int run();

  void on_drop(int count, const char** paths);  // any thread
  void on_key_event(int key, int scancode, int action, int mods) { keys_.on_key_event(key, scancode, action, mods); }

 private:
  using Clock = std::chrono::steady_clock;

  void wait_or_poll();
  void open_dropped_files();
  void advance_clock();  // the UI frame time and the turntable
  void detect_changes();
  void schedule_renders();
  void collect_results();
  void accept_result(Slot& slot, RenderResult result);
  bool up_to_date() const;
  bool ready_to_quit(Clock::time_point now) const;
  void build_ui();
  void handle_shortcuts();
  void handle_key(int key);  // one key without modifiers
  bool walk(int key, bool shift);  // the arrows and Page Up / Down move the eye; false: not such a key
  void present(int* width, int* height);
  void print_summary();

  GLFWwindow* window_;
  AppLaunch launch_;
  AppState state_;

  // The panels (in the order they are built: each refers only to those above it).
  WindowExport export_;
  KeyQueue keys_;
  AlgorithmTools tools_;
  ReferencePanel reference_;
  SampleViewPanel sample_view_;
  RayInspector rays_;
  InspectorPanel inspector_;
  ViewsPanel views_;
  PhotospherePanel photosphere_;
  LatencyPanel latency_;
  LodPanel lod_;
  SpeedChartPanel speed_chart_;  // the "Speed vs accuracy" window
  StatsPanel stats_;
  ControlsPanel controls_;

  // Files dropped onto the window (GLFW's callback), opened by the loop.
  std::mutex drop_mutex_;
  std::vector<std::string> dropped_;

  // Change detection: the inputs of the current generation.
  uint64_t prev_scene_version_ = 0;
  RenderSettings prev_settings_;
  Camera prev_camera_;
  std::string prev_algorithms_;
  uint64_t prev_photosphere_version_ = 0;
  std::array<std::optional<Quat>, 2> prev_heads_;
  uint64_t prev_lod_version_ = 0;
  int prev_movie_frame_ = 0;

  // The loop and exit.
  Clock::time_point last_frame_time_;
  Clock::time_point start_time_;
  int frames_ = 0;
  bool quit_requested_ = false;
  Clock::time_point quit_time_;
};

}  // namespace rlab::ui
