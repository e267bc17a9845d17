#include "lab_app.h"

#include "cli/options.h"
#include "cli/render_json.h"
#include "cli/scene_source.h"
#include "gpu_backend.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <rlab/base/render.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace rlab::ui {

namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kHistory = 240;       // frames kept for the FPS plots
constexpr double kQuitWaitSeconds = 60;  // --quit-after-frames waits this long for renders

bool same_vec(const std::optional<Vec3>& a, const std::optional<Vec3>& b) {
  return a.has_value() == b.has_value() && (!a || *a == *b);
}

// Every RenderSettings field a render depends on (threads excluded: output is identical).
bool same_settings(const RenderSettings& a, const RenderSettings& b) {
  return a.width == b.width && a.height == b.height && a.shading == b.shading &&
         a.ambient == b.ambient && a.normals == b.normals && a.inside == b.inside &&
         a.depth == b.depth && a.interpolation == b.interpolation &&
         a.cull_backfaces == b.cull_backfaces && a.shininess == b.shininess &&
         same_vec(a.specular, b.specular) && same_vec(a.diffuse, b.diffuse) &&
         same_vec(a.ambient_color, b.ambient_color) && a.near_plane == b.near_plane &&
         a.far_plane == b.far_plane && a.intersect == b.intersect && a.shadows == b.shadows &&
         a.painter_sort == b.painter_sort && a.aa == b.aa && a.samples == b.samples &&
         a.aa_seed == b.aa_seed && a.textures == b.textures && a.texture_filter == b.texture_filter &&
         a.normal_maps == b.normal_maps;
}

bool same_camera(const Camera& a, const Camera& b) {
  return a.position == b.position && a.orientation == b.orientation &&
         a.fov_y_degrees == b.fov_y_degrees && a.near_plane == b.near_plane &&
         a.far_plane == b.far_plane;
}

bool same_depth_options(const DepthViewOptions& a, const DepthViewOptions& b) {
  return a.linear == b.linear && a.map == b.map && a.range == b.range &&
         a.manual_lo == b.manual_lo && a.manual_hi == b.manual_hi;
}

void push_history(std::deque<float>& h, float v) {
  h.push_back(v);
  while (h.size() > kHistory) h.pop_front();
}

}  // namespace

Camera Slot::camera() const { return effective_camera(job.camera, job.settings); }

LabApp::LabApp(GLFWwindow* window, const AppLaunch& launch) : window_(window), launch_(launch) {
  settings_ = launch.settings;
  slots_[0].label = "A";
  slots_[1].label = "B";
  slots_[0].algorithm = find_algorithm(settings_.algorithm) ? settings_.algorithm : "zbuffer";
  slots_[1].algorithm = kGpuAlgorithm;  // --algo gl: the swap below puts the GPU in A, zbuffer in B
  if (settings_.algorithm == kGpuAlgorithm) std::swap(slots_[0].algorithm, slots_[1].algorithm);
  turntable_ = launch.turntable;
  if (launch.step >= 0) for (AlgorithmState& a : algo_) a.step = true, a.k = launch.step;
  reference_on_ = launch.error_vs_reference;
  start_time_ = last_frame_time_ = Clock::now();
}

LabApp::~LabApp() = default;

Status LabApp::init() {
  if (Status st = load_scene(launch_.scene, true); !st) return st;
  if (launch_.camera) camera_ = initial_camera_ = *launch_.camera;
  if (launch_.inspect_x >= 0) {  // --inspect X,Y: pinned as if clicked
    pin_valid_ = true;
    pin_x_ = launch_.inspect_x;
    pin_y_ = launch_.inspect_y;
  }
  return ok_status();
}

// ---------------------------------------------------------------------------------------
// Scene and camera

Status LabApp::load_scene(const std::string& name_or_path, bool initial) {
  std::vector<std::string> warnings;
  Expected<Scene> scene = cli::load_scene(name_or_path, &warnings);
  if (!scene) return make_error(scene.error());
  std::string name = name_or_path.empty() ? std::string(scene->name) : name_or_path;
  if (name.empty()) name = "showcase";
  scene_warnings_ = std::move(warnings);
  auto shared = std::make_shared<const Scene>(std::move(scene).value());
  initial_camera_ = cli::scene_camera(*shared);
  camera_ = initial_camera_;
  orbit_active_ = false;
  set_scene(shared, name);
  if (!initial) set_status("opened " + name);
  return ok_status();
}

