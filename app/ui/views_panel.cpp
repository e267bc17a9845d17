#include "views_panel.h"

#include "ui_style.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rlab::ui {

namespace {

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
bool is_map(ViewKind k) { return k == ViewKind::a_map || k == ViewKind::b_map; }
bool is_color(ViewKind k) { return k == ViewKind::a_color || k == ViewKind::b_color; }
int slot_of(ViewKind k) {  // the slot a view of A or B shows
  return k == ViewKind::a_color || k == ViewKind::a_depth || k == ViewKind::a_map ? 0 : 1;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Visibility and pictures

int ViewsPanel::visible_panels() const {
  return layout_ == Layout::single ? 1 : layout_ == Layout::side_by_side ? 2 : 4;
}

bool ViewsPanel::panel_visible(ViewKind kind) const {
  for (int i = 0; i < visible_panels(); ++i)
    if (panels_[size_t(i)] == kind) return true;
  return false;
}

bool ViewsPanel::slot_needed(int index) const {
  for (int i = 0; i < visible_panels(); ++i) {
    ViewKind k = panels_[size_t(i)];
    if (k == ViewKind::diff) return true;
    bool a = k == ViewKind::a_color || k == ViewKind::a_depth || k == ViewKind::a_map;
    if (a == (index == 0)) return true;
  }
  return false;
}

void ViewsPanel::update_pictures() {
  VisiblePictures v;
  v.color = {panel_visible(ViewKind::a_color), panel_visible(ViewKind::b_color)};
  v.depth = {panel_visible(ViewKind::a_depth), panel_visible(ViewKind::b_depth)};
  v.diff = panel_visible(ViewKind::diff);
  pictures_.update(state_, v);
}

void ViewsPanel::next_preset() {
  static constexpr std::array<std::pair<Layout, std::array<ViewKind, 4>>, 4> kPresets{{
      {Layout::grid, {ViewKind::a_color, ViewKind::a_depth, ViewKind::b_color, ViewKind::b_depth}},
      {Layout::side_by_side, {ViewKind::a_color, ViewKind::b_color, ViewKind::b_color, ViewKind::b_depth}},
      {Layout::side_by_side, {ViewKind::a_color, ViewKind::diff, ViewKind::b_color, ViewKind::b_depth}},
      {Layout::grid, {ViewKind::a_color, ViewKind::a_depth, ViewKind::b_color, ViewKind::diff}},
  }};
  preset_ = (preset_ + 1) % int(kPresets.size());
  layout_ = kPresets[size_t(preset_)].first;
  panels_ = kPresets[size_t(preset_)].second;
}

void ViewsPanel::next_color_map() {
  DepthViewOptions& o = pictures_.depth_options;
  o.map = ColorMap((int(o.map) + 1) % 4);
}

const GlTexture* ViewsPanel::view_texture(ViewKind kind, const Slot** slot, std::string* missing) const {
  *slot = nullptr;
  if (kind == ViewKind::diff) {
    if (!pictures_.diff.error.empty()) *missing = pictures_.diff.error;
    else if (!pictures_.diff_tex.valid()) *missing = "waiting for both frames";
    return pictures_.diff.error.empty() && pictures_.diff_tex.valid() ? &pictures_.diff_tex : nullptr;
  }
  const Slot& s = state_.slots[size_t(slot_of(kind))];
  *slot = &s;
  if (!s.frame) {
    *missing = !s.error.empty() ? s.error : std::string("rendering ") + s.algorithm + "...";
    return nullptr;
  }
  const SlotPictures& p = pictures_.slots[size_t(slot_of(kind))];
  const GlTexture& t = is_depth(kind) ? p.depth_tex : p.color_tex;
  if (!t.valid()) {
    *missing = "no picture yet";
    return nullptr;
  }
  return &t;
}

bool ViewsPanel::save_view_png(ViewKind kind) {
  const Rgb8Image* img = nullptr;
  if (kind == ViewKind::diff) {
    img = &pictures_.diff.image;
  } else if (is_map(kind)) {
    for (size_t i = 0; i < panels_.size() && !img; ++i)
      if (panels_[i] == kind) img = &maps_[i].picture.image;
  } else {
    const SlotPictures& p = pictures_.slots[size_t(slot_of(kind))];
    img = is_depth(kind) ? &p.depth_img : &p.color_img;
  }
  if (!img || img->empty()) {
    state_.set_status("nothing to save in this view yet", true);
    return false;
  }
  std::string path = state_.save_path(std::string("renderlab-") + kind_slug(kind));
  Status st = write_png_rgb8(path, img->width, img->height, img->rgb);
  if (!st) {
    state_.set_status(st.error(), true);
    return false;
  }
  state_.set_status("saved " + path);
  return true;
}

// ---------------------------------------------------------------------------------------
// The column and its panels

void ViewsPanel::draw() {
  ImGuiIO& io = ImGui::GetIO();
  float x0 = kControlsWidth * state_.ui_scale, x1 = io.DisplaySize.x - kSideWidth * state_.ui_scale;
  ImGui::SetNextWindowPos(ImVec2(x0, 0));
  ImGui::SetNextWindowSize(ImVec2(std::max(50.0f, x1 - x0), io.DisplaySize.y));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
  ImGui::Begin("Views", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                   ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleVar();
  state_.pick.hover_valid = false;
  ImVec2 p = ImGui::GetCursorScreenPos();
  ImVec2 avail = ImGui::GetContentRegionAvail();
  const float gap = 4.0f;
  switch (layout_) {
    case Layout::single: draw_panel(0, p.x, p.y, avail.x, avail.y); break;
    case Layout::side_by_side: {
      float w = (avail.x - gap) * 0.5f;
      // Two 16:9 views side by side use about half the height; centre them vertically.
      float h = std::min(avail.y, w * 9.0f / 16.0f + 30.0f);
      float y = p.y + std::max(0.0f, (avail.y - h) * 0.5f);
      draw_panel(0, p.x, y, w, h);
      draw_panel(1, p.x + w + gap, y, w, h);
      break;
    }
    case Layout::grid: {
      float w = (avail.x - gap) * 0.5f, h = (avail.y - gap) * 0.5f;
      for (int i = 0; i < 4; ++i)
        draw_panel(i, p.x + float(i % 2) * (w + gap), p.y + float(i / 2) * (h + gap), w, h);
      break;
    }
  }
  ImGui::End();
}

void ViewsPanel::draw_panel(int index, float px, float py, float pw, float ph) {
  ImGui::SetCursorScreenPos(ImVec2(px, py));
  ImGui::PushID(index);
  ImGui::BeginChild("panel", ImVec2(pw, ph), true, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  // Pick the panel's picture and say what it is.
  const Slot* slot = nullptr;
  std::string missing;
  const GlTexture* tex = draw_header(index, &slot, &missing);
  // Lay out the image area: one button for all three mouse buttons.
  const ImageArea a = image_area(tex);
  if (!tex) {
    draw_missing(a, missing);
  } else {
    const ViewKind kind = panels_[size_t(index)];
    a.dl->PushClipRect(a.pos, ImVec2(a.pos.x + a.size.x, a.pos.y + a.size.y), true);
    // Draw the picture, the pixel grid, the algorithm's overlay and the pinned pixel.
    a.dl->AddImage(tex_id(tex->id()), a.o, ImVec2(a.o.x + a.w * a.z, a.o.y + a.h * a.z));
    if (a.z >= 12.0f) draw_pixel_grid(a);
    draw_overlay(index, a);
    if (state_.pick.pin_valid) mark_pixel(a, state_.pick.pin_x, state_.pick.pin_y, IM_COL32(255, 220, 0, 255));
    // Label it: the depth colour bar, the difference counts, the slot's error.
    if (is_depth(kind) && slot) {
      const SlotPictures& p = pictures_.slots[size_t(slot_of(kind))];
      draw_depth_bar(a, pictures_.depth_options, p.depth_lo, p.depth_hi);
    }
    if (kind == ViewKind::diff && pictures_.diff.compared) draw_diff_counts(a, pictures_.diff, pictures_.diff_tolerance);
    if (slot && !slot->error.empty()) draw_error_banner(a, slot->error);
    // Mouse: hover inspects, left-drag orbits, right-drag pans the camera, wheel dollies;
    // Ctrl+wheel zooms the image about the cursor, middle- or Shift+left-drag pans it.
    if (a.hovered) {
      pick_pixel(a);
      handle_wheel(a);
    }
    handle_drag(a);
    a.dl->PopClipRect();
  }
  ImGui::EndChild();
  ImGui::PopID();
}

const GlTexture* ViewsPanel::draw_header(int index, const Slot** slot, std::string* missing) {
  // What this panel shows, its frame's facts, a PNG button.
  ImGui::SetNextItemWidth(150.0f * state_.ui_scale);
  draw_kind_combo(index);
  const ViewKind kind = panels_[size_t(index)];
  const GlTexture* tex = nullptr;
  if (is_map(kind)) {
    *slot = &state_.slots[size_t(slot_of(kind))];
    tex = map_texture(maps_[size_t(index)], **slot, pictures_.depth_options.map, missing);
  } else {
    tex = view_texture(kind, slot, missing);
  }
  if (tex && is_color(kind))
    tex = tools_.color_texture(slot_of(kind), tex, pictures_.slots[size_t(slot_of(kind))].color_img);
  ImGui::SameLine();
  if (const Slot* s = *slot) {
    ImGui::Text("%s", s->algorithm.c_str());
    if (s->frame) {
      ImGui::SameLine();
      ImGui::TextColored(kDimColor, "%dx%d %.1f ms", s->frame->width, s->frame->height, s->frame->times.total_ms);
    }
    if (s->shown != state_.generation) {
      ImGui::SameLine();
      ImGui::TextColored(kWarningColor, "rendering...");
    }
  } else if (kind == ViewKind::diff) {
    ImGui::TextColored(kDimColor, "%s vs %s, x%.0f", state_.slots[0].algorithm.c_str(),
                       state_.slots[1].algorithm.c_str(), double(pictures_.diff_amplify));
  }
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 34.0f * state_.ui_scale);
  if (ImGui::SmallButton("PNG")) save_view_png(kind);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("save this view at its own resolution to the save folder");
  return tex;
}

bool ViewsPanel::draw_kind_combo(int panel) {
  ViewKind& kind = panels_[size_t(panel)];
  MapPanel& mp = maps_[size_t(panel)];
  std::string preview = kViewKindNames[int(kind)];
  if (is_map(kind)) preview = std::string(kind == ViewKind::a_map ? "A" : "B") + " map: " + mp.name;
  bool changed = false;
  if (!ImGui::BeginCombo("##kind", preview.c_str())) return false;
  // The five views, then every map of A's and B's frames.
  for (int i = 0; i <= int(ViewKind::diff); ++i)
    if (ImGui::Selectable(kViewKindNames[i], int(kind) == i)) {
      kind = ViewKind(i);
      changed = true;
    }
  for (int s = 0; s < 2; ++s) {
    if (!state_.slots[size_t(s)].frame) continue;
    for (const auto& [name, map] : state_.slots[size_t(s)].frame->maps) {
      ViewKind mk = s == 0 ? ViewKind::a_map : ViewKind::b_map;
      std::string label = std::string(s == 0 ? "A" : "B") + " map: " + name;
      if (ImGui::Selectable(label.c_str(), kind == mk && mp.name == name)) {
        kind = mk;
        mp.name = name;
        changed = true;
      }
    }
  }
  ImGui::EndCombo();
  return changed;
}

ImageArea ViewsPanel::image_area(const GlTexture* tex) const {
  ImageArea a{};
  a.pos = ImGui::GetCursorScreenPos();
  a.size = ImGui::GetContentRegionAvail();
  a.size.x = std::max(a.size.x, 8.0f);
  a.size.y = std::max(a.size.y, 8.0f);
  a.dl = ImGui::GetWindowDrawList();
  a.dl->AddRectFilled(a.pos, ImVec2(a.pos.x + a.size.x, a.pos.y + a.size.y), IM_COL32(18, 18, 20, 255));
  ImGui::InvisibleButton("##image", a.size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  a.hovered = ImGui::IsItemHovered();
  a.active = ImGui::IsItemActive();
  if (!tex) return a;
  a.w = float(tex->width());
  a.h = float(tex->height());
  a.z = zoom_ > 0 ? zoom_ : std::min(a.size.x / a.w, a.size.y / a.h);
  a.c = zoom_ > 0 ? center_ : Vec2(a.w * 0.5f, a.h * 0.5f);
  a.o = ImVec2(std::floor(a.pos.x + a.size.x * 0.5f - a.c.x * a.z), std::floor(a.pos.y + a.size.y * 0.5f - a.c.y * a.z));
  return a;
}




void ViewsPanel::draw_overlay(int index, const ImageArea& a) const {
  const ViewKind kind = panels_[size_t(index)];
  if (is_map(kind))
    draw_map_legend(maps_[size_t(index)], pictures_.depth_options.map, a.dl, a.pos.x, a.pos.y, a.size.x, a.size.y);
  else if (is_color(kind))
    tools_.draw_step_overlay(slot_of(kind), a.dl, a.o.x, a.o.y, a.z, a.pos.x, a.pos.y, a.size.y);
}




// ---------------------------------------------------------------------------------------
// Mouse

void ViewsPanel::pick_pixel(const ImageArea& a) {
  // Hover inspects the pixel; a click pins it, a click on the pinned pixel releases it.
  ImGuiIO& io = ImGui::GetIO();
  const Vec2 q = (Vec2(io.MousePos.x, io.MousePos.y) - Vec2(a.o.x, a.o.y)) / a.z;
  int hx = int(std::floor(q.x)), hy = int(std::floor(q.y));
  if (hx < 0 || hy < 0 || hx >= int(a.w) || hy >= int(a.h)) return;
  PixelPick& pick = state_.pick;
  pick.hover_valid = true;
  pick.hover_x = hx;
  pick.hover_y = hy;
  mark_pixel(a, hx, hy, IM_COL32(255, 255, 255, 200));
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 9.0f) {
    if (pick.pin_valid && pick.pin_x == hx && pick.pin_y == hy) {
      pick.pin_valid = false;
    } else {
      pick.pin_valid = true;
      pick.pin_x = hx;
      pick.pin_y = hy;
    }
  }
}

void ViewsPanel::handle_wheel(const ImageArea& a) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.MouseWheel == 0.0f) return;
  const Vec2 m(io.MousePos.x, io.MousePos.y);
  if (io.KeyCtrl) {
    // Zoom in powers of two, keeping the image point under the cursor where it is.
    float l = std::log2(a.z);
    float nz = std::exp2(io.MouseWheel > 0 ? std::floor(l + 1e-3f) + 1.0f : std::ceil(l - 1e-3f) - 1.0f);
    nz = std::clamp(nz, 1.0f / 16.0f, 256.0f);
    const Vec2 q = (m - Vec2(a.o.x, a.o.y)) / a.z;
    center_ = q - (m - Vec2(a.pos.x + a.size.x * 0.5f, a.pos.y + a.size.y * 0.5f)) / nz;
    zoom_ = nz;
  } else {
    state_.ensure_orbit();
    orbit_dolly(state_.orbit, io.MouseWheel);
    state_.camera = camera_from_orbit(state_.orbit, state_.camera);
  }
}

void ViewsPanel::handle_drag(const ImageArea& a) {
  // Not on the press itself: the press frame's delta includes the jump of the pointer
  // from wherever it was before (one slow frame can hold a move and a click).
  if (!a.active || ImGui::IsItemActivated()) return;
  ImGuiIO& io = ImGui::GetIO();
  const Vec2 d(io.MouseDelta.x, io.MouseDelta.y);
  if (d == Vec2(0.0f)) return;
  if (ImGui::IsMouseDown(ImGuiMouseButton_Middle) || (ImGui::IsMouseDown(ImGuiMouseButton_Left) && io.KeyShift)) {
    if (zoom_ <= 0) {
      zoom_ = a.z;
      center_ = a.c;
    }
    center_ -= d / zoom_;
  } else if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    state_.ensure_orbit();
    orbit_rotate(state_.orbit, d.x, d.y);
    state_.camera = camera_from_orbit(state_.orbit, state_.camera);
    state_.turntable = false;
  } else if (ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
    state_.ensure_orbit();
    orbit_pan(state_.orbit, state_.camera, d.x, d.y, a.h * a.z);
    state_.camera = camera_from_orbit(state_.orbit, state_.camera);
  }
}

