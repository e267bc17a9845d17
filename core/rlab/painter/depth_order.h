// Which of two triangles is behind the other where their screen projections overlap: the
// relation the painter's algorithm must respect ("A must be drawn before B"), used by the
// depth-cycle graph, by the Newell-Newell-Sancha exact overlap test and by the order checks.
//
// Sources: Newell, Newell and Sancha 1972, "A solution to the hidden surface problem"
// (test 6, projections overlap); Sutherland, Sproull and Schumacker 1974, "A
// characterization of ten hidden-surface algorithms" (sec. on priority and cycles).
//
// Numeric contract:
// - Triangles are compared in window coordinates (pixels), with the nearness 1/w of each
//   triangle as an affine function of (x, y) (w = eye depth; 1/w is exactly affine in
//   screen space for a planar triangle, which is why the rasterizer can interpolate depth).
// - The overlap is the convex polygon A clipped by B's three edges (Sutherland-Hodgman, in
//   double). It counts only with an area above kMinOverlapArea pixels^2: triangles that
//   share an edge or a vertex touch but do not overlap.
// - f = nearness(B) - nearness(A) is affine over the convex overlap, so its extremes are at
//   the overlap's corners. A is behind B when f > tol at some corner and f >= -tol at all;
//   both signs beyond tol: they interpenetrate inside the overlap (a 2-cycle); neither:
//   coplanar or touching (any order). tol = kNearnessTolerance * max |nearness| +
//   |grad f| * kSnapTolerancePixels: a sign only counts where the line f = 0 (where the two
//   planes cross on screen) is more than two sub-pixel steps away. Snapping vertices to the
//   24.8 grid moves an edge by up to half a step, so pieces split exactly along the line
//   where they meet another triangle would otherwise look like they cross it.
#pragma once

#include <rlab/raster/pipeline.h>

#include <cstdint>
#include <vector>

namespace rlab::painter {

inline constexpr double kMinOverlapArea = 1e-6;      // pixels^2
inline constexpr double kNearnessTolerance = 1e-6;   // relative, ~16 float steps
inline constexpr double kSnapTolerancePixels = 2.0 / raster::kSubpixelScale;  // 1/128 pixel

// A triangle on screen for the comparison: pixel coordinates and nearness 1/w per vertex.
struct ProjectedTriangle {
  double x[3], y[3], inv_w[3];
  double min_x, max_x, min_y, max_y;
};

ProjectedTriangle projected(const raster::ScreenTriangle& t);

enum class Overlap { none, a_behind_b, b_behind_a, crossing, touching };

Overlap compare_overlap(const ProjectedTriangle& a, const ProjectedTriangle& b);

// nearness(b) - nearness(a) at (x, y) (positive: b is nearer there); 0 when degenerate.
double nearness_gap(const ProjectedTriangle& a, const ProjectedTriangle& b, double x, double y);

// Distance in pixels from (x, y) to the screen line where the planes of a and b are at the
// same depth (infinity when their nearness planes are parallel or a triangle is degenerate).
double crossing_distance(const ProjectedTriangle& a, const ProjectedTriangle& b, double x, double y);

struct OverlapPair {
  uint32_t a, b;  // indices into the triangle list given, a < b
  Overlap relation;  // a_behind_b, b_behind_a or crossing (none / touching are not listed)
};

// Every pair of triangles whose projections overlap, with its relation, sorted by (a, b).
// Candidates come from a grid of 32 x 32-pixel cells over the screen bounding boxes, each
// pair tested once (in the first cell both boxes share). Deterministic for any threads.
std::vector<OverlapPair> overlapping_pairs(const std::vector<ProjectedTriangle>& triangles,
                                           int width, int height, int threads);

// Pairs drawn in the wrong order: b behind a but a drawn first (position[] is each
// triangle's place in the draw order), or crossing pairs (no order is right).
uint64_t order_violations(const std::vector<OverlapPair>& pairs,
                          const std::vector<uint32_t>& position);

}  // namespace rlab::painter
