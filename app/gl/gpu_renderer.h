// The GPU reference renderer: the scene drawn by OpenGL (3.3 core, 4.5 for reversed-Z and
// the upper-left window origin) with the conventions of core's z-buffer, read back into the
// same Frame every CPU algorithm returns, so the two can be diffed pixel by pixel.
//
// What matches core exactly (by construction):
// - Matrices: rlab::view_matrix / rlab::projection_matrix of rlab::effective_camera,
//   multiplied on the CPU into one view-projection matrix as core/rlab/raster/setup.cpp does.
// - Window coordinates: glClipControl(GL_UPPER_LEFT, ...) when available, so GL's window y
//   points down like core's (y_win = (1 - y_ndc) H / 2) and framebuffer row 0 is the top
//   row; without 4.5 the origin is lower-left and readback flips the rows. Either way
//   facing is counter-clockwise in NDC = front (glClipControl keeps NDC winding).
// - Depth: standard d = (z_ndc + 1) / 2, cleared to 1, GL_LESS; reversed-Z (DepthFormat::
//   float32_reversed) d = z_ndc with glClipControl(..., GL_ZERO_TO_ONE), cleared to 0,
//   GL_GREATER. DEPTH_COMPONENT32F / 24 / 16; unorm depth is read back as integers and
//   decoded code / (2^bits - 1) like core. Draw order is scene triangle order, so equal
//   depths resolve to the first triangle like core's strict test.
// - Ids: one draw per run of triangles with one material; id = first triangle of the run +
//   gl_PrimitiveID (R32UI target, cleared to kBackgroundId).
// - Barycentrics: (b1, b2) of the scene triangle, perspective-correct (or affine with
//   Interpolation::affine), RG32F target, (0, 0) on the background.
// - Shading: shaders.cpp, the formulas of core/rlab/shading/shading.h and the conventions of
//   core/rlab/shading/shade_pass.cpp (two-sided lighting, flat / Gouraud / per-pixel normals,
//   overrides, nearest / bilinear / trilinear textures, the trilinear level from core's analytic
//   per-pixel footprint PixelFootprint, not from dFdx / dFdy).
// - Anti-aliasing (settings.aa): msaa renders into multisample targets with the GL
//   implementation's sample pattern and resolves (multisample.h: colour by the blit's box
//   filter in linear float; ids, barycentrics, depth of sample 0; maps["coverage"]);
//   grid / rotated / jittered render one pass per core sample position
//   (core/rlab/sampling/sampling.h sample_positions, the projection shifted by the sub-pixel
//   offset exactly as core's setup shifts window coordinates) and average the passes' linear
//   colour on the CPU in core's order (the accumulation buffer); ids, barycentrics, depth
//   from the first pass.
// What may differ: pixels whose centre lies on (or within float rounding of) an edge, where
// llvmpipe's and core's snapping and fill rule decide differently, and float rounding of
// the shading and of the interpolated depth (tests/app/test_gpu.cpp measures both). With
// msaa, the sample positions: core takes the rotated grid for 4 samples and the n x n grid
// otherwise, GL its own pattern (llvmpipe's 4x pattern is the same rotated grid; the frame
// records GL's positions, see sample_positions()).
#pragma once

