#include <rlab/panorama/photosphere.h>

#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>
#include <rlab/texture/texture.h>

#include <algorithm>
#include <cmath>

namespace rlab::pano {

ViewRays view_rays(const Camera& camera, int width, int height) {
  ViewRays r;
  r.forward = camera_forward(camera);
  r.right = camera_right(camera);
  r.up = camera_up(camera);
  r.tan_half = std::tan(glm::radians(camera.fov_y_degrees) * 0.5f);
  r.aspect = float(width) / float(height);
  r.step = 2.0f * r.tan_half / float(height);
  r.width = width;
  r.height = height;
  return r;
}

PixelRay pixel_ray(const ViewRays& r, int x, int y) {
  const float a = (2.0f * (float(x) + 0.5f) / float(r.width) - 1.0f) * r.tan_half * r.aspect;
  const float b = (1.0f - 2.0f * (float(y) + 0.5f) / float(r.height)) * r.tan_half;
  return {r.forward + a * r.right + b * r.up, r.step / std::sqrt(1.0f + a * a + b * b)};
}

namespace {

Status check(const Panorama& pano, const Camera& camera, const RenderSettings& settings) {
  if (pano.levels.empty()) return make_error("the panorama is empty");
  if (Status s = validate(camera); !s.ok()) return s;
  return validate(settings);
}

Frame empty_frame(const RenderSettings& settings) {
  Frame frame;
  frame.width = settings.width;
  frame.height = settings.height;
  frame.depth_clear = depth_is_reversed(settings.depth) ? 0.0f : 1.0f;
  frame.depth = DepthImage(settings.width, settings.height, frame.depth_clear);
  frame.ids = IdImage(settings.width, settings.height, kBackgroundId);
  frame.bary = Image<Vec2>(settings.width, settings.height, Vec2(0.0f));
  frame.color = ColorImage::uninitialized(settings.width, settings.height);
  return frame;
}

constexpr float kPi = 3.14159265358979f;

// atan(t) for |t| <= 1: an odd polynomial of degree 11 (the coefficients common in shader
// code); max error 1.7e-6 rad on [0, 1], checked in tests/test_panorama.cpp.
inline float atan_unit(float t) {
  const float t2 = t * t;
  return t * (0.99997726f + t2 * (-0.33262347f + t2 * (0.19354346f + t2 * (-0.11643287f + t2 * (0.05265332f + t2 * -0.01172120f)))));
}

inline float atan2_fast(float y, float x) {
  const float ay = std::abs(y), ax = std::abs(x);
  const bool swap = ay > ax;
  const float denominator = swap ? ay : ax;
  if (denominator == 0.0f) return 0.0f;
  float r = atan_unit((swap ? ax : ay) / denominator);
  if (swap) r = 0.5f * kPi - r;
  if (x < 0.0f) r = kPi - r;
  return y < 0.0f ? -r : r;
}

// acos(c) = atan2(sqrt(1 - c^2), c), through the same polynomial.
inline float acos_fast(float c) {
  c = std::clamp(c, -1.0f, 1.0f);
  return atan2_fast(std::sqrt(std::max(0.0f, (1.0f - c) * (1.0f + c))), c);
}

// sample_equirect_bilinear for u in [0, 1) and v in [0, 1] (what the fast lookup gives):
// the column left of the first centre is -1 (the last), right of the last is W (the first).
inline Vec3 bilinear_unit(const ColorImage& level, float u, float v) {
  const int w = level.width, h = level.height;
  const float x = u * float(w) - 0.5f, y = v * float(h) - 0.5f;
  const float fx = floor_fast(x), fy = floor_fast(y);
  const float ax = x - fx, ay = y - fy;
  int i0 = int(fx), i1 = i0 + 1;
  if (i0 < 0) i0 += w;
  if (i1 >= w) i1 -= w;
  const int j0 = std::clamp(int(fy), 0, h - 1), j1 = std::clamp(int(fy) + 1, 0, h - 1);
  const Vec3* row0 = &level.pixels[size_t(j0) * size_t(w)];
  const Vec3* row1 = &level.pixels[size_t(j1) * size_t(w)];
  const Vec3 top = row0[i0] * (1.0f - ax) + row0[i1] * ax;
  const Vec3 bottom = row1[i0] * (1.0f - ax) + row1[i1] * ax;
  return top * (1.0f - ay) + bottom * ay;
}

uint32_t nearest_id(const Panorama& pano, Vec2 uv) {
  const TexelIndex t = texel_containing(uv, pano.ids.width, pano.ids.height);
  return pano.ids.at(t.i, t.j);
}

}  // namespace

Expected<Frame> render_photosphere_readable(const Panorama& pano, const Camera& camera, const RenderSettings& settings) {
  if (Status s = check(pano, camera, settings); !s.ok()) return make_error(s.error());
  const auto t0 = Clock::now();
  Frame frame = empty_frame(settings);
  const ViewRays rays = view_rays(camera, settings.width, settings.height);
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      const PixelRay ray = pixel_ray(rays, x, y);
      frame.color.at(x, y) = sample_direction(pano, ray.direction, ray.angle);
      if (!pano.ids.empty()) frame.ids.at(x, y) = nearest_id(pano, direction_to_equirect(ray.direction));
    }
  frame.times.total_ms = frame.times.shade_ms = ms_since(t0);
  frame.extra["resample_ms"] = frame.times.total_ms;
  return frame;
}

Expected<Frame> render_photosphere(const Panorama& pano, const Camera& camera, const RenderSettings& settings) {
  if (Status s = check(pano, camera, settings); !s.ok()) return make_error(s.error());
  const auto t0 = Clock::now();
  Frame frame = empty_frame(settings);
  const ViewRays rays = view_rays(camera, settings.width, settings.height);
  const float inv_texel = 1.0f / pano.texel_angle();
  const int threads = thread_count(settings.threads);
  const bool has_ids = !pano.ids.empty();
  // The footprint is largest at the centre (s / sqrt(1 + a^2 + b^2)): when even that pixel
  // magnifies (lambda <= 0), every pixel reads level 0 bilinearly, as sample_equirect would.
  const bool magnified = !(std::log2(rays.step * inv_texel) > 0.0f);
  const ColorImage& level0 = pano.levels[0];
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      const PixelRay ray = pixel_ray(rays, x, y);
      const Vec3 d = ray.direction;
      float u = 0.5f + atan2_fast(d.x, -d.z) * (0.5f / kPi);
      if (u >= 1.0f) u -= 1.0f;
      const float v = acos_fast(d.y / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z)) * (1.0f / kPi);
      frame.color.at(x, y) = magnified ? bilinear_unit(level0, u, v)
                                       : sample_equirect(pano, Vec2(u, v), std::log2(ray.angle * inv_texel));
      if (has_ids) frame.ids.at(x, y) = nearest_id(pano, Vec2(u, v));
    }
  frame.times.total_ms = frame.times.shade_ms = ms_since(t0);
  frame.extra["resample_ms"] = frame.times.total_ms;
  return frame;
}

}  // namespace rlab::pano
