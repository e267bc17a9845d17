// Multisampling for the GPU reference (`--algo gl --aa msaa --samples N`): multisample
// render targets, the sample counts and sample positions the GL implementation offers, and
// the resolve into the single-sample targets the readback (and the app) use.
//
// Sources: OpenGL 4.6 core specification sec. 14.3.1 (multisampling: coverage, depth and
// stencil per sample, one fragment shader invocation per pixel and primitive unless sample
// shading is on; GL_SAMPLE_POSITION, glGetMultisamplefv: the sample's location in the
// pixel, (0, 0) its lower-left corner in window coordinates, (1, 1) its upper right),
// 18.3.2 (glBlitFramebuffer from a multisample to a single-sample framebuffer: floating-point
// samples "resolved in an implementation-dependent manner", integer samples "a single
// sample's value"), 8.8 and 9.2 (multisample textures, texelFetch of one sample), 22.3
// (glGetInternalformativ GL_SAMPLES: the supported counts per format).
//
// The resolve (what each output of a multisampled frame holds):
// - colour: glBlitFramebuffer of the linear RGBA32F samples; llvmpipe (and every desktop
//   driver) takes the box filter, the mean of the samples (tests/app/test_gpu.cpp checks it
//   on a half-covered analytic edge, where it is exact). Linear, before the sRGB encoding on
//   output, as core's supersampling: a half-covered white pixel resolves to 0.5, sRGB code 188.
// - triangle ids, barycentrics, depth: those of sample 0 (texelFetch in a full-screen pass),
//   as core's multisampling keeps its first sample's visibility. The barycentrics of sample
//   0 are interpolated at sample 0's position (interpolateAtSample, GLSL 4.00), so they are
//   those of core's first pass; shading itself happens once per pixel at the pixel centre.
// - coverage map (Frame::maps["coverage"]): the fraction of samples with a triangle id.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <rlab/base/expected.h>
#include "gl_api.h"
#include <rlab/base/math.h>
#include <rlab/base/settings.h>

namespace rlab::gl {

// The multisample targets of one size, sample count and depth format: RGBA32F colour,
// R32UI ids, RG32F barycentrics, depth, all GL_TEXTURE_2D_MULTISAMPLE with fixed sample
// locations, in one framebuffer (colour attachments 0, 1, 2 as the single-sample one).
struct MultisampleTargets {
  GLuint fbo = 0, color = 0, ids = 0, bary = 0, depth = 0;
  int width = 0, height = 0, samples = 0;
  DepthFormat depth_format = DepthFormat::float32;
};

// The sample counts > 1 every target format (RGBA32F, R32UI, RG32F and the depth format)
// supports as a multisample texture, ascending (glGetInternalformativ, GL 4.2; before
// that every count up to the smallest of GL_MAX_{COLOR,DEPTH}_TEXTURE_SAMPLES and
// GL_MAX_INTEGER_SAMPLES).
std::vector<int> supported_sample_counts(DepthFormat depth);

// The counts `--algo gl --aa msaa` accepts: 1 (no multisampling) and the supported counts
// that core's msaa also takes (4, the rotated grid, or a square).
std::vector<int> allowed_msaa_samples(DepthFormat depth);

// OK when `samples` is allowed; otherwise one line naming the flag, the value and the
// allowed values, e.g. "--samples: 16 is not supported by the GPU's multisampling
// (GL_MAX_SAMPLES 4); --algo gl --aa msaa takes 1, 4".
Status check_msaa_samples(int samples, DepthFormat depth);

// Creates (or keeps, when size, count and format match) the multisample targets.
Status ensure_multisample_targets(MultisampleTargets& t, int width, int height, int samples,
                                  DepthFormat depth);
void release_multisample_targets(MultisampleTargets& t);

// GL_SAMPLE_POSITION of each sample of the targets' framebuffer: window coordinates in the
// pixel, (0, 0) its lower-left corner.
std::vector<Vec2> query_sample_positions(const MultisampleTargets& t);

// A GL sample position as core's sample offset (core/rlab/sampling/sampling.h: pixels from the
// pixel centre, x right, y down the image). With the upper-left origin (glClipControl) window y
// already runs down the image; with the lower-left origin it runs up.
Vec2 sample_offset_from_gl(Vec2 gl_position, bool upper_left_origin);

// The GL sample positions a frame recorded in Frame::extra ("gl_sample_<i>_x", "_y", in
// sample order; GpuRenderer::render of an msaa frame writes them) and whether its window
// origin was the upper-left one ("gl_upper_left_origin"). Empty when there are none.
std::vector<Vec2> recorded_sample_positions(const std::map<std::string, double>& extra);
bool recorded_upper_left_origin(const std::map<std::string, double>& extra);

// The full-screen pass that copies sample 0's id, barycentrics and depth and the coverage
// fraction from the multisample targets into the single-sample framebuffer `fbo` (colour
// attachments 1, 2, 3 and depth; attachment 0, the colour, is resolved by the blit).
class MultisampleResolve {
 public:
  static Expected<MultisampleResolve> create();
  MultisampleResolve() = default;
  MultisampleResolve(MultisampleResolve&& other) noexcept;
  MultisampleResolve& operator=(MultisampleResolve&& other) noexcept;
  ~MultisampleResolve();

  // Needs GL's default clip control (lower-left, so gl_FragCoord is the framebuffer
  // position in both framebuffers); leaves no program, framebuffer or texture bound.
  Status resolve(const MultisampleTargets& from, GLuint fbo) const;

 private:
  GLuint program_ = 0, vao_ = 0;
};

}  // namespace rlab::gl
