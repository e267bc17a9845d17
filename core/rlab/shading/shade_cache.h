// Internal to the shading pass (shade_pass.cpp, shade_span.cpp): what every pixel of one
// triangle shares, resolved once per run of pixels that see it.
#pragma once

#include <rlab/shading/shade_pass.h>
#include <rlab/texture/texture.h>

namespace rlab {

struct MaterialParams {
  Vec3 d, s;
  float x;
  TextureView color, normal, bump;  // level0 == nullptr: none
  float bump_scale;
};

struct ShadeContext::TriangleCache {
  uint32_t id = kBackgroundId;
  glm::uvec3 tri;
  Vec3 p0, p1, p2;
  Vec3 ng;    // unit geometric normal
  bool back;  // seen from behind: the shading normal is negated
  Vec2 uv0, uv1, uv2;
  MaterialParams m;
  bool textured;  // any of m.color, m.normal, m.bump
  SurfaceTangents tangents;  // for normal and bump maps
  // The texture footprint (PixelFootprint) on this triangle's plane, n = (p1 - p0) x (p2 - p0):
  // the point p = eye + w d0 (dot(d0, forward) = 1) moves to where the ray eye + t (d0 + step)
  // meets the plane, by dq = w (dot(n, d0) step - dot(n, step) d0) / dot(n, d0 + step)
  // (no large coordinates cancel, for uv of 100 and more on long floors), whose
  // barycentric change is b1 = dq . g1, b2 = dq . g2 with g1 = (e2 x n) / |n|^2,
  // g2 = (n x e1) / |n|^2. Per step k (0: right, 1: down): ns = n . step, sg1 = step . g1,
  // sg2 = step . g2.
  Vec3 n, g1, g2;
  float ns[2], sg1[2], sg2[2];
};

}  // namespace rlab
