// Foveated supersampling through the driver's visibility passes (sources in foveated.h).
#include <rlab/sampling/foveated.h>

#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>
#include <rlab/sampling/sampling.h>
#include <rlab/shading/shade_cache.h>
#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace rlab {

namespace {

struct Eccentricity {
  double f, cx, cy;
  glm::dvec3 gaze;  // unit
  double cos_fovea, cos_ring;
};

Eccentricity eccentricity(const Camera& camera, const RenderSettings& s) {
  Eccentricity e;
  e.f = 0.5 * s.height / std::tan(0.5 * glm::radians(double(camera.fov_y_degrees)));
  e.cx = 0.5 * s.width;
  e.cy = 0.5 * s.height;
  const Vec2 g = s.gaze ? *s.gaze : Vec2(float(e.cx), float(e.cy));
  e.gaze = glm::normalize(glm::dvec3((g.x - e.cx) / e.f, -(g.y - e.cy) / e.f, -1.0));
  e.cos_fovea = std::cos(glm::radians(double(s.fovea_degrees)));
  e.cos_ring = std::cos(glm::radians(double(s.fovea_ring_degrees)));
  return e;
}

int rate_of(const Eccentricity& e, int x, int y) {
  const glm::dvec3 d = glm::normalize(glm::dvec3((x + 0.5 - e.cx) / e.f, -(y + 0.5 - e.cy) / e.f, -1.0));
  const double c = glm::dot(d, e.gaze);  // cos of the eccentricity; larger is nearer the gaze
  return c >= e.cos_fovea ? 16 : c >= e.cos_ring ? 4 : 1;
}


}  // namespace

int foveated_rate(const Camera& camera, const RenderSettings& settings, int x, int y) {
  return rate_of(eccentricity(camera, settings), x, y);
}

