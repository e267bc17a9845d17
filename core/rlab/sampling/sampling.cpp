// Supersampling driver and sample patterns (Haeberli and Akeley 1990; sources in sampling.h).
#include <rlab/sampling/sampling.h>

#include <rlab/base/parallel.h>
#include <rlab/sampling/foveated.h>
#include <rlab/base/timing.h>
#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <cmath>

namespace rlab {

namespace {

int grid_side(int samples) { return int(std::lround(std::sqrt(double(samples)))); }

// Barycentrics (b1, b2) where the ray through the centre of pixel (x, y) meets the plane of
// the triangle; outside [0, 1] when the triangle only covers other samples of the pixel
// (multisampling evaluates attributes at the pixel centre, extrapolating, as GPUs do
// without centroid sampling).
Vec2 centre_barycentrics(const WorldGeometry& world, uint32_t triangle, Vec3 origin, Vec3 dir) {
  const glm::uvec3 t = world.triangles[triangle];
  const Vec3 p0 = world.positions[t.x], e1 = world.positions[t.y] - p0, e2 = world.positions[t.z] - p0;
  Vec3 n = glm::cross(e1, e2);
  float denom = glm::dot(n, dir);
  if (denom == 0.0f) return {1.0f / 3.0f, 1.0f / 3.0f};  // seen edge-on: its centroid
  Vec3 hit = origin + dir * (glm::dot(n, p0 - origin) / denom);
  Vec3 q = hit - p0;
  float nn = glm::dot(n, n);
  return {glm::dot(glm::cross(q, e2), n) / nn, glm::dot(glm::cross(e1, q), n) / nn};
}


}  // namespace

// PCG-style integer hash (O'Neill 2014) -> uniform float in [0, 1).
float jitter_unit(uint32_t seed, uint32_t index) {
  uint32_t state = seed * 747796405u + index * 2891336453u + 1u;
  uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  word = (word >> 22u) ^ word;
  return float(word >> 8) * (1.0f / 16777216.0f);
}

std::vector<Vec2> sample_positions(AntiAliasing pattern, int samples, uint32_t seed) {
  std::vector<Vec2> out;
  if (pattern == AntiAliasing::none) return {Vec2(0.0f)};
  if (pattern == AntiAliasing::rotated || (pattern == AntiAliasing::msaa && samples == 4))
    return {{-0.125f, -0.375f}, {0.375f, -0.125f}, {-0.375f, 0.125f}, {0.125f, 0.375f}};
  const int n = grid_side(samples);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      float u = 0.5f, v = 0.5f;
      if (pattern == AntiAliasing::jittered) {
        uint32_t k = uint32_t(j * n + i);
        u = jitter_unit(seed, 2 * k);
        v = jitter_unit(seed, 2 * k + 1);
      }
      out.push_back({(float(i) + u) / float(n) - 0.5f, (float(j) + v) / float(n) - 0.5f});
    }
  return out;
}

Expected<Frame> render_supersampled(const SampleRenderFunction& render_one, const Scene& scene,
                                    const Camera& camera, const RenderSettings& settings) {
  if (settings.aa == AntiAliasing::foveated) return render_foveated(render_one, scene, camera, settings);
  auto t0 = Clock::now();
  const std::vector<Vec2> positions = sample_positions(settings.aa, settings.samples, settings.aa_seed);
  const bool msaa = settings.aa == AntiAliasing::msaa;
  const int w = settings.width, h = settings.height;
  const int threads = thread_count(settings.threads);

  RenderSettings pass = settings;
  pass.aa = AntiAliasing::none;
  pass.samples = 1;
  pass.shade = !msaa;
  pass.footprint_scale = msaa ? 1.0f : 1.0f / std::sqrt(float(positions.size()));
  std::vector<Frame> samples;  // msaa: every sample's visibility; otherwise only the first
  Frame result;
  std::vector<Vec3> sum(size_t(w) * size_t(h), Vec3(0.0f));
  DepthImage coverage(w, h, 0.0f);
  for (size_t s = 0; s < positions.size(); ++s) {
    pass.subpixel_offset = positions[s];
    Expected<Frame> frame = render_one(scene, camera, pass);
    if (!frame) return frame;
    for (size_t i = 0; i < sum.size(); ++i) {
      if (!msaa) sum[i] += frame->color.pixels[i];
      coverage.pixels[i] += frame->ids.pixels[i] != kBackgroundId;
    }
    if (s == 0) {
      result = *frame;
    } else {
      add_counters(result.counters, frame->counters);
      for (const auto& [name, value] : frame->extra) result.extra[name] += value;
    }
    if (msaa) samples.push_back(std::move(*frame));
  }
  const float inv = 1.0f / float(positions.size());
  result.color = ColorImage(w, h);
  if (!msaa) {
    for (size_t i = 0; i < sum.size(); ++i) result.color.pixels[i] = sum[i] * inv;
  } else {
    // Shade once per pixel and distinct triangle, at the pixel centre; every sample takes
    // its triangle's colour; the box filter averages.
    auto t_shade = Clock::now();
    const Camera used = effective_camera(camera, settings);
    const WorldGeometry world = flatten(scene);
    const ShadeContext context(scene, world, used, settings);
    const Mat4 inverse_vp = glm::inverse(projection_matrix(used, float(w) / float(h), DepthConvention::standard) *
                                         view_matrix(used));
#pragma omp parallel for num_threads(threads) schedule(dynamic, 8)
    for (int y = 0; y < h; ++y) {
      std::vector<std::pair<uint32_t, Vec3>> shaded;  // per pixel: (triangle, colour)
      for (int x = 0; x < w; ++x) {
        const size_t i = size_t(y) * size_t(w) + size_t(x);
        Vec4 far_point = inverse_vp * Vec4(2.0f * (float(x) + 0.5f) / float(w) - 1.0f,
                                           1.0f - 2.0f * (float(y) + 0.5f) / float(h), 1.0f, 1.0f);
        Vec3 dir = glm::normalize(Vec3(far_point) / far_point.w - used.position);
        shaded.clear();
        Vec3 color(0.0f);
        for (const Frame& f : samples) {
          uint32_t id = f.ids.pixels[i];
          if (id == kBackgroundId) {
            color += scene.background;
            continue;
          }
          auto it = std::find_if(shaded.begin(), shaded.end(), [&](auto& p) { return p.first == id; });
          if (it == shaded.end()) {
            shaded.push_back({id, context.shade(id, centre_barycentrics(world, id, used.position, dir))});
            it = shaded.end() - 1;
          }
          color += it->second;
        }
        result.color.pixels[i] = color * inv;
      }
    }
    result.times.shade_ms = ms_since(t_shade);
  }
  for (float& c : coverage.pixels) c *= inv;
  result.maps["coverage"] = std::move(coverage);
  result.extra["samples"] = double(positions.size());
  result.times.total_ms = ms_since(t0);
  return result;
}

}  // namespace rlab
