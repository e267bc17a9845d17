#include <rlab/image/depth_view.h>

#include <algorithm>

namespace rlab {

Vec3 turbo_colormap(float t) {
  // Polynomial fit of Google's Turbo colormap (Mikhailov 2019), in sRGB; returned linear.
  t = std::clamp(t, 0.0f, 1.0f);
  const Vec4 kr(0.13572138f, 4.61539260f, -42.66032258f, 132.13108234f);
  const Vec4 kg(0.09140261f, 2.19418839f, 4.84296658f, -14.18503333f);
  const Vec4 kb(0.10667330f, 12.64194608f, -60.58204836f, 110.36276771f);
  const Vec2 kr2(-152.94239396f, 59.28637943f), kg2(4.27729857f, 2.82956604f),
      kb2(-89.90310912f, 27.34824973f);
  Vec4 v4(1.0f, t, t * t, t * t * t);
  Vec2 v2 = Vec2(v4.z, v4.w) * v4.z;
  Vec3 srgb(glm::dot(v4, kr) + glm::dot(v2, kr2), glm::dot(v4, kg) + glm::dot(v2, kg2),
            glm::dot(v4, kb) + glm::dot(v2, kb2));
  return {srgb_to_linear(srgb.x), srgb_to_linear(srgb.y), srgb_to_linear(srgb.z)};
}

ColorImage visualize_depth(const Frame& frame, const Camera& camera, const DepthViewOptions& o) {
  DepthConvention conv = frame.depth_clear == 0.0f ? DepthConvention::reversed : DepthConvention::standard;
  auto value = [&](float d) { return o.linear ? eye_depth_from_window(d, camera, conv) : d; };
  float lo = o.lo, hi = o.hi;
  if (!(lo < hi)) {
    lo = kInfinity;
    hi = -kInfinity;
    for (size_t i = 0; i < frame.depth.pixels.size(); ++i) {
      if (frame.ids.pixels[i] == kBackgroundId) continue;
      float v = value(frame.depth.pixels[i]);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (!(lo < hi)) hi = lo + 1.0f;
  }
  ColorImage out(frame.width, frame.height, Vec3(0.0f));
  for (size_t i = 0; i < frame.depth.pixels.size(); ++i) {
    if (frame.ids.pixels[i] == kBackgroundId && frame.depth.pixels[i] == frame.depth_clear) continue;
    float t = std::clamp((value(frame.depth.pixels[i]) - lo) / (hi - lo), 0.0f, 1.0f);
    if (conv == DepthConvention::reversed && !o.linear) t = 1.0f - t;  // keep near bright
    out.pixels[i] = o.colormap == DepthColormap::turbo ? turbo_colormap(1.0f - t)
                                                       : Vec3(srgb_to_linear(1.0f - 0.85f * t));
  }
  return out;
}

}  // namespace rlab
