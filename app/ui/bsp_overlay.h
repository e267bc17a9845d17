// painter-bsp step-through: the splitting planes behind the piece drawn at step k
// (docs/painter.md, "Step-through of the BSP tree").
//
// The piece drawn at step k is stored at one BSP node X (it lies on X's plane). Its place
// in the back-to-front order is decided by X's ancestors: at each one the walk visits the
// side away from the eye first, so the piece comes before that node's own pieces when it
// lies on the far side and after them when it lies on the eye's side (Fuchs, Kedem and
// Naylor 1980). This overlay outlines X's plane and (toggle) its ancestors' planes, each
// clipped to the scene's bounding box and the near plane (core/painter/plane_outline.h),
// one colour per tree depth, and the panel lists them with the node's numbers.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/math.h>
#include <rlab/base/settings.h>
#include <rlab/painter/bsp.h>

#include <cstdint>
#include <vector>

struct ImDrawList;

namespace rlab::ui {

// One plane on the path from the root to X.
struct PlaneOutline {
  int32_t node = -1;
  int depth = 0;             // the root is 1
  std::vector<Vec2> window;  // closed outline in window pixels; empty: not in view
  bool eye_in_front = false; // the walk's rule: eye in front -> back subtree first
  int piece_side = 0;        // +1 / -1: X lies in this node's front / back subtree; 0: X itself
};

struct BspStepView {
  bool valid = false;
  painter::BspTree tree;
  painter::BspLayout layout;
  std::vector<uint32_t> piece_of_triangle;  // screen triangle of the plan -> tree piece
  Aabb bounds;
  Camera camera;
  RenderSettings settings;
  bool ancestors = true;  // the toggle: ancestors' planes too, or this node only
  // Outlines of the path to X for screen triangle `for_triangle` (root first, X last).
  int64_t for_triangle = -1;
  std::vector<PlaneOutline> path;
};

// Keeps plan_bsp_traced's tree and mapping for the outlines; returns the plan to draw.
painter::PainterPlan set_bsp_plan(BspStepView& view, painter::BspPlan plan, const Camera& camera,
                                  const RenderSettings& settings);

// The path's outlines for a screen triangle of the plan (recomputed only on change).
void update_outlines(BspStepView& view, uint32_t screen_triangle);

// Draws the outlines (after update_outlines) in a view whose window pixel (x, y) is at
// screen (ox + x z, oy + y z): the ancestors thin, X thick over a faint fill.
void draw_plane_outlines(const BspStepView& view, ImDrawList* dl, float ox, float oy, float z);

// The colour key of the outlines in the view's bottom-left corner (panel at px, py, height
// ph): one line per outlined plane, its depth, node, the eye's side and the piece's.
void draw_plane_legend(const BspStepView& view, ImDrawList* dl, float px, float py, float ph);

// The panel: toggle, colour legend by depth, X's depth, plane, subtree sizes, eye side.
void draw_bsp_step_panel(BspStepView& view);

// The outline colour of a tree depth (1 = root); 8 colours, repeating, none yellow (the
// current triangle's outline).
Vec3 depth_color(int depth);

}  // namespace rlab::ui
