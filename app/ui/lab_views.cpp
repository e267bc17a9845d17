// The views (colour, depth, difference) with zoom and pan locked together, mouse camera
// control, and the pixel inspector.
//
// View transform shared by every panel: zoom z = screen pixels per image pixel (0 = fit
// the panel), centre c = the image point at the panel's centre. Image pixel (x, y) covers
// screen [o + (x, y) z, o + (x + 1, y + 1) z) with o = floor(panel centre - c z), so with
// z a power of two (the zoom steps) every image pixel is an exact square of screen pixels
// (the textures magnify with GL_NEAREST).
#include "lab_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <rlab/base/render.h>
#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <cmath>

namespace rlab::ui {

namespace {

constexpr float kControlsWidth = 370.0f;  // as in lab_panels.cpp
constexpr float kSideWidth = 380.0f;      // as in lab_stats.cpp
const ImVec4 kDimColor{0.65f, 0.65f, 0.65f, 1.0f};
const ImVec4 kErrorColor{1.0f, 0.35f, 0.35f, 1.0f};

ImTextureID tex_id(GLuint id) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(id)); }

const char* kind_slug(ViewKind k) {
  switch (k) {
    case ViewKind::a_color: return "A-color";
    case ViewKind::a_depth: return "A-depth";
    case ViewKind::b_color: return "B-color";
    case ViewKind::b_depth: return "B-depth";
    case ViewKind::diff: return "diff";
    case ViewKind::a_map: return "A-map";
    case ViewKind::b_map: return "B-map";
  }
  return "view";
}

bool is_depth(ViewKind k) { return k == ViewKind::a_depth || k == ViewKind::b_depth; }

ImU32 to_u32(Vec3 c) { return IM_COL32(int(c.x * 255.0f + 0.5f), int(c.y * 255.0f + 0.5f), int(c.z * 255.0f + 0.5f), 255); }

}  // namespace

const GlTexture* LabApp::view_texture(ViewKind kind, const Slot** slot, std::string* missing) const {
  *slot = nullptr;
  if (kind == ViewKind::diff) {
    if (!diff_.error.empty()) *missing = diff_.error;
    else if (!diff_tex_.valid()) *missing = "waiting for both frames";
    return diff_.error.empty() && diff_tex_.valid() ? &diff_tex_ : nullptr;
  }
  const Slot& s = (kind == ViewKind::a_color || kind == ViewKind::a_depth) ? slots_[0] : slots_[1];
  *slot = &s;
  if (!s.frame) {
    *missing = !s.error.empty() ? s.error : std::string("rendering ") + s.algorithm + "...";
    return nullptr;
  }
  const GlTexture& t = is_depth(kind) ? s.depth_tex : s.color_tex;
  if (!t.valid()) {
    *missing = "no picture yet";
    return nullptr;
  }
  return &t;
}

