#include "lab_app.h"

#include <framework/labs.h>

#include "gpu_backend.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace rlab::ui {

namespace {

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

}  // namespace

LabApp::LabApp(GLFWwindow* window, const AppLaunch& launch)
    : window_(window),
      launch_(launch),
      export_(window, state_),
      keys_(window),
      tools_(state_, launch.step),
      reference_(state_, launch.error_vs_reference),
      sample_view_(state_),
      rays_(state_),
      inspector_(state_, sample_view_, rays_),
      views_(state_, tools_),
      photosphere_(state_, views_),
      latency_(state_, views_),
      lod_(state_, views_),
      speed_chart_(state_, lod_, launch.speed_chart),
      stats_(state_, views_, inspector_),
      controls_(state_, tools_, reference_, views_, photosphere_, latency_, lod_, export_) {
  state_.settings = launch.settings;
  std::array<Slot, 2>& slots = state_.slots;
  slots[0].label = "A";
  slots[1].label = "B";
  slots[0].algorithm = find_algorithm(state_.settings.algorithm) ? state_.settings.algorithm : "zbuffer";
  slots[1].algorithm = kGpuAlgorithm;  // --algo gl: the swap below puts the GPU in A, zbuffer in B
  if (state_.settings.algorithm == kGpuAlgorithm) std::swap(slots[0].algorithm, slots[1].algorithm);
  if (const labs::Lab* lab = launch.lab.empty() ? nullptr : labs::find_lab(launch.lab)) {
    // --lab NN: A the implementation (the student's by default), B the reference, and |A - B|.
    slots[0].algorithm = labs::lab_algorithm(*lab, launch.implementation);
    slots[1].algorithm = labs::lab_algorithm(*lab, "reference");
    views_.set_panels(Layout::grid, {ViewKind::a_color, ViewKind::b_color, ViewKind::diff, ViewKind::a_depth});
  }
  if (launch.photosphere) photosphere_.show_beside_scene();
  state_.turntable = launch.turntable;
  controls_.set_speed_chart(&speed_chart_);
  start_time_ = last_frame_time_ = Clock::now();
}

LabApp::~LabApp() = default;

Status LabApp::init() {
  if (Status st = state_.load_scene(launch_.scene, true); !st) return st;
  if (launch_.camera) {
    state_.camera = state_.initial_camera = *launch_.camera;
    state_.photosphere.eye = state_.camera.position;
  }
  if (!launch_.panorama.empty()) state_.photosphere.file = launch_.panorama;
  if (!launch_.latency.empty())
    if (Status st = latency_.start(launch_.latency, launch_.latency_warp, launch_.latency_predict); !st) return st;
  lod_.launch(cli::lod_mode(launch_.lod, launch_.lod_error_px, launch_.frame_budget_ms));
  if (!launch_.moviesphere.empty())
    photosphere_.start_movie(launch_.moviesphere == "turned" ? pano::MovieMethod::turned : pano::MovieMethod::rig);
  if (launch_.inspect_x >= 0) {  // --inspect X,Y: pinned as if clicked
    state_.pick.pin_valid = true;
    state_.pick.pin_x = launch_.inspect_x;
    state_.pick.pin_y = launch_.inspect_y;
  }
  return ok_status();
}

void LabApp::on_drop(int count, const char** paths) {
  std::lock_guard lock(drop_mutex_);
  for (int i = 0; i < count; ++i) dropped_.emplace_back(paths[i]);
}

// ---------------------------------------------------------------------------------------
// Rendering

void LabApp::detect_changes() {
  std::string algorithms = state_.slots[0].algorithm + "|" + state_.slots[1].algorithm;
  const std::array<std::optional<Quat>, 2> heads{state_.slots[0].head, state_.slots[1].head};
  RenderSettings s = state_.render_settings();
  if (state_.scene_version != prev_scene_version_ || !same_settings(s, prev_settings_) ||
      !same_camera(state_.camera, prev_camera_) || algorithms != prev_algorithms_ ||
      state_.photosphere.version != prev_photosphere_version_ ||
      state_.photosphere.movie_frame != prev_movie_frame_ || heads != prev_heads_ ||
      lod_.version() != prev_lod_version_) {
    prev_heads_ = heads;
    ++state_.generation;
    prev_lod_version_ = lod_.version();
    prev_movie_frame_ = state_.photosphere.movie_frame;
    prev_photosphere_version_ = state_.photosphere.version;
    prev_scene_version_ = state_.scene_version;
    prev_settings_ = s;
    prev_camera_ = state_.camera;
    prev_algorithms_ = algorithms;
  }
}

