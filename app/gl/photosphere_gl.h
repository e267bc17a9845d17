// The photosphere view on the GPU: one full-screen triangle whose fragment shader computes each
// pixel's ray, its equirectangular (u, v) and its mip level exactly as
// core/rlab/panorama/photosphere.h states them, and reads the panorama with textureLod
// (GL_LINEAR_MIPMAP_LINEAR, u repeating, v clamped to the edge). The mip chain is core's
// (uploaded level by level), so the two paths differ only in the GPU's atan and acos (llvmpipe:
// about 1.5e-4 rad, 0.025 texels of a 1024-wide panorama) and its filtering weights (8 bits
// of sub-texel position); tests/app/test_gpu.cpp bounds both (smooth content within 1 sRGB
// code, a hard edge within 0.05 of its step).
#pragma once

#include "gl_api.h"

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/panorama/equirect.h>

#include <memory>

namespace rlab::gl {

class GpuPhotosphere {
 public:
  // Needs a current GL 3.3+ core context; the object must be destroyed while it is current.
  static Expected<std::unique_ptr<GpuPhotosphere>> create();
  ~GpuPhotosphere();
  GpuPhotosphere(const GpuPhotosphere&) = delete;
  GpuPhotosphere& operator=(const GpuPhotosphere&) = delete;

  Status set_panorama(const pano::Panorama& panorama);
  // The view at settings.width x settings.height, read back (row 0 at the top). times.total_ms:
  // the draw bracketed by glFinish, the median of `frames` after a warm-up.
  Expected<Frame> render(const Camera& camera, const RenderSettings& settings, int frames = 1);

 private:
  GpuPhotosphere() = default;
  GLuint program_ = 0, vao_ = 0, texture_ = 0, fbo_ = 0, target_ = 0;
  int width_ = 0, height_ = 0, pano_height_ = 0;
};

}  // namespace rlab::gl
