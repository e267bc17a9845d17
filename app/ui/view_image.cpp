#include "view_image.h"

#include <rlab/image/srgb8.h>

#include <algorithm>
#include <cmath>

namespace rlab::ui {

namespace {

uint8_t to_code(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Polynomial fits of the matplotlib colour maps (display values, not linear):
// turbo: Anton Mikhailov, "Turbo, An Improved Rainbow Colormap" (Google AI blog, 2019),
// polynomial approximation; viridis: Matt Zucker's degree-6 fit (shadertoy WlfXRN).
Vec3 turbo(float x) {
  const Vec4 kr{0.13572138f, 4.61539260f, -42.66032258f, 132.13108234f};
  const Vec4 kg{0.09140261f, 2.19418839f, 4.84296658f, -14.18503333f};
  const Vec4 kb{0.10667330f, 12.64194608f, -60.58204836f, 110.36276771f};
  const Vec2 kr2{-152.94239396f, 59.28637943f};
  const Vec2 kg2{4.27729857f, 2.82956604f};
  const Vec2 kb2{-89.90310912f, 27.34824973f};
  Vec4 v4{1.0f, x, x * x, x * x * x};
  Vec2 v2 = Vec2(v4.z, v4.w) * v4.z;
  return glm::clamp(Vec3(glm::dot(v4, kr) + glm::dot(v2, kr2), glm::dot(v4, kg) + glm::dot(v2, kg2),
                         glm::dot(v4, kb) + glm::dot(v2, kb2)),
                    0.0f, 1.0f);
}

Vec3 viridis(float t) {
  const Vec3 c0{0.2777273272234177f, 0.005407344544966578f, 0.3340998053353061f};
  const Vec3 c1{0.1050930431085774f, 1.404613529898575f, 1.384590162594685f};
  const Vec3 c2{-0.3308618287255563f, 0.214847559468213f, 0.09509516302823659f};
  const Vec3 c3{-4.634230498983486f, -5.799100973351585f, -19.33244095627987f};
  const Vec3 c4{6.228269936347081f, 14.17993336680509f, 56.69055260068105f};
  const Vec3 c5{4.776384997670288f, -13.74514537774601f, -65.35303263337234f};
  const Vec3 c6{-5.435455855934631f, 4.645852612178535f, 26.3124352495832f};
  return glm::clamp(c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6))))), 0.0f, 1.0f);
}

bool is_background(const Frame& f, size_t i) {
  if (!f.ids.empty()) return f.ids.pixels[i] == kBackgroundId;
  return f.depth.pixels[i] == f.depth_clear;
}

}  // namespace

Vec3 color_map(ColorMap map, float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  switch (map) {
    case ColorMap::grey: return Vec3(t);
    case ColorMap::inverted_grey: return Vec3(1.0f - t);
    case ColorMap::viridis: return viridis(t);
    case ColorMap::turbo: return turbo(t);
  }
  return Vec3(t);
}

float depth_view_value(float d, const Camera& camera, bool reversed, bool linear) {
  if (!linear) return d;
  return eye_depth_from_window(d, camera, reversed ? DepthConvention::reversed : DepthConvention::standard);
}

DepthStats depth_stats(const Frame& frame, const Camera& camera, bool linear) {
  DepthStats s;
  float lo = kInfinity, hi = -kInfinity;
  bool reversed = frame.depth_clear == 0.0f;
  for (size_t i = 0; i < frame.depth.pixels.size(); ++i) {
    if (is_background(frame, i)) continue;
    float v = depth_view_value(frame.depth.pixels[i], camera, reversed, linear);
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    ++s.covered;
  }
  if (s.covered) {
    s.lo = lo;
    s.hi = hi;
  }
  return s;
}

