// The ray casters' part of the pixel inspector: pinning a pixel traces its primary ray
// again (rc::trace_pixel) and lists the hit (triangle id, t, barycentrics, window depth,
// which lights it sees) and the nodes and triangles tested. Traced once per (frame, pixel).
#pragma once

#include "app_state.h"

#include <rlab/raycast/raycast.h>

#include <array>
#include <memory>
#include <optional>
#include <string>

namespace rlab::ui {

class RayInspector {
 public:
  explicit RayInspector(const AppState& state) : state_(state) {}
  // For every ray-casting slot with a frame: the ray through pixel (x, y) when it is pinned.
  void draw(int x, int y);

 private:
  struct Trace {
    std::shared_ptr<const Frame> source;
    int x = -1, y = -1;
    std::optional<rc::PixelTrace> trace;
    std::string error;
  };
  void draw_trace(const Slot& slot, const rc::PixelTrace& t);

  const AppState& state_;
  std::array<Trace, 2> traces_;
};

}  // namespace rlab::ui
