// Newell, Newell and Sancha 1972, "A solution to the hidden surface problem", Proc. ACM
// National Conference: sort by farthest depth, then fix the order with a sequence of ever
// more expensive tests, moving a triangle ahead when it must be drawn first and splitting
// a triangle by another's plane when no order exists (a cycle or an interpenetration).
// As described in Foley, van Dam, Feiner and Hughes, Computer Graphics: Principles and
// Practice, 2nd ed., sec. 15.5.1, with perspective: "behind" is judged from the eye.
//
// For the farthest remaining piece P and every Q whose depth range overlaps P's, P may be
// drawn before Q when any test succeeds, cheapest first:
//   1. depth extents do not overlap    2. screen x extents disjoint   3. y extents disjoint
//   4. P lies wholly on the far side of Q's plane (vertices within eps count as on it)
//   5. Q lies wholly on the eye's side of P's plane
//   6. the screen projections do not overlap (exact polygon clip, depth_order.h)
//   7. inside the overlap P is behind Q (the exact form of 4 and 5, depth_order.h: the
//      1972 paper stops at 6 and splits; 7 avoids splitting pairs that 4/5 cannot order)
// Otherwise, if the reversed tests 4', 5', 7' succeed, Q must be drawn first: Q moves to
// the front and is marked; a marked Q that must move again closes a cycle, and a pair
// that interpenetrates has no order at all: then a piece is split by the other's plane
// (pieces.h) and the pieces re-enter the sorted list.
//
// Pieces are first clipped to the near plane in world space (w >= near) and those wholly
// outside the view volume dropped, so every piece projects with w > 0.
// Guards: kMaxNewellSteps per input triangle and kMaxNewellPieces; when hit, the rest is
// drawn in its current order and extra["newell_unresolved"] counts the steps given up.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/painter/painter_frame.h>
#include <rlab/scene/scene.h>

namespace rlab::painter {

inline constexpr size_t kMaxNewellPieces = size_t(1) << 22;
inline constexpr size_t kMaxNewellSteps = 64;  // per input triangle, plus a constant

// extra: newell_ms, newell_moves, newell_splits, newell_pieces, newell_tests (pairs
// examined), newell_unresolved.
PainterPlan plan_newell(const WorldGeometry& world, const Camera& camera, const RenderSettings& settings);

}  // namespace rlab::painter

namespace rlab {

// --algo painter-newell.
Expected<Frame> render_painter_newell(const Scene& scene, const Camera& camera,
                                      const RenderSettings& settings);

}  // namespace rlab