void depth_view_range(const DepthViewOptions& o, const DepthStats& stats, const Camera& camera,
                      float* lo, float* hi) {
  switch (o.range) {
    case DepthRangeMode::automatic:
      *lo = stats.lo;
      *hi = stats.hi;
      break;
    case DepthRangeMode::full:
      *lo = o.linear ? camera.near_plane : 0.0f;
      *hi = o.linear ? camera.far_plane : 1.0f;
      break;
    case DepthRangeMode::manual:
      *lo = o.manual_lo;
      *hi = o.manual_hi;
      break;
  }
  if (!(*hi > *lo)) *hi = *lo + std::max(1e-6f, std::abs(*lo) * 1e-6f);
}

Rgb8Image encode_color(const ColorImage& image) {
  Rgb8Image out{image.width, image.height, std::vector<uint8_t>(image.pixels.size() * 3)};
  const int64_t n = int64_t(image.pixels.size());
  for (int64_t i = 0; i < n; ++i) {
    const Vec3& c = image.pixels[size_t(i)];
    out.rgb[size_t(i) * 3 + 0] = encode_srgb8_table(c.x);  // encode_srgb8 exactly (srgb8.h)
    out.rgb[size_t(i) * 3 + 1] = encode_srgb8_table(c.y);
    out.rgb[size_t(i) * 3 + 2] = encode_srgb8_table(c.z);
  }
  return out;
}

Rgb8Image colorize_depth(const Frame& frame, const Camera& camera, const DepthViewOptions& o,
                         float lo, float hi) {
  Rgb8Image out{frame.depth.width, frame.depth.height,
                std::vector<uint8_t>(frame.depth.pixels.size() * 3)};
  const bool reversed = frame.depth_clear == 0.0f;
  const float scale = 1.0f / (hi - lo);
  const int w = frame.depth.width;
  const int64_t n = int64_t(frame.depth.pixels.size());
  for (int64_t i = 0; i < n; ++i) {
    Vec3 c;
    if (is_background(frame, size_t(i))) {
      int x = int(i % w), y = int(i / w);
      c = Vec3(((x >> 3) + (y >> 3)) & 1 ? 0.30f : 0.22f);
    } else {
      float v = depth_view_value(frame.depth.pixels[size_t(i)], camera, reversed, o.linear);
      c = color_map(o.map, (v - lo) * scale);
    }
    out.rgb[size_t(i) * 3 + 0] = to_code(c.x);
    out.rgb[size_t(i) * 3 + 1] = to_code(c.y);
    out.rgb[size_t(i) * 3 + 2] = to_code(c.z);
  }
  return out;
}

DiffResult diff_frames(const Frame& a, const Frame& b, float amplify, int tolerance, bool mark_ids) {
  DiffResult r;
  if (a.color.empty() || b.color.empty()) {
    r.error = "both views need a finished frame";
    return r;
  }
  if (a.color.width != b.color.width || a.color.height != b.color.height) {
    r.error = "sizes differ: " + std::to_string(a.color.width) + "x" + std::to_string(a.color.height) +
              " vs " + std::to_string(b.color.width) + "x" + std::to_string(b.color.height);
    return r;
  }
  const int w = a.color.width, h = a.color.height;
  r.image = blank_image(w, h);
  const bool ids = !a.ids.empty() && !b.ids.empty();
  const size_t n = size_t(w) * size_t(h);
  r.compared = n;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      int d = std::abs(int(encode_srgb8_table(a.color.pixels[i][c])) - int(encode_srgb8_table(b.color.pixels[i][c])));
      worst = std::max(worst, d);
      r.image.rgb[i * 3 + size_t(c)] = uint8_t(std::min(255.0f, float(d) * amplify + 0.5f));
    }
    r.max_code_diff = std::max(r.max_code_diff, worst);
    if (worst > tolerance) ++r.differing;
    if (ids && a.ids.pixels[i] != b.ids.pixels[i]) {
      ++r.id_mismatch;
      if ((a.ids.pixels[i] == kBackgroundId) != (b.ids.pixels[i] == kBackgroundId)) ++r.coverage_mismatch;
      if (mark_ids) {
        r.image.rgb[i * 3 + 0] = 255;
        r.image.rgb[i * 3 + 1] = 0;
        r.image.rgb[i * 3 + 2] = 255;
      }
    }
  }
  return r;
}

}  // namespace rlab::ui
