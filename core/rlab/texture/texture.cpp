// Mip chains, trilinear filtering, normal and bump maps (sources and contracts in texture.h).
#include <rlab/texture/texture.h>

namespace rlab {

std::vector<ColorImage> build_mip_chain(const ColorImage& level0) {
  std::vector<ColorImage> chain;
  const ColorImage* prev = &level0;
  while (prev->width > 1 || prev->height > 1) {
    const int w = std::max(1, prev->width / 2), h = std::max(1, prev->height / 2);
    ColorImage next(w, h);
    const int pw = prev->width, ph = prev->height;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const int x0 = std::min(2 * i, pw - 1), x1 = std::min(2 * i + 1, pw - 1);
        const int y0 = std::min(2 * j, ph - 1), y1 = std::min(2 * j + 1, ph - 1);
        next.at(i, j) = 0.25f * (prev->at(x0, y0) + prev->at(x1, y0) + prev->at(x0, y1) + prev->at(x1, y1));
      }
    chain.push_back(std::move(next));
    prev = &chain.back();
  }
  return chain;
}

Vec3 sample_trilinear(const TextureView& t, Vec2 uv, float lambda) {
  // Magnification (or a zero / non-finite-small footprint): the full-size image.
  if (!(lambda > 0.0f)) return sample_bilinear(*t.level0, uv, t.wrap);
  const int last = t.levels() - 1;
  if (lambda >= float(last)) return sample_bilinear(t.level(last), uv, t.wrap);  // also +inf
  const int d = int(floor_fast(lambda));
  const float f = lambda - float(d);
  const Vec3 a = sample_bilinear(t.level(d), uv, t.wrap);
  const Vec3 b = sample_bilinear(t.level(d + 1), uv, t.wrap);
  return glm::mix(a, b, f);
}

Vec3 sample_texture(const TextureView& t, Vec2 uv, float lambda, TextureFilter filter) {
  switch (filter) {
    case TextureFilter::nearest: return sample_nearest(*t.level0, uv, t.wrap);
    case TextureFilter::bilinear: return sample_bilinear(*t.level0, uv, t.wrap);
    case TextureFilter::trilinear: break;
  }
  return sample_trilinear(t, uv, lambda);
}

namespace {

// One mip level as the batch sampler reads it.
struct Level {
  const Vec3* texels;
  int width, height;
  float fw, fh;  // float(width), float(height)
};

// sample_bilinear with the wrap mode fixed: the same indices and the same arithmetic. Pow2:
// W is repeat and every level's sides are powers of two.
template <Wrap W, bool Pow2>
inline Vec3 bilinear(const Level& t, float u, float v) {
  const float x = u * t.fw - 0.5f, y = v * t.fh - 0.5f;
  const float fx = floor_fast(x), fy = floor_fast(y);
  const float ax = x - fx, ay = y - fy;
  const int x0 = int(fx), y0 = int(fy);
  int i0, i1, j0, j1;
  if (Pow2) {  // repeat on a power-of-two level: wrap_index's mask, without its branches
    i0 = x0 & (t.width - 1), i1 = (x0 + 1) & (t.width - 1);
    j0 = y0 & (t.height - 1), j1 = (y0 + 1) & (t.height - 1);
  } else {
    i0 = wrap_index(x0, t.width, W), j0 = wrap_index(y0, t.height, W);
    i1 = W == Wrap::repeat ? (i0 + 1 == t.width ? 0 : i0 + 1) : wrap_index(x0 + 1, t.width, W);
    j1 = W == Wrap::repeat ? (j0 + 1 == t.height ? 0 : j0 + 1) : wrap_index(y0 + 1, t.height, W);
  }
  const Vec3* row0 = t.texels + size_t(j0) * size_t(t.width);
  const Vec3* row1 = t.texels + size_t(j1) * size_t(t.width);
  const Vec3 top = glm::mix(row0[i0], row0[i1], ax);
  const Vec3 bottom = glm::mix(row1[i0], row1[i1], ax);
  return glm::mix(top, bottom, ay);
}

// sample_trilinear(t, uv, log2(rho)) over a batch, levels from a table.
template <Wrap W, bool Pow2>
void trilinear_batch(const Level* levels, int last, const float* u, const float* v,
                     const float* rho, int n, Vec3* out) {
  for (int i = 0; i < n; ++i) {
    const float lambda = std::log2(rho[i]);
    if (!(lambda > 0.0f)) {
      out[i] = bilinear<W, Pow2>(levels[0], u[i], v[i]);
    } else if (lambda >= float(last)) {
      out[i] = bilinear<W, Pow2>(levels[last], u[i], v[i]);
    } else {
      const int d = int(floor_fast(lambda));
      const float f = lambda - float(d);
      out[i] = glm::mix(bilinear<W, Pow2>(levels[d], u[i], v[i]), bilinear<W, Pow2>(levels[d + 1], u[i], v[i]), f);
    }
  }
}

}  // namespace