void LabApp::draw_views() {
  ImGuiIO& io = ImGui::GetIO();
  float x0 = kControlsWidth * ui_scale_, x1 = io.DisplaySize.x - kSideWidth * ui_scale_;
  ImGui::SetNextWindowPos(ImVec2(x0, 0));
  ImGui::SetNextWindowSize(ImVec2(std::max(50.0f, x1 - x0), io.DisplaySize.y));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
  ImGui::Begin("Views", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                   ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleVar();
  hover_valid_ = false;
  ImVec2 p = ImGui::GetCursorScreenPos();
  ImVec2 avail = ImGui::GetContentRegionAvail();
  const float gap = 4.0f;
  switch (layout_) {
    case Layout::single: draw_view_panel(0, p.x, p.y, avail.x, avail.y); break;
    case Layout::side_by_side: {
      float w = (avail.x - gap) * 0.5f;
      // Two 16:9 views side by side use about half the height; centre them vertically.
      float h = std::min(avail.y, w * 9.0f / 16.0f + 30.0f);
      float y = p.y + std::max(0.0f, (avail.y - h) * 0.5f);
      draw_view_panel(0, p.x, y, w, h);
      draw_view_panel(1, p.x + w + gap, y, w, h);
      break;
    }
    case Layout::grid: {
      float w = (avail.x - gap) * 0.5f, h = (avail.y - gap) * 0.5f;
      for (int i = 0; i < 4; ++i)
        draw_view_panel(i, p.x + float(i % 2) * (w + gap), p.y + float(i / 2) * (h + gap), w, h);
      break;
    }
  }
  ImGui::End();
}

void LabApp::draw_view_panel(int index, float px, float py, float pw, float ph) {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetCursorScreenPos(ImVec2(px, py));
  ImGui::PushID(index);
  ImGui::BeginChild("panel", ImVec2(pw, ph), true, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ViewKind& kind = panels_[size_t(index)];

  // Header: what this panel shows, its frame's facts, a PNG button.
  ImGui::SetNextItemWidth(150.0f * ui_scale_);
  draw_kind_combo(index);
  const Slot* slot = nullptr;
  std::string missing;
  const GlTexture* tex = (kind == ViewKind::a_map || kind == ViewKind::b_map)
                             ? map_texture(index, &slot, &missing)
                             : view_texture(kind, &slot, &missing);
  if (tex && (kind == ViewKind::a_color || kind == ViewKind::b_color))
    tex = algorithm_color_texture(kind == ViewKind::a_color ? 0 : 1, tex);
  ImGui::SameLine();
  if (slot) {
    bool stale = slot->shown != generation_;
    ImGui::Text("%s", slot->algorithm.c_str());
    if (slot->frame) {
      ImGui::SameLine();
      ImGui::TextColored(kDimColor, "%dx%d %.1f ms", slot->frame->width, slot->frame->height,
                         slot->frame->times.total_ms);
    }
    if (stale) {
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "rendering...");
    }
  } else if (kind == ViewKind::diff) {
    ImGui::TextColored(kDimColor, "%s vs %s, x%.0f", slots_[0].algorithm.c_str(), slots_[1].algorithm.c_str(),
                       double(diff_amplify_));
  }
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 34.0f * ui_scale_);
  if (ImGui::SmallButton("PNG")) save_view_png(kind);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("save this view at its own resolution to the save folder");

  ImVec2 pos = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  size.x = std::max(size.x, 8.0f);
  size.y = std::max(size.y, 8.0f);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(pos, ImVec2(pos.x + size.x, pos.y + size.y), IM_COL32(18, 18, 20, 255));
  ImGui::InvisibleButton("##image", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();

  if (!tex) {
    ImVec2 ts = ImGui::CalcTextSize(missing.c_str(), nullptr, false, size.x - 20.0f);
    ImVec2 at(pos.x + std::max(10.0f, (size.x - ts.x) * 0.5f), pos.y + (size.y - ts.y) * 0.5f);
    dl->AddText(nullptr, 0.0f, at, IM_COL32(200, 200, 200, 255), missing.c_str(), nullptr, size.x - 20.0f);
    ImGui::EndChild();
    ImGui::PopID();
    return;
  }

  const float W = float(tex->width()), H = float(tex->height());
  const float z = zoom_ > 0 ? zoom_ : std::min(size.x / W, size.y / H);
  const Vec2 c = zoom_ > 0 ? center_ : Vec2(W * 0.5f, H * 0.5f);
  const ImVec2 o(std::floor(pos.x + size.x * 0.5f - c.x * z), std::floor(pos.y + size.y * 0.5f - c.y * z));
  dl->PushClipRect(pos, ImVec2(pos.x + size.x, pos.y + size.y), true);
  dl->AddImage(tex_id(tex->id()), o, ImVec2(o.x + W * z, o.y + H * z));

  // Pixel grid and the inspected pixel, when pixels are big enough to see.
  if (z >= 12.0f) {
    int x_lo = std::max(0, int((pos.x - o.x) / z)), x_hi = std::min(int(W), int((pos.x + size.x - o.x) / z) + 1);
    int y_lo = std::max(0, int((pos.y - o.y) / z)), y_hi = std::min(int(H), int((pos.y + size.y - o.y) / z) + 1);
    for (int x = x_lo; x <= x_hi; ++x)
      dl->AddLine(ImVec2(o.x + float(x) * z, o.y + float(y_lo) * z), ImVec2(o.x + float(x) * z, o.y + float(y_hi) * z),
                  IM_COL32(0, 0, 0, 70));
    for (int y = y_lo; y <= y_hi; ++y)
      dl->AddLine(ImVec2(o.x + float(x_lo) * z, o.y + float(y) * z), ImVec2(o.x + float(x_hi) * z, o.y + float(y) * z),
                  IM_COL32(0, 0, 0, 70));
  }
  auto mark = [&](int x, int y, ImU32 color) {
    float s = std::max(z, 3.0f), d = (s - z) * 0.5f;
    ImVec2 a(o.x + float(x) * z - d, o.y + float(y) * z - d);
    dl->AddRect(a, ImVec2(a.x + s, a.y + s), color, 0.0f, 0, 1.5f);
  };
  draw_view_overlay(index, kind, dl, o.x, o.y, z, pos.x, pos.y, size.x, size.y);
  if (pin_valid_) mark(pin_x_, pin_y_, IM_COL32(255, 220, 0, 255));

  // Depth views: the colour bar and its range.
  if (is_depth(kind) && slot) {
    const float bw = std::min(180.0f, size.x - 20.0f), bh = 10.0f;
    ImVec2 b0(pos.x + 8.0f, pos.y + size.y - bh - 24.0f);
    dl->AddRectFilled(ImVec2(b0.x - 4, b0.y - 4), ImVec2(b0.x + bw + 4, b0.y + bh + 20), IM_COL32(0, 0, 0, 160));
    for (int i = 0; i < 32; ++i) {
      float t0 = float(i) / 32.0f, t1 = float(i + 1) / 32.0f;
      dl->AddRectFilled(ImVec2(b0.x + t0 * bw, b0.y), ImVec2(b0.x + t1 * bw, b0.y + bh),
                        to_u32(color_map(depth_options_.map, (t0 + t1) * 0.5f)));
    }
    char text[96];
    std::snprintf(text, sizeof text, "%.5g", double(slot->depth_lo));
    dl->AddText(ImVec2(b0.x, b0.y + bh + 2), IM_COL32(230, 230, 230, 255), text);
    std::snprintf(text, sizeof text, "%.5g %s", double(slot->depth_hi), depth_options_.linear ? "w" : "d");
    ImVec2 ts = ImGui::CalcTextSize(text);
    dl->AddText(ImVec2(b0.x + bw - ts.x, b0.y + bh + 2), IM_COL32(230, 230, 230, 255), text);
  }
  if (kind == ViewKind::diff && diff_.compared) {
    char lines[3][128];
    std::snprintf(lines[0], sizeof lines[0], "%llu px differ by more than %d/255 (%.3f%%)",
                  static_cast<unsigned long long>(diff_.differing), diff_tolerance_,
                  100.0 * double(diff_.differing) / double(diff_.compared));
    std::snprintf(lines[1], sizeof lines[1], "ids differ: %llu px (coverage %llu)",
                  static_cast<unsigned long long>(diff_.id_mismatch),
                  static_cast<unsigned long long>(diff_.coverage_mismatch));
    std::snprintf(lines[2], sizeof lines[2], "largest difference: %d/255", diff_.max_code_diff);
    float line_h = ImGui::GetTextLineHeight(), wmax = 0;
    for (const char* l : lines) wmax = std::max(wmax, ImGui::CalcTextSize(l).x);
    dl->AddRectFilled(ImVec2(pos.x + 4, pos.y + 4), ImVec2(pos.x + 12 + wmax, pos.y + 10 + 3 * line_h),
                      IM_COL32(0, 0, 0, 190));
    for (int i = 0; i < 3; ++i)
      dl->AddText(ImVec2(pos.x + 8, pos.y + 7 + float(i) * line_h), IM_COL32(235, 235, 235, 255), lines[i]);
  }
  if (slot && !slot->error.empty()) {
    dl->AddRectFilled(pos, ImVec2(pos.x + size.x, pos.y + 40.0f), IM_COL32(60, 0, 0, 200));
    dl->AddText(nullptr, 0.0f, ImVec2(pos.x + 6, pos.y + 4), IM_COL32(255, 120, 120, 255),
                slot->error.c_str(), nullptr, size.x - 12.0f);
  }

  // Mouse: hover inspects, left-drag orbits, right-drag pans the camera, wheel dollies;
  // Ctrl+wheel zooms the image about the cursor, middle- or Shift+left-drag pans it.
  const Vec2 m(io.MousePos.x, io.MousePos.y);
  const Vec2 q = (m - Vec2(o.x, o.y)) / z;
  if (hovered) {
    int hx = int(std::floor(q.x)), hy = int(std::floor(q.y));
    if (hx >= 0 && hy >= 0 && hx < int(W) && hy < int(H)) {
      hover_valid_ = true;
      hover_x_ = hx;
      hover_y_ = hy;
      mark(hx, hy, IM_COL32(255, 255, 255, 200));
      if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 9.0f) {
        if (pin_valid_ && pin_x_ == hx && pin_y_ == hy) {
          pin_valid_ = false;
        } else {
          pin_valid_ = true;
          pin_x_ = hx;
          pin_y_ = hy;
        }
      }
    }
    if (io.MouseWheel != 0.0f) {
      if (io.KeyCtrl) {
        float l = std::log2(z);
        float nz = std::exp2(io.MouseWheel > 0 ? std::floor(l + 1e-3f) + 1.0f : std::ceil(l - 1e-3f) - 1.0f);
        nz = std::clamp(nz, 1.0f / 16.0f, 256.0f);
        // Keep the image point under the cursor where it is.
        center_ = q - (m - Vec2(pos.x + size.x * 0.5f, pos.y + size.y * 0.5f)) / nz;
        zoom_ = nz;
      } else {
        ensure_orbit();
        orbit_dolly(orbit_, io.MouseWheel);
        camera_ = camera_from_orbit(orbit_, camera_);
      }
    }
  }
  // Not on the press itself: the press frame's delta includes the jump of the pointer
  // from wherever it was before (one slow frame can hold a move and a click).
  if (active && !ImGui::IsItemActivated()) {
    const Vec2 d(io.MouseDelta.x, io.MouseDelta.y);
    if (d != Vec2(0.0f)) {
      if (ImGui::IsMouseDown(ImGuiMouseButton_Middle) || (ImGui::IsMouseDown(ImGuiMouseButton_Left) && io.KeyShift)) {
        if (zoom_ <= 0) {
          zoom_ = z;
          center_ = c;
        }
        center_ -= d / zoom_;
      } else if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        ensure_orbit();
        orbit_rotate(orbit_, d.x, d.y);
        camera_ = camera_from_orbit(orbit_, camera_);
        turntable_ = false;
      } else if (ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
        ensure_orbit();
        orbit_pan(orbit_, camera_, d.x, d.y, H * z);
        camera_ = camera_from_orbit(orbit_, camera_);
      }
    }
  }
  dl->PopClipRect();
  ImGui::EndChild();
  ImGui::PopID();
}

