// The state every panel of the lab window reads: the scene, the camera, the render
// settings, the two slots A and B (each one algorithm on its own worker thread), the
// generation of the render inputs, the inspected pixel and the window-wide status line.
// LabApp owns the one AppState; a panel keeps a reference and writes only the fields its
// widgets edit (a setting, the camera, a light, a slot's algorithm, the pinned pixel).
#pragma once

#include "orbit_camera.h"
#include "render_worker.h"

#include <rlab/base/expected.h>
#include <rlab/base/render.h>

#include <array>
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rlab::ui {

inline constexpr const char* kGpuAlgorithm = "gl";
inline bool is_painter(const std::string& algorithm) { return algorithm.rfind("painter", 0) == 0; }
inline bool is_raycast(const std::string& algorithm) { return algorithm.rfind("raycast", 0) == 0; }
inline constexpr size_t kHistory = 240;  // frames kept for the FPS plots

// Appends v and keeps the last kHistory values.
void push_history(std::deque<float>& history, float v);

struct Slot {
  const char* label = "A";
  std::string algorithm = "zbuffer";
  std::unique_ptr<RenderWorker> worker;  // CPU algorithms, or the GPU in its own context
  bool gpu_worker = false;               // worker renders with the GPU backend
  uint64_t requested = 0;                // generation last submitted
  // The last finished frame and the job it came from.
  std::shared_ptr<const Frame> frame;
  RenderJob job;
  uint64_t shown = 0;  // generation of `frame` (or of the error)
  std::string error;
  double wall_ms = 0;
  uint64_t finished = 0;
  std::deque<float> fps_history;  // 1000 / total_ms of each finished frame
  // The Latency section's head orientation while it plays: the slot's camera is the
  // scene camera turned by it (camera.orientation * head), about the same position.
  std::optional<Quat> head;
  // The Latency section's warp: the section supplies the slot's frames (rendered at the
  // render's pose with an overscan, warped to the shown pose); the worker renders none.
  bool external = false;

  bool is_gpu() const { return algorithm == kGpuAlgorithm; }
  Camera camera() const;  // effective camera of the shown frame
};

// The pixel under inspection: hovered in a view this frame, or pinned by a click (or
// --inspect X,Y); the pin wins.
struct PixelPick {
  bool hover_valid = false;
  int hover_x = 0, hover_y = 0;
  bool pin_valid = false;
  int pin_x = 0, pin_y = 0;
};

struct AppState {
  // Scene.
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const WorldGeometry> world;
  std::string scene_name;  // built-in name or the path as opened (for the command line)
  uint64_t scene_version = 0;
  bool lights_edited = false;
  std::vector<Light> lights;  // edited copy of scene->lights
  std::string scene_error;
  std::vector<std::string> scene_warnings;

  // Settings and camera.
  RenderSettings settings;  // width/height are the base resolution (before the scale)
  float resolution_scale = 1.0f;
  Camera camera;
  Camera initial_camera;
  Orbit orbit;
  bool orbit_active = false;
  bool turntable = false;

  // The "photosphere" algorithm's source: by default the scene captured at its initial camera
  // position (set on every scene load); the Photosphere section moves it or names a file.
  PhotosphereSource photosphere;

  uint64_t generation = 1;  // bumped whenever a render input changes
  std::array<Slot, 2> slots;
  PixelPick pick;

  // Window-wide.
  std::string status;
  bool status_error = false;
  std::string save_dir = ".";
  float ui_scale = 1.0f;
  std::chrono::steady_clock::time_point active_until;  // the loop polls (doesn't wait) until then

  // Loads a built-in scene or a file; the error names it. The camera becomes the scene's.
  Status load_scene(const std::string& name_or_path, bool initial);
  // The path box and dropped files: a scene that does not load keeps the previous one and
  // leaves its error in scene_error (and on stderr).
  void open_from_ui(const std::string& path);
  void set_scene(std::shared_ptr<const Scene> scene, const std::string& name);
  void apply_light_edits();  // a new Scene object with `lights`
  void reset_camera();
  void ensure_orbit();  // the orbit about the scene's centre, from the current camera

  RenderSettings render_settings() const;  // settings with the resolution scale applied
  RenderSettings slot_settings(const Slot& slot) const;

  void set_status(const std::string& message, bool error = false);
  // save_dir/STEM.png, or STEM-1.png, ... : the first name not taken, absolute.
  std::string save_path(const std::string& stem) const;
};

}  // namespace rlab::ui
