// Polygon clipping in homogeneous clip space (Sutherland and Hodgman 1974, "Reentrant
// polygon clipping"; Blinn and Newell 1978, "Clipping using homogeneous coordinates").
#pragma once

#include <rlab/base/math.h>

namespace rlab::raster {

struct ClipVertex {
  Vec4 clip;  // clip-space position
  Vec3 bary;  // barycentrics in the original triangle
};

// A triangle clipped by at most 5 planes has at most 3 + 5 vertices.
inline constexpr int kMaxClipVertices = 9;

// Keeps the part of the convex polygon in[0..n) where dot(plane, clip) + offset >= 0;
// returns the new vertex count (0 when nothing is left). out must hold kMaxClipVertices.
int clip_polygon(const ClipVertex* in, int n, Vec4 plane, float offset, ClipVertex* out);

}  // namespace rlab::raster
