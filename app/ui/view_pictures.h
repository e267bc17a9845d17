// The pictures the views show, converted from the slots' frames on the UI thread: each
// slot's colour (sRGB codes), its depth (through the depth view's colour map over its
// range) and the difference |A - B|. A picture is converted again only when its frame or
// its options change, and only while a visible panel shows it (a hidden one catches up
// when shown). The CPU copies stay for the views' PNG buttons.
#pragma once

#include "app_state.h"
#include "gl_texture.h"
#include "view_image.h"

#include <array>
#include <memory>

namespace rlab::ui {

struct SlotPictures {
  std::shared_ptr<const Frame> color_source, depth_source;  // the frames in the textures
  GlTexture color_tex, depth_tex;
  Rgb8Image color_img, depth_img;
  DepthStats depth_stats;
  float depth_lo = 0, depth_hi = 1;  // the depth colour map's range
};

// Which pictures a visible panel shows.
struct VisiblePictures {
  std::array<bool, 2> color{}, depth{};
  bool diff = false;
};

struct ViewPictures {
  std::array<SlotPictures, 2> slots;
  DepthViewOptions depth_options;
  // Difference view.
  float diff_amplify = 16.0f;
  int diff_tolerance = 2;
  bool diff_mark_ids = true;
  DiffResult diff;
  GlTexture diff_tex;

  void update(const AppState& state, const VisiblePictures& visible);
  void invalidate_diff() { diff_a_.reset(), diff_b_.reset(); }  // the difference options changed

 private:
  DepthViewOptions prev_depth_options_;
  std::shared_ptr<const Frame> diff_a_, diff_b_;  // the frames in `diff`
};

}  // namespace rlab::ui