// ---------------------------------------------------------------------------------------
// The controls' "Views" section

void ViewsPanel::draw_options() {
  if (!ImGui::CollapsingHeader("Views", ImGuiTreeNodeFlags_DefaultOpen)) return;
  draw_layout_options();
  draw_zoom_options();
  ImGui::Separator();
  draw_depth_options();
  ImGui::Separator();
  draw_diff_options();
}

void ViewsPanel::draw_layout_options() {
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
}

void ViewsPanel::draw_zoom_options() {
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
}

void ViewsPanel::draw_depth_options() {
  DepthViewOptions& o = pictures_.depth_options;
  const SlotPictures& a = pictures_.slots[0];
  ImGui::TextUnformatted("depth view");
  int linear = o.linear ? 1 : 0;
  ImGui::RadioButton("window depth d (non-linear)", &linear, 0);
  ImGui::RadioButton("eye distance w (linear) (L)", &linear, 1);
  o.linear = linear == 1;
  int map = int(o.map);
  if (ImGui::Combo("colour map (M)", &map, kColorMapNames, IM_ARRAYSIZE(kColorMapNames))) o.map = ColorMap(map);
  int range = int(o.range);
  if (ImGui::Combo("range", &range, "covered min..max\0full (0..1 or near..far)\0manual\0")) {
    DepthRangeMode mode = DepthRangeMode(range);
    if (mode == DepthRangeMode::manual && o.range != DepthRangeMode::manual) {
      o.manual_lo = a.depth_lo;  // start from what is shown
      o.manual_hi = a.depth_hi;
    }
    o.range = mode;
  }
  if (o.range == DepthRangeMode::manual) {
    float speed = std::max(1e-5f, (o.manual_hi - o.manual_lo) * 0.005f);
    ImGui::DragFloatRange2("lo..hi", &o.manual_lo, &o.manual_hi, speed, 0.0f, o.linear ? 1e7f : 1.0f, "%.6g",
                           "%.6g");
  }
  ImGui::TextColored(kDimColor, "A range %.6g .. %.6g %s", double(a.depth_lo), double(a.depth_hi),
                     o.linear ? "(eye units)" : "(d)");
}

void ViewsPanel::draw_diff_options() {
  ImGui::TextUnformatted("difference view");
  bool changed = ImGui::SliderFloat("amplify", &pictures_.diff_amplify, 1.0f, 128.0f, "x%.0f",
                                    ImGuiSliderFlags_Logarithmic);
  changed |= ImGui::SliderInt("tolerance", &pictures_.diff_tolerance, 0, 32, "%d / 255");
  changed |= ImGui::Checkbox("mark differing triangle ids (magenta)", &pictures_.diff_mark_ids);
  if (changed) pictures_.invalidate_diff();
}

}  // namespace rlab::ui
