// Per-algorithm tools of the lab window (docs/app.md, "Algorithm tools"):
// - map views: any Frame::maps entry of a slot's frame (overdraw, tests, nodes, cycles,
//   coverage, ...) through a colour map over its range, picked in a view's kind combo;
// - painters: Frame::extra counters, the depth cycles found (triangle ids), the cycle
//   overlay (pixels with maps["cycles"] > 0 tinted on the colour view) and the
//   step-through (the first k triangles of the draw order, the k-th outlined; for
//   painter-bsp also the splitting planes that place it, bsp_overlay.h);
// - ray casters: the pinned pixel's primary ray (rc::trace_pixel): hit, nodes and
//   triangles tested.
// Everything here runs on the UI thread from the slot's finished frame and its job
// (scene, world, camera, settings), recomputed only when the frame or the input changes.
#pragma once

#include "bsp_overlay.h"
#include "gl_texture.h"
#include "view_image.h"

#include <rlab/base/frame.h>
#include <rlab/painter/depth_cycles.h>
#include <rlab/painter/painter_frame.h>
#include <rlab/raycast/raycast.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rlab::ui {

// The picture of one map: zero pixels dark, the rest through the colour map over
// [lo, hi] (lo, hi: min and max of the non-zero values); "cycles" (1 + cycle index) gets
// one distinct colour per cycle.
struct MapImage {
  Rgb8Image image;
  float lo = 0, hi = 0;
  uint64_t nonzero = 0;
  double sum = 0;
};
MapImage colorize_map(const DepthImage& map, const std::string& name, ColorMap colors);

// A distinct display colour for cycle index i (0-based).
Vec3 cycle_color(size_t i);

// Tints image pixels where mask > 0 toward the colour of cycle mask - 1 (same size only).
void tint_cycles(Rgb8Image& image, const DepthImage& mask, float strength = 0.6f);

// One view panel's map texture, rebuilt when the frame or the map name changes.
struct MapPanel {
  std::string name = "overdraw";
  std::shared_ptr<const Frame> source;
  std::string source_name;
  ColorMap source_colors = ColorMap::turbo;
  MapImage picture;
  GlTexture tex;
};

// The painter / ray caster tools of one slot.
struct AlgorithmState {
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
  int k = 0;                  // triangles drawn
  float speed = 30.0f;        // triangles per second while playing
  double play_accum = 0;
  std::shared_ptr<const Frame> plan_source;
  std::optional<painter::PainterPlan> plan;
  std::string plan_error;
  int drawn_k = -1;  // k of step_img
  std::shared_ptr<const Frame> step_frame;  // the partial frame (for the overlay mask)
  Rgb8Image step_img;
  GlTexture step_tex;
  BspStepView bsp;  // painter-bsp: the tree behind the plan, the planes outlined

  // Ray inspector.
  std::shared_ptr<const Frame> trace_source;
  int trace_x = -1, trace_y = -1;
  std::optional<rc::PixelTrace> trace;
  std::string trace_error;
};

inline bool is_painter(const std::string& algorithm) { return algorithm.rfind("painter", 0) == 0; }
inline bool is_raycast(const std::string& algorithm) { return algorithm.rfind("raycast", 0) == 0; }

}  // namespace rlab::ui
