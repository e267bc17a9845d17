// Map views (docs/app.md, "Algorithm tools"): any Frame::maps entry of a slot's frame
// (overdraw, tests, nodes, cycles, coverage, ...) through a colour map over its range,
// picked in a view's kind combo; and the cycle colours the painter tools share.
#pragma once

#include "app_state.h"
#include "gl_texture.h"
#include "view_image.h"

#include <rlab/base/frame.h>

#include <memory>
#include <string>

struct ImDrawList;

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

// The panel's texture of the slot's map `panel.name` (the frame's first map when it has
// no such map); null with the reason in *missing.
const GlTexture* map_texture(MapPanel& panel, const Slot& slot, ColorMap colors, std::string* missing);

// The colour bar with the map's range in the panel's bottom-left corner, and a header line
// with its non-zero pixel count and their mean; (px, py, pw, ph): the image area.
void draw_map_legend(const MapPanel& panel, ColorMap colors, ImDrawList* dl, float px, float py, float pw,
                     float ph);

}  // namespace rlab::ui
