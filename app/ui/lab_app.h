// The lab window's state and its frame loop (see docs/app.md for what the user sees).
//
// Data flow per UI frame:
//   1. poll GLFW events (mouse, keys, dropped files)
//   2. if a render input changed (scene, camera, settings, a slot's algorithm) bump the
//      generation; give every CPU slot whose request is older a job (the worker keeps only
//      the newest), render the GPU slot on this thread (it owns the GL context)
//   3. take finished CPU frames, rebuild the textures of what changed (colour, depth map,
//      difference)
//   4. build the ImGui panels (controls, views, inspector, stats) and draw them
// Two view slots, A and B, each show one algorithm (a CPU one or "gl"); the views are
// A colour, A depth, B colour, B depth and |A - B|.
#pragma once

#include "algorithm_panels.h"
#include "app.h"
#include "gl_texture.h"
#include "orbit_camera.h"
#include "reference_error.h"
#include "render_worker.h"
#include "sample_view.h"
#include "view_image.h"

#include <array>
#include <chrono>
#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;
struct ImDrawList;

namespace rlab::ui {

inline constexpr const char* kGpuAlgorithm = "gl";

enum class ViewKind { a_color, a_depth, b_color, b_depth, diff, a_map, b_map };
inline constexpr const char* kViewKindNames[] = {"A framebuffer", "A depth buffer", "B framebuffer",
                                                 "B depth buffer", "difference |A-B|", "A map", "B map"};
enum class Layout { single, side_by_side, grid };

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
  // Textures and their CPU copies (for per-view PNG screenshots).
  GlTexture color_tex, depth_tex;
  Rgb8Image color_img, depth_img;
  bool color_dirty = false, depth_dirty = false;  // a new frame not yet in the textures
  DepthStats depth_stats;
  float depth_lo = 0, depth_hi = 1;

  bool is_gpu() const { return algorithm == kGpuAlgorithm; }
  Camera camera() const;  // effective camera of the shown frame
};

class LabApp {
 public:
  LabApp(GLFWwindow* window, const AppLaunch& launch);
  ~LabApp();
  // Loads the launch scene; the error names the scene.
  Status init();
  int run();

  void on_drop(int count, const char** paths);
  // Every GLFW key event. Dear ImGui 1.86 polls key state once per frame, so a press and
  // release arriving within one frame (xdotool, a fast tap on a slow frame) would be lost:
  // such a release is held back and handed to ImGui just before the following NewFrame()
  // (never mid-frame: ImGui asserts that modifier state stays put within a frame), and
  // presses are queued for the app's own shortcuts.
  void on_key_event(int key, int scancode, int action, int mods);

 private:
  // lab_app.cpp: scene, camera, scheduling, loop.
  Status load_scene(const std::string& name_or_path, bool initial);
  void open_from_ui(const std::string& path);
  void set_scene(std::shared_ptr<const Scene> scene, const std::string& name);
  void apply_light_edits();
  void reset_camera();
  void ensure_orbit();
  void detect_changes();
  void schedule_renders();
  void collect_results();
  void accept_result(Slot& slot, RenderResult result);
  void update_textures();
  bool up_to_date() const;
  bool slot_needed(int slot) const;  // shown by a visible panel (or the difference view)
  bool panel_visible(ViewKind kind) const;
  RenderSettings slot_settings(const Slot& slot) const;
  RenderSettings render_settings() const;  // settings_ with the resolution scale applied
  void handle_shortcuts();
  bool write_window_png(const std::string& path);
  void set_status(const std::string& message, bool error = false);
  std::string save_path(const std::string& stem) const;
  void copy_command_line();
  void print_summary();

  // lab_panels.cpp: the controls column.
  void draw_controls();
  void draw_scene_section();
  void draw_render_section();
  void draw_material_section();
  void draw_lights_section();
  void draw_view_section();
  void draw_export_section();
  void draw_help_section();

  // lab_views.cpp: the views, zoom/pan and the pixel inspector.
  void draw_views();
  void draw_view_panel(int index, float x, float y, float w, float h);
  void draw_inspector();
  void inspect_slot(const Slot& slot, int x, int y);
  bool save_view_png(ViewKind kind);
  const GlTexture* view_texture(ViewKind kind, const Slot** slot, std::string* missing) const;

  // algorithm_panels.cpp: map views, painter tools, step-through, ray inspector.
  bool draw_kind_combo(int panel);  // the panel's kind (and map) picker; true on change
  const GlTexture* map_texture(int panel, const Slot** slot, std::string* missing);
  // The colour view's texture when the step-through or the cycle overlay replaces it.
  const GlTexture* algorithm_color_texture(int slot_index, const GlTexture* base);
  void draw_view_overlay(int panel, ViewKind kind, ImDrawList* dl, float ox, float oy, float z,
                         float px, float py, float pw, float ph);
  void draw_algorithm_section();
  void draw_painter_tools(int slot_index);
  void update_step(int slot_index);
  void draw_ray_inspector(int x, int y);

