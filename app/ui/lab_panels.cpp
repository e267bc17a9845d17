// The controls column: scene, algorithms and render settings, materials, lights, view
// options, export. Every widget writes straight into RenderSettings (or the scene's
// lights); LabApp::detect_changes() sees the difference and starts new renders.
#include "lab_app.h"

#include "gl/shaders.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <rlab/base/render.h>
#include <rlab/scene/builtin_scenes.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rlab::ui {

namespace {

constexpr float kControlsWidth = 370.0f;
const ImVec4 kErrorColor{1.0f, 0.35f, 0.35f, 1.0f};
const ImVec4 kDimColor{0.65f, 0.65f, 0.65f, 1.0f};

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

const char* slot_algorithm_label(const std::string& name) {
  if (name == kGpuAlgorithm) return "gl (GPU reference)";
  return name.c_str();
}

}  // namespace

void LabApp::draw_controls() {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(kControlsWidth * ui_scale_, io.DisplaySize.y));
  ImGui::Begin("Controls", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  ImGui::TextUnformatted("renderlab");
  ImGui::SameLine();
  ImGui::TextColored(kDimColor, "- the rendering lab");
  if (!status_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(status_error_ ? kErrorColor : ImVec4(0.55f, 0.85f, 0.55f, 1.0f), "%s",
                       status_.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Separator();
  ImGui::PushItemWidth(-150.0f * ui_scale_);
  draw_scene_section();
  draw_render_section();
  draw_algorithm_section();
  draw_material_section();
  draw_lights_section();
  draw_view_section();
  draw_export_section();
  draw_help_section();
  ImGui::PopItemWidth();
  ImGui::End();
}

void LabApp::draw_scene_section() {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const auto& scenes = builtin_scenes();
  if (ImGui::BeginCombo("built-in", scene_name_.c_str())) {
    for (const BuiltinSceneInfo& info : scenes) {
      if (ImGui::Selectable(info.name, scene_name_ == info.name)) {
        if (Status st = load_scene(info.name, false); !st)
          scene_error_ = st.error();
        else
          scene_error_.clear();
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info.description);
    }
    ImGui::EndCombo();
  }
  for (const BuiltinSceneInfo& info : scenes)
    if (scene_name_ == info.name) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(kDimColor, "%s", info.description);
      ImGui::PopTextWrapPos();
    }

  if (focus_path_box_) {
    ImGui::SetKeyboardFocusHere();
    focus_path_box_ = false;
  }
  bool enter = ImGui::InputTextWithHint("##path", ".gltf / .glb / .obj path (Ctrl+O)", &path_box_,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Open") || enter) open_from_ui(path_box_);
  ImGui::TextColored(kDimColor, "or drop a file onto the window");
  if (!scene_error_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColor, "Error: %s", scene_error_.c_str());
    ImGui::TextColored(kErrorColor, "(still showing '%s')", scene_name_.c_str());
    ImGui::PopTextWrapPos();
  }
  for (const std::string& w : scene_warnings_) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "warning: %s", w.c_str());
    ImGui::PopTextWrapPos();
  }

  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(kDimColor, "camera: drag a view = orbit, right-drag = pan, wheel = dolly");
  ImGui::PopTextWrapPos();
  if (ImGui::Button("Reset camera (R)")) reset_camera();
  ImGui::SameLine();
  ImGui::Checkbox("turntable (T)", &turntable_);
  ImGui::DragFloat("fov y", &camera_.fov_y_degrees, 0.2f, 5.0f, 150.0f, "%.1f deg");
}

