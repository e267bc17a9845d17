// Texture sampling (lecture 8, "Texture Mapping": colour, bump, displacement and normal maps).
//
// Sources: OpenGL 4.6 core specification sec. 8.14 (level of detail lambda = log2 rho,
// rho = the larger screen-space footprint of a pixel in texels, eq. 8.6-8.9 without the
// per-axis max), 8.14.2 (GL_LINEAR_MIPMAP_LINEAR: bilinear in levels floor(lambda) and
// floor(lambda) + 1, blended by frac(lambda)) and 8.14.4 (glGenerateMipmap: each level half
// the previous, floor(size / 2), at least 1); Williams 1983, "Pyramidal parametrics";
// Blinn 1978, "Simulation of wrinkled surfaces" (bump mapping); the glTF 2.0 specification
// sec. 3.9.3 (tangent-space normal textures: +X right, +Y up in the image, +Z out).
//
// Texture coordinates follow glTF: (0, 0) is the top-left corner of the image, u to the
// right, v down; texel (i, j) of a W x H level has its centre at ((i + 0.5) / W, (j + 0.5) / H).
//
// Mip chain (build_mip_chain): level k + 1 texel (i, j) is the mean of level k texels
// (2i, 2j), (2i + 1, 2j), (2i, 2j + 1), (2i + 1, 2j + 1), indices clamped to the level
// (odd sizes drop the last row/column; a 1-texel side repeats its texel), down to 1 x 1.
// Texels are linear RGB, so the box filter averages light, not sRGB codes.
#pragma once

#include <rlab/base/math.h>
#include <rlab/base/settings.h>
#include <rlab/image/image.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rlab {

enum class Wrap { repeat, clamp };

inline int wrap_index(int i, int n, Wrap wrap) {
  if (unsigned(i) < unsigned(n)) return i;  // inside: no division
  if (wrap == Wrap::clamp) return std::clamp(i, 0, n - 1);
  if ((n & (n - 1)) == 0) return i & (n - 1);  // a power of two (two's complement)
  int m = i % n;
  return m < 0 ? m + n : m;
}

// std::floor, without the library call baseline x86-64 (no SSE4.1 round) makes of it:
// truncation corrected for negative x; std::floor itself beyond +-2^30 (and for NaN, inf).
inline float floor_fast(float x) {
  if (!(std::abs(x) < 1073741824.0f)) return std::floor(x);
  const float t = float(int(x));
  return t > x ? t - 1.0f : t;
}

// LAB05.1 the texel whose square contains uv (GL_NEAREST).
inline Vec3 sample_nearest(const ColorImage& t, Vec2 uv, Wrap wrap = Wrap::repeat) {
  int i = int(floor_fast(uv.x * float(t.width)));
  int j = int(floor_fast(uv.y * float(t.height)));
  return t.at(wrap_index(i, t.width, wrap), wrap_index(j, t.height, wrap));
}

// LAB05.2 bilinear interpolation between the four texel centres around uv (GL_LINEAR).
inline Vec3 sample_bilinear(const ColorImage& t, Vec2 uv, Wrap wrap = Wrap::repeat) {
  float x = uv.x * float(t.width) - 0.5f, y = uv.y * float(t.height) - 0.5f;
  float fx = floor_fast(x), fy = floor_fast(y);
  float ax = x - fx, ay = y - fy;
  int x0 = int(fx), y0 = int(fy);
  int i0 = wrap_index(x0, t.width, wrap), j0 = wrap_index(y0, t.height, wrap);
  int i1 = wrap == Wrap::repeat ? (i0 + 1 == t.width ? 0 : i0 + 1) : wrap_index(x0 + 1, t.width, wrap);
  int j1 = wrap == Wrap::repeat ? (j0 + 1 == t.height ? 0 : j0 + 1) : wrap_index(y0 + 1, t.height, wrap);
  Vec3 top = glm::mix(t.at(i0, j0), t.at(i1, j0), ax);
  Vec3 bottom = glm::mix(t.at(i0, j1), t.at(i1, j1), ax);
  return glm::mix(top, bottom, ay);
}

// Levels 1, 2, ... of the box-filtered chain of `level0` (level 0 itself is not copied),
// down to 1 x 1. Empty for a 1 x 1 image.
std::vector<ColorImage> build_mip_chain(const ColorImage& level0);