void sample_texture_batch(const TextureView& t, const float* u, const float* v, const float* rho,
                          int n, TextureFilter filter, Vec3* out) {
  if (filter != TextureFilter::trilinear) {
    for (int i = 0; i < n; ++i) out[i] = sample_texture(t, {u[i], v[i]}, 0.0f, filter);
    return;
  }
  // A chain of 32 levels would need a 2^31-texel side: more than an int indexes.
  constexpr int kMaxLevels = 32;
  Level levels[kMaxLevels];
  const int count = std::min(t.levels(), kMaxLevels);
  for (int k = 0; k < count; ++k) {
    const ColorImage& img = t.level(k);
    levels[k] = {img.pixels.data(), img.width, img.height, float(img.width), float(img.height)};
  }
  auto pow2 = [](int side) { return (side & (side - 1)) == 0; };
  const bool all_pow2 = pow2(t.level0->width) && pow2(t.level0->height);  // then every level
  if (t.wrap == Wrap::clamp)
    trilinear_batch<Wrap::clamp, false>(levels, count - 1, u, v, rho, n, out);
  else if (all_pow2)
    trilinear_batch<Wrap::repeat, true>(levels, count - 1, u, v, rho, n, out);
  else
    trilinear_batch<Wrap::repeat, false>(levels, count - 1, u, v, rho, n, out);
}

float mip_level_used(const TextureView& t, float lambda, TextureFilter filter) {
  if (filter != TextureFilter::trilinear || !(lambda > 0.0f)) return 0.0f;
  return std::min(lambda, float(t.levels() - 1));
}

SurfaceTangents triangle_tangents(Vec3 p0, Vec3 p1, Vec3 p2, Vec2 uv0, Vec2 uv1, Vec2 uv2) {
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  const Vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
  const float det = d1.x * d2.y - d2.x * d1.y;
  if (!(std::abs(det) > 1e-20f)) return {};
  const float r = 1.0f / det;
  return {(e1 * d2.y - e2 * d1.y) * r, (e2 * d1.x - e1 * d2.x) * r};
}

Vec3 apply_normal_map(Vec3 n, const SurfaceTangents& tangents, Vec3 texel) {
  Vec3 t = tangents.dpdu - n * glm::dot(n, tangents.dpdu);
  const float tl = glm::length(t);
  if (!(tl > 1e-20f)) return n;
  t /= tl;
  Vec3 b = glm::cross(n, t);
  if (glm::dot(b, tangents.dpdv) > 0.0f) b = -b;  // B points up the image: -dp/dv
  const Vec3 c = 2.0f * texel - 1.0f;
  const Vec3 m = c.x * t + c.y * b + c.z * n;
  const float ml = glm::length(m);
  return ml > 0.0f ? m / ml : n;
}

Vec3 apply_bump(Vec3 n, const SurfaceTangents& tangents, Vec2 dF) {
  const Vec3 cross_uv = glm::cross(tangents.dpdu, tangents.dpdv);
  const float area = glm::length(cross_uv);
  if (!(area > 1e-20f)) return n;
  // N' = |N| n + sigma (F_u n x dp/dv - F_v n x dp/du), sigma = the orientation of dp/du x
  // dp/dv against n (mirrored uv mappings flip it).
  const float sigma = glm::dot(cross_uv, n) >= 0.0f ? 1.0f : -1.0f;
  const Vec3 m = area * n + sigma * (dF.x * glm::cross(n, tangents.dpdv) - dF.y * glm::cross(n, tangents.dpdu));
  const float ml = glm::length(m);
  return ml > 0.0f ? m / ml : n;
}

Vec2 height_gradient(const TextureView& t, Vec2 uv, float lambda, TextureFilter filter, float scale) {
  const int k = int(std::floor(mip_level_used(t, lambda, filter)));
  const ColorImage& img = t.level(k);
  const float du = 1.0f / float(img.width), dv = 1.0f / float(img.height);
  const float hu1 = texel_height(sample_bilinear(img, uv + Vec2(du, 0.0f), t.wrap));
  const float hu0 = texel_height(sample_bilinear(img, uv - Vec2(du, 0.0f), t.wrap));
  const float hv1 = texel_height(sample_bilinear(img, uv + Vec2(0.0f, dv), t.wrap));
  const float hv0 = texel_height(sample_bilinear(img, uv - Vec2(0.0f, dv), t.wrap));
  return scale * Vec2((hu1 - hu0) / (2.0f * du), (hv1 - hv0) / (2.0f * dv));
}

}  // namespace rlab
