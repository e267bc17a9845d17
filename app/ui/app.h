// The interactive lab window (GLFW + Dear ImGui + OpenGL 3.3 core).
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/settings.h>

#include <optional>
#include <string>

namespace rlab::ui {

struct AppLaunch {
  std::string scene;              // built-in name or a .gltf/.glb/.obj path
  RenderSettings settings;        // initial settings (flags of `renderlab render` apply)
  std::optional<Camera> camera;   // from --camera render.json
  std::string screenshot;         // --screenshot FILE: write the window to FILE (PNG) ...
  int quit_after_frames = -1;     // --quit-after-frames N: ... and quit after N frames
                                  // (then waits, up to 60 s, until every view shows the
                                  // current settings, draws once more, saves and quits)
  bool turntable = false;         // --turntable: orbit the camera continuously (FPS demo)
  int step = -1;                  // --step K: painters' step-through on, K triangles drawn
  int inspect_x = -1, inspect_y = -1;  // --inspect X,Y: the pinned pixel of the inspector
  bool error_vs_reference = false;     // --error-vs-reference: the AA panel's checkbox on
  bool photosphere = false;            // --photosphere: A the scene, B its photosphere, |A - B|
  std::string panorama;                // --panorama FILE: the photosphere's panorama
  std::string latency;                 // --latency TRACE: the Latency section playing TRACE
  std::string latency_warp;            // --latency-warp KIND: its warp (none|rotation|depth)
  std::string latency_predict;         // --latency-predict KIND: its predictor
  std::string moviesphere;             // --moviesphere rig|turned: capture and play a moviesphere
  std::string lod;                     // --lod auto|N: view A levels of detail, B the full scene
  double lod_error_px = 1.0;           // --lod-error PIXELS
  double frame_budget_ms = 0;          // --frame-budget MS
  bool speed_chart = false;            // --speed-chart: the Speed vs accuracy window, swept at start
  std::string lab;                     // --lab NN: view A the implementation, B the reference
  std::string implementation = "student";  // --impl
};

// Runs the window until it is closed. Returns the process exit code. With no display, prints
// one line saying so (naming `renderlab render` as the headless alternative) and returns 1.
int run_app(const AppLaunch& launch);

}  // namespace rlab::ui
