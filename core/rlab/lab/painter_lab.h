// LAB06 the painter's algorithm and depth cycles: the lecture's "Painter's Algorithm" and
// "Depth Cycles" slides (Newell, Newell and Sancha 1972, "A solution to the hidden surface
// problem"; Foley, van Dam, Feiner and Hughes, Computer Graphics: Principles and Practice,
// 2nd ed., sec. 15.5.1; Tarjan 1972, "Depth-first search and linear graph algorithms"),
// written to be read, serial, with the lab's functions called through a table so that a
// student's sort and cycle finder render the picture the student sees in the app:
//
//   Painter's Algorithm                                       render_painter_readable
//   - sort triangles by their depths (z value)                table.draw_order   (LAB06.1)
//   - draw them in order, farthest to closest; closer ones    painter::draw_in_order
//     paint over farther ones (no depth buffer)
//   Depth Cycles: where no order of the triangles is right
//   - for each pair (A, B) whose projections overlap:         painter::overlapping_pairs
//       which must be drawn first?                            table.drawn_before (LAB06.2)
//   - the graph "A must be drawn before B" has a right order
//     exactly when it is acyclic; its strongly connected
//     components of two or more triangles are the cycles     table.depth_cycles (LAB06.3)
//
// Contract: with the reference table, the frame equals render_painter's (--algo painter
// --sort far) bit for bit: ids, barycentrics, depth, colour, the overdraw and cycle maps, and
// every Frame::extra counter but the timings (*_ms) (tests/test_lab_paths.cpp). The depths are
// render_painter's own (the same dot products), the sort's ties must stay in index order as
// its radix sort keeps them, and the drawing and the z-buffer comparison are the fast
// painter's (painter_frame.h): this lab is about the order, not about rasterizing.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/painter/depth_order.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace rlab::lab {

// A triangle's three vertices' eye depths w = (p - eye) . forward: the distance along the
// view direction, larger is farther (the slide's "z value", positive in front of the eye).
struct TriangleDepths {
  float w[3];
};

// LAB06.1 the painter's draw order: a permutation of 0 .. n-1 (indices into `depths`), back
// to front by the key max(w0, w1, w2), the farthest vertex (the slide's "farthest away"
// first; Newell's sort). Equal keys keep index order (a stable sort), so the order, and the
// picture, are the same on every machine.
using DrawOrderFunction = std::vector<uint32_t> (*)(const std::vector<TriangleDepths>& depths);

// LAB06.2 which of two overlapping triangles must be drawn first, from the geometry of their
// overlap (painter::compare_overlap: a_behind_b, b_behind_a, crossing, touching, none): the
// edges of the "drawn before" graph between them. A behind B: A first. Crossing (they
// interpenetrate inside the overlap): each must be drawn before the other, both edges (a
// cycle of two). Touching or none: no constraint, no edge.
struct DrawnBefore {
  bool a_first = false;  // edge A -> B: A must be drawn before B
  bool b_first = false;  // edge B -> A
};
using DrawnBeforeFunction = DrawnBefore (*)(painter::Overlap relation);

// LAB06.3 the depth cycles of the graph with `nodes` nodes 0 .. nodes-1 and the directed edges
// (from, to) ("from must be drawn before to"; no self-loops, duplicates possible): its strongly
// connected components of two or more nodes, each the list of its nodes, in any order.
// A node lies on a cycle exactly when it is in such a component; a node on a path into or out
// of a cycle is not. Iterative: a chain of 10^5 nodes must not overflow the call stack.
using DepthCyclesFunction = std::vector<std::vector<uint32_t>> (*)(uint32_t nodes,
                                                                   const std::vector<std::pair<uint32_t, uint32_t>>& edges);

struct PainterLab {
  DrawOrderFunction draw_order = nullptr;      // LAB06.1
  DrawnBeforeFunction drawn_before = nullptr;  // LAB06.2
  DepthCyclesFunction depth_cycles = nullptr;  // LAB06.3
};

// Eye depths of every scene triangle, in scene order: the same floats render_painter sorts.
std::vector<TriangleDepths> triangle_depths(const WorldGeometry& world, const Camera& camera);

// The painter's draw order from table.draw_order, made safe to draw: indices out of range or
// repeated are dropped (an empty order draws nothing).
std::vector<uint32_t> painter_order(const WorldGeometry& world, const Camera& camera, const PainterLab& table);

// The cycle report of the scene's own screen triangles (`original`, as project_triangles gives
// them) from table.drawn_before and table.depth_cycles: the counts and the mask that
// render_painter's find_depth_cycles gives (DepthCycle::cycle, one witness path, is left empty).
struct ReadableCycles {
  std::vector<std::vector<uint32_t>> cycles;  // scene triangle ids, ascending; by smallest id
  std::vector<std::pair<uint32_t, uint32_t>> interpenetrating;  // pairs with both edges
  uint64_t overlapping_pairs = 0, graph_edges = 0, triangles_in_cycles = 0;
};
ReadableCycles readable_cycles(const raster::ScreenGeometry& original, const PainterLab& table, int threads);

// The lecture's painter with the table's sort, the z-buffer comparison, and the cycle report
// (Frame::extra cycles, cycle_triangles, interpenetrating_pairs, overlapping_pairs;
// Frame::maps["cycles"]) from the table's drawn_before and depth_cycles.
Expected<Frame> render_painter_readable(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                        const PainterLab& table);

}  // namespace rlab::lab
