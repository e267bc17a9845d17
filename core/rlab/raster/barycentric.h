// Inside tests and barycentric coordinates for the rasterizer (LaValle, Virtual Reality,
// sec. 7.2 "Barycentric coordinates"; Pineda 1988, "A parallel algorithm for polygon
// rasterization", for edge functions).
#pragma once

#include <rlab/base/math.h>

#include <cstdint>

namespace rlab {

// LAB09.1 barycentric coordinates of p in the triangle (p1, p2, p3) by the lecture's dot-
// product formula. Returns (alpha for p1, alpha for p2, alpha for p3), summing to 1.
// With e1 = p2 - p1, e2 = p3 - p1, e3 = p - p1 and d_ij = e_i . e_j:
//   s = 1 / (d11 d22 - d12^2),  beta2 = s (d22 d31 - d12 d32),  beta3 = s (d11 d32 - d12 d31),
//   beta1 = 1 - beta2 - beta3.
// (The slide writes e1 = p3 - p, e2 = p2 - p, e3 = p1 - p, and names the results alpha1,
// alpha2, alpha3 = 1 - alpha1 - alpha2; with the book's labels above the slide's alpha1
// and alpha2 are the weights of p2 and p3.) In float the formula cancels badly on needle
// triangles: d11 d22 - d12^2 is a difference of two nearly equal products.
// Degenerate triangles (d11 d22 == d12^2) return (-1, -1, -1): never inside.
inline Vec3 barycentric_lecture(Vec2 p, Vec2 p1, Vec2 p2, Vec2 p3) {
  Vec2 e1 = p2 - p1, e2 = p3 - p1, e3 = p - p1;
  float d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
  float d31 = glm::dot(e3, e1), d32 = glm::dot(e3, e2);
  float denom = d11 * d22 - d12 * d12;
  if (denom == 0.0f) return Vec3(-1.0f);
  float s = 1.0f / denom;
  float beta2 = s * (d22 * d31 - d12 * d32);
  float beta3 = s * (d11 * d32 - d12 * d31);
  return {1.0f - beta2 - beta3, beta2, beta3};
}

// LAB09.3 the 2D edge function of the directed edge a -> b at p: twice the signed area of
// (a, b, p). In window coordinates (y down) it is positive when p is to the right of
// a -> b as seen on screen, i.e. inside a triangle whose vertices run clockwise on screen.
inline int64_t edge_function(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t px,
                             int64_t py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}
inline float edge_function(Vec2 a, Vec2 b, Vec2 p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// LAB09.3 top-left fill rule for the edge a -> b of a triangle with positive area (as
// above): a top edge is horizontal with the triangle below it (dy == 0, dx > 0), a left
// edge goes up the screen (dy < 0). Pixels exactly on such an edge are inside.
inline bool is_top_left_edge(int64_t ax, int64_t ay, int64_t bx, int64_t by) {
  int64_t dx = bx - ax, dy = by - ay;
  return (dy == 0 && dx > 0) || dy < 0;
}

}  // namespace rlab