void LabApp::schedule_renders() {
  for (Slot& slot : state_.slots) {
    if (slot.external) continue;  // a panel supplies its frame (the Latency section's warp)
    if (slot.requested == state_.generation || !views_.slot_needed(int(&slot - state_.slots.data()))) continue;
    if (!slot.worker || slot.gpu_worker != slot.is_gpu()) {  // new, or the algorithm changed kind
      slot.worker = std::make_unique<RenderWorker>([] { glfwPostEmptyEvent(); },
                                                   slot.is_gpu() ? BackendFactory(make_gpu_backend) : nullptr);
      slot.gpu_worker = slot.is_gpu();
    }
    Camera camera = state_.camera;
    if (slot.head) camera.orientation = glm::normalize(camera.orientation * *slot.head);
    const int i = int(&slot - state_.slots.data());
    slot.worker->submit(RenderJob{state_.generation, lod_.scene_for(i), lod_.world_for(i), camera,
                                  state_.slot_settings(slot), state_.photosphere});
    slot.requested = state_.generation;
  }
}

void LabApp::collect_results() {
  for (Slot& slot : state_.slots)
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
  } else {
    slot.error = r.error;  // the last good frame stays on screen under the error
  }
}

bool LabApp::up_to_date() const {
  for (size_t i = 0; i < state_.slots.size(); ++i)
    if (views_.slot_needed(int(i)) && state_.slots[i].shown != state_.generation) return false;
  return true;
}

bool LabApp::ready_to_quit(Clock::time_point now) const {
  double waited = std::chrono::duration<double>(now - quit_time_).count();
  const double limit = speed_chart_.settled() ? kQuitWaitSeconds : 5 * kQuitWaitSeconds;  // a sweep takes longer
  return (up_to_date() && reference_.current() && sample_view_.settled() && speed_chart_.settled()) || waited > limit;
}

// ---------------------------------------------------------------------------------------
// Keys (when no text field has the keyboard)

void LabApp::handle_shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  for (const KeyPress& k : keys_.take_presses()) {
    const bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0;
    if (ctrl && k.key == GLFW_KEY_O) controls_.focus_path_box();
    if (ctrl && k.key == GLFW_KEY_Q) quit_requested_ = true;
    if (io.WantTextInput || (k.mods & (GLFW_MOD_ALT | GLFW_MOD_SUPER))) continue;
    if (ctrl) {
      if (k.key == GLFW_KEY_C) export_.copy_command_line();
      continue;
    }
    if (!walk(k.key, (k.mods & GLFW_MOD_SHIFT) != 0)) handle_key(k.key);
  }
}

// Arrow keys walk the eye (and the orbit's target with it) in the horizontal plane of the
// view, Page Up / Page Down lift it: 1 % of the scene's size a press, 10 % with Shift. The
// way to leave a photosphere's capture point and watch the parallax grow in |A - B|.
bool LabApp::walk(int key, bool shift) {
  Vec3 step(0.0f);
  const Vec3 forward = camera_forward(state_.camera);
  Vec3 ahead(forward.x, 0.0f, forward.z);
  ahead = glm::length(ahead) > 1e-6f ? glm::normalize(ahead) : Vec3(0.0f, 0.0f, -1.0f);
  const Vec3 right = glm::normalize(glm::cross(ahead, Vec3(0, 1, 0)));
  switch (key) {
    case GLFW_KEY_UP: step = ahead; break;
    case GLFW_KEY_DOWN: step = -ahead; break;
    case GLFW_KEY_RIGHT: step = right; break;
    case GLFW_KEY_LEFT: step = -right; break;
    case GLFW_KEY_PAGE_UP: step = Vec3(0, 1, 0); break;
    case GLFW_KEY_PAGE_DOWN: step = Vec3(0, -1, 0); break;
    default: return false;
  }
  const Aabb b = state_.world->bounds;
  const float size = b.empty() ? 1.0f : glm::length(b.extent());
  state_.ensure_orbit();
  state_.orbit.target += step * (shift ? 0.1f : 0.01f) * size;
  state_.camera = camera_from_orbit(state_.orbit, state_.camera);
  state_.turntable = false;
  return true;
}

void LabApp::handle_key(int key) {
  RenderSettings& s = state_.settings;
  switch (key) {
    case GLFW_KEY_1: views_.set_layout(Layout::single); break;
    case GLFW_KEY_2: views_.set_layout(Layout::side_by_side); break;
    case GLFW_KEY_3: views_.set_layout(Layout::grid); break;
    case GLFW_KEY_S: s.shading = ShadingModel((int(s.shading) + 1) % 3); break;
    case GLFW_KEY_N: s.normals = NormalMode((int(s.normals) + 1) % 3); break;
    case GLFW_KEY_I: s.inside = InsideTest((int(s.inside) + 1) % 2); break;
    case GLFW_KEY_A: s.ambient = !s.ambient; break;
    case GLFW_KEY_B: s.cull_backfaces = !s.cull_backfaces; break;
    case GLFW_KEY_L: views_.toggle_linear_depth(); break;
    case GLFW_KEY_M: views_.next_color_map(); break;
    case GLFW_KEY_T: state_.turntable = !state_.turntable; break;
    case GLFW_KEY_R: state_.reset_camera(); break;
    case GLFW_KEY_F: views_.zoom_to_fit(); break;
    case GLFW_KEY_V: views_.next_preset(); break;
    case GLFW_KEY_X: std::swap(state_.slots[0].algorithm, state_.slots[1].algorithm); break;
    case GLFW_KEY_F12: export_.write_window_png(state_.save_path("renderlab-window")); break;
    default: break;
  }
}

