// LAB05 texture mapping: write the four functions below. README.md explains the task, how to
// see your picture in the app and how to grade it.
//
// A texture is a ColorImage: texture.width x texture.height texels of linear RGB (Vec3),
// texture.at(i, j) the texel in column i, row j (row 0 at the top). Texture coordinates uv
// run from (0, 0) at the image's top-left corner to (1, 1) at its bottom-right corner, u to
// the right, v down; texel (i, j) is the square [i / W, (i + 1) / W) x [j / H, (j + 1) / H),
// with its centre at ((i + 0.5) / W, (j + 0.5) / H). Outside [0, 1) the wrap mode decides:
// wrap_index(i, n, wrap) (core/rlab/texture/texture.h) maps any integer index i, negative
// ones too, into 0 .. n - 1: Wrap::repeat modulo n, Wrap::clamp to the border texel.
//
// Vec2 and Vec3 are glm vectors: +, -, * (per component, and by a float), glm::length,
// glm::mix(a, b, t) = a (1 - t) + b t. std::floor, std::log2 are in <cmath>.
#include "lab05.h"

#include <cmath>

namespace rlab::labs::lab05 {
namespace {

// LAB05.1 sample_nearest (GL_NEAREST): the texel whose square contains uv:
// i = floor(u W), j = floor(v H), each passed through wrap_index. Use std::floor: int(x)
// truncates toward zero, so u = -0.1 would read texel 0 instead of texel -1 (the last one,
// with repeat); rounding picks the wrong texel on half of each square.
Vec3 sample_nearest(const ColorImage& texture, Vec2 uv, Wrap wrap) {
  // TODO(LAB05.1)
  (void)texture;
  (void)uv;
  (void)wrap;
  return Vec3(0.0f);  // black: the skeleton's texture multiplies every surface's colour by 0
}

// LAB05.2 sample_bilinear (GL_LINEAR): blend the four texel centres around uv. In units where
// the texel centres are the integers, x = u W - 0.5 and y = v H - 0.5 (the half texel!);
// i0 = floor(x), j0 = floor(y), i1 = i0 + 1, j1 = j0 + 1 (each wrapped with wrap_index), and
// the weights a = x - floor(x), b = y - floor(y):
//   top = mix(T(i0, j0), T(i1, j0), a),  bottom = mix(T(i0, j1), T(i1, j1), a),
//   result = mix(top, bottom, b).
// At a texel centre the result is that texel; halfway between two centres their mean.
Vec3 sample_bilinear(const ColorImage& texture, Vec2 uv, Wrap wrap) {
  // TODO(LAB05.2)
  (void)texture;
  (void)uv;
  (void)wrap;
  return Vec3(0.0f);
}

// LAB05.3 mip_lambda: the mip level of detail lambda = log2(rho). duv_dx and duv_dy are how
// much uv changes from this pixel to the next pixel right and down; times (W, H) they are the
// pixel's footprint in texels of level 0. rho = the LONGER of the two vectors' lengths
// (glm::length): max(|duv_dx (W, H)|, |duv_dy (W, H)|). rho = 2 texels per pixel gives
// lambda = 1 (level 1 has texels twice as big); a zero footprint gives log2(0) = -infinity.
float mip_lambda(Vec2 duv_dx, Vec2 duv_dy, int width, int height) {
  // TODO(LAB05.3)
  (void)duv_dx;
  (void)duv_dy;
  (void)width;
  (void)height;
  return 0.0f;
}

// LAB05.4 sample_trilinear (GL_LINEAR_MIPMAP_LINEAR): texture.level(k) is mip level k
// (level 0 full size, each next one half as wide and high, down to 1 x 1), texture.levels()
// how many there are, texture.wrap the wrap mode. Sample with `bilinear(level, uv, wrap)`:
//   lambda <= 0 (magnification) or NaN: bilinear in level 0;
//   lambda >= levels() - 1: bilinear in the last level;
//   otherwise d = floor(lambda), f = lambda - d: mix(bilinear in level d, bilinear in level d + 1, f).
// Blend the two levels: picking one gives visible seams where the level changes.
Vec3 sample_trilinear(const TextureView& texture, Vec2 uv, float lambda, lab::SampleBilinearFunction bilinear) {
  // TODO(LAB05.4)
  (void)texture;
  (void)uv;
  (void)lambda;
  (void)bilinear;
  return Vec3(0.0f);
}

Table make() { return Table{sample_nearest, sample_bilinear, mip_lambda, sample_trilinear}; }

}  // namespace
}  // namespace rlab::labs::lab05

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab05::Table, "student", "", rlab::labs::lab05::make);