bool LabApp::save_view_png(ViewKind kind) {
  const Rgb8Image* img = nullptr;
  if (kind == ViewKind::diff) img = &diff_.image;
  else if (kind == ViewKind::a_map || kind == ViewKind::b_map) {
    for (size_t i = 0; i < panels_.size() && !img; ++i)
      if (panels_[i] == kind) img = &map_panels_[i].picture.image;
  } else {
    const Slot& s = (kind == ViewKind::a_color || kind == ViewKind::a_depth) ? slots_[0] : slots_[1];
    img = is_depth(kind) ? &s.depth_img : &s.color_img;
  }
  if (!img || img->empty()) {
    set_status("nothing to save in this view yet", true);
    return false;
  }
  std::string path = save_path(std::string("renderlab-") + kind_slug(kind));
  Status st = write_png_rgb8(path, img->width, img->height, img->rgb);
  if (!st) {
    set_status(st.error(), true);
    return false;
  }
  set_status("saved " + path);
  return true;
}

// ---------------------------------------------------------------------------------------
// Pixel inspector

void LabApp::draw_inspector() {
  bool use_pin = pin_valid_;
  int x = use_pin ? pin_x_ : hover_x_, y = use_pin ? pin_y_ : hover_y_;
  if (!use_pin && !hover_valid_) {
    ImGui::TextColored(kDimColor, "hover a view to inspect a pixel; click to pin it");
    return;
  }
  ImGui::Text("pixel (%d, %d)%s", x, y, use_pin ? "  [pinned: click it again to release]" : "");
  ImGui::TextColored(kDimColor, "centre at (%.1f, %.1f), row 0 at the top", x + 0.5, y + 0.5);
  draw_sample_view(x, y);
  for (const Slot& slot : slots_) {
    ImGui::Separator();
    inspect_slot(slot, x, y);
  }
  draw_ray_inspector(x, y);
}