// ---------------------------------------------------------------------------------------
// The loop

void LabApp::wait_or_poll() {
  // Poll while something moves (input in the last moments, the turntable,
  // --quit-after-frames); otherwise sleep until an event or a frame arrives (the workers
  // post an empty event), so an idle window leaves the cores to rendering.
  bool active = state_.turntable || photosphere_.playing() || quit_requested_ || launch_.quit_after_frames >= 0 ||
                Clock::now() < state_.active_until || ImGui::IsAnyMouseDown();
  if (active) {
    glfwPollEvents();
    return;
  }
  auto t0 = Clock::now();
  glfwWaitEventsTimeout(0.5);
  // Woken before the timeout: an event (or a frame) came; keep drawing for a moment so
  // hover states and the new frame settle.
  if (Clock::now() - t0 < std::chrono::milliseconds(490))
    state_.active_until = Clock::now() + std::chrono::milliseconds(300);
}

void LabApp::open_dropped_files() {
  std::vector<std::string> dropped;
  {
    std::lock_guard lock(drop_mutex_);
    dropped.swap(dropped_);
  }
  if (!dropped.empty()) controls_.open_dropped(dropped.back());  // several files: the last one wins
}

void LabApp::advance_clock() {
  auto now = Clock::now();
  float dt = std::chrono::duration<float>(now - last_frame_time_).count();
  last_frame_time_ = now;
  if (frames_ > 0) stats_.record_frame(dt);
  latency_.update(frames_ > 0 ? dt : 0.0);
  photosphere_.advance(dt);
  if (state_.turntable) {
    state_.ensure_orbit();
    state_.orbit.yaw += std::min(dt, 0.1f) * 0.6f;
    state_.camera = camera_from_orbit(state_.orbit, state_.camera);
  }
}

void LabApp::build_ui() {
  keys_.before_new_frame();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  keys_.after_new_frame();
  ImGui::GetIO().FontGlobalScale = state_.ui_scale;
  handle_shortcuts();
  controls_.draw();
  views_.draw();
  stats_.draw();
  speed_chart_.draw();
  ImGui::Render();
}

void LabApp::present(int* fw, int* fh) {
  glfwGetFramebufferSize(window_, fw, fh);
  glViewport(0, 0, *fw, *fh);
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  ++frames_;
}

int LabApp::run() {
  bool final_frame = false;
  start_time_ = last_frame_time_ = Clock::now();
  while (!glfwWindowShouldClose(window_) || quit_requested_) {
    // Take the events: files dropped, the frame time, the turntable's step.
    wait_or_poll();
    if (glfwWindowShouldClose(window_) && !quit_requested_) break;
    open_dropped_files();
    advance_clock();
    const Clock::time_point now = last_frame_time_;

    // Start the renders the inputs need; take the finished frames and their pictures.
    lod_.update();
    detect_changes();
    schedule_renders();
    collect_results();
    reference_.update();
    speed_chart_.update();
    views_.update_pictures();
    if (quit_requested_) {
      state_.turntable = false;  // let the views catch up with a camera that stays put
      latency_.freeze();
      // Draw one more frame once every view shows the current settings, then save and quit.
      if (ready_to_quit(now)) final_frame = true;
    }

    // Build the panels and draw them.
    build_ui();
    int fw = 0, fh = 0;
    present(&fw, &fh);

    // Save and quit, or count towards --quit-after-frames, and show the frame.
    if (final_frame) {
      if (!launch_.screenshot.empty() && export_.write_window_png(launch_.screenshot))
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

void LabApp::print_summary() {
  double seconds = std::chrono::duration<double>(Clock::now() - start_time_).count();
  RenderSettings rs = state_.render_settings();
  std::printf("renderlab app: %d frames in %.2f s (%.1f FPS UI loop overall, %.1f FPS over the last %zu), "
              "scene '%s', %dx%d\n",
              frames_, seconds, frames_ / std::max(seconds, 1e-9), stats_.recent_fps(), stats_.recent_frames(),
              state_.scene_name.c_str(), rs.width, rs.height);
  for (const Slot& slot : state_.slots) {
    std::printf("renderlab app: slot %s %s: %llu frames finished (%.1f per second)", slot.label,
                slot.algorithm.c_str(), static_cast<unsigned long long>(slot.finished),
                double(slot.finished) / std::max(seconds, 1e-9));
    if (slot.frame) std::printf(", last %.2f ms (total_ms)", slot.frame->times.total_ms);
    if (!slot.error.empty()) std::printf(", error: %s", slot.error.c_str());
    std::printf("\n");
  }
  reference_.print_summary();
  speed_chart_.print_summary();
  latency_.print_summary();
  if (!state_.scene_error.empty())
    std::printf("renderlab app: scene error shown: %s\n", state_.scene_error.c_str());
  std::fflush(stdout);
}

}  // namespace rlab::ui