void LabApp::open_from_ui(const std::string& raw) {
  std::string path = raw;
  while (!path.empty() && std::isspace(static_cast<unsigned char>(path.back()))) path.pop_back();
  while (!path.empty() && std::isspace(static_cast<unsigned char>(path.front()))) path.erase(0, 1);
  if (path.size() >= 7 && path.rfind("file://", 0) == 0) path = path.substr(7);
  if (path.empty()) return;
  Status st = load_scene(path, false);
  if (!st) {
    // Keep the previous scene; the error stays visible under the scene picker.
    scene_error_ = st.error();
    set_status("could not open " + path + " (kept " + scene_name_ + ")", true);
    std::fprintf(stderr, "renderlab: %s (keeping scene '%s')\n", st.error().c_str(),
                 scene_name_.c_str());
  } else {
    scene_error_.clear();
  }
}

void LabApp::set_scene(std::shared_ptr<const Scene> scene, const std::string& name) {
  scene_ = std::move(scene);
  world_ = std::make_shared<const WorldGeometry>(flatten(*scene_));
  scene_name_ = name;
  lights_ = scene_->lights;
  lights_edited_ = false;
  pin_valid_ = false;
  ++scene_version_;
}

void LabApp::apply_light_edits() {
  auto copy = std::make_shared<Scene>(*scene_);
  copy->lights = lights_;
  scene_ = std::move(copy);
  lights_edited_ = true;
  ++scene_version_;
}

void LabApp::reset_camera() {
  camera_ = initial_camera_;
  orbit_active_ = false;
  turntable_ = false;
}

void LabApp::ensure_orbit() {
  if (orbit_active_) return;
  Aabb b = world_->bounds;
  Vec3 centre = b.empty() ? Vec3(0.0f) : b.center();
  float radius = b.empty() ? 1.0f : 0.5f * glm::length(b.extent());
  orbit_ = orbit_from_camera(camera_, centre, std::max(0.05f * radius, 1e-3f));
  orbit_active_ = true;
}

void LabApp::on_drop(int count, const char** paths) {
  std::lock_guard lock(drop_mutex_);
  for (int i = 0; i < count; ++i) dropped_.emplace_back(paths[i]);
}

// ---------------------------------------------------------------------------------------
// Rendering

RenderSettings LabApp::render_settings() const {
  RenderSettings s = settings_;
  s.width = std::clamp(int(std::lround(float(settings_.width) * resolution_scale_)), 1, kMaxResolution);
  s.height = std::clamp(int(std::lround(float(settings_.height) * resolution_scale_)), 1, kMaxResolution);
  return s;
}

RenderSettings LabApp::slot_settings(const Slot& slot) const {
  RenderSettings s = render_settings();
  s.algorithm = slot.algorithm;
  return s;
}

void LabApp::detect_changes() {
  std::string algorithms = slots_[0].algorithm + "|" + slots_[1].algorithm;
  RenderSettings s = render_settings();
  if (scene_version_ != prev_scene_version_ || !same_settings(s, prev_settings_) ||
      !same_camera(camera_, prev_camera_) || algorithms != prev_algorithms_) {
    ++generation_;
    prev_scene_version_ = scene_version_;
    prev_settings_ = s;
    prev_camera_ = camera_;
    prev_algorithms_ = algorithms;
  }
}

bool LabApp::panel_visible(ViewKind kind) const {
  int visible = layout_ == Layout::single ? 1 : layout_ == Layout::side_by_side ? 2 : 4;
  for (int i = 0; i < visible; ++i)
    if (panels_[size_t(i)] == kind) return true;
  return false;
}

bool LabApp::slot_needed(int index) const {
  int visible = layout_ == Layout::single ? 1 : layout_ == Layout::side_by_side ? 2 : 4;
  for (int i = 0; i < visible; ++i) {
    ViewKind k = panels_[size_t(i)];
    if (k == ViewKind::diff) return true;
    bool a = k == ViewKind::a_color || k == ViewKind::a_depth || k == ViewKind::a_map;
    if (a == (index == 0)) return true;
  }
  return false;
}

void LabApp::schedule_renders() {
  for (Slot& slot : slots_) {
    if (slot.requested == generation_ || !slot_needed(int(&slot - slots_.data()))) continue;
    if (!slot.worker || slot.gpu_worker != slot.is_gpu()) {  // new, or the algorithm changed kind
      slot.worker = std::make_unique<RenderWorker>([] { glfwPostEmptyEvent(); },
                                                   slot.is_gpu() ? BackendFactory(make_gpu_backend) : nullptr);
      slot.gpu_worker = slot.is_gpu();
    }
    slot.worker->submit(RenderJob{generation_, scene_, world_, camera_, slot_settings(slot)});
    slot.requested = generation_;
  }
}

