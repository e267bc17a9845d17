// LAB05 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The same operations in the same order as texture.h's samplers,
// which the fast shading pass uses (glm::mix(a, b, t) = a (1 - t) + b t for every blend), so
// the readable path's picture equals the fast pass's bit for bit.
#include "lab05.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab05 {
namespace {

// LAB05.1 (contracts in student.cpp): texel i covers u in [i / W, (i + 1) / W), so i is
// floor(u W): floor, not int() (which truncates -0.25 to 0, not -1) and not rounding (which
// picks the nearest texel *corner*). Then the wrap mode maps i into 0 .. W - 1.
Vec3 sample_nearest(const ColorImage& texture, Vec2 uv, Wrap wrap) {
  const int i = int(std::floor(uv.x * float(texture.width)));
  const int j = int(std::floor(uv.y * float(texture.height)));
  return texture.at(wrap_index(i, texture.width, wrap), wrap_index(j, texture.height, wrap));
}

// LAB05.2: texel centres sit at (i + 0.5) / W, so in "centre units" x = u W - 0.5 the texel
// left of uv is floor(x) and the weight of the one to its right is x - floor(x).
Vec3 sample_bilinear(const ColorImage& texture, Vec2 uv, Wrap wrap) {
  const float x = uv.x * float(texture.width) - 0.5f, y = uv.y * float(texture.height) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float a = x - fx, b = y - fy;
  const int x0 = int(fx), y0 = int(fy);
  const int i0 = wrap_index(x0, texture.width, wrap), i1 = wrap_index(x0 + 1, texture.width, wrap);
  const int j0 = wrap_index(y0, texture.height, wrap), j1 = wrap_index(y0 + 1, texture.height, wrap);
  const Vec3 top = glm::mix(texture.at(i0, j0), texture.at(i1, j0), a);
  const Vec3 bottom = glm::mix(texture.at(i0, j1), texture.at(i1, j1), a);
  return glm::mix(top, bottom, b);
}

// LAB05.3: both footprint vectors in level-0 texels; the longer one decides (OpenGL's rho),
// and each halving of the level doubles the texel, so the level is log base 2 of it.
float mip_lambda(Vec2 duv_dx, Vec2 duv_dy, int width, int height) {
  const Vec2 size{float(width), float(height)};
  const float rho = std::max(glm::length(duv_dx * size), glm::length(duv_dy * size));
  return std::log2(rho);
}

// LAB05.4: magnification reads level 0; beyond the last level, the last; in between the two
// levels around lambda, blended by its fraction.
Vec3 sample_trilinear(const TextureView& texture, Vec2 uv, float lambda, lab::SampleBilinearFunction bilinear) {
  if (!(lambda > 0.0f)) return bilinear(*texture.level0, uv, texture.wrap);  // also NaN
  const int last = texture.levels() - 1;
  if (lambda >= float(last)) return bilinear(texture.level(last), uv, texture.wrap);
  const int d = int(std::floor(lambda));
  const float f = lambda - float(d);
  const Vec3 fine = bilinear(texture.level(d), uv, texture.wrap);
  const Vec3 coarse = bilinear(texture.level(d + 1), uv, texture.wrap);
  return glm::mix(fine, coarse, f);
}

Table make() { return Table{sample_nearest, sample_bilinear, mip_lambda, sample_trilinear}; }

}  // namespace
}  // namespace rlab::labs::lab05

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab05::Table, "reference", "", rlab::labs::lab05::make);
