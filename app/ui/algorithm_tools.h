// The painters' tools of the lab window (docs/app.md, "Algorithm tools"): the frame's
// Frame::extra counters, the depth cycles found (triangle ids), the cycle overlay (pixels
// with maps["cycles"] > 0 tinted on the colour view) and the step-through (the first k
// triangles of the draw order, the k-th outlined; for painter-bsp also the splitting
// planes that place it, bsp_overlay.h). Each slot has its own tools; everything runs on
// the UI thread from the slot's finished frame and its job (scene, world, camera,
// settings), recomputed only when the frame or the input changes.
#pragma once

#include "app_state.h"
#include "bsp_overlay.h"
#include "gl_texture.h"
#include "view_image.h"

#include <rlab/painter/depth_cycles.h>
#include <rlab/painter/painter_frame.h>

#include <array>
#include <memory>
#include <optional>
#include <string>

struct ImDrawList;

namespace rlab::ui {

// The painter tools of one slot.
struct PainterState {
  // Cycle overlay on the colour view.
  bool overlay = true;
  std::shared_ptr<const Frame> overlay_source;
  int overlay_k = -2;  // the step it was made for (-1: the full frame)
  Rgb8Image overlay_img;
  GlTexture overlay_tex;

  // The depth cycles of the frame's scene triangles, for the list.
  std::shared_ptr<const Frame> cycles_source;
  painter::CycleReport cycles;

  // Step-through.
  bool step = false;
  bool playing = false;
  int k = 0;            // triangles drawn
  float speed = 30.0f;  // triangles per second while playing
  double play_accum = 0;
  std::shared_ptr<const Frame> plan_source;
  std::optional<painter::PainterPlan> plan;
  std::string plan_error;
  int drawn_k = -1;                         // k of step_img
  std::shared_ptr<const Frame> step_frame;  // the partial frame (for the overlay mask)
  Rgb8Image step_img;
  GlTexture step_tex;
  BspStepView bsp;  // painter-bsp: the tree behind the plan, the planes outlined
};

class AlgorithmTools {
 public:
  // step >= 0 (--step K): the step-through on at K triangles drawn.
  AlgorithmTools(AppState& state, int step);

  // The colour view's texture when the step-through or the cycle overlay replaces
  // `base` (whose picture is base_img); `base` otherwise.
  const GlTexture* color_texture(int slot, const GlTexture* base, const Rgb8Image& base_img);
  // On slot's colour view: the step's current triangle, its BSP planes and the corner
  // line; (ox, oy, z): the image's screen origin and zoom, (px, py, ph): the image area.
  void draw_step_overlay(int slot, ImDrawList* dl, float ox, float oy, float z, float px, float py, float ph) const;
  // The controls column's "Algorithm tools" section.
  void draw_section();

 private:
  void update_step(int slot);
  void plan_steps(int slot);
  void draw_painter_tools(int slot);
  void draw_counters(const Frame& frame);
  void draw_cycles(int slot);
  void draw_step_controls(int slot);

  AppState& state_;
  std::array<PainterState, 2> painters_;
};

}  // namespace rlab::ui
