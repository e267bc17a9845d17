// The views (the middle column): one, two side by side or a 2x2 grid of panels, each
// showing A's or B's colour, depth or a map, or the difference |A - B|, with zoom and pan
// locked together; the mouse orbits, pans and dollies the camera and picks the inspected
// pixel. Also the controls' "Views" section (layout, zoom, depth view, difference view).
//
// View transform shared by every panel: zoom z = screen pixels per image pixel (0 = fit
// the panel), centre c = the image point at the panel's centre. Image pixel (x, y) covers
// screen [o + (x, y) z, o + (x + 1, y + 1) z) with o = floor(panel centre - c z), so with
// z a power of two (the zoom steps) every image pixel is an exact square of screen pixels
// (the textures magnify with GL_NEAREST).
#pragma once

#include "algorithm_tools.h"
#include "app_state.h"
#include "map_view.h"
#include "view_overlays.h"
#include "view_pictures.h"

#include <imgui.h>

#include <array>
#include <string>


namespace rlab::ui {

enum class ViewKind { a_color, a_depth, b_color, b_depth, diff, a_map, b_map };
inline constexpr const char* kViewKindNames[] = {"A framebuffer", "A depth buffer", "B framebuffer",
                                                 "B depth buffer", "difference |A-B|", "A map", "B map"};
enum class Layout { single, side_by_side, grid };

class ViewsPanel {
 public:
  ViewsPanel(AppState& state, AlgorithmTools& tools) : state_(state), tools_(tools) {}

  void update_pictures();  // converts the new frames that a visible panel shows
  void draw();             // the middle column
  void draw_options();     // the controls' "Views" section

  bool panel_visible(ViewKind kind) const;
  bool slot_needed(int slot) const;  // shown by a visible panel (or the difference view)

  // Keys.
  void set_layout(Layout layout) { layout_ = layout; }
  void next_preset();  // V: four views, A|B, A|diff, with diff
  void set_panels(Layout layout, const std::array<ViewKind, 4>& panels) {
    layout_ = layout;
    panels_ = panels;
  }
  void toggle_linear_depth() { pictures_.depth_options.linear = !pictures_.depth_options.linear; }
  void next_color_map();
  void zoom_to_fit() { zoom_ = 0; }

 private:
  int visible_panels() const;
  void draw_panel(int index, float x, float y, float w, float h);
  const GlTexture* draw_header(int index, const Slot** slot, std::string* missing);
  bool draw_kind_combo(int index);  // the panel's kind (and map) picker; true on change
  const GlTexture* view_texture(ViewKind kind, const Slot** slot, std::string* missing) const;
  ImageArea image_area(const GlTexture* tex) const;
  void draw_overlay(int index, const ImageArea& a) const;
  void pick_pixel(const ImageArea& a);
  void handle_wheel(const ImageArea& a);
  void handle_drag(const ImageArea& a);
  bool save_view_png(ViewKind kind);
  void draw_layout_options();
  void draw_zoom_options();
  void draw_depth_options();
  void draw_diff_options();

  AppState& state_;
  AlgorithmTools& tools_;
  Layout layout_ = Layout::grid;
  std::array<ViewKind, 4> panels_{ViewKind::a_color, ViewKind::a_depth, ViewKind::b_color, ViewKind::b_depth};
  int preset_ = 0;  // the V key's view preset
  float zoom_ = 0;  // screen pixels per image pixel; 0 = fit
  Vec2 center_{0};  // image coordinates at the centre of every view
  ViewPictures pictures_;
  std::array<MapPanel, 4> maps_;
};

}  // namespace rlab::ui
