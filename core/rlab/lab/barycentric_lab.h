// LAB09 bounding boxes and barycentric coordinates: the lecture's depth-buffer loop (slides
// "Depth-Buffer Algorithm" and "Rendering Triangles and Pixels"), written to be read, serial,
// with the lab's functions called through a table:
//
//   depthBuff(x, y) = far, frameBuff(x, y) = background         render_barycentric_readable
//   for (each triangle, projected and snapped)                    raster::project_triangles
//     for (each pixel (x, y) of its bounding box)                 table.bounding_box  (LAB09.2)
//       inside?  edge functions with the top-left rule            table.covers        (LAB09.3)
//                or the lecture's barycentric formula             table.barycentric   (LAB09.1)
//       z at the pixel centre; if z < depthBuff(x, y): write      (the rasterizer's arithmetic)
//   shade each pixel                                              shade_frame (the shared pass)
//
// With settings.diagnostic_maps, Frame::maps["coverage"] counts the triangles each pixel
// centre is inside, before the depth test (the depth complexity); an inside test without the
// top-left rule counts a centre exactly on a shared edge twice.
//
// settings.inside chooses the inside test, as for the fast z-buffer: edge_function (the
// default) or barycentric (the lecture's formula).
//
// Contract: with the reference table, ids, barycentrics, depth and colour equal
// render_zbuffer's bit for bit, for both inside tests, every depth format and both
// interpolations (tests/test_lab_paths.cpp): the same snapped triangles, the same integer
// edge functions and the same float operations per pixel, in the same order per pixel.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/scene/scene.h>

#include <cstdint>

namespace rlab::lab {

// LAB09.1's signature: the barycentric coordinates of p in the triangle (p1, p2, p3) by the
// lecture's dot-product formula, as (weight of p1, weight of p2, weight of p3), summing to 1;
// (-1, -1, -1) for a degenerate triangle (d11 d22 - d12^2 == 0).
using BarycentricFunction = Vec3 (*)(Vec2 p, Vec2 p1, Vec2 p2, Vec2 p3);

// A pixel rectangle, inclusive: columns x0..x1, rows y0..y1; empty when x0 > x1 or y0 > y1.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
  bool operator==(const PixelBox&) const = default;
};

// LAB09.2's signature: the pixels of a width x height image whose centres (x + 0.5, y + 0.5)
// can lie in the triangle a, b, c (window coordinates in pixels, row 0 at the top): every
// pixel whose centre is inside the triangle's bounding rectangle [min, max] (closed), and no
// other, clipped to the image.
using BoundingBoxFunction = PixelBox (*)(Vec2 a, Vec2 b, Vec2 c, int width, int height);

// LAB09.3's signature: is the centre of pixel (px, py) inside the triangle x[i], y[i] (24.8
// fixed point, 256 units per pixel, ordered so that twice its signed area
// (x1 - x0)(y2 - y0) - (x2 - x0)(y1 - y0) is > 0, i.e. clockwise on screen)? With the edge
// functions E_i of the edges from vertex i+1 to vertex i+2 at the centre (256 px + 128,
// 256 py + 128): inside when every E_i > 0, or E_i == 0 on a top or left edge (the top-left
// rule: raster/barycentric.h is_top_left_edge).
using CoversFunction = bool (*)(const int32_t x[3], const int32_t y[3], int px, int py);

struct BarycentricLab {
  BarycentricFunction barycentric = nullptr;  // LAB09.1
  BoundingBoxFunction bounding_box = nullptr; // LAB09.2
  CoversFunction covers = nullptr;            // LAB09.3
};

// The reference functions (raster/barycentric.h and the rasterizer's set-up).
Vec3 reference_barycentric(Vec2 p, Vec2 p1, Vec2 p2, Vec2 p3);
PixelBox reference_bounding_box(Vec2 a, Vec2 b, Vec2 c, int width, int height);
bool reference_covers(const int32_t x[3], const int32_t y[3], int px, int py);

// The lecture's z-buffer loop with the table's functions; see above.
Expected<Frame> render_barycentric_readable(const Scene& scene, const Camera& camera,
                                        const RenderSettings& settings, const BarycentricLab& table);

}  // namespace rlab::lab
