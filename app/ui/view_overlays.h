// One view panel's image area on screen with its view transform (views_panel.h), and
// what is drawn over the picture in it. Draw-list only: none of these adds an ImGui item,
// so the area's button stays the last item (its hover and drag state are read after them).
#pragma once

#include "view_image.h"

#include <imgui.h>

#include <rlab/base/math.h>

#include <string>

namespace rlab::ui {

struct ImageArea {
  ImDrawList* dl;
  ImVec2 pos, size;
  bool hovered, active;  // of the area's button
  float w, h;            // the texture's size in image pixels
  float z;               // screen pixels per image pixel
  Vec2 c;                // the image point at the area's centre
  ImVec2 o;              // the screen position of image point (0, 0)
};

// Centred text where the picture would be (no frame yet, an error).
void draw_missing(const ImageArea& a, const std::string& missing);
// The image pixels' outlines (from a zoom of 12:1 on).
void draw_pixel_grid(const ImageArea& a);
// A square around image pixel (x, y), at least 3 screen pixels wide.
void mark_pixel(const ImageArea& a, int x, int y, ImU32 color);
// The depth view's colour bar over [lo, hi] in the bottom-left corner.
void draw_depth_bar(const ImageArea& a, const DepthViewOptions& options, float lo, float hi);
// The difference view's counts in the top-left corner.
void draw_diff_counts(const ImageArea& a, const DiffResult& diff, int tolerance);
// A slot's render error across the top (the last good frame stays under it).
void draw_error_banner(const ImageArea& a, const std::string& error);

}  // namespace rlab::ui
