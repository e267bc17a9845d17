// Equirectangular mapping and sampling: the readable version. photosphere.cpp has the fast
// lookup used per pixel, tested against this one.
#include <rlab/panorama/equirect.h>

#include <rlab/texture/texture.h>

#include <algorithm>
#include <cmath>

namespace rlab::pano {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Vec2 direction_to_equirect(Vec3 d) {
  const double x = d.x, y = d.y, z = d.z;
  const double length = std::sqrt(x * x + y * y + z * z);
  double u = 0.5 + std::atan2(x, -z) / (2.0 * kPi);
  if (u >= 1.0) u -= 1.0;  // atan2 = pi exactly (d along +Z with x = +0): the seam is u = 0
  const double v = std::acos(std::clamp(y / length, -1.0, 1.0)) / kPi;
  // Within about 3e-8 of 1, u rounds to 1.0f: that is the seam too.
  const float uf = float(u) < 1.0f ? float(u) : 0.0f;
  return {uf, float(v)};
}

Vec3 equirect_to_direction(Vec2 uv) {
  const double phi = 2.0 * kPi * (double(uv.x) - 0.5);
  const double theta = kPi * std::clamp(double(uv.y), 0.0, 1.0);
  const double s = std::sin(theta);
  return {float(s * std::sin(phi)), float(std::cos(theta)), float(-s * std::cos(phi))};
}

float Panorama::texel_angle() const { return height() > 0 ? float(kPi / height()) : 0.0f; }

Expected<Panorama> make_panorama(ColorImage level0, const std::string& name) {
  if (level0.width != 2 * level0.height || level0.height < 1)
    return make_error(name + ": an equirectangular panorama is 2:1 (width = 2 height), this image is " +
                      std::to_string(level0.width) + "x" + std::to_string(level0.height));
  Panorama pano;
  std::vector<ColorImage> mips = build_mip_chain(level0);
  pano.levels.reserve(mips.size() + 1);
  pano.levels.push_back(std::move(level0));
  for (ColorImage& level : mips) pano.levels.push_back(std::move(level));
  for (const ColorImage& level : pano.levels) {
    std::vector<float>& rgba = pano.packed.emplace_back(level.pixels.size() * 4, 0.0f);
    for (size_t i = 0; i < level.pixels.size(); ++i) {
      rgba[4 * i] = level.pixels[i].x;
      rgba[4 * i + 1] = level.pixels[i].y;
      rgba[4 * i + 2] = level.pixels[i].z;
    }
  }
  return pano;
}

TexelIndex texel_containing(Vec2 uv, int width, int height) {
  return {wrap_index(int(std::floor(uv.x * float(width))), width, Wrap::repeat),
          wrap_index(int(std::floor(uv.y * float(height))), height, Wrap::clamp)};
}

Vec3 sample_equirect_bilinear(const ColorImage& level, Vec2 uv) {
  // Texel centres at (i + 0.5) / W: the texel left of uv is floor(u W - 0.5).
  const float x = uv.x * float(level.width) - 0.5f, y = uv.y * float(level.height) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  const int i0 = wrap_index(int(x0), level.width, Wrap::repeat), i1 = wrap_index(int(x0) + 1, level.width, Wrap::repeat);
  const int j0 = wrap_index(int(y0), level.height, Wrap::clamp), j1 = wrap_index(int(y0) + 1, level.height, Wrap::clamp);
  const Vec3 top = level.at(i0, j0) * (1.0f - fx) + level.at(i1, j0) * fx;
  const Vec3 bottom = level.at(i0, j1) * (1.0f - fx) + level.at(i1, j1) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

Vec3 sample_equirect(const Panorama& pano, Vec2 uv, float lambda) {
  const int last = int(pano.levels.size()) - 1;
  if (!(lambda > 0.0f)) return sample_equirect_bilinear(pano.levels[0], uv);  // NaN too
  if (lambda >= float(last)) return sample_equirect_bilinear(pano.levels[size_t(last)], uv);
  const int k = int(lambda);
  const float f = lambda - float(k);
  const Vec3 a = sample_equirect_bilinear(pano.levels[size_t(k)], uv);
  const Vec3 b = sample_equirect_bilinear(pano.levels[size_t(k) + 1], uv);
  return a * (1.0f - f) + b * f;
}

Vec3 sample_direction(const Panorama& pano, Vec3 d, float pixel_angle) {
  const float lambda = std::log2(pixel_angle / pano.texel_angle());
  return sample_equirect(pano, direction_to_equirect(d), lambda);
}

}  // namespace rlab::pano
