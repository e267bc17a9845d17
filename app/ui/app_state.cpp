#include "app_state.h"

#include "cli/scene_source.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace rlab::ui {

void push_history(std::deque<float>& history, float v) {
  history.push_back(v);
  while (history.size() > kHistory) history.pop_front();
}

Camera Slot::camera() const { return effective_camera(job.camera, job.settings); }

// ---------------------------------------------------------------------------------------
// Scene and camera

Status AppState::load_scene(const std::string& name_or_path, bool initial) {
  std::vector<std::string> warnings;
  Expected<Scene> loaded = cli::load_scene(name_or_path, &warnings);
  if (!loaded) return make_error(loaded.error());
  std::string name = name_or_path.empty() ? std::string(loaded->name) : name_or_path;
  if (name.empty()) name = "showcase";
  scene_warnings = std::move(warnings);
  auto shared = std::make_shared<const Scene>(std::move(loaded).value());
  initial_camera = cli::scene_camera(*shared);
  camera = initial_camera;
  orbit_active = false;
  photosphere.eye = initial_camera.position;
  ++photosphere.version;
  set_scene(shared, name);
  if (!initial) set_status("opened " + name);
  return ok_status();
}

void AppState::open_from_ui(const std::string& raw) {
  std::string path = raw;
  while (!path.empty() && std::isspace(static_cast<unsigned char>(path.back()))) path.pop_back();
  while (!path.empty() && std::isspace(static_cast<unsigned char>(path.front()))) path.erase(0, 1);
  if (path.size() >= 7 && path.rfind("file://", 0) == 0) path = path.substr(7);
  if (path.empty()) return;
  Status st = load_scene(path, false);
  if (!st) {
    // Keep the previous scene; the error stays visible under the scene picker.
    scene_error = st.error();
    set_status("could not open " + path + " (kept " + scene_name + ")", true);
    std::fprintf(stderr, "renderlab: %s (keeping scene '%s')\n", st.error().c_str(), scene_name.c_str());
  } else {
    scene_error.clear();
  }
}

void AppState::set_scene(std::shared_ptr<const Scene> new_scene, const std::string& name) {
  scene = std::move(new_scene);
  world = std::make_shared<const WorldGeometry>(flatten(*scene));
  scene_name = name;
  lights = scene->lights;
  lights_edited = false;
  pick.pin_valid = false;
  ++scene_version;
}

void AppState::apply_light_edits() {
  auto copy = std::make_shared<Scene>(*scene);
  copy->lights = lights;
  scene = std::move(copy);
  lights_edited = true;
  ++scene_version;
}

void AppState::reset_camera() {
  camera = initial_camera;
  orbit_active = false;
  turntable = false;
}

void AppState::ensure_orbit() {
  if (orbit_active) return;
  Aabb b = world->bounds;
  Vec3 centre = b.empty() ? Vec3(0.0f) : b.center();
  float radius = b.empty() ? 1.0f : 0.5f * glm::length(b.extent());
  orbit = orbit_from_camera(camera, centre, std::max(0.05f * radius, 1e-3f));
  orbit_active = true;
}

// ---------------------------------------------------------------------------------------
// Settings and output

RenderSettings AppState::render_settings() const {
  RenderSettings s = settings;
  s.width = std::clamp(int(std::lround(float(settings.width) * resolution_scale)), 1, kMaxResolution);
  s.height = std::clamp(int(std::lround(float(settings.height) * resolution_scale)), 1, kMaxResolution);
  return s;
}

RenderSettings AppState::slot_settings(const Slot& slot) const {
  RenderSettings s = render_settings();
  s.algorithm = slot.algorithm;
  return s;
}

void AppState::set_status(const std::string& message, bool error) {
  status = message;
  status_error = error;
}

std::string AppState::save_path(const std::string& stem) const {
  namespace fs = std::filesystem;
  fs::path dir = save_dir.empty() ? fs::path(".") : fs::path(save_dir);
  for (int i = 0;; ++i) {
    std::string name = stem;
    if (i) name += '-' + std::to_string(i);
    fs::path p = dir / (name + ".png");
    if (!fs::exists(p)) return fs::absolute(p).lexically_normal().string();
  }
}

}  // namespace rlab::ui
