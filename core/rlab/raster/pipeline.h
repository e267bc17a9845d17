// The object-order pipeline shared by the z-buffer and the painters: vertex stage
// (world -> clip), triangle setup (back-face culling, near-plane and guard-band clipping,
// snapping to the sub-pixel grid), then rasterization of the screen triangles in a given
// order into a Frame's depth / id / barycentric buffers.
//
// Numeric contract:
// - Window coordinates are snapped to 24.8 fixed point (kSubpixelBits = 8, as Direct3D
//   and current GPUs); pixel (x, y) is sampled at its centre (x + 0.5, y + 0.5).
// - Guard-band clipping keeps every snapped coordinate within +-2^15 pixels, so an edge
//   function (a product of two 24-bit differences) fits in int64 with room to spare.
// - Top-left fill rule: a pixel centre exactly on an edge belongs to the triangle only
//   when the edge is a top edge or a left edge, so two triangles sharing an edge never
//   both draw (nor both miss) a pixel on it.
#pragma once

#include <functional>

#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace rlab::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr int kSubpixelScale = 1 << kSubpixelBits;  // 256 steps per pixel
inline constexpr float kGuardBandPixels = 32768.0f;

// One triangle on screen, ready to rasterize. A scene triangle cut by the near plane
// becomes up to several ScreenTriangles with the same id.
struct ScreenTriangle {
  int32_t x[3], y[3];  // 24.8 fixed-point window coordinates, ordered so that area2 > 0
  float z[3];          // window depth at each vertex (affine in screen space)
  float inv_w[3];      // 1 / w_clip, for perspective-correct interpolation
  Vec3 bary[3];        // barycentrics of each vertex in the original scene triangle
  int32_t min_x, max_x, min_y, max_y;  // pixel bounding box, clipped to the screen
  int64_t area2;       // twice the signed area in 16.16 (> 0)
  uint32_t id;         // scene triangle id
  bool front_facing;   // counter-clockwise in NDC (the glTF / OpenGL front face)
};

// An allocator whose resize() leaves the new elements default-initialised, so uninitialised
// for a trivial type like ScreenTriangle: the set-up sizes the array once and its threads
// then fill their parts (a value-initialising resize would first zero megabytes serially).
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  using std::allocator<T>::allocator;
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using ScreenTriangles = std::vector<ScreenTriangle, UninitializedAllocator<ScreenTriangle>>;

struct ScreenGeometry {
  int width = 0, height = 0;
  ScreenTriangles triangles;  // in scene order, or in project_triangles' order
  Counters counters;          // the setup counters
  double vertex_ms = 0, setup_ms = 0;
};

// Snaps one triangle given in window coordinates (pixels, row 0 at the top) and sets up its
// bounding box, orientation and area. Returns false when its snapped area is zero. Vertices
// are reordered to positive area; front_facing records the original winding.
bool setup_screen_triangle(const Vec2 window[3], const float z[3], const float inv_w[3],
                           const Vec3 bary[3], uint32_t id, int width, int height,
                           ScreenTriangle& out);

// Vertex stage and triangle setup for every triangle of `world`, in scene order, or in
// `order` (world triangle indices, each at most once) when given: the painter projects its
// triangles already sorted, so that drawing reads them in sequence. The pieces of a
// clipped triangle stay together, in clipping order, either way.
ScreenGeometry project_triangles(const WorldGeometry& world, const Camera& camera,
                                 const RenderSettings& settings,
                                 const std::vector<uint32_t>* order = nullptr);

enum class DepthTest { less, always };  // always: the painter's "no depth buffer"

struct RasterOptions {
  InsideTest inside = InsideTest::edge_function;
  DepthFormat depth = DepthFormat::float32;
  Interpolation interpolation = Interpolation::perspective;
  DepthTest depth_test = DepthTest::less;
  int threads = 0;
  // When not null: draw only these screen triangles, in this order (indices into
  // ScreenGeometry::triangles). Otherwise all of them, in order.
  const std::vector<uint32_t>* order = nullptr;
  // When not null: number of fragments written per pixel (overdraw), sized width x height.
  DepthImage* writes = nullptr;
  // When set: called for each band of rows y0..y1, on the thread that drew it, once the
  // band's ids and barycentrics are final (the z-buffer shades there, while the band is in
  // cache). The time it takes is counted in raster_ms.
  std::function<void(int y0, int y1)> band_done;
};

// Clears the frame's buffers (depth to the format's clear value, ids to background) and
// rasterizes. Deterministic: the result does not depend on the thread count.
void rasterize(const ScreenGeometry& geometry, const RasterOptions& options, Frame& frame);

}  // namespace rlab::raster
