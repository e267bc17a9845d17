// What every painter shares: drawing screen triangles back to front with no depth test
// (DepthTest::always: the depth buffer ends up holding the depth of the triangle painted
// last at each pixel), the overdraw map, and the accuracy check against the z-buffer.
//
// Source: lecture 8, "Painter's Algorithm" and "Depth-Buffer Algorithm".
//
// Frame::extra keys written here:
//   draw_ms            rasterizing in the painter's order (no depth test)
//   triangles_drawn    screen triangles drawn (after splitting and near-plane clipping)
//   overdraw_ratio     pixel writes / pixels written at least once
//   covered_pixels     pixels both the painter and the z-buffer cover
//   wrong_pixels       of those, a different triangle than the z-buffer's, and farther there
//   equal_depth_pixels a different triangle at the same depth: the same stored value, or
//                      nearness 1/w equal within kNearnessTolerance (coplanar triangles,
//                      whose interpolated depths differ only by rounding). A tie no order
//                      can break; the z-buffer keeps the first drawn, a painter the last.
//   edge_pixels        coverage, not order: the painter's triangle does not cover the pixel
//                      centre in the z-buffer's rasterization (a piece's edge spilled over
//                      it), or none of the pieces of the z-buffer's triangle covers it (a
//                      crack at a T-junction between pieces): split vertices are rounded to
//                      float and snapped to the 24.8 grid (pieces.h)
//   crossing_pixels    the pixel centre lies within kSnapTolerancePixels (1/128 px) of the
//                      screen line where the two triangles' planes cross: no snapped
//                      geometry can decide which is in front there (depth_order.h)
//   compare_ms         the z-buffer reference render and the comparison
// Frame::maps["overdraw"]: writes per pixel (0 where nothing was drawn).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/base/timing.h>
#include <rlab/raster/pipeline.h>
#include <rlab/scene/scene.h>

#include <bit>
#include <cstdint>
#include <functional>
#include <vector>

namespace rlab::painter {

// Rasterizes geometry in `order` with DepthTest::always; fills ids, bary, depth, counters,
// draw_ms / triangles_drawn / overdraw_ratio, and the overdraw map when
// settings.diagnostic_maps.
Frame draw_in_order(const raster::ScreenGeometry& geometry, const std::vector<uint32_t>& order,
                    const RenderSettings& settings);
// The same into `frame`, with band_done as RasterOptions::band_done (finish_painter shades
// each band there, shade_pass.h BandShader).
void draw_in_order(const raster::ScreenGeometry& geometry, const std::vector<uint32_t>& order,
                   const RenderSettings& settings, std::function<void(int, int)> band_done,
                   Frame& frame);

struct ZbufferComparison {
  uint64_t covered = 0, wrong = 0, equal_depth = 0, edge = 0, crossing = 0;
  double ms = 0;
};

// Rasterizes `original` (the scene's own screen triangles, in id order, as
// project_triangles gives them) with the depth test and classifies every pixel where
// the painter frame and the z-buffer both cover but show different triangles. `painted`
// is what the painter drew (its pieces, ids remapped).
ZbufferComparison compare_with_zbuffer(const Frame& painter, const raster::ScreenGeometry& painted,
                                       const raster::ScreenGeometry& original,
                                       const RenderSettings& settings);

void add_comparison(const ZbufferComparison& c, Frame& frame);

// Stable sort of values (descending) returning the permutation: LSD radix sort on the
// float bit patterns, ties kept in index order.
std::vector<uint32_t> sort_descending(const std::vector<float>& keys);

// Descending float order as ascending unsigned order (-0 just after +0, NaNs at the ends):
// flip all bits of the positives' complement mapping (the usual radix-sortable float
// transform, ascending floats as ascending unsigned), then invert. Inline: the key pass
// calls it once per triangle.
inline uint32_t descending_bits(float f) {
  const uint32_t u = std::bit_cast<uint32_t>(f);
  const uint32_t ascending = (u & 0x80000000u) ? ~u : (u | 0x80000000u);
  return ~ascending;
}

// Keys as the radix sort reads them, for a key pass that fills them itself: each key's
// descending_bits, and the least and greatest of them (no pass of the sort's own to find
// them).
struct DescendingKeys {
  std::vector<uint32_t, raster::UninitializedAllocator<uint32_t>> bits;
  uint32_t lo = ~0u, hi = 0;
};
// sort_descending of the floats whose descending_bits these are: the same permutation.
std::vector<uint32_t> sort_descending_bits(const DescendingKeys& keys);

// What a painter decided, before drawing: the screen triangles (split pieces remapped to
// their scene ids) and the back-to-front order. The app's step-through draws a prefix of
// `order` with draw_in_order and outlines geometry.triangles[order[k]].
struct PainterPlan {
  raster::ScreenGeometry geometry;
  std::vector<uint32_t> order;          // indices into geometry.triangles, back to front
  std::map<std::string, double> extra;  // the algorithm's own counters (sort_ms, bsp_*, ...)
  double plan_ms = 0;                   // sorting / building / ordering, vertex stage included
};

// Draws the plan, shades, then measures: the z-buffer comparison and the depth cycles of
// the scene's own triangles (`original`: project_triangles of the scene, in scene order;
// render_painter projects it apart, untimed, since the naive painter's plan is in draw
// order). times.total_ms is the painter's own time (plan,
// draw, shade); the analysis is timed apart (compare_ms, cycles_ms).
Frame finish_painter(PainterPlan plan, const raster::ScreenGeometry& original, const Scene& scene,
                     const WorldGeometry& world, const Camera& camera, const RenderSettings& settings,
                     bool analyze = true);

}  // namespace rlab::painter