void LabApp::inspect_slot(const Slot& slot, int x, int y) {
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
  const Camera cam = slot.camera();
  const bool reversed = f.depth_clear == 0.0f;
  Vec3 col = f.color.empty() ? Vec3(0.0f) : f.color.at(x, y);
  ImGui::ColorButton("##swatch", ImVec4(linear_to_srgb(std::clamp(col.x, 0.0f, 1.0f)),
                                        linear_to_srgb(std::clamp(col.y, 0.0f, 1.0f)),
                                        linear_to_srgb(std::clamp(col.z, 0.0f, 1.0f)), 1.0f),
                     ImGuiColorEditFlags_NoTooltip, ImVec2(18, 18));
  ImGui::SameLine();
  ImGui::Text("linear %.4f %.4f %.4f  sRGB %d %d %d", col.x, col.y, col.z, encode_srgb8(col.x),
              encode_srgb8(col.y), encode_srgb8(col.z));
  uint32_t id = f.ids.empty() ? kBackgroundId : f.ids.at(x, y);
  if (!f.depth.empty()) {
    float d = f.depth.at(x, y);
    if (id == kBackgroundId)
      ImGui::Text("depth d = %.9g (cleared value: background)", double(d));
    else
      ImGui::Text("depth d = %.9g   eye distance w = %.6g", double(d),
                  double(eye_depth_from_window(d, cam, reversed ? DepthConvention::reversed : DepthConvention::standard)));
  }
  if (id == kBackgroundId) {
    ImGui::Text("triangle: background (0xFFFFFFFF)");
    return;
  }
  Vec2 b = f.bary.empty() ? Vec2(0.0f) : f.bary.at(x, y);
  ImGui::Text("triangle %u   bary (%.4f, %.4f, %.4f)", id, 1.0 - b.x - b.y, double(b.x), double(b.y));
  if (!slot.job.scene || !slot.job.world || id >= slot.job.world->triangles.size()) return;
  const Scene& scene = *slot.job.scene;
  const WorldGeometry& world = *slot.job.world;
  const RenderSettings& s = slot.job.settings;
  uint32_t mat = world.triangle_material[id];
  if (mat < scene.materials.size() && !scene.materials[mat].name.empty())
    ImGui::TextColored(kDimColor, "material %s", scene.materials[mat].name.c_str());

  SurfacePoint sp = surface_point(scene, world, cam, s, id, b);
  ShadingSetup setup = shading_setup(scene, s);
  std::vector<LightTerms> terms =
      shade_terms(setup, sp.position, sp.normal, sp.view, sp.diffuse, sp.specular, sp.shininess);
  ImGui::TextColored(kDimColor, "n (%.3f %.3f %.3f)  d (%.3f %.3f %.3f)  x %.4g", sp.normal.x, sp.normal.y,
                     sp.normal.z, sp.diffuse.x, sp.diffuse.y, sp.diffuse.z, double(sp.shininess));
  if (ImGui::BeginTable("terms", 4, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("term");
    ImGui::TableSetupColumn("R");
    ImGui::TableSetupColumn("G");
    ImGui::TableSetupColumn("B");
    ImGui::TableHeadersRow();
    auto row = [](const char* name, Vec3 v) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      for (int c = 0; c < 3; ++c) {
        ImGui::TableNextColumn();
        ImGui::Text("%.4f", double(v[c]));
      }
    };
    Vec3 ambient = setup.use_ambient ? setup.ambient : Vec3(0.0f);
    Vec3 sum = ambient;
    row("ambient L_a", ambient);
    if (setup.model == ShadingModel::flat_color) {
      row("flat d", sp.diffuse);
      sum += sp.diffuse;
    }
    char name[48];
    for (size_t i = 0; i < terms.size(); ++i) {
      std::snprintf(name, sizeof name, "light %zu diffuse", i);
      row(name, terms[i].diffuse);
      if (setup.model == ShadingModel::blinn_phong) {
        std::snprintf(name, sizeof name, "light %zu specular", i);
        row(name, terms[i].specular);
      }
      sum += terms[i].diffuse + terms[i].specular;
    }
    row("sum", sum);
    row("in the frame", col);
    ImGui::EndTable();
  }
  if (s.normals == NormalMode::vertex)
    ImGui::TextColored(kDimColor, "Gouraud: the frame interpolates vertex lighting; the terms\n"
                                  "above are evaluated at this point, so they differ");
}

}  // namespace rlab::ui
