// Image-order rendering (lecture 8, "Ray Tracing" and "Image-Order Rendering Pseudo-Code"):
// for each pixel a viewing ray and its nearest intersection among all triangles, then the
// shared shading pass (shade_pass.h) at the hit, so the ray casters and the rasterizer
// shade identically.
//
// Numeric contract (the rasterizer's, core/rlab/base/camera.h and core/rlab/raster/pipeline.h):
// - Pixel (x, y) is sampled at its centre: NDC x = 2 (x + 0.5) / W - 1, y = 1 - 2 (y + 0.5) / H
//   (row 0 at the top). The ray starts at the camera position and passes through the
//   point unprojected by inverse(projection * view) (evaluated in double), d unit length.
// - The ray's parameter range is the view volume's: w = t dot(d, forward) in [near, far],
//   i.e. t in [near / dot(d, f), far / dot(d, f)]. Geometry before the near plane is
//   clipped away (what lies behind it shows), as the rasterizer's near-plane clipping does.
// - Frame::depth holds the window depth of the hit point p = b0 p0 + b1 p1 + b2 p2
//   projected with the same float matrices as the rasterizer (standard or reversed by
//   settings.depth, quantised like the unorm formats); Frame::bary holds (b1, b2), the
//   true 3D barycentrics, which are what perspective-correct interpolation recovers.
// - Frame::ids holds the scene triangle id of the closest hit (the tie rule of ray.h).
// - Deterministic for any thread count: rows in parallel, every pixel independent.
//
// Per-pixel maps: maps["tests"] triangle tests and maps["nodes"] node tests of the
// pixel's rays (primary and shadow). Frame::extra: rays, primary_rays, shadow_rays,
// triangle_tests, node_tests, build_ms (the time this frame spent building the BVH or
// kd-tree: 0 when a cached one was reused), accel_reused (1 when it was), trace_ms,
// trace_cpu_ms (the trace stage's CPU time, all threads of the process),
// mrays_per_s, accel_bytes_per_triangle, tree_depth, tree_nodes. Frame::times.setup_ms is
// the build, or with a reused structure the cache's key comparison (accel_cache.h).
//
// Shadow rays (settings.shadows): the lecture's line-of-sight test between the hit point
// and each light (the first 32). The origin is offset along the geometric normal on the
// viewer's side by offset_ray_origin (Wachter, Binder, Ray Tracing Gems ch. 6); a light
// on the other side of the surface is blocked by the surface itself without a ray. The
// rasterizer has no shadows: the two images differ there, by design.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/raycast/bvh.h>
#include <rlab/raycast/bvh4.h>
#include <rlab/raycast/kdtree.h>
#include <rlab/scene/scene.h>

#include <vector>

namespace rlab {

Expected<Frame> render_raycast(const Scene& scene, const Camera& camera, const RenderSettings& settings);
Expected<Frame> render_raycast_bvh(const Scene& scene, const Camera& camera, const RenderSettings& settings);
Expected<Frame> render_raycast_kd(const Scene& scene, const Camera& camera, const RenderSettings& settings);
// --algo raycast-bvh4: the same frames (ids, barycentrics, depth, colour) as raycast-bvh,
// traced through the 4-wide BVH (bvh4.h); only the per-pixel counters differ (boxes and
// triangles tested by the wide traversal). raycast-bvh stays the binary tree whose
// counters lab 03's readable traversal reproduces.
Expected<Frame> render_raycast_bvh4(const Scene& scene, const Camera& camera, const RenderSettings& settings);

namespace rc {
class AccelCache;
}
// The same frames, bit for bit, with the BVH or kd-tree taken from `cache` and built only
// when the scene's triangles differ from the ones it was built from (accel_cache.h).
Expected<Frame> render_raycast_bvh_cached(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                          rc::AccelCache& cache);
Expected<Frame> render_raycast_bvh4_cached(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                           rc::AccelCache& cache);
Expected<Frame> render_raycast_kd_cached(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                         rc::AccelCache& cache);

namespace rc {

// The camera as the ray generator uses it.
struct PrimaryRays {
  glm::dmat4 inverse_view_projection;
  Vec3 eye;
  Vec3 forward;
  float near_plane, far_plane;
  int width, height;
};
PrimaryRays primary_rays(const Camera& camera, int width, int height);
// The ray through window position (px, py); the pixel centre of (x, y) is (x + 0.5, y + 0.5).
// The readable version; the render loop generates the same rays, bit for bit, a chunk of a
// row at a time (primary_rows.h).
Ray primary_ray(const PrimaryRays& rays, float px, float py);

std::vector<TrianglePoints> triangle_points(const WorldGeometry& world);

// Window depth of a world point with the rasterizer's matrices, quantised as `format` stores it.
float hit_window_depth(const Mat4& view_projection, Vec3 p, DepthFormat format);

// Brute force: every triangle, in id order (the lecture's loop).
template <IntersectTest Test>
Hit brute_closest(const std::vector<TrianglePoints>& triangles, const RayData& ray, RayStats& stats,
                  RayRecord* record = nullptr);
template <IntersectTest Test>
bool brute_any(const std::vector<TrianglePoints>& triangles, const RayData& ray, RayStats& stats);

// The ray inspector: what the pixel's primary ray did with settings.algorithm's
// structure (raycast, raycast-bvh or raycast-kd; any other name, raycast-bvh4 included,
// uses the binary BVH, whose nodes the inspector can number), and which
// lights its hit sees. Rebuilds the structure: meant for one click, not per frame.
struct PixelTrace {
  Ray ray;
  Hit hit;             // hit.triangle is kBackgroundId for a miss
  RayRecord record;    // node indices (BVH or kd-tree numbering) and triangle ids tested
  Vec3 position{0.0f}; // world hit point
  float depth = 1.0f;  // window depth as Frame::depth stores it
  std::vector<bool> light_visible;  // per light; all false for a miss
};
Expected<PixelTrace> trace_pixel(const Scene& scene, const Camera& camera,
                                 const RenderSettings& settings, int x, int y);

}  // namespace rc
}  // namespace rlab
