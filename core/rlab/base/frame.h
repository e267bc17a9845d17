// Frame: what every algorithm returns, so any two can be shown side by side and diffed.
#pragma once

#include <rlab/base/math.h>
#include <rlab/base/settings.h>
#include <rlab/image/image.h>

#include <cstdint>
#include <map>
#include <string>

namespace rlab {

// Triangle id of a pixel where nothing was drawn.
inline constexpr uint32_t kBackgroundId = 0xFFFFFFFFu;

// Counters of the object-order pipeline; other algorithms fill what applies and add their
// own to Frame::extra.
struct Counters {
  uint64_t triangles_in = 0;          // scene triangles submitted
  uint64_t triangles_culled = 0;      // back faces removed (when culling is on)
  uint64_t triangles_degenerate = 0;  // zero area after snapping to the sub-pixel grid
  uint64_t triangles_outside = 0;     // entirely outside the view volume
  uint64_t triangles_clipped = 0;     // crossed the near plane (or the guard band) and were clipped
  uint64_t triangles_rasterized = 0;  // triangles drawn after clipping (a clipped one may give several)
  uint64_t pixels_tested = 0;         // pixel centres visited inside bounding boxes
  uint64_t pixels_inside = 0;         // of those, inside the triangle
  uint64_t depth_passed = 0;          // z < depth(x, y): written
  uint64_t depth_failed = 0;
  // Painters (no depth test) only: pixels given a fragment, counted at each pixel's first
  // paint; fragments drawn (depth_passed) over it is the overdraw ratio. 0 for the z-buffer.
  uint64_t pixels_covered = 0;
};

// Every counter of c added to `to` (the supersampling passes' sums).
inline void add_counters(Counters& to, const Counters& c) {
  to.triangles_in += c.triangles_in;
  to.triangles_culled += c.triangles_culled;
  to.triangles_degenerate += c.triangles_degenerate;
  to.triangles_outside += c.triangles_outside;
  to.triangles_clipped += c.triangles_clipped;
  to.triangles_rasterized += c.triangles_rasterized;
  to.pixels_tested += c.pixels_tested;
  to.pixels_inside += c.pixels_inside;
  to.depth_passed += c.depth_passed;
  to.depth_failed += c.depth_failed;
  to.pixels_covered += c.pixels_covered;
}

struct StageTimes {
  double vertex_ms = 0;  // model -> clip space for every vertex
  double setup_ms = 0;   // culling, clipping, snapping, edge functions, binning
  double raster_ms = 0;  // bounding-box scan, inside tests, depth tests
  double shade_ms = 0;   // shading the visible samples
  double total_ms = 0;
};

struct Frame {
  int width = 0;
  int height = 0;
  ColorImage color;      // linear RGB
  DepthImage depth;      // stored window depth in [0,1], decoded from the depth format
  float depth_clear = 1.0f;  // 1 (far) for standard depth, 0 for reversed-Z
  IdImage ids;           // triangle id per pixel, kBackgroundId where nothing was drawn
  Image<Vec2> bary;      // perspective-correct barycentrics (b1, b2) of the id's triangle; b0 = 1 - b1 - b2
  Counters counters;
  StageTimes times;
  std::map<std::string, double> extra;           // algorithm-specific counters
  std::map<std::string, DepthImage> maps;        // algorithm-specific per-pixel maps (overdraw, heat, ...)
};

}  // namespace rlab