void LabApp::collect_results() {
  for (Slot& slot : slots_)
    if (slot.worker)
      if (auto r = slot.worker->take_result()) accept_result(slot, std::move(*r));
}

void LabApp::accept_result(Slot& slot, RenderResult r) {
  slot.shown = r.job.generation;
  slot.wall_ms = r.wall_ms;
  ++slot.finished;
  if (r.frame) {
    slot.frame = std::move(r.frame);
    slot.job = std::move(r.job);
    slot.error.clear();
    double ms = slot.frame->times.total_ms > 0 ? slot.frame->times.total_ms : r.wall_ms;
    push_history(slot.fps_history, float(1000.0 / std::max(ms, 1e-3)));
    slot.color_dirty = slot.depth_dirty = true;
    diff_dirty_ = true;
  } else {
    slot.error = r.error;  // the last good frame stays on screen under the error
  }
}

void LabApp::update_textures() {
  // Only what a visible panel shows is converted (a hidden view catches up when shown).
  if (!same_depth_options(depth_options_, prev_depth_options_))
    for (Slot& slot : slots_) slot.depth_dirty = true;
  prev_depth_options_ = depth_options_;
  for (size_t i = 0; i < slots_.size(); ++i) {
    Slot& slot = slots_[i];
    if (!slot.frame) continue;
    if (slot.color_dirty && panel_visible(i == 0 ? ViewKind::a_color : ViewKind::b_color)) {
      slot.color_img = encode_color(slot.frame->color);
      slot.color_tex.upload(slot.color_img);
      slot.color_dirty = false;
    }
    if (slot.depth_dirty && panel_visible(i == 0 ? ViewKind::a_depth : ViewKind::b_depth)) {
      Camera cam = slot.camera();
      slot.depth_stats = depth_stats(*slot.frame, cam, depth_options_.linear);
      depth_view_range(depth_options_, slot.depth_stats, cam, &slot.depth_lo, &slot.depth_hi);
      slot.depth_img = colorize_depth(*slot.frame, cam, depth_options_, slot.depth_lo, slot.depth_hi);
      slot.depth_tex.upload(slot.depth_img);
      slot.depth_dirty = false;
    }
  }
  if (diff_dirty_ && slots_[0].frame && slots_[1].frame && panel_visible(ViewKind::diff)) {
    diff_ = diff_frames(*slots_[0].frame, *slots_[1].frame, diff_amplify_, diff_tolerance_, diff_mark_ids_);
    if (!diff_.image.empty()) diff_tex_.upload(diff_.image);
    diff_dirty_ = false;
  }
}

bool LabApp::up_to_date() const {
  for (size_t i = 0; i < slots_.size(); ++i)
    if (slot_needed(int(i)) && slots_[i].shown != generation_) return false;
  return true;
}

// ---------------------------------------------------------------------------------------
// Output

void LabApp::set_status(const std::string& message, bool error) {
  status_ = message;
  status_error_ = error;
}

std::string LabApp::save_path(const std::string& stem) const {
  namespace fs = std::filesystem;
  fs::path dir = save_dir_.empty() ? fs::path(".") : fs::path(save_dir_);
  for (int i = 0;; ++i) {
    fs::path p = dir / (stem + (i ? "-" + std::to_string(i) : std::string()) + ".png");
    if (!fs::exists(p)) return fs::absolute(p).lexically_normal().string();
  }
}

