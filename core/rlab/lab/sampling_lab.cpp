// LAB10's readable path; see sampling_lab.h. Lecture 8, "Aliasing" and "Super Sampling";
// Haeberli and Akeley 1990 (one pass per sample position, then the average).
#include <rlab/lab/sampling_lab.h>

#include <rlab/base/render.h>
#include <rlab/base/timing.h>

#include <cmath>
#include <string>

namespace rlab::lab {

namespace {

constexpr double kMaxKeptBytes = 1024.0 * 1024.0 * 1024.0;  // the passes' colour kept for the resolve


}  // namespace

Expected<std::vector<Vec2>> lab_sample_offsets(const RenderSettings& settings, const SamplingLab& table) {
  const int n = int(std::lround(std::sqrt(double(settings.samples))));
  std::vector<Vec2> offsets;
  const char* function = "";
  size_t expected = size_t(settings.samples);
  switch (settings.aa) {
    case AntiAliasing::none: return std::vector<Vec2>{Vec2(0.0f)};  // the pixel centre alone
    case AntiAliasing::grid: function = "grid_offsets", offsets = table.grid_offsets(n); break;
    case AntiAliasing::rotated: function = "rotated_offsets", offsets = table.rotated_offsets(), expected = 4; break;
    case AntiAliasing::jittered:
      function = "jittered_offsets", offsets = table.jittered_offsets(n, settings.aa_seed);
      break;
    case AntiAliasing::msaa:
      return make_error("lab 10 supersamples (--aa grid|rotated|jittered); msaa shades once per pixel: "
                        "render it without --lab");
    case AntiAliasing::foveated:
      return make_error("lab 10 supersamples (--aa grid|rotated|jittered); foveated: render it without --lab");
  }
  if (offsets.size() != expected)
    return make_error("lab 10: " + std::string(function) + " returned " + std::to_string(offsets.size()) +
                      " offsets, " + std::to_string(expected) + " expected");
  return offsets;
}

Expected<Frame> render_supersampled_readable(const Scene& scene, const Camera& camera_in,
                                             const RenderSettings& settings, const SamplingLab& table) {
  const auto start = Clock::now();
  if (!table.grid_offsets || !table.rotated_offsets || !table.jittered_offsets || !table.resolve_box)
    return make_error("lab 10: the implementation lacks one of grid_offsets, rotated_offsets, jittered_offsets, resolve_box");
  if (Status st = validate(settings); !st) return make_error(st.error());
  if (Status st = validate(scene); !st) return make_error(st.error());
  const Camera camera = effective_camera(camera_in, settings);
  if (Status st = validate(camera); !st) return make_error(st.error());
  // The passes: settings.algorithm, or the z-buffer where it names no core algorithm (the
  // app names a lab's view "lab10:student", ...).
  const AlgorithmInfo* algorithm = find_algorithm(settings.algorithm);
  if (!algorithm) algorithm = find_algorithm("zbuffer");

  // offsets = the pattern's sample positions in the pixel (LAB10.1).
  Expected<std::vector<Vec2>> offsets = lab_sample_offsets(settings, table);
  if (!offsets) return make_error(offsets.error());
  const size_t count = offsets->size();
  const int w = settings.width, h = settings.height;
  const size_t pixels = size_t(w) * size_t(h);
  if (double(count) * double(pixels) * sizeof(Vec3) > kMaxKeptBytes)
    return make_error("lab 10: " + std::to_string(count) + " passes of " + std::to_string(w) + "x" +
                      std::to_string(h) + " keep more than 1 GiB for the resolve; fewer samples or a smaller image");

  // One pass per offset: the whole frame shifted by o_s, one sample per pixel. As in core,
  // each pass's textures are filtered for the samples' spacing, 1 / sqrt(count) of a pixel.
  RenderSettings pass = settings;
  pass.aa = AntiAliasing::none;
  pass.samples = 1;
  pass.shade = true;
  pass.footprint_scale = 1.0f / std::sqrt(float(count));
  std::vector<ColorImage> passes;  // pass_s(x, y), linear RGB
  Frame result;
  DepthImage coverage(w, h, 0.0f);
  for (size_t s = 0; s < count; ++s) {
    pass.subpixel_offset = (*offsets)[s];
    Expected<Frame> frame = algorithm->render(scene, camera, pass);
    if (!frame) return frame;
    for (size_t i = 0; i < pixels; ++i) coverage.pixels[i] += frame->ids.pixels[i] != kBackgroundId;
    passes.push_back(std::move(frame->color));
    if (s == 0) {
      result = std::move(*frame);  // depth, ids, barycentrics: the first sample's
    } else {
      add_counters(result.counters, frame->counters);
      for (const auto& [name, value] : frame->extra) result.extra[name] += value;
    }
  }

  // for (each pixel) colour = the box filter of its samples, in linear light (LAB10.2).
  result.color = ColorImage(w, h);
  std::vector<Vec3> samples(count);
  for (size_t i = 0; i < pixels; ++i) {
    for (size_t s = 0; s < count; ++s) samples[s] = passes[s].pixels[i];
    result.color.pixels[i] = table.resolve_box(samples);
  }
  const float inv = 1.0f / float(count);
  for (float& c : coverage.pixels) c *= inv;
  result.maps["coverage"] = std::move(coverage);
  result.extra["samples"] = double(count);
  result.times.total_ms = ms_since(start);
  return result;
}

}  // namespace rlab::lab
