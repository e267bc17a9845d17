// Texture sampling. Texture coordinates follow glTF: (0, 0) is the top-left corner of the
// image, u to the right, v down; texel (i, j) has its centre at ((i + 0.5) / W, (j + 0.5) / H).
#pragma once

#include "image.h"
#include "math.h"

#include <algorithm>
#include <cmath>

namespace rlab {

enum class Wrap { repeat, clamp };

inline int wrap_index(int i, int n, Wrap wrap) {
  if (wrap == Wrap::clamp) return std::clamp(i, 0, n - 1);
  int m = i % n;
  return m < 0 ? m + n : m;
}

inline Vec3 sample_nearest(const ColorImage& t, Vec2 uv, Wrap wrap = Wrap::repeat) {
  int i = int(std::floor(uv.x * float(t.width)));
  int j = int(std::floor(uv.y * float(t.height)));
  return t.at(wrap_index(i, t.width, wrap), wrap_index(j, t.height, wrap));
}

inline Vec3 sample_bilinear(const ColorImage& t, Vec2 uv, Wrap wrap = Wrap::repeat) {
  float x = uv.x * float(t.width) - 0.5f, y = uv.y * float(t.height) - 0.5f;
  float fx = std::floor(x), fy = std::floor(y);
  float ax = x - fx, ay = y - fy;
  int x0 = int(fx), y0 = int(fy);
  int i0 = wrap_index(x0, t.width, wrap), i1 = wrap_index(x0 + 1, t.width, wrap);
  int j0 = wrap_index(y0, t.height, wrap), j1 = wrap_index(y0 + 1, t.height, wrap);
  Vec3 top = glm::mix(t.at(i0, j0), t.at(i1, j0), ax);
  Vec3 bottom = glm::mix(t.at(i0, j1), t.at(i1, j1), ax);
  return glm::mix(top, bottom, ay);
}

}  // namespace rlab