Expected<Frame> render_foveated(const SampleRenderFunction& render_one, const Scene& scene, const Camera& camera,
                                const RenderSettings& settings) {
  const auto t0 = Clock::now();
  const int w = settings.width, h = settings.height;
  const int threads = thread_count(settings.threads);
  const std::vector<Vec2> grid = sample_positions(AntiAliasing::grid, 16, settings.aa_seed);
  const std::vector<Vec2> rotated = sample_positions(AntiAliasing::rotated, 4, settings.aa_seed);
  // rotated_slot[s]: which rotated sample grid position s is (-1: none).
  std::array<int, 16> rotated_slot;
  rotated_slot.fill(-1);
  for (int r = 0; r < 4; ++r)
    for (int s = 0; s < 16; ++s)
      if (grid[size_t(s)] == rotated[size_t(r)]) rotated_slot[size_t(s)] = r;

  // The rate of every pixel, and where the ring pixels keep their four samples.
  const Eccentricity ecc = eccentricity(camera, settings);
  std::vector<uint8_t> rate(size_t(w) * size_t(h));
  std::vector<int32_t> ring_index(rate.size(), -1);
  uint64_t n_fovea = 0, n_ring = 0, n_out = 0;
  // Bounding boxes (x0, y0, x1, y1 inclusive) of the fovea's pixels and of the fovea's and
  // the ring's: a pass that only they need shades only there.
  int fovea_box[4] = {w, h, -1, -1}, ring_box[4] = {w, h, -1, -1};
  auto grow = [](int* box, int x, int y) {
    box[0] = std::min(box[0], x), box[1] = std::min(box[1], y), box[2] = std::max(box[2], x), box[3] = std::max(box[3], y);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      const int r = rate_of(ecc, x, y);
      if (r == 16) grow(fovea_box, x, y);
      if (r >= 4) grow(ring_box, x, y);
      rate[i] = uint8_t(r);
      if (r == 16) ++n_fovea;
      if (r == 4) ring_index[i] = int32_t(n_ring++);
      if (r == 1) ++n_out;
    }

  // One shading context per rate: the texture footprint of its sample spacing.
  const WorldGeometry world = flatten(scene);
  RenderSettings s16 = settings, s4 = settings, s1 = settings;
  s16.footprint_scale = 0.25f;
  s4.footprint_scale = 0.5f;
  s1.footprint_scale = 1.0f;
  for (RenderSettings* s : {&s16, &s4, &s1}) {
    s->aa = AntiAliasing::none;
    s->samples = 1;
  }
  const ShadeContext c16(scene, world, camera, s16), c4(scene, world, camera, s4), c1(scene, world, camera, s1);
  const Vec3 background = scene.background;

  std::vector<Vec3> sum16(size_t(n_fovea ? rate.size() : 0), Vec3(0.0f));
  std::vector<std::array<Vec3, 4>> ring(n_ring);
  Frame result;
  result.color = ColorImage::uninitialized(w, h);
  DepthImage coverage(w, h, 0.0f);
  double shade_ms = 0.0;
  Counters counters;
  std::map<std::string, double> extra;

  int passes = 0;
  RenderSettings pass = settings;
  pass.aa = AntiAliasing::none;
  pass.samples = 1;
  pass.shade = false;
  // Passes 0..15: the grid positions (the fovea's, and the ring's among them); pass 16: the centre.
  for (int s = 0; s <= 16; ++s) {
    if (s < 16 && n_fovea == 0 && (n_ring == 0 || rotated_slot[size_t(s)] < 0)) continue;  // nobody needs it
    pass.subpixel_offset = s < 16 ? grid[size_t(s)] : Vec2(0.0f);
    pass.footprint_scale = s < 16 ? 0.25f : 1.0f;
    const int slot = s < 16 ? rotated_slot[size_t(s)] : -1;
    const int full_box[4] = {0, 0, w - 1, h - 1};
    const int* box = s == 16 ? full_box : slot >= 0 ? ring_box : fovea_box;
    // The pass is read only in its box: the renderer may compute only there (the ray casters
    // trace and the z-buffer rasterizes the fovea's box for a grid pass, not the frame).
    pass.only_pixels.reset();
    if (s < 16) pass.only_pixels = RenderSettings::PixelRect{box[0], box[1], box[2], box[3]};
    Expected<Frame> frame = render_one(scene, camera, pass);
    if (!frame) return frame;
    ++passes;
    add_counters(counters, frame->counters);
    for (const auto& [name, value] : frame->extra) extra[name] += value;
    const auto t_shade = Clock::now();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int y = box[1]; y <= box[3]; ++y) {
      ShadeContext::TriangleCache cache16, cache4, cache1;
      for (int x = box[0]; x <= box[2]; ++x) {
        const size_t i = size_t(y) * size_t(w) + size_t(x);
        const uint32_t id = frame->ids.pixels[i];
        const Vec2 bary = frame->bary.pixels[i];
        if (s < 16 && rate[i] == 16) {
          Vec3 c = background;
          if (id != kBackgroundId) {
            c16.prepare(cache16, id);
            c = c16.shade(cache16, bary);
          }
          sum16[i] += c;
          coverage.pixels[i] += id != kBackgroundId;
        } else if (s < 16 && rate[i] == 4 && slot >= 0) {
          Vec3 c = background;
          if (id != kBackgroundId) {
            c4.prepare(cache4, id);
            c = c4.shade(cache4, bary);
          }
          ring[size_t(ring_index[i])][size_t(slot)] = c;
          coverage.pixels[i] += id != kBackgroundId;
        } else if (s == 16 && rate[i] == 1) {
          Vec3 c = background;
          if (id != kBackgroundId) {
            c1.prepare(cache1, id);
            c = c1.shade(cache1, bary);
          }
          result.color.pixels[i] = c;
          coverage.pixels[i] += id != kBackgroundId;
        }
      }
    }
    shade_ms += ms_since(t_shade);
    if (s == 16) {
      result.width = frame->width;
      result.height = frame->height;
      result.depth = std::move(frame->depth);
      result.depth_clear = frame->depth_clear;
      result.ids = std::move(frame->ids);
      result.bary = std::move(frame->bary);
      result.times = frame->times;
    }
  }
  // Resolve: the box filter of each rate, in its own pattern's order.
  DepthImage rate_map(w, h);
  for (size_t i = 0; i < rate.size(); ++i) {
    rate_map.pixels[i] = float(rate[i]);
    if (rate[i] == 16) {
      result.color.pixels[i] = sum16[i] * (1.0f / 16.0f);
      coverage.pixels[i] *= 1.0f / 16.0f;
    } else if (rate[i] == 4) {
      const std::array<Vec3, 4>& r = ring[size_t(ring_index[i])];
      Vec3 sum(0.0f);
      for (const Vec3& c : r) sum += c;
      result.color.pixels[i] = sum * 0.25f;
      coverage.pixels[i] *= 0.25f;
    }
  }
  result.counters = counters;
  result.extra = extra;
  result.maps["coverage"] = std::move(coverage);
  result.maps["rate"] = std::move(rate_map);
  result.extra["samples"] = 16.0;
  result.extra["samples_shaded"] = double(16 * n_fovea + 4 * n_ring + n_out);
  result.extra["pixels_fovea"] = double(n_fovea);
  result.extra["pixels_ring"] = double(n_ring);
  result.extra["pixels_outside"] = double(n_out);
  result.extra["visibility_passes"] = double(passes);
  result.times.shade_ms = shade_ms;
  result.times.total_ms = ms_since(t0);
  return result;
}

}  // namespace rlab
