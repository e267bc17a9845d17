// The pixel inspector (the right column's first section): the pinned or hovered pixel for
// A and B: linear colour and sRGB codes, stored depth d and eye distance w, triangle id,
// barycentrics, material, and the shading terms from surface_point() and shade_terms();
// above them the sample view, below them the ray casters' primary ray.
#pragma once

#include "app_state.h"
#include "ray_inspector.h"
#include "sample_view_panel.h"

namespace rlab::ui {

class InspectorPanel {
 public:
  InspectorPanel(const AppState& state, SampleViewPanel& samples, RayInspector& rays)
      : state_(state), samples_(samples), rays_(rays) {}
  void draw();

 private:
  void inspect_slot(const Slot& slot, int x, int y);
  // The stored values of the slot's pixel; returns its triangle id.
  uint32_t draw_pixel_values(const Slot& slot, int x, int y);
  // The terms of the lecture's shading formula at the pixel, per light.
  void draw_shading_terms(const Slot& slot, uint32_t id, Vec2 bary, Vec3 in_frame);

  const AppState& state_;
  SampleViewPanel& samples_;
  RayInspector& rays_;
};

}  // namespace rlab::ui
