// Depth cycles: the painter's algorithm needs an order in which every triangle is drawn
// after all triangles behind it. Among triangles whose screen projections overlap, the
// graph "A must be drawn before B" (A behind B where they overlap) has such an order
// exactly when it is acyclic. Its strongly connected components of two or more triangles
// are the depth cycles; two triangles that interpenetrate inside their overlap need an
// edge both ways and so form a cycle of two.
//
// Sources: lecture 8, "Depth Cycles"; Newell, Newell and Sancha 1972 (cyclic overlap);
// Tarjan 1972, "Depth-first search and linear graph algorithms" (SCCs, run iteratively
// here so a long chain cannot overflow the stack).
#pragma once

#include <rlab/base/frame.h>
#include <rlab/painter/depth_order.h>
#include <rlab/raster/pipeline.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace rlab::painter {

struct DepthCycle {
  std::vector<uint32_t> triangles;  // the component's scene triangle ids, ascending
  // One closed path through the component: cycle[0] before cycle[1] ... before cycle[0].
  std::vector<uint32_t> cycle;
};

struct CycleReport {
  std::vector<DepthCycle> cycles;  // by smallest member id
  // Interpenetrating pairs (each a 2-cycle, also inside one of `cycles`), ascending.
  std::vector<std::pair<uint32_t, uint32_t>> interpenetrating;
  uint64_t overlapping_pairs = 0;  // pairs of distinct triangles with overlapping projections
  uint64_t graph_edges = 0;        // "before" edges, both directions of a crossing counted
  uint64_t triangles_in_cycles = 0;
  double ms = 0;
};

// The graph over the screen triangles of `geometry` (nodes are their scene ids; the
// pieces of one triangle clipped by the near plane are one node) and its cycles.
CycleReport find_depth_cycles(const raster::ScreenGeometry& geometry, int threads);

// Per-pixel mask: 1 + the index (in report.cycles) of the nearest cycle triangle covering
// the pixel, 0 where no triangle of any cycle covers it. Same size as the frame.
DepthImage cycle_mask(const raster::ScreenGeometry& geometry, const CycleReport& report,
                      const RenderSettings& settings);

// Writes the report's counts into frame.extra ("cycles", "cycle_triangles",
// "interpenetrating_pairs", "overlapping_pairs", "cycles_ms") and the mask into
// frame.maps["cycles"].
void add_cycle_report(const raster::ScreenGeometry& geometry, const CycleReport& report,
                      const RenderSettings& settings, Frame& frame);

}  // namespace rlab::painter
