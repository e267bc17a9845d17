#include "photosphere_gl.h"

#include "gl_program.h"

#include <rlab/base/timing.h>
#include <rlab/panorama/photosphere.h>

#include <algorithm>
#include <vector>

namespace rlab::gl {

namespace {

const char* kVertex = R"(#version 330 core
void main() {
  // One triangle over the whole viewport: (-1, -1), (3, -1), (-1, 3).
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

// core/rlab/panorama/photosphere.h and equirect.h, in GLSL.
const char* kFragment = R"(#version 330 core
uniform sampler2D panorama;
uniform vec3 forward, right_axis, up_axis;
uniform float tan_half, aspect, step_in_texels;  // step_in_texels: 2 tan(fov / 2) / H over pi / pano H
uniform vec2 size;
out vec4 color;
const float PI = 3.14159265358979;
void main() {
  // gl_FragCoord is the pixel centre (x + 0.5, row-from-bottom + 0.5); image row 0 is the top.
  float x = gl_FragCoord.x, y = size.y - gl_FragCoord.y;
  float a = (2.0 * x / size.x - 1.0) * tan_half * aspect;
  float b = (1.0 - 2.0 * y / size.y) * tan_half;
  vec3 d = forward + a * right_axis + b * up_axis;
  float u = 0.5 + atan(d.x, -d.z) / (2.0 * PI);
  if (u >= 1.0) u -= 1.0;
  float v = acos(clamp(d.y / length(d), -1.0, 1.0)) / PI;
  float lambda = log2(step_in_texels / sqrt(1.0 + a * a + b * b));
  color = vec4(textureLod(panorama, vec2(u, v), max(lambda, 0.0)).rgb, 1.0);
}
)";

}  // namespace

Expected<std::unique_ptr<GpuPhotosphere>> GpuPhotosphere::create() {
  std::unique_ptr<GpuPhotosphere> p(new GpuPhotosphere());
  Expected<GLuint> program = link_program(kVertex, kFragment, {"color"}, "photosphere");
  if (!program.ok()) return make_error(program.error());
  p->program_ = *program;
  glGenVertexArrays(1, &p->vao_);
  glGenTextures(1, &p->texture_);
  glGenFramebuffers(1, &p->fbo_);
  if (std::string e = take_gl_errors("photosphere set-up"); !e.empty()) return make_error(e);
  return p;
}

GpuPhotosphere::~GpuPhotosphere() {
  glDeleteProgram(program_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteTextures(1, &texture_);
  glDeleteTextures(1, &target_);
  glDeleteFramebuffers(1, &fbo_);
}

Status GpuPhotosphere::set_panorama(const pano::Panorama& panorama) {
  if (panorama.levels.empty()) return make_error("the panorama is empty");
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (size_t k = 0; k < panorama.levels.size(); ++k) {
    const ColorImage& level = panorama.levels[k];
    glTexImage2D(GL_TEXTURE_2D, GLint(k), GL_RGB32F, level.width, level.height, 0, GL_RGB, GL_FLOAT, level.pixels.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(panorama.levels.size()) - 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  pano_height_ = panorama.height();
  if (std::string e = take_gl_errors("photosphere upload"); !e.empty()) return make_error(e);
  return ok_status();
}

Expected<Frame> GpuPhotosphere::render(const Camera& camera, const RenderSettings& settings, int frames) {
  if (!pano_height_) return make_error("photosphere: no panorama uploaded");
  if (Status s = validate(camera); !s.ok()) return make_error(s.error());
  if (Status s = validate(settings); !s.ok()) return make_error(s.error());
  const int w = settings.width, h = settings.height;
  if (w != width_ || h != height_) {
    glDeleteTextures(1, &target_);
    glGenTextures(1, &target_);
    glBindTexture(GL_TEXTURE_2D, target_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target_, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) return make_error("photosphere: incomplete framebuffer");
    width_ = w, height_ = h;
  }
  const pano::ViewRays rays = pano::view_rays(camera, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w, h);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(program_);
  glUniform3f(glGetUniformLocation(program_, "forward"), rays.forward.x, rays.forward.y, rays.forward.z);
  glUniform3f(glGetUniformLocation(program_, "right_axis"), rays.right.x, rays.right.y, rays.right.z);
  glUniform3f(glGetUniformLocation(program_, "up_axis"), rays.up.x, rays.up.y, rays.up.z);
  glUniform1f(glGetUniformLocation(program_, "tan_half"), rays.tan_half);
  glUniform1f(glGetUniformLocation(program_, "aspect"), rays.aspect);
  glUniform1f(glGetUniformLocation(program_, "step_in_texels"), rays.step * float(pano_height_) / 3.14159265358979f);
  glUniform2f(glGetUniformLocation(program_, "size"), float(w), float(h));
  glUniform1i(glGetUniformLocation(program_, "panorama"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glBindVertexArray(vao_);
  std::vector<double> times;
  for (int k = 0; k <= std::max(1, frames); ++k) {  // k = 0: the warm-up
    glFinish();
    const auto t0 = Clock::now();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    if (k) times.push_back(ms_since(t0));
  }
  std::vector<float> rgba(size_t(w) * size_t(h) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (std::string e = take_gl_errors("photosphere draw"); !e.empty()) return make_error(e);
  Frame frame;
  frame.width = w;
  frame.height = h;
  frame.color = ColorImage(w, h);
  for (int y = 0; y < h; ++y)  // GL's row 0 is the bottom
    for (int x = 0; x < w; ++x) {
      const float* p = &rgba[(size_t(h - 1 - y) * size_t(w) + size_t(x)) * 4];
      frame.color.at(x, y) = Vec3(p[0], p[1], p[2]);
    }
  frame.depth = DepthImage(w, h, 1.0f);
  frame.ids = IdImage(w, h, kBackgroundId);
  frame.bary = Image<Vec2>(w, h, Vec2(0.0f));
  std::sort(times.begin(), times.end());
  frame.times.total_ms = times[times.size() / 2];
  frame.extra["resample_ms"] = frame.times.total_ms;
  return frame;
}

}  // namespace rlab::gl
