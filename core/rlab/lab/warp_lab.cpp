// LAB13's readable path: foveated supersampling at the earlier pose, then the rotation-only
// warp to the later one (sources and contract in warp_lab.h).
#include <rlab/lab/warp_lab.h>

#include <rlab/base/render.h>
#include <rlab/base/timing.h>

#include <glm/gtc/quaternion.hpp>

#include <string>

namespace rlab::lab {

Expected<WarpViews> warp_views(const Camera& camera, const RenderSettings& settings, const WarpView& view) {
  View b{camera, settings.width, settings.height};
  if (Status st = warp::validate_view(b, "lab 13 camera"); !st) return make_error(st.error());
  // The head turned from A to B by yaw (world up) and pitch (its own right axis): B = yaw A pitch.
  const Quat yaw = glm::angleAxis(glm::radians(view.yaw_deg), Vec3(0, 1, 0));
  const Quat pitch = glm::angleAxis(glm::radians(view.pitch_deg), Vec3(1, 0, 0));
  View a_target = b;
  a_target.camera.orientation = glm::normalize(glm::inverse(yaw) * camera.orientation * glm::inverse(pitch));
  Expected<warp::Overscan> over = warp::overscan_view(a_target, view.margin);
  if (!over) return make_error(over.error());
  WarpViews v;
  v.a = over->view;
  v.b = b;
  const Vec2 g = settings.gaze ? *settings.gaze : Vec2(0.5f * float(b.width), 0.5f * float(b.height));
  v.gaze_a = DVec2(double(g.x) + over->margin_x, double(g.y) + over->margin_y);
  return v;
}

Expected<Frame> render_foveated_readable(const Scene& scene, const View& a, DVec2 gaze_a, const RenderSettings& settings,
                                         const WarpLab& table) {
  const int w = a.width, h = a.height;
  // Every pixel's rate, from the table.
  std::vector<int> rate(size_t(w) * size_t(h));
  uint64_t n16 = 0, n4 = 0, n1 = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double e = table.eccentricity_deg(a, gaze_a, x, y);  // LAB13.3
      const int n = table.samples_for_eccentricity(e, settings.fovea_degrees, settings.fovea_ring_degrees);  // LAB13.4
      if (n != 16 && n != 4 && n != 1)
        return make_error("LAB13.4 samples_for_eccentricity(" + std::to_string(e) + ", " +
                          std::to_string(settings.fovea_degrees) + ", " + std::to_string(settings.fovea_ring_degrees) +
                          ") returned " + std::to_string(n) + " samples: only 16, 4 and 1 have sample patterns");
      rate[size_t(y) * size_t(w) + size_t(x)] = n;
      n16 += n == 16, n4 += n == 4, n1 += n == 1;
    }

  // The supersampling driver's frame at each rate some pixel needs (the same samples,
  // shaded and summed as the foveated pass does: foveated.h).
  RenderSettings s = settings;
  s.width = w;
  s.height = h;
  s.algorithm = "zbuffer";
  s.shadows = false;
  s.gaze.reset();
  auto driver = [&](AntiAliasing aa, int samples) {
    RenderSettings r = s;
    r.aa = aa;
    r.samples = samples;
    return render(scene, a.camera, r);
  };
  Expected<Frame> one = driver(AntiAliasing::none, 1);
  if (!one) return one;
  Frame four, sixteen;
  if (n4) {
    Expected<Frame> f = driver(AntiAliasing::rotated, 4);
    if (!f) return f;
    four = std::move(*f);
  }
  if (n16) {
    Expected<Frame> f = driver(AntiAliasing::grid, 16);
    if (!f) return f;
    sixteen = std::move(*f);
  }

  Frame out = std::move(*one);  // ids, depth and barycentrics of the centre, as foveated.h's
  DepthImage rate_map(w, h);
  for (size_t i = 0; i < rate.size(); ++i) {
    rate_map.pixels[i] = float(rate[i]);
    if (rate[i] == 4) out.color.pixels[i] = four.color.pixels[i];
    if (rate[i] == 16) out.color.pixels[i] = sixteen.color.pixels[i];
  }
  out.maps["rate"] = std::move(rate_map);
  out.extra["pixels_fovea"] = double(n16);
  out.extra["pixels_ring"] = double(n4);
  out.extra["pixels_outside"] = double(n1);
  out.extra["samples_shaded"] = double(16 * n16 + 4 * n4 + n1);
  return out;
}

Expected<Frame> warp_readable(const Frame& source, const View& a, const View& b, const WarpLab& table,
                              Vec3 hole_color) {
  if (Status st = warp::validate_view(a, "warp source camera"); !st) return make_error(st.error());
  if (Status st = warp::validate_view(b, "warp target camera"); !st) return make_error(st.error());
  if (source.color.width != a.width || source.color.height != a.height)
    return make_error("warp source frame: its colour is not " + std::to_string(a.width) + "x" +
                      std::to_string(a.height) + " as its camera's view says");
  const int w = b.width, h = b.height;
  const DMat3 back = table.warp_homography(a, b);  // LAB13.1
  Frame out;
  out.width = w;
  out.height = h;
  out.color = ColorImage(w, h);
  out.depth = DepthImage(w, h, source.depth_clear);
  out.depth_clear = source.depth_clear;
  out.ids = IdImage(w, h, kBackgroundId);
  out.bary = Image<Vec2>(w, h, Vec2(0.0f));
  DepthImage holes(w, h, 0.0f);
  uint64_t hole_count = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const WarpedPixel p = table.warp_pixel(source.color, back, x, y);  // LAB13.2
      out.color.at(x, y) = p.hole ? hole_color : p.color;
      if (p.hole) {
        holes.at(x, y) = 1.0f;
        ++hole_count;
      }
    }
  out.maps["holes"] = std::move(holes);
  out.extra["holes"] = double(hole_count);
  return out;
}

Expected<Frame> render_warp_view(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                 const WarpLab& table, const WarpView& view) {
  Expected<WarpViews> v = warp_views(camera, settings, view);
  if (!v) return make_error(v.error());
  const auto t0 = Clock::now();
  Expected<Frame> source = render_foveated_readable(scene, v->a, v->gaze_a, settings, table);
  if (!source) return source;
  const double source_ms = ms_since(t0);
  const auto t1 = Clock::now();
  Expected<Frame> out = warp_readable(*source, v->a, v->b, table);
  if (!out) return out;
  out->extra["warp_ms"] = ms_since(t1);
  out->extra["source_ms"] = source_ms;
  for (const char* k : {"pixels_fovea", "pixels_ring", "pixels_outside", "samples_shaded"})
    out->extra[k] = source->extra[k];
  out->counters = source->counters;
  out->times.total_ms = ms_since(t0);
  return out;
}

}  // namespace rlab::lab
