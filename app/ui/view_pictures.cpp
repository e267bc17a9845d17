#include "view_pictures.h"

namespace rlab::ui {

namespace {

bool same_depth_options(const DepthViewOptions& a, const DepthViewOptions& b) {
  return a.linear == b.linear && a.map == b.map && a.range == b.range && a.manual_lo == b.manual_lo &&
         a.manual_hi == b.manual_hi;
}

}  // namespace

void ViewPictures::update(const AppState& state, const VisiblePictures& visible) {
  // New depth options: every depth picture is converted again.
  if (!same_depth_options(depth_options, prev_depth_options_))
    for (SlotPictures& p : slots) p.depth_source.reset();
  prev_depth_options_ = depth_options;
  for (size_t i = 0; i < slots.size(); ++i) {
    const Slot& slot = state.slots[i];
    SlotPictures& p = slots[i];
    if (!slot.frame) continue;
    if (p.color_source != slot.frame && visible.color[i]) {
      p.color_img = encode_color(slot.frame->color);
      p.color_tex.upload(p.color_img);
      p.color_source = slot.frame;
    }
    if (p.depth_source != slot.frame && visible.depth[i]) {
      Camera cam = slot.camera();
      p.depth_stats = depth_stats(*slot.frame, cam, depth_options.linear);
      depth_view_range(depth_options, p.depth_stats, cam, &p.depth_lo, &p.depth_hi);
      p.depth_img = colorize_depth(*slot.frame, cam, depth_options, p.depth_lo, p.depth_hi);
      p.depth_tex.upload(p.depth_img);
      p.depth_source = slot.frame;
    }
  }
  const auto& a = state.slots[0].frame;
  const auto& b = state.slots[1].frame;
  if ((diff_a_ != a || diff_b_ != b) && a && b && visible.diff) {
    // A frame without triangle ids (a panorama that has none: a file, a stitched capture)
    // would mark every covered pixel of the other: mark ids only where both have them.
    const bool ids = !a->extra.count("no_ids") && !b->extra.count("no_ids");
    diff = diff_frames(*a, *b, diff_amplify, diff_tolerance, diff_mark_ids && ids);
    if (!diff.image.empty()) diff_tex.upload(diff.image);
    diff_a_ = a;
    diff_b_ = b;
  }
}

}  // namespace rlab::ui