bool LabApp::write_window_png(const std::string& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  std::vector<uint8_t> rows(size_t(w) * size_t(h) * 3), flipped(rows.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  const size_t stride = size_t(w) * 3;
  for (int y = 0; y < h; ++y)  // GL's row 0 is the bottom; PNG's is the top
    std::memcpy(&flipped[size_t(y) * stride], &rows[size_t(h - 1 - y) * stride], stride);
  Status st = write_png_rgb8(path, w, h, flipped);
  if (!st) {
    std::fprintf(stderr, "renderlab: %s\n", st.error().c_str());
    set_status(st.error(), true);
    return false;
  }
  set_status("saved the window to " + path);
  return true;
}

void LabApp::copy_command_line() {
  namespace fs = std::filesystem;
  fs::path dir = save_dir_.empty() ? fs::path(".") : fs::path(save_dir_);
  std::string camera_file = fs::absolute(dir / "renderlab-camera.json").lexically_normal().string();
  RenderSettings s = slot_settings(slots_[0]);
  nlohmann::json j;
  j["camera"] = cli::camera_json(camera_, s);
  std::string text = j.dump(2) + "\n";
  Status st = write_file_atomic(camera_file, text.data(), text.size());
  std::string scene = scene_name_;
  if (fs::exists(scene)) scene = fs::absolute(scene).lexically_normal().string();
  command_line_ = cli::command_line(scene, s, st ? camera_file : "");
  if (!st) command_line_ += "   # camera not saved: " + st.error();
  if (lights_edited_) command_line_ += "   # note: the edited lights are not reproduced";
  glfwSetClipboardString(window_, command_line_.c_str());
  std::printf("renderlab app: copied: %s\n", command_line_.c_str());
  std::fflush(stdout);
  set_status("copied the command line to the clipboard (camera in " + camera_file + ")");
}

void LabApp::print_summary() {
  double seconds = std::chrono::duration<double>(Clock::now() - start_time_).count();
  // The recent rate: the mean frame time of the last (up to) 240 frames.
  double recent = 0;
  for (float fps : ui_fps_history_) recent += 1.0 / std::max(1e-6, double(fps));
  recent = ui_fps_history_.empty() ? 0.0 : double(ui_fps_history_.size()) / recent;
  std::printf("renderlab app: %d frames in %.2f s (%.1f FPS UI loop overall, %.1f FPS over the last %zu), "
              "scene '%s', %dx%d\n",
              frames_, seconds, frames_ / std::max(seconds, 1e-9), recent, ui_fps_history_.size(),
              scene_name_.c_str(), render_settings().width, render_settings().height);
  for (const Slot& slot : slots_) {
    std::printf("renderlab app: slot %s %s: %llu frames finished (%.1f per second)", slot.label,
                slot.algorithm.c_str(), static_cast<unsigned long long>(slot.finished),
                double(slot.finished) / std::max(seconds, 1e-9));
    if (slot.frame) std::printf(", last %.2f ms (total_ms)", slot.frame->times.total_ms);
    if (!slot.error.empty()) std::printf(", error: %s", slot.error.c_str());
    std::printf("\n");
  }
  print_reference_summary();
  if (!scene_error_.empty()) std::printf("renderlab app: scene error shown: %s\n", scene_error_.c_str());
  std::fflush(stdout);
}

// ---------------------------------------------------------------------------------------
// Keys (when no text field has the keyboard)

void LabApp::on_key_event(int key, int scancode, int action, int mods) {
  auto seen = std::find(pressed_this_frame_.begin(), pressed_this_frame_.end(), key);
  if (action == GLFW_RELEASE && seen != pressed_this_frame_.end()) {
    deferred_releases_.push_back({key, scancode, mods});
    return;
  }
  ImGui_ImplGlfw_KeyCallback(window_, key, scancode, action, mods);
  if (action == GLFW_PRESS) pressed_this_frame_.push_back(key);
  if (action == GLFW_PRESS || action == GLFW_REPEAT) keys_.push_back({key, mods});
}

void LabApp::before_new_frame() {
  for (const KeyRelease& r : ready_releases_)
    ImGui_ImplGlfw_KeyCallback(window_, r.key, r.scancode, GLFW_RELEASE, r.mods);
  ready_releases_.clear();
}

void LabApp::after_new_frame() {
  pressed_this_frame_.clear();
  ready_releases_.swap(deferred_releases_);
}

void LabApp::handle_shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  std::vector<KeyPress> keys;
  keys.swap(keys_);
  for (const KeyPress& k : keys) {
    const bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0;
    if (ctrl && k.key == GLFW_KEY_O) focus_path_box_ = true;
    if (ctrl && k.key == GLFW_KEY_Q) quit_requested_ = true;
    if (io.WantTextInput || (k.mods & (GLFW_MOD_ALT | GLFW_MOD_SUPER))) continue;
    if (ctrl) {
      if (k.key == GLFW_KEY_C) copy_command_line();
      continue;
    }
    switch (k.key) {
      case GLFW_KEY_1: layout_ = Layout::single; break;
      case GLFW_KEY_2: layout_ = Layout::side_by_side; break;
      case GLFW_KEY_3: layout_ = Layout::grid; break;
      case GLFW_KEY_S: settings_.shading = ShadingModel((int(settings_.shading) + 1) % 3); break;
      case GLFW_KEY_N: settings_.normals = NormalMode((int(settings_.normals) + 1) % 3); break;
      case GLFW_KEY_I: settings_.inside = InsideTest((int(settings_.inside) + 1) % 2); break;
      case GLFW_KEY_A: settings_.ambient = !settings_.ambient; break;
      case GLFW_KEY_B: settings_.cull_backfaces = !settings_.cull_backfaces; break;
      case GLFW_KEY_L: depth_options_.linear = !depth_options_.linear; break;
      case GLFW_KEY_M: depth_options_.map = ColorMap((int(depth_options_.map) + 1) % 4); break;
      case GLFW_KEY_T: turntable_ = !turntable_; break;
      case GLFW_KEY_R: reset_camera(); break;
      case GLFW_KEY_F: zoom_ = 0; break;
      case GLFW_KEY_V: {  // cycle the view presets
        static constexpr std::array<std::pair<Layout, std::array<ViewKind, 4>>, 4> kPresets{{
            {Layout::grid, {ViewKind::a_color, ViewKind::a_depth, ViewKind::b_color, ViewKind::b_depth}},
            {Layout::side_by_side, {ViewKind::a_color, ViewKind::b_color, ViewKind::b_color, ViewKind::b_depth}},
            {Layout::side_by_side, {ViewKind::a_color, ViewKind::diff, ViewKind::b_color, ViewKind::b_depth}},
            {Layout::grid, {ViewKind::a_color, ViewKind::a_depth, ViewKind::b_color, ViewKind::diff}},
        }};
        preset_ = (preset_ + 1) % int(kPresets.size());
        layout_ = kPresets[size_t(preset_)].first;
        panels_ = kPresets[size_t(preset_)].second;
        break;
      }
      case GLFW_KEY_F12: write_window_png(save_path("renderlab-window")); break;
      default: break;
    }
  }
}

