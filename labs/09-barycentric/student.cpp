// LAB09 bounding boxes and barycentric coordinates: write barycentric(), bounding_box() and
// covers() below. README.md explains the task, how to see your picture in the app and how to
// grade it.
#include "lab09.h"

#include <rlab/raster/barycentric.h>

namespace rlab::labs::lab09 {
namespace {

// LAB09.1 barycentric: the weights (of p1, of p2, of p3) of the point p in the triangle
// (p1, p2, p3), by the lecture's dot-product formula (slide "Barycentric Coordinates
// Continued"):
//   d_ij = e_i . e_j,  s = 1 / (d11 d22 - d12 d12),
//   alpha1 = s (d22 d31 - d12 d32),  alpha2 = s (d11 d32 - d12 d31),  alpha3 = 1 - alpha1 - alpha2.
// Beware: the slide's labels (e1 = p3 - p, e2 = p2 - p, e3 = p1 - p) do not fit that formula.
// It needs e1 = p2 - p1, e2 = p3 - p1, e3 = p - p1 (LaValle's book), and then alpha1 is the
// weight of p2, alpha2 that of p3 and alpha3 that of p1 (README.md, "The slide's labels").
// A degenerate triangle (d11 d22 - d12 d12 == 0) returns (-1, -1, -1): never inside.
Vec3 barycentric(Vec2 p, Vec2 p1, Vec2 p2, Vec2 p3) {
  // TODO(LAB09.1): the dot-product formula.
  (void)p;
  (void)p1;
  (void)p2;
  (void)p3;
  return Vec3(-1.0f);  // never inside: the skeleton draws only the background
}

// LAB09.2 bounding_box: the pixels of a width x height image whose centres (x + 0.5, y + 0.5)
// lie in the triangle's bounding rectangle [min, max] (closed, window coordinates in pixels,
// row 0 at the top), clipped to the image: columns x0..x1, rows y0..y1, inclusive. A triangle
// whose rectangle holds no pixel centre gets an empty box (x0 > x1 or y0 > y1).
lab::PixelBox bounding_box(Vec2 a, Vec2 b, Vec2 c, int width, int height) {
  // TODO(LAB09.2): the pixel centres in [min, max].
  (void)a;
  (void)b;
  (void)c;
  (void)width;
  (void)height;
  return lab::PixelBox{};  // empty
}

// LAB09.3 covers: is the centre of pixel (px, py) inside the triangle with vertices
// (x[i], y[i]) in 24.8 fixed point (256 units per pixel; the centre is (256 px + 128,
// 256 py + 128))? The vertices are ordered so that twice the area
// (x1 - x0)(y2 - y0) - (x2 - x0)(y1 - y0) is > 0 (clockwise on screen, y pointing down).
//   - E_i, the edge function of the edge from vertex i+1 to vertex i+2 (indices mod 3) at the
//     centre: edge_function(ax, ay, bx, by, cx, cy) in raster/barycentric.h, exact in int64;
//   - inside when every E_i > 0, or E_i == 0 and that edge is a top or a left edge
//     (is_top_left_edge in raster/barycentric.h): the top-left rule, so a pixel centre on an
//     edge shared by two triangles belongs to exactly one of them.
bool covers(const int32_t x[3], const int32_t y[3], int px, int py) {
  // TODO(LAB09.3): three edge functions and the top-left rule.
  (void)x;
  (void)y;
  (void)px;
  (void)py;
  return false;
}

Table make() { return Table{barycentric, bounding_box, covers}; }

}  // namespace
}  // namespace rlab::labs::lab09

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab09::Table, "student", "", rlab::labs::lab09::make);