#include "gl_api.h"
#include "multisample.h"
#include "shaders.h"

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace rlab::gl {

class HeadlessContext;

struct GpuOptions {
  // Use glClipControl(GL_UPPER_LEFT, ...) (GL 4.5) so GL's window y matches core's; false
  // forces the lower-left origin and a row flip on readback (for comparing the two).
  bool upper_left_origin = true;
};

class GpuRenderer {
 public:
  // Needs a current GL 3.3+ core context (headless or the app's window); compiles the shader
  // variants. The renderer must be destroyed while that context is current.
  static Expected<std::unique_ptr<GpuRenderer>> create(GpuOptions options = {});
  ~GpuRenderer();
  GpuRenderer(const GpuRenderer&) = delete;
  GpuRenderer& operator=(const GpuRenderer&) = delete;

  // Validates and flattens the scene (rlab::flatten) and uploads geometry and textures.
  // Errors when the scene has more than kMaxLights lights.
  Status set_scene(const Scene& scene);

  // Renders `frames` times into the offscreen targets at settings.width x settings.height
  // and reads the last one back. settings.aa: see the top of this file; an msaa sample count
  // the GPU does not support is an error naming --samples and the allowed counts
  // (multisample.h check_msaa_samples). times.total_ms is the median wall time of one
  // frame (clear + draw, and for msaa the resolve, bracketed by glFinish; a supersampled
  // frame: all passes with their readbacks and the CPU average) over `frames` timed renders
  // after one untimed warm-up render; extra["gl_frames"] is the number of timed frames,
  // extra["gl_min_ms"] the fastest. counters.triangles_in is the scene's triangle count
  // (times the passes) and counters.depth_passed the samples that passed the depth test
  // (GL_SAMPLES_PASSED: N per covered pixel with msaa). An msaa frame records GL's sample
  // positions in extra (multisample.h recorded_sample_positions).
  Expected<Frame> render(const Camera& camera, const RenderSettings& settings, int frames = 1);

  // For the app: render once without readback (settings.aa none or msaa, resolved; the
  // supersampling patterns need render()); the results stay in these textures (valid
  // until the next render at another size or depth format). Row 0 of the textures is the
  // top row of the image when upper_left_origin() (display with uv (0,0) at the top-left),
  // else the bottom row.
  Status render_to_textures(const Camera& camera, const RenderSettings& settings);
  GLuint color_texture() const { return color_tex_; }  // GL_RGBA32F, linear RGB
  GLuint depth_texture() const { return depth_tex_; }  // the settings.depth format
  GLuint id_texture() const { return id_tex_; }        // GL_R32UI
  GLuint bary_texture() const { return bary_tex_; }    // GL_RG32F
  GLuint coverage_texture() const { return coverage_tex_; }  // GL_R32F, msaa only: covered fraction
  GLuint framebuffer() const { return fbo_; }
  bool upper_left_origin() const { return upper_left_; }

  // GL_SAMPLE_POSITION of each sample of the last msaa render (window coordinates in the
  // pixel, (0, 0) its lower-left corner); empty before any.
  const std::vector<Vec2>& sample_positions() const { return sample_positions_; }

  size_t triangle_count() const { return triangle_count_; }

 private:
  GpuRenderer() = default;
  Expected<GLuint> program(NormalVariant normals, Interpolation interpolation, bool multisample);
  Status ensure_targets(int width, int height, DepthFormat depth);
  Status prepare(const Camera& camera, const RenderSettings& settings);
  Status draw_frame(const Camera& camera, const RenderSettings& settings);
  Status draw(const Camera& camera, const RenderSettings& settings, GLuint target, bool multisample);
  Frame read_frame(const RenderSettings& settings, bool multisample) const;
  Expected<Frame> render_supersampled(const Camera& camera, const RenderSettings& settings, int frames);
  void release_targets();

  struct Draw {
    GLint first_vertex;
    GLsizei vertex_count;
    uint32_t first_triangle;
    uint32_t material;
  };

  bool upper_left_ = false;
  bool has_clip_control_ = false;
  int version_ = 0;
  std::array<GLuint, 12> programs_{};  // NormalVariant x Interpolation x multisample, compiled on first use
  GLuint vao_ = 0, vbo_ = 0;
  GLuint fbo_ = 0, color_tex_ = 0, id_tex_ = 0, bary_tex_ = 0, depth_tex_ = 0, coverage_tex_ = 0;
  MultisampleTargets ms_;
  std::unique_ptr<MultisampleResolve> resolve_;
  std::vector<Vec2> sample_positions_;
  GLuint samples_query_ = 0;
  int target_width_ = 0, target_height_ = 0;
  DepthFormat target_depth_ = DepthFormat::float32;
  std::vector<GLuint> textures_;
  std::vector<Vec2> texture_levels_wrap_;  // per texture: (mip levels, 0 repeat / 1 clamp)
  std::vector<Draw> draws_;
  Scene scene_;  // materials, lights and ambient; meshes are dropped after upload
  size_t triangle_count_ = 0;
  bool has_scene_ = false;
};

// One-shot headless render (EGL context + renderer + scene), used by
// `renderlab render --algo gl` and `renderlab bench`. Validates scene, settings and camera
// like rlab::render. It makes its own context current and leaves no context current on
// return: a caller with a context of its own (the app's window) makes it current again.
// times.total_ms is the median of `frames` timed frames (see GpuRenderer::render).
Expected<Frame> render_headless(const Scene& scene, const Camera& camera,
                                const RenderSettings& settings, int frames = 1);

}  // namespace rlab::gl
