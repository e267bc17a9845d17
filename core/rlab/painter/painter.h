// The painter's algorithm (lecture 8, "Painter's Algorithm"): sort the triangles by depth
// and draw them from the farthest to the nearest with no depth buffer, closer ones
// painting over farther ones. Wrong wherever no depth order exists (depth_cycles.h) and,
// with a single sort key per triangle, often where one does.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/painter/painter_frame.h>
#include <rlab/scene/scene.h>

#include <vector>

namespace rlab::painter {

// Sort key of each scene triangle: the camera-space depth w = (p - eye) . forward of its
// farthest vertex, nearest vertex or centroid (the whole triangle, before near clipping).
std::vector<float> depth_keys(const WorldGeometry& world, const Camera& camera, PainterSort sort,
                              int threads = 0);  // 0: every core
// The same keys (bit for bit) from the scene's meshes, transformed as flatten does; serial.
std::vector<float> depth_keys(const Scene& scene, const Camera& camera, PainterSort sort);

// sort_descending(depth_keys(world, camera, sort)), the same permutation, on one thread in
// fewer passes (the keys go to the sort as its bits, with their range).
std::vector<uint32_t> depth_order(const WorldGeometry& world, const Camera& camera,
                                  PainterSort sort);
// sort_descending(depth_keys(scene, camera, sort)), the same permutation, the same way.
std::vector<uint32_t> depth_order(const Scene& scene, const Camera& camera, PainterSort sort);

// The scene's screen triangles by decreasing key (ties in id order), projected in that
// order: geometry.triangles is the draw order itself and `order` is 0, 1, 2, ...
PainterPlan plan_painter(const WorldGeometry& world, const Camera& camera,
                         const RenderSettings& settings);

// The same plan from the scene, which it flattens into `world`: the sort runs on a second
// thread while flatten (serial) runs, so a frame pays for the two at once. plan_ms counts
// both, as the z-buffer's total_ms counts its flatten.
PainterPlan plan_painter(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                         WorldGeometry& world);

}  // namespace rlab::painter

namespace rlab {

// --algo painter. Frame::extra: sort_ms, draw_ms, triangles_drawn, overdraw_ratio,
// wrong_pixels, equal_depth_pixels, edge_pixels, cycles, ... (painter_frame.h,
// depth_cycles.h); Frame::maps: overdraw, cycles.
Expected<Frame> render_painter(const Scene& scene, const Camera& camera, const RenderSettings& settings);

}  // namespace rlab