// LAB05.3 level of detail: lambda = log2(rho), rho = max(|d uv / dx|, |d uv / dy|) measured
// in level-0 texels (du/dx W, dv/dx H). -infinity for a zero footprint (magnification).
inline float mip_lambda(Vec2 duv_dx, Vec2 duv_dy, int width, int height) {
  const Vec2 size{float(width), float(height)};
  const float rho = std::max(glm::length(duv_dx * size), glm::length(duv_dy * size));
  return std::log2(rho);
}

// A texture and its mip chain, as the sampler sees it (no ownership).
struct TextureView {
  const ColorImage* level0 = nullptr;
  const std::vector<ColorImage>* mips = nullptr;  // levels 1..; may be empty
  Wrap wrap = Wrap::repeat;
  int levels() const { return 1 + (mips ? int(mips->size()) : 0); }
  const ColorImage& level(int k) const { return k == 0 ? *level0 : (*mips)[size_t(k - 1)]; }
};

// LAB05.4 trilinear filtering (GL_LINEAR_MIPMAP_LINEAR with GL_LINEAR magnification):
// lambda <= 0 -> bilinear in level 0; otherwise bilinear in levels floor(lambda) and
// floor(lambda) + 1 (clamped to the last level), mixed by frac(lambda).
Vec3 sample_trilinear(const TextureView& t, Vec2 uv, float lambda);

// The filter of settings: nearest and bilinear ignore lambda and the chain (GL_NEAREST,
// GL_LINEAR minification), trilinear uses both.
Vec3 sample_texture(const TextureView& t, Vec2 uv, float lambda, TextureFilter filter);

// sample_texture over n pixels: out[i] = sample_texture(t, {u[i], v[i]}, log2(rho[i]), filter),
// bit for bit (the same operations in the same order; tested), with the mip levels looked up
// once and no call per pixel: the span shader's path. rho (mip_lambda's footprint in level-0
// texels) is read only by trilinear and may be null for the other filters.
void sample_texture_batch(const TextureView& t, const float* u, const float* v, const float* rho,
                          int n, TextureFilter filter, Vec3* out);

// The mip level the filter reads from (for views and tests): 0 for nearest and bilinear,
// clamp(lambda, 0, levels - 1) for trilinear.
float mip_level_used(const TextureView& t, float lambda, TextureFilter filter);

// --- Map types ---------------------------------------------------------------------------
// Surface tangents of a triangle from its positions and uvs: dp/du and dp/dv (world units
// per uv unit), solving [p1 - p0, p2 - p0] = [dp/du, dp/dv] [uv1 - uv0, uv2 - uv0].
// Zero vectors when the uv triangle is degenerate.
struct SurfaceTangents {
  Vec3 dpdu{0.0f}, dpdv{0.0f};
};
SurfaceTangents triangle_tangents(Vec3 p0, Vec3 p1, Vec3 p2, Vec2 uv0, Vec2 uv1, Vec2 uv2);

// LAB05.5 normal map (tangent space, glTF): the texel c in [0,1]^3 encodes
// t = 2 c - 1 in the frame T = dp/du orthonormalised against n, B = n x T oriented toward
// the image's up (-dp/dv), N = n. Returns normalize(t.x T + t.y B + t.z N); n when the
// tangents are degenerate. (0.5, 0.5, 1) gives n itself.
Vec3 apply_normal_map(Vec3 n, const SurfaceTangents& tangents, Vec3 texel);

// LAB05.6 bump map (Blinn 1978): the surface displaced by F(u, v) along n has the normal
// N' = dp/du x dp/dv + F_u (n x dp/dv) - F_v (n x dp/du) (terms in dn dropped), taken on
// n's side. dF = (F_u, F_v), the height's derivatives per uv unit (world units).
Vec3 apply_bump(Vec3 n, const SurfaceTangents& tangents, Vec2 dF);

// Height of a bump texel: the mean of its three channels.
inline float texel_height(Vec3 c) { return (c.x + c.y + c.z) * (1.0f / 3.0f); }

// dF/du, dF/dv of height texture t (times scale) at uv: central differences of bilinear
// samples one texel apart in the mip level the filter reads from (level 0 for nearest and
// bilinear). Exact for a height that is linear across the neighbouring texels.
Vec2 height_gradient(const TextureView& t, Vec2 uv, float lambda, TextureFilter filter, float scale);

}  // namespace rlab
