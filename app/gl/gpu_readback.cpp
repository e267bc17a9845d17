// Readback of the single-sample targets into a Frame, and supersampling by passes: one
// single-sample frame per core sample position (core/rlab/sampling/sampling.h), averaged in linear
// float on the CPU in core's order (the accumulation buffer: Haeberli and Akeley 1990, "The
// accumulation buffer: hardware support for high-quality rendering"). OpenGL 4.5 core
// specification sec. 18.2 (glReadPixels).
#include "gpu_renderer.h"

#include <rlab/sampling/sampling.h>

#include <rlab/base/timing.h>

#include <algorithm>
#include <cmath>

namespace rlab::gl {

namespace {

// Rows of a bottom-up GL readback reversed in place so row 0 is the top.
template <class Pixels>
void flip_rows(Pixels& pixels, int width, int height) {
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(pixels.begin() + ptrdiff_t(y) * width, pixels.begin() + ptrdiff_t(y + 1) * width,
                     pixels.begin() + ptrdiff_t(height - 1 - y) * width);
}

// The colour and ids of a single-sample pass, row 0 at the top of the image.
void read_color_and_ids(GLuint fbo, int w, int h, bool upper_left, std::vector<Vec3>& color,
                        std::vector<uint32_t>& ids) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGB, GL_FLOAT, color.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, ids.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  if (!upper_left) {
    flip_rows(color, w, h);
    flip_rows(ids, w, h);
  }
}

}  // namespace

Frame GpuRenderer::read_frame(const RenderSettings& settings, bool multisample) const {
  // Rows come bottom-up with the lower-left origin and are flipped.
  const int w = settings.width, h = settings.height;
  Frame frame;
  frame.width = w;
  frame.height = h;
  frame.color = ColorImage(w, h);
  frame.depth = DepthImage(w, h);
  frame.ids = IdImage(w, h);
  frame.bary = Image<Vec2>(w, h);
  frame.depth_clear = depth_is_reversed(settings.depth) ? 0.0f : 1.0f;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGB, GL_FLOAT, frame.color.pixels.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, frame.ids.pixels.data());
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  glReadPixels(0, 0, w, h, GL_RG, GL_FLOAT, frame.bary.pixels.data());
  if (multisample) {
    DepthImage coverage(w, h);
    glReadBuffer(GL_COLOR_ATTACHMENT3);
    glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, coverage.pixels.data());
    if (!upper_left_) flip_rows(coverage.pixels, w, h);
    frame.maps["coverage"] = std::move(coverage);
  }
  // Depth: float formats as float; unorm formats as integers, decoded code / (2^bits - 1)
  // exactly as core/rlab/raster/rasterize.cpp does (GL returns unorm24 as code << 8 | code >> 16).
  if (settings.depth == DepthFormat::unorm24 || settings.depth == DepthFormat::unorm16) {
    std::vector<uint32_t> codes(size_t(w) * size_t(h));
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, codes.data());
    const bool d24 = settings.depth == DepthFormat::unorm24;
    const float scale = depth_scale(settings.depth);
    for (size_t i = 0; i < codes.size(); ++i)
      frame.depth.pixels[i] = float(d24 ? codes[i] >> 8 : codes[i] >> 16) / scale;
  } else {
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, frame.depth.pixels.data());
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  if (!upper_left_) {
    flip_rows(frame.color.pixels, w, h);
    flip_rows(frame.depth.pixels, w, h);
    flip_rows(frame.ids.pixels, w, h);
    flip_rows(frame.bary.pixels, w, h);
  }
  return frame;
}

Expected<Frame> GpuRenderer::render_supersampled(const Camera& camera, const RenderSettings& settings, int frames) {
  // One pass per core sample position (sampling.h), each a complete single-sample frame.
  const std::vector<Vec2> positions = rlab::sample_positions(settings.aa, settings.samples, settings.aa_seed);
  RenderSettings pass = settings;
  pass.aa = AntiAliasing::none;
  pass.samples = 1;
  // Each pass shades one of N samples spaced 1 / sqrt(N) of a pixel apart: core's
  // per-sample texture footprint (RenderSettings::footprint_scale, as
  // core/rlab/sampling/sampling.cpp sets it).
  pass.footprint_scale = 1.0f / std::sqrt(float(positions.size()));
  if (Status st = prepare(camera, pass); !st) return make_error(st.error());
  const int w = settings.width, h = settings.height;
  const size_t n = size_t(w) * size_t(h);

  // A whole supersampled frame: the passes, the first one read back completely, the others'
  // colour and ids; the box filter over the passes in linear float, summed in pass order as
  // core's render_supersampled sums them (so equal passes give core's exact average).
  auto one_frame = [&]() -> Expected<Frame> {
    Frame result;
    std::vector<Vec3> sum(n, Vec3(0.0f)), color(n);
    std::vector<uint32_t> ids(n);
    DepthImage coverage(w, h, 0.0f);
    for (size_t s = 0; s < positions.size(); ++s) {
      pass.subpixel_offset = positions[s];
      if (Status st = draw(camera, pass, fbo_, false); !st) return make_error(st.error());
      const Vec3* c = color.data();
      const uint32_t* id = ids.data();
      if (s == 0) {
        result = read_frame(pass, false);
        c = result.color.pixels.data();
        id = result.ids.pixels.data();
      } else {
        read_color_and_ids(fbo_, w, h, upper_left_, color, ids);
      }
      for (size_t i = 0; i < n; ++i) {
        sum[i] += c[i];
        coverage.pixels[i] += id[i] != kBackgroundId;
      }
    }
    if (std::string e = take_gl_errors("GPU renderer: supersampling readback"); !e.empty()) return make_error(e);
    const float inv = 1.0f / float(positions.size());
    for (size_t i = 0; i < n; ++i) result.color.pixels[i] = sum[i] * inv;
    for (float& c : coverage.pixels) c *= inv;
    result.maps["coverage"] = std::move(coverage);
    result.extra["samples"] = double(positions.size());
    return result;
  };

  // Warm-up (untimed, counts the samples passed over all passes), then the timed frames.
  glBeginQuery(GL_SAMPLES_PASSED, samples_query_);
  Expected<Frame> frame = one_frame();
  glEndQuery(GL_SAMPLES_PASSED);
  if (!frame) return frame;
  GLuint passed = 0;
  glGetQueryObjectuiv(samples_query_, GL_QUERY_RESULT, &passed);
  std::vector<double> times;
  for (int f = 0; f < frames; ++f) {
    glFinish();
    auto t0 = Clock::now();
    frame = one_frame();
    if (!frame) return frame;
    times.push_back(ms_since(t0));
  }
  std::sort(times.begin(), times.end());
  const size_t m = times.size();
  frame->counters.triangles_in = triangle_count_ * positions.size();  // summed over passes, as core
  frame->counters.depth_passed = passed;
  frame->times.total_ms = m % 2 ? times[m / 2] : 0.5 * (times[m / 2 - 1] + times[m / 2]);
  frame->extra["gl_frames"] = double(frames);
  frame->extra["gl_min_ms"] = times.front();
  return frame;
}

}  // namespace rlab::gl