// ---------------------------------------------------------------------------------------
// The loop

int LabApp::run() {
  bool final_frame = false;
  start_time_ = last_frame_time_ = Clock::now();
  while (!glfwWindowShouldClose(window_) || quit_requested_) {
    // Poll while something moves (input in the last moments, the turntable,
    // --quit-after-frames); otherwise sleep until an event or a frame arrives (the workers
    // post an empty event), so an idle window leaves the cores to rendering.
    bool active = turntable_ || quit_requested_ || launch_.quit_after_frames >= 0 ||
                  Clock::now() < active_until_ || ImGui::IsAnyMouseDown();
    if (active) {
      glfwPollEvents();
    } else {
      auto t0 = Clock::now();
      glfwWaitEventsTimeout(0.5);
      // Woken before the timeout: an event (or a frame) came; keep drawing for a moment
      // so hover states and the new frame settle.
      if (Clock::now() - t0 < std::chrono::milliseconds(490))
        active_until_ = Clock::now() + std::chrono::milliseconds(300);
    }
    if (glfwWindowShouldClose(window_) && !quit_requested_) break;
    {
      std::vector<std::string> dropped;
      {
        std::lock_guard lock(drop_mutex_);
        dropped.swap(dropped_);
      }
      if (!dropped.empty()) {
        path_box_ = dropped.back();
        open_from_ui(dropped.back());  // several files: the last one wins
      }
    }
    auto now = Clock::now();
    float dt = std::chrono::duration<float>(now - last_frame_time_).count();
    last_frame_time_ = now;
    if (frames_ > 0) push_history(ui_fps_history_, 1.0f / std::max(dt, 1e-6f));
    if (turntable_) {
      ensure_orbit();
      orbit_.yaw += std::min(dt, 0.1f) * 0.6f;
      camera_ = camera_from_orbit(orbit_, camera_);
    }

    detect_changes();
    schedule_renders();
    collect_results();
    update_reference();
    update_textures();
    if (quit_requested_) {
      turntable_ = false;  // let the views catch up with a camera that stays put
      double waited = std::chrono::duration<double>(now - quit_time_).count();
      // Draw one more frame once every view shows the current settings, then save and quit.
      if ((up_to_date() && reference_current() && sample_view_settled()) || waited > kQuitWaitSeconds)
        final_frame = true;
    }

    before_new_frame();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    after_new_frame();
    ImGui::GetIO().FontGlobalScale = ui_scale_;
    handle_shortcuts();
    draw_controls();
    draw_views();
    draw_stats();
    ImGui::Render();

    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    glViewport(0, 0, fw, fh);
    glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frames_;

    if (final_frame) {
      if (!launch_.screenshot.empty() && write_window_png(launch_.screenshot))
        std::printf("renderlab app: wrote %s (%dx%d)\n", launch_.screenshot.c_str(), fw, fh);
      print_summary();
      break;
    }
    if (!quit_requested_ && launch_.quit_after_frames >= 0 && frames_ >= launch_.quit_after_frames) {
      quit_requested_ = true;
      quit_time_ = Clock::now();
    }
    if (quit_requested_ && quit_time_ == Clock::time_point{}) quit_time_ = Clock::now();
    glfwSwapBuffers(window_);
  }
  return 0;
}

}  // namespace rlab::ui