  // lab_sample_view.cpp: the sample view (sample_view.h); lab_reference.cpp: the error
  // against the reference (reference_error.h).
  void draw_sample_view(int x, int y);
  const Slot* sample_view_slot() const;  // the first CPU slot with a frame
  bool sample_view_settled() const;      // nothing pinned, or its tracer is built
  void update_reference();      // submit / collect the reference, recompute the errors
  bool reference_current() const;  // off, or the shown reference matches the current inputs
  void draw_reference_error();
  void draw_reference_image();
  void print_reference_summary() const;

  // lab_stats.cpp
  void draw_stats();
  void draw_slot_stats(const Slot& slot);
  void draw_fps_plot(const char* label, const std::deque<float>& history, float height);

  GLFWwindow* window_;
  AppLaunch launch_;

  // Scene.
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const WorldGeometry> world_;
  std::string scene_name_;  // built-in name or the path as opened (for the command line)
  uint64_t scene_version_ = 0;
  bool lights_edited_ = false;
  std::vector<Light> lights_;  // edited copy of scene_->lights
  std::string scene_error_;
  std::vector<std::string> scene_warnings_;
  std::string path_box_;
  bool focus_path_box_ = false;
  std::mutex drop_mutex_;
  std::vector<std::string> dropped_;
  struct KeyPress {
    int key, mods;
  };
  std::vector<KeyPress> keys_;
  std::vector<int> pressed_this_frame_;
  struct KeyRelease {
    int key, scancode, mods;
  };
  std::vector<KeyRelease> deferred_releases_;  // from this frame's events
  std::vector<KeyRelease> ready_releases_;     // their press has been seen by NewFrame()
  void before_new_frame();
  void after_new_frame();

  // Settings and camera.
  RenderSettings settings_;  // width/height are the base resolution (before the scale)
  float resolution_scale_ = 1.0f;
  Camera camera_;
  Camera initial_camera_;
  Orbit orbit_;
  bool orbit_active_ = false;
  bool turntable_ = false;

  // Change detection.
  uint64_t generation_ = 1;
  uint64_t prev_scene_version_ = 0;
  RenderSettings prev_settings_;
  Camera prev_camera_;
  std::string prev_algorithms_;
  float prev_scale_ = 0;

  // Slots (each renders on its own worker thread).
  std::array<Slot, 2> slots_;

  // Views.
  Layout layout_ = Layout::grid;
  std::array<ViewKind, 4> panels_{ViewKind::a_color, ViewKind::a_depth, ViewKind::b_color,
                                  ViewKind::b_depth};
  int preset_ = 0;  // the V key's view preset
  DepthViewOptions depth_options_;
  DepthViewOptions prev_depth_options_;
  float zoom_ = 0;  // screen pixels per image pixel; 0 = fit
  Vec2 center_{0};  // image coordinates at the centre of every view
  bool hover_valid_ = false;
  int hover_x_ = 0, hover_y_ = 0;
  bool pin_valid_ = false;  // a clicked pixel stays in the inspector
  int pin_x_ = 0, pin_y_ = 0;
  // Difference view.
  float diff_amplify_ = 16.0f;
  int diff_tolerance_ = 2;
  bool diff_mark_ids_ = true;
  DiffResult diff_;
  GlTexture diff_tex_;
  bool diff_dirty_ = true;

  // Algorithm tools (algorithm_panels.h).
  std::array<MapPanel, 4> map_panels_;
  std::array<AlgorithmState, 2> algo_;

  // Sample view: cached per scene (the BVH) and per pixel and frame (the samples).
  std::unique_ptr<SampleTracer> sample_tracer_;
  std::future<std::unique_ptr<SampleTracer>> sample_tracer_build_;  // its BVH, off the UI thread
  std::shared_ptr<const Frame> samples_source_;
  std::unique_ptr<FrameSampler> sampler_;  // for samples_source_
  std::optional<PixelSamples> samples_;

  // Error against the reference.
  bool reference_on_ = false;
  std::unique_ptr<ReferenceWorker> reference_worker_;
  std::optional<ReferenceJob> reference_requested_;  // the inputs last submitted
  ReferenceJob reference_job_;                        // the inputs of reference_
  std::shared_ptr<const ReferenceFrame> reference_;
  std::deque<std::pair<ReferenceJob, std::shared_ptr<const ReferenceFrame>>> reference_cache_;
  std::string reference_error_;
  struct SlotError {
    std::shared_ptr<const Frame> frame;
    std::shared_ptr<const ReferenceFrame> reference;
    FrameError error;
  };
  std::array<SlotError, 2> slot_errors_;
  bool reference_image_on_ = true;  // the thumbnail of |frame - reference| x16
  int reference_image_slot_ = -1;
  std::shared_ptr<const Frame> reference_image_frame_;
  std::shared_ptr<const ReferenceFrame> reference_image_ref_;
  GlTexture reference_tex_;

  // Stats and exit.
  std::deque<float> ui_fps_history_;
  std::chrono::steady_clock::time_point last_frame_time_;
  std::chrono::steady_clock::time_point start_time_;
  std::chrono::steady_clock::time_point active_until_;  // poll (don't wait) until then
  int frames_ = 0;
  bool quit_requested_ = false;
  std::chrono::steady_clock::time_point quit_time_;
  std::string status_;
  bool status_error_ = false;
  std::string command_line_;
  std::string save_dir_ = ".";
  int save_counter_ = 0;
  float ui_scale_ = 1.0f;
};

}  // namespace rlab::ui