void LabApp::draw_render_section() {
  if (!ImGui::CollapsingHeader("Algorithm and pipeline", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (Slot& slot : slots_) {
    ImGui::PushID(slot.label);
    std::string label = std::string("view ") + slot.label;
    if (ImGui::BeginCombo(label.c_str(), slot_algorithm_label(slot.algorithm))) {
      for (const AlgorithmInfo& a : algorithms()) {
        if (ImGui::Selectable(a.name, slot.algorithm == a.name)) slot.algorithm = a.name;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", a.description);
      }
      if (ImGui::Selectable("gl (GPU reference)", slot.is_gpu())) slot.algorithm = kGpuAlgorithm;
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("OpenGL (Mesa llvmpipe here) with the same formulas in GLSL");
      ImGui::EndCombo();
    }
    ImGui::PopID();
  }
  static constexpr ShadingModel kShading[] = {ShadingModel::flat_color, ShadingModel::lambert,
                                              ShadingModel::blinn_phong};
  static constexpr NormalMode kNormals[] = {NormalMode::flat, NormalMode::vertex, NormalMode::pixel};
  static constexpr InsideTest kInside[] = {InsideTest::edge_function, InsideTest::barycentric};
  static constexpr DepthFormat kDepth[] = {DepthFormat::float32, DepthFormat::unorm24,
                                           DepthFormat::unorm16, DepthFormat::float32_reversed};
  static constexpr Interpolation kInterp[] = {Interpolation::perspective, Interpolation::affine};
  enum_combo("shading (S)", &settings_.shading, kShading);
  ImGui::Checkbox("ambient L_a (A)", &settings_.ambient);
  enum_combo("normals (N)", &settings_.normals, kNormals);
  help_marker("flat: the face normal; vertex: Gouraud, lighting at the vertices, interpolated; "
              "pixel: the interpolated normal, lit per pixel");
  enum_combo("inside test (I)", &settings_.inside, kInside);
  help_marker("edge: 2D edge functions with the top-left rule; barycentric: the lecture's formula "
              "(e_i, d_ij, s = 1/(d11 d22 - d12^2))");
  enum_combo("depth format", &settings_.depth, kDepth);
  enum_combo("interpolation", &settings_.interpolation, kInterp);
  ImGui::Checkbox("back-face culling (B)", &settings_.cull_backfaces);
  static constexpr AntiAliasing kAa[] = {AntiAliasing::none, AntiAliasing::grid, AntiAliasing::rotated,
                                         AntiAliasing::jittered, AntiAliasing::msaa};
  static constexpr TextureFilter kFilter[] = {TextureFilter::nearest, TextureFilter::bilinear,
                                              TextureFilter::trilinear};
  static constexpr IntersectTest kIntersect[] = {IntersectTest::moller, IntersectTest::watertight};
  static constexpr PainterSort kSort[] = {PainterSort::farthest, PainterSort::nearest, PainterSort::centroid};
  enum_combo("anti-aliasing", &settings_.aa, kAa);
  if (settings_.aa != AntiAliasing::none) {
    static constexpr int kSamples[] = {1, 4, 9, 16};
    int current = 0;
    for (int i = 0; i < 4; ++i)
      if (settings_.samples == kSamples[i]) current = i;
    if (ImGui::Combo("samples per pixel", &current, "1\0" "4\0" "9\0" "16\0")) settings_.samples = kSamples[current];
  } else {
    settings_.samples = 1;
  }
  draw_reference_error();
  ImGui::Checkbox("textures", &settings_.textures);
  ImGui::SameLine();
  ImGui::Checkbox("normal/bump maps", &settings_.normal_maps);
  help_marker("the lecture's map types: off, the interpolated normal is lit (colour textures stay)");
  enum_combo("texture filter", &settings_.texture_filter, kFilter);
  enum_combo("ray/triangle test", &settings_.intersect, kIntersect);
  ImGui::SameLine();
  ImGui::Checkbox("shadows", &settings_.shadows);
  help_marker("ray casters only: Moller-Trumbore or watertight (Woop et al. 2013); shadow rays to every light");
  enum_combo("painter sort key", &settings_.painter_sort, kSort);

  // Near / far: the scene camera's, or an override.
  Camera eff = effective_camera(camera_, settings_);
  bool near_on = settings_.near_plane.has_value(), far_on = settings_.far_plane.has_value();
  if (ImGui::Checkbox("##near_on", &near_on))
    settings_.near_plane = near_on ? std::optional<float>(eff.near_plane) : std::nullopt;
  ImGui::SameLine();
  float n = eff.near_plane, f = eff.far_plane;
  ImGui::BeginDisabled(!near_on);
  if (ImGui::DragFloat("near", &n, std::max(1e-4f, n * 0.01f), 1e-5f, 1e5f, "%.5g",
                       ImGuiSliderFlags_Logarithmic) &&
      near_on)
    settings_.near_plane = std::max(n, 1e-6f);
  ImGui::EndDisabled();
  if (ImGui::Checkbox("##far_on", &far_on))
    settings_.far_plane = far_on ? std::optional<float>(eff.far_plane) : std::nullopt;
  ImGui::SameLine();
  ImGui::BeginDisabled(!far_on);
  if (ImGui::DragFloat("far", &f, std::max(1e-3f, f * 0.01f), 1e-4f, 1e7f, "%.5g",
                       ImGuiSliderFlags_Logarithmic) &&
      far_on)
    settings_.far_plane = std::max(f, 1e-5f);
  ImGui::EndDisabled();
  help_marker("tick to override the scene camera's plane; window depth d = f (w - n) / (w (f - n))");

  RenderSettings rs = render_settings();
  char scale_text[48];
  std::snprintf(scale_text, sizeof scale_text, "%.2f -> %dx%d", double(resolution_scale_), rs.width, rs.height);
  ImGui::SliderFloat("resolution scale", &resolution_scale_, 0.1f, 2.0f, scale_text);
  if (ImGui::Button("960x540")) {
    settings_.width = 960;
    settings_.height = 540;
    resolution_scale_ = 1.0f;
  }
  ImGui::SameLine();
  if (ImGui::Button("1280x720")) {
    settings_.width = 1280;
    settings_.height = 720;
    resolution_scale_ = 1.0f;
  }
  ImGui::SameLine();
  if (ImGui::Button("160x90")) {
    settings_.width = 160;
    settings_.height = 90;
    resolution_scale_ = 1.0f;
  }
}

void LabApp::draw_material_section() {
  if (!ImGui::CollapsingHeader("Material overrides")) return;
  const Material fallback = scene_->materials.empty() ? Material{} : scene_->materials[0];
  bool x_on = settings_.shininess.has_value();
  if (ImGui::Checkbox("##x_on", &x_on))
    settings_.shininess = x_on ? std::optional<float>(std::clamp(fallback.shininess, 1.0f, 1000.0f))
                               : std::nullopt;
  ImGui::SameLine();
  if (x_on) {
    ImGui::SliderFloat("shininess x", &*settings_.shininess, 1.0f, 1000.0f, "%.1f",
                       ImGuiSliderFlags_Logarithmic);
  } else {
    ImGui::TextColored(kDimColor, "shininess x: the scene's own");
  }
  help_marker("Blinn-Phong exponent x in s I max(0, n.b)^x (logarithmic slider 1..1000)");
  optional_color("specular s", &settings_.specular, fallback.specular, "s in s I max(0, n.b)^x");
  optional_color("diffuse d", &settings_.diffuse, fallback.diffuse, "d in d I max(0, n.l)");
  optional_color("ambient L_a", &settings_.ambient_color, scene_->ambient,
                 "L_a, added as is (not multiplied by d), as on the slides");
}

void LabApp::draw_lights_section() {
  if (!ImGui::CollapsingHeader("Lights")) return;
  bool changed = false;
  int remove = -1;
  for (size_t i = 0; i < lights_.size(); ++i) {
    Light& l = lights_[i];
    ImGui::PushID(int(i));
    ImGui::Separator();
    ImGui::Text("light %zu", i);
    ImGui::SameLine();
    int type = l.type == LightType::point ? 0 : 1;
    ImGui::SetNextItemWidth(110.0f * ui_scale_);
    if (ImGui::Combo("##type", &type, "point\0directional\0")) {
      l.type = type == 0 ? LightType::point : LightType::directional;
      changed = true;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) remove = int(i);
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
    ImGui::PopID();
  }
  if (remove >= 0) {
    lights_.erase(lights_.begin() + remove);
    changed = true;
  }
  ImGui::Separator();
  ImGui::BeginDisabled(int(lights_.size()) >= gl::kMaxLights);
  if (ImGui::Button("Add point light")) {
    Light l;
    l.type = LightType::point;
    l.position = camera_.position + camera_up(camera_) * 1.0f;  // over the viewer's shoulder
    l.intensity = Vec3(0.5f);
    lights_.push_back(l);
    changed = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Add directional")) {
    Light l;
    l.type = LightType::directional;
    l.direction = camera_forward(camera_);
    l.intensity = Vec3(0.5f);
    lights_.push_back(l);
    changed = true;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Scene's lights")) {
    lights_ = scene_->lights;
    changed = true;
  }
  if (changed) apply_light_edits();
}

void LabApp::draw_view_section() {
  if (!ImGui::CollapsingHeader("Views", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int layout = int(layout_);
  ImGui::RadioButton("one (1)", &layout, 0);
  ImGui::SameLine();
  ImGui::RadioButton("side by side (2)", &layout, 1);
  ImGui::SameLine();
  ImGui::RadioButton("2x2 (3)", &layout, 2);
  layout_ = Layout(layout);
  if (ImGui::Button("A | B")) {
    layout_ = Layout::side_by_side;
    panels_[0] = ViewKind::a_color;
    panels_[1] = ViewKind::b_color;
  }
  ImGui::SameLine();
  if (ImGui::Button("colour | depth")) {
    layout_ = Layout::side_by_side;
    panels_[0] = ViewKind::a_color;
    panels_[1] = ViewKind::a_depth;
  }
  ImGui::SameLine();
  if (ImGui::Button("A | diff")) {
    layout_ = Layout::side_by_side;
    panels_[0] = ViewKind::a_color;
    panels_[1] = ViewKind::diff;
  }
  ImGui::SameLine();
  if (ImGui::Button("all four")) {
    layout_ = Layout::grid;
    panels_ = {ViewKind::a_color, ViewKind::a_depth, ViewKind::b_color, ViewKind::b_depth};
  }

  ImGui::Text("zoom");
  ImGui::SameLine();
  if (ImGui::SmallButton("fit (F)")) zoom_ = 0;
  for (float z : {1.0f, 2.0f, 4.0f, 8.0f, 16.0f}) {
    ImGui::SameLine();
    char label[16];
    std::snprintf(label, sizeof label, "%g:1", double(z));
    if (ImGui::SmallButton(label)) zoom_ = z;
  }
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(kDimColor, "Ctrl+wheel: zoom in x2 steps; middle- or Shift-drag: pan the image");
  ImGui::PopTextWrapPos();

  ImGui::Separator();
  ImGui::TextUnformatted("depth view");
  int linear = depth_options_.linear ? 1 : 0;
  ImGui::RadioButton("window depth d (non-linear)", &linear, 0);
  ImGui::RadioButton("eye distance w (linear) (L)", &linear, 1);
  depth_options_.linear = linear == 1;
  int map = int(depth_options_.map);
  if (ImGui::Combo("colour map (M)", &map, kColorMapNames, IM_ARRAYSIZE(kColorMapNames)))
    depth_options_.map = ColorMap(map);
  int range = int(depth_options_.range);
  if (ImGui::Combo("range", &range, "covered min..max\0full (0..1 or near..far)\0manual\0")) {
    DepthRangeMode mode = DepthRangeMode(range);
    if (mode == DepthRangeMode::manual && depth_options_.range != DepthRangeMode::manual) {
      depth_options_.manual_lo = slots_[0].depth_lo;  // start from what is shown
      depth_options_.manual_hi = slots_[0].depth_hi;
    }
    depth_options_.range = mode;
  }
  if (depth_options_.range == DepthRangeMode::manual) {
    float speed = std::max(1e-5f, (depth_options_.manual_hi - depth_options_.manual_lo) * 0.005f);
    ImGui::DragFloatRange2("lo..hi", &depth_options_.manual_lo, &depth_options_.manual_hi, speed,
                           0.0f, depth_options_.linear ? 1e7f : 1.0f, "%.6g", "%.6g");
  }
  ImGui::TextColored(kDimColor, "A range %.6g .. %.6g %s", double(slots_[0].depth_lo),
                     double(slots_[0].depth_hi), depth_options_.linear ? "(eye units)" : "(d)");

  ImGui::Separator();
  ImGui::TextUnformatted("difference view");
  bool diff_changed = ImGui::SliderFloat("amplify", &diff_amplify_, 1.0f, 128.0f, "x%.0f",
                                         ImGuiSliderFlags_Logarithmic);
  diff_changed |= ImGui::SliderInt("tolerance", &diff_tolerance_, 0, 32, "%d / 255");
  diff_changed |= ImGui::Checkbox("mark differing triangle ids (magenta)", &diff_mark_ids_);
  if (diff_changed) diff_dirty_ = true;
}

void LabApp::draw_export_section() {
  if (!ImGui::CollapsingHeader("Export")) return;
  ImGui::InputText("save folder", &save_dir_);
  if (ImGui::Button("Copy `renderlab render` command (Ctrl+C)")) copy_command_line();
  if (!command_line_.empty()) {
    ImGui::InputTextMultiline("##cmd", &command_line_, ImVec2(-1, 70 * ui_scale_),
                              ImGuiInputTextFlags_ReadOnly);
  }
  if (ImGui::Button("Screenshot the window (F12)")) write_window_png(save_path("renderlab-window"));
  ImGui::TextColored(kDimColor, "each view has its own PNG button");
  ImGui::SliderFloat("UI scale", &ui_scale_, 0.75f, 2.0f, "%.2f");
}

void LabApp::draw_help_section() {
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
