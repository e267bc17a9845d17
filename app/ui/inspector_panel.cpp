#include "inspector_panel.h"

#include "ui_style.h"

#include <imgui.h>

#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace rlab::ui {

namespace {

// One row of the terms table: the name, then R, G, B.
void term_row(const char* name, Vec3 v) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(name);
  for (int c = 0; c < 3; ++c) {
    ImGui::TableNextColumn();
    ImGui::Text("%.4f", double(v[c]));
  }
}

}  // namespace

void InspectorPanel::draw() {
  const PixelPick& pick = state_.pick;
  bool use_pin = pick.pin_valid;
  int x = use_pin ? pick.pin_x : pick.hover_x, y = use_pin ? pick.pin_y : pick.hover_y;
  if (!use_pin && !pick.hover_valid) {
    ImGui::TextColored(kDimColor, "hover a view to inspect a pixel; click to pin it");
    return;
  }
  ImGui::Text("pixel (%d, %d)%s", x, y, use_pin ? "  [pinned: click it again to release]" : "");
  ImGui::TextColored(kDimColor, "centre at (%.1f, %.1f), row 0 at the top", x + 0.5, y + 0.5);
  samples_.draw(x, y);
  for (const Slot& slot : state_.slots) {
    ImGui::Separator();
    inspect_slot(slot, x, y);
  }
  rays_.draw(x, y);
}

void InspectorPanel::inspect_slot(const Slot& slot, int x, int y) {
  ImGui::Text("%s: %s", slot.label, slot.algorithm.c_str());
  if (!slot.frame) {
    ImGui::TextColored(kDimColor, "no frame yet");
    return;
  }
  const Frame& f = *slot.frame;
  if (x < 0 || y < 0 || x >= f.width || y >= f.height) {
    ImGui::TextColored(kDimColor, "outside this frame (%dx%d)", f.width, f.height);
    return;
  }
  uint32_t id = draw_pixel_values(slot, x, y);
  if (id == kBackgroundId) {
    ImGui::Text("triangle: background (0xFFFFFFFF)");
    return;
  }
  Vec2 b = f.bary.empty() ? Vec2(0.0f) : f.bary.at(x, y);
  ImGui::Text("triangle %u   bary (%.4f, %.4f, %.4f)", id, 1.0 - b.x - b.y, double(b.x), double(b.y));
  if (!slot.job.scene || !slot.job.world || id >= slot.job.world->triangles.size()) return;
  uint32_t mat = slot.job.world->triangle_material[id];
  const Scene& scene = *slot.job.scene;
  if (mat < scene.materials.size() && !scene.materials[mat].name.empty())
    ImGui::TextColored(kDimColor, "material %s", scene.materials[mat].name.c_str());
  draw_shading_terms(slot, id, b, f.color.empty() ? Vec3(0.0f) : f.color.at(x, y));
}

uint32_t InspectorPanel::draw_pixel_values(const Slot& slot, int x, int y) {
  const Frame& f = *slot.frame;
  // Colour: a swatch, linear and sRGB codes.
  Vec3 col = f.color.empty() ? Vec3(0.0f) : f.color.at(x, y);
  ImGui::ColorButton("##swatch", ImVec4(linear_to_srgb(std::clamp(col.x, 0.0f, 1.0f)),
                                        linear_to_srgb(std::clamp(col.y, 0.0f, 1.0f)),
                                        linear_to_srgb(std::clamp(col.z, 0.0f, 1.0f)), 1.0f),
                     ImGuiColorEditFlags_NoTooltip, ImVec2(18, 18));
  ImGui::SameLine();
  ImGui::Text("linear %.4f %.4f %.4f  sRGB %d %d %d", col.x, col.y, col.z, encode_srgb8(col.x),
              encode_srgb8(col.y), encode_srgb8(col.z));
  // Depth: the stored d and the eye distance w.
  uint32_t id = f.ids.empty() ? kBackgroundId : f.ids.at(x, y);
  if (!f.depth.empty()) {
    const bool reversed = f.depth_clear == 0.0f;
    float d = f.depth.at(x, y);
    if (id == kBackgroundId)
      ImGui::Text("depth d = %.9g (cleared value: background)", double(d));
    else
      ImGui::Text("depth d = %.9g   eye distance w = %.6g", double(d),
                  double(eye_depth_from_window(d, slot.camera(),
                                               reversed ? DepthConvention::reversed : DepthConvention::standard)));
  }
  return id;
}

void InspectorPanel::draw_shading_terms(const Slot& slot, uint32_t id, Vec2 b, Vec3 in_frame) {
  const Scene& scene = *slot.job.scene;
  const RenderSettings& s = slot.job.settings;
  // The surface at the pixel and its terms per light.
  SurfacePoint sp = surface_point(scene, *slot.job.world, slot.camera(), s, id, b);
  ShadingSetup setup = shading_setup(scene, s);
  std::vector<LightTerms> terms =
      shade_terms(setup, sp.position, sp.normal, sp.view, sp.diffuse, sp.specular, sp.shininess);
  ImGui::TextColored(kDimColor, "n (%.3f %.3f %.3f)  d (%.3f %.3f %.3f)  x %.4g", sp.normal.x, sp.normal.y,
                     sp.normal.z, sp.diffuse.x, sp.diffuse.y, sp.diffuse.z, double(sp.shininess));
  // The table: ambient, each light's diffuse (and specular), their sum, the frame's colour.
  if (ImGui::BeginTable("terms", 4, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("term");
    ImGui::TableSetupColumn("R");
    ImGui::TableSetupColumn("G");
    ImGui::TableSetupColumn("B");
    ImGui::TableHeadersRow();
    Vec3 ambient = setup.use_ambient ? setup.ambient : Vec3(0.0f);
    Vec3 sum = ambient;
    term_row("ambient L_a", ambient);
    if (setup.model == ShadingModel::flat_color) {
      term_row("flat d", sp.diffuse);
      sum += sp.diffuse;
    }
    char name[48];
    for (size_t i = 0; i < terms.size(); ++i) {
      std::snprintf(name, sizeof name, "light %zu diffuse", i);
      term_row(name, terms[i].diffuse);
      if (setup.model == ShadingModel::blinn_phong) {
        std::snprintf(name, sizeof name, "light %zu specular", i);
        term_row(name, terms[i].specular);
      }
      sum += terms[i].diffuse + terms[i].specular;
    }
    term_row("sum", sum);
    term_row("in the frame", in_frame);
    ImGui::EndTable();
  }
  if (s.normals == NormalMode::vertex)
    ImGui::TextColored(kDimColor, "Gouraud: the frame interpolates vertex lighting; the terms\n"
                                  "above are evaluated at this point, so they differ");
}

}  // namespace rlab::ui
