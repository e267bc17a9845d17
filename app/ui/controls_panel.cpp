#include "controls_panel.h"

#include <cli/scene_source.h>
#include <framework/labs.h>

#include "gl/shaders.h"
#include "speed_chart_panel.h"
#include "ui_style.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <rlab/scene/builtin_scenes.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rlab::ui {

namespace {

void help_marker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

template <class E, size_t N>
bool enum_combo(const char* label, E* value, const E (&values)[N]) {
  bool changed = false;
  if (ImGui::BeginCombo(label, to_string(*value))) {
    for (E v : values) {
      bool selected = v == *value;
      if (ImGui::Selectable(to_string(v), selected)) {
        *value = v;
        changed = true;
      }
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  return changed;
}

// An optional<Vec3> colour override: a checkbox, then the colour when it is on.
void optional_color(const char* label, std::optional<Vec3>* value, Vec3 fallback, const char* help) {
  bool on = value->has_value();
  ImGui::PushID(label);
  if (ImGui::Checkbox("##on", &on)) *value = on ? std::optional<Vec3>(fallback) : std::nullopt;
  ImGui::SameLine();
  if (on) {
    Vec3& v = **value;
    ImGui::ColorEdit3(label, &v.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
    v = glm::max(v, Vec3(0.0f));
  } else {
    ImGui::TextColored(kDimColor, "%s: the scene's own", label);
  }
  help_marker(help);
  ImGui::PopID();
}

// An optional<float> plane override: a checkbox, then the value (disabled when off).
void optional_plane(const char* label, std::optional<float>* value, float current, float min_speed, float lo,
                    float hi, float floor) {
  bool on = value->has_value();
  std::string id = std::string("##") + label + "_on";
  if (ImGui::Checkbox(id.c_str(), &on)) *value = on ? std::optional<float>(current) : std::nullopt;
  ImGui::SameLine();
  ImGui::BeginDisabled(!on);
  float v = current;
  if (ImGui::DragFloat(label, &v, std::max(min_speed, v * 0.01f), lo, hi, "%.5g", ImGuiSliderFlags_Logarithmic) && on)
    *value = std::max(v, floor);
  ImGui::EndDisabled();
}

const char* slot_algorithm_label(const std::string& name) {
  if (name == kGpuAlgorithm) return "gl (GPU reference)";
  return name.c_str();
}

}  // namespace

void ControlsPanel::draw() {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(kControlsWidth * state_.ui_scale, io.DisplaySize.y));
  ImGui::Begin("Controls", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  ImGui::TextUnformatted("renderlab");
  ImGui::SameLine();
  ImGui::TextColored(kDimColor, "- the rendering lab");
  if (!state_.status.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(state_.status_error ? kErrorColor : ImVec4(0.55f, 0.85f, 0.55f, 1.0f), "%s",
                       state_.status.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Separator();
  ImGui::PushItemWidth(-150.0f * state_.ui_scale);
  const bool latency_on_top = latency_.active();  // playing: on top, where its numbers show
  if (latency_on_top) latency_.draw_section();
  draw_scene_section();
  draw_render_section();
  tools_.draw_section();
  photosphere_.draw_section();
  if (!latency_on_top) latency_.draw_section();
  lod_.draw_section();
  draw_material_section();
  draw_lights_section();
  views_.draw_options();
  draw_export_section();
  draw_help_section();
  ImGui::PopItemWidth();
  ImGui::End();
}

void ControlsPanel::open_dropped(const std::string& path) {
  path_box_ = path;
  state_.open_from_ui(path);
}

// ---------------------------------------------------------------------------------------
// Scene and camera

void ControlsPanel::draw_scene_section() {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  draw_scene_picker();
  // The path box (Enter or Open) and what a file that did not load said.
  if (focus_path_box_) {
    ImGui::SetKeyboardFocusHere();
    focus_path_box_ = false;
  }
  bool enter = ImGui::InputTextWithHint("##path", ".gltf / .glb / .obj path (Ctrl+O)", &path_box_,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Open") || enter) state_.open_from_ui(path_box_);
  ImGui::TextColored(kDimColor, "or drop a file onto the window");
  if (!state_.scene_error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColor, "Error: %s", state_.scene_error.c_str());
    ImGui::TextColored(kErrorColor, "(still showing '%s')", state_.scene_name.c_str());
    ImGui::PopTextWrapPos();
  }
  for (const std::string& w : state_.scene_warnings) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kWarningColor, "warning: %s", w.c_str());
    ImGui::PopTextWrapPos();
  }
  draw_camera_controls();
}

void ControlsPanel::draw_scene_picker() {
  const auto& scenes = builtin_scenes();
  if (ImGui::BeginCombo("built-in", state_.scene_name.c_str())) {
    for (const BuiltinSceneInfo& info : scenes) {
      if (ImGui::Selectable(info.name, state_.scene_name == info.name)) {
        if (Status st = state_.load_scene(info.name, false); !st)
          state_.scene_error = st.error();
        else
          state_.scene_error.clear();
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info.description);
    }
    // Built from the course's meshes by the CLI (cli/scene_source.h), not by core.
    if (ImGui::Selectable(cli::kLodFieldName, state_.scene_name == cli::kLodFieldName)) {
      if (Status st = state_.load_scene(cli::kLodFieldName, false); !st)
        state_.scene_error = st.error();
      else
        state_.scene_error.clear();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("120 bunnies and spot cows from 2 to 60 m: the LOD section's scene");
    ImGui::EndCombo();
  }
  for (const BuiltinSceneInfo& info : scenes)
    if (state_.scene_name == info.name) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(kDimColor, "%s", info.description);
      ImGui::PopTextWrapPos();
    }
}

void ControlsPanel::draw_camera_controls() {
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(kDimColor, "camera: drag a view = orbit, right-drag = pan, wheel = dolly");
  ImGui::PopTextWrapPos();
  if (ImGui::Button("Reset camera (R)")) state_.reset_camera();
  ImGui::SameLine();
  ImGui::Checkbox("turntable (T)", &state_.turntable);
  ImGui::DragFloat("fov y", &state_.camera.fov_y_degrees, 0.2f, 5.0f, 150.0f, "%.1f deg");
}

// ---------------------------------------------------------------------------------------
// Algorithm and pipeline

void ControlsPanel::draw_render_section() {
  if (!ImGui::CollapsingHeader("Algorithm and pipeline", ImGuiTreeNodeFlags_DefaultOpen)) return;
  draw_algorithm_pickers();
  draw_pipeline_options();
  draw_antialiasing_options();
  reference_.draw();
  if (speed_chart_) speed_chart_->draw_button();
  draw_other_options();
  draw_near_far();
  draw_resolution();
}

void ControlsPanel::draw_algorithm_pickers() {
  for (Slot& slot : state_.slots) {
    ImGui::PushID(slot.label);
    std::string label = std::string("view ") + slot.label;
    if (ImGui::BeginCombo(label.c_str(), slot_algorithm_label(slot.algorithm))) {
      for (const AlgorithmInfo& a : algorithms()) {
        if (ImGui::Selectable(a.name, slot.algorithm == a.name)) slot.algorithm = a.name;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", a.description);
      }
      if (ImGui::Selectable("gl (GPU reference)", slot.is_gpu())) slot.algorithm = kGpuAlgorithm;
      if (ImGui::Selectable(kPhotosphereAlgorithm, slot.algorithm == kPhotosphereAlgorithm)) slot.algorithm = kPhotosphereAlgorithm;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("the scene captured once in every direction (Photosphere section), re-sampled for the view");
      if (ImGui::Selectable(kPhotosphereDepthAlgorithm, slot.algorithm == kPhotosphereDepthAlgorithm)) slot.algorithm = kPhotosphereDepthAlgorithm;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("the captured photosphere reprojected to the eye with its depth: parallax back, holes where the capture point saw nothing");
      // The labs' implementations, through each lab's readable path (labs/README.md).
      for (const labs::Lab& lab : labs::all_labs())
        for (const labs::ImplementationInfo& impl : lab.implementations()) {
          const std::string name = labs::lab_algorithm(lab, impl.name);
          if (ImGui::Selectable(name.c_str(), slot.algorithm == name)) slot.algorithm = name;
          if (ImGui::IsItemHovered())
            ImGui::SetTooltip("lab %s, %s: %s", lab.id, impl.name.c_str(), impl.mistake.empty() ? lab.title : impl.mistake.c_str());
        }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("OpenGL (Mesa llvmpipe here) with the same formulas in GLSL");
      ImGui::EndCombo();
    }
    ImGui::PopID();
  }
}

void ControlsPanel::draw_pipeline_options() {
  static constexpr ShadingModel kShading[] = {ShadingModel::flat_color, ShadingModel::lambert,
                                              ShadingModel::blinn_phong};
  static constexpr NormalMode kNormals[] = {NormalMode::flat, NormalMode::vertex, NormalMode::pixel};
  static constexpr InsideTest kInside[] = {InsideTest::edge_function, InsideTest::barycentric};
  static constexpr DepthFormat kDepth[] = {DepthFormat::float32, DepthFormat::unorm24, DepthFormat::unorm16,
                                           DepthFormat::float32_reversed};
  static constexpr Interpolation kInterp[] = {Interpolation::perspective, Interpolation::affine};
  RenderSettings& s = state_.settings;
  enum_combo("shading (S)", &s.shading, kShading);
  ImGui::Checkbox("ambient L_a (A)", &s.ambient);
  enum_combo("normals (N)", &s.normals, kNormals);
  help_marker("flat: the face normal; vertex: Gouraud, lighting at the vertices, interpolated; "
              "pixel: the interpolated normal, lit per pixel");
  enum_combo("inside test (I)", &s.inside, kInside);
  help_marker("edge: 2D edge functions with the top-left rule; barycentric: the lecture's formula "
              "(e_i, d_ij, s = 1/(d11 d22 - d12^2))");
  enum_combo("depth format", &s.depth, kDepth);
  enum_combo("interpolation", &s.interpolation, kInterp);
  ImGui::Checkbox("back-face culling (B)", &s.cull_backfaces);
}

void ControlsPanel::draw_antialiasing_options() {
  static constexpr AntiAliasing kAa[] = {AntiAliasing::none, AntiAliasing::grid, AntiAliasing::rotated,
                                         AntiAliasing::jittered, AntiAliasing::msaa};
  RenderSettings& s = state_.settings;
  enum_combo("anti-aliasing", &s.aa, kAa);
  if (s.aa == AntiAliasing::none) {
    s.samples = 1;
    return;
  }
  static constexpr int kSamples[] = {1, 4, 9, 16};
  int current = 0;
  for (int i = 0; i < 4; ++i)
    if (s.samples == kSamples[i]) current = i;
  if (ImGui::Combo("samples per pixel", &current, "1\0" "4\0" "9\0" "16\0")) s.samples = kSamples[current];
}

void ControlsPanel::draw_other_options() {
  static constexpr TextureFilter kFilter[] = {TextureFilter::nearest, TextureFilter::bilinear,
                                              TextureFilter::trilinear};
  static constexpr IntersectTest kIntersect[] = {IntersectTest::moller, IntersectTest::watertight};
  static constexpr PainterSort kSort[] = {PainterSort::farthest, PainterSort::nearest, PainterSort::centroid};
  RenderSettings& s = state_.settings;
  ImGui::Checkbox("textures", &s.textures);
  ImGui::SameLine();
  ImGui::Checkbox("normal/bump maps", &s.normal_maps);
  help_marker("the lecture's map types: off, the interpolated normal is lit (colour textures stay)");
  enum_combo("texture filter", &s.texture_filter, kFilter);
  enum_combo("ray/triangle test", &s.intersect, kIntersect);
  ImGui::SameLine();
  ImGui::Checkbox("shadows", &s.shadows);
  help_marker("ray casters only: Moller-Trumbore or watertight (Woop et al. 2013); shadow rays to every light");
  enum_combo("painter sort key", &s.painter_sort, kSort);
}

void ControlsPanel::draw_near_far() {
  // The scene camera's planes, or an override.
  Camera eff = effective_camera(state_.camera, state_.settings);
  optional_plane("near", &state_.settings.near_plane, eff.near_plane, 1e-4f, 1e-5f, 1e5f, 1e-6f);
  optional_plane("far", &state_.settings.far_plane, eff.far_plane, 1e-3f, 1e-4f, 1e7f, 1e-5f);
  help_marker("tick to override the scene camera's plane; window depth d = f (w - n) / (w (f - n))");
}

void ControlsPanel::draw_resolution() {
  RenderSettings rs = state_.render_settings();
  char scale_text[48];
  std::snprintf(scale_text, sizeof scale_text, "%.2f -> %dx%d", double(state_.resolution_scale), rs.width, rs.height);
  ImGui::SliderFloat("resolution scale", &state_.resolution_scale, 0.1f, 2.0f, scale_text);
  // The presets set the base resolution at scale 1.
  const int presets[3][2] = {{960, 540}, {1280, 720}, {160, 90}};
  for (int i = 0; i < 3; ++i) {
    if (i) ImGui::SameLine();
    char label[16];
    std::snprintf(label, sizeof label, "%dx%d", presets[i][0], presets[i][1]);
    if (ImGui::Button(label)) {
      state_.settings.width = presets[i][0];
      state_.settings.height = presets[i][1];
      state_.resolution_scale = 1.0f;
    }
  }
}

// ---------------------------------------------------------------------------------------
// Materials and lights

void ControlsPanel::draw_material_section() {
  if (!ImGui::CollapsingHeader("Material overrides")) return;
  RenderSettings& s = state_.settings;
  const Material fallback = state_.scene->materials.empty() ? Material{} : state_.scene->materials[0];
  bool x_on = s.shininess.has_value();
  if (ImGui::Checkbox("##x_on", &x_on))
    s.shininess = x_on ? std::optional<float>(std::clamp(fallback.shininess, 1.0f, 1000.0f)) : std::nullopt;
  ImGui::SameLine();
  if (x_on) {
    ImGui::SliderFloat("shininess x", &*s.shininess, 1.0f, 1000.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
  } else {
    ImGui::TextColored(kDimColor, "shininess x: the scene's own");
  }
  help_marker("Blinn-Phong exponent x in s I max(0, n.b)^x (logarithmic slider 1..1000)");
  optional_color("specular s", &s.specular, fallback.specular, "s in s I max(0, n.b)^x");
  optional_color("diffuse d", &s.diffuse, fallback.diffuse, "d in d I max(0, n.l)");
  optional_color("ambient L_a", &s.ambient_color, state_.scene->ambient,
                 "L_a, added as is (not multiplied by d), as on the slides");
}

void ControlsPanel::draw_lights_section() {
  if (!ImGui::CollapsingHeader("Lights")) return;
  std::vector<Light>& lights = state_.lights;
  bool changed = false;
  int remove = -1;
  for (size_t i = 0; i < lights.size(); ++i) {
    ImGui::PushID(int(i));
    ImGui::Separator();
    ImGui::Text("light %zu", i);
    ImGui::SameLine();
    bool removed = false;
    changed |= draw_light(lights[i], &removed);
    if (removed) remove = int(i);
    ImGui::PopID();
  }
  if (remove >= 0) {
    lights.erase(lights.begin() + remove);
    changed = true;
  }
  ImGui::Separator();
  changed |= draw_add_lights();
  ImGui::SameLine();
  if (ImGui::Button("Scene's lights")) {
    lights = state_.scene->lights;
    changed = true;
  }
  if (changed) state_.apply_light_edits();
}

bool ControlsPanel::draw_light(Light& l, bool* remove) {
  bool changed = false;
  // Type, and the remove button.
  int type = l.type == LightType::point ? 0 : 1;
  ImGui::SetNextItemWidth(110.0f * state_.ui_scale);
  if (ImGui::Combo("##type", &type, "point\0directional\0")) {
    l.type = type == 0 ? LightType::point : LightType::directional;
    changed = true;
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("remove")) *remove = true;
  // Where it is.
  if (l.type == LightType::point) {
    changed |= ImGui::DragFloat3("position", &l.position.x, 0.05f);
  } else {
    changed |= ImGui::DragFloat3("direction", &l.direction.x, 0.01f);
    if (glm::dot(l.direction, l.direction) < 1e-8f) l.direction = Vec3(0, -1, 0);
  }
  // Colour (normalised) times intensity = the spectral intensity I.
  float strength = std::max({l.intensity.x, l.intensity.y, l.intensity.z});
  Vec3 color = strength > 0 ? l.intensity / strength : Vec3(1.0f);
  if (ImGui::ColorEdit3("colour", &color.x, ImGuiColorEditFlags_Float)) {
    l.intensity = glm::max(color, Vec3(0.0f)) * (strength > 0 ? strength : 1.0f);
    changed = true;
  }
  if (ImGui::DragFloat("intensity", &strength, 0.01f, 0.0f, 100.0f, "%.3f")) {
    l.intensity = color * std::max(strength, 0.0f);
    changed = true;
  }
  return changed;
}

bool ControlsPanel::draw_add_lights() {
  bool changed = false;
  std::vector<Light>& lights = state_.lights;
  ImGui::BeginDisabled(int(lights.size()) >= gl::kMaxLights);
  if (ImGui::Button("Add point light")) {
    Light l;
    l.type = LightType::point;
    l.position = state_.camera.position + camera_up(state_.camera) * 1.0f;  // over the viewer's shoulder
    l.intensity = Vec3(0.5f);
    lights.push_back(l);
    changed = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Add directional")) {
    Light l;
    l.type = LightType::directional;
    l.direction = camera_forward(state_.camera);
    l.intensity = Vec3(0.5f);
    lights.push_back(l);
    changed = true;
  }
  ImGui::EndDisabled();
  return changed;
}

// ---------------------------------------------------------------------------------------
// Export and keys

void ControlsPanel::draw_export_section() {
  if (!ImGui::CollapsingHeader("Export")) return;
  ImGui::InputText("save folder", &state_.save_dir);
  if (ImGui::Button("Copy `renderlab render` command (Ctrl+C)")) export_.copy_command_line();
  if (!export_.command_line().empty()) {
    ImGui::InputTextMultiline("##cmd", &export_.command_line(), ImVec2(-1, 70 * state_.ui_scale),
                              ImGuiInputTextFlags_ReadOnly);
  }
  if (ImGui::Button("Screenshot the window (F12)")) export_.write_window_png(state_.save_path("renderlab-window"));
  ImGui::TextColored(kDimColor, "each view has its own PNG button");
  ImGui::SliderFloat("UI scale", &state_.ui_scale, 0.75f, 2.0f, "%.2f");
}

void ControlsPanel::draw_help_section() {
  if (!ImGui::CollapsingHeader("Keys")) return;
  ImGui::TextUnformatted(
      "1 / 2 / 3   one view, side by side, 2x2\n"
      "S           cycle shading model\n"
      "N           cycle normals\n"
      "I           toggle inside test\n"
      "A           toggle ambient\n"
      "B           toggle back-face culling\n"
      "L           depth view linear / non-linear\n"
      "M           cycle depth colour map\n"
      "V           cycle view presets (four, A|B, A|diff, with diff)\n"
      "X           swap the algorithms of views A and B (--lab: yours and the reference)\n"
      "T           turntable on / off\n"
      "R           reset camera\n"
      "F           zoom to fit\n"
      "F12         screenshot the window\n"
      "Ctrl+O      type a scene path\n"
      "Ctrl+C      copy the command line\n"
      "Ctrl+Q      quit\n"
      "click       pin the inspected pixel");
}

}  // namespace rlab::ui
