// Multisample targets, sample counts and positions, and the sample-0 resolve pass
// (OpenGL 4.6 sec. 14.3.1, 18.3.2, 22.3; contracts in multisample.h).
#include "multisample.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>

#include "gl_program.h"

namespace rlab::gl {

namespace {

GLenum depth_format_enum(DepthFormat f) {
  switch (f) {
    case DepthFormat::unorm24:
      return GL_DEPTH_COMPONENT24;
    case DepthFormat::unorm16:
      return GL_DEPTH_COMPONENT16;
    default:
      return GL_DEPTH_COMPONENT32F;
  }
}

GLint max_samples() {
  GLint n = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &n);
  return n;
}

// Counts > 1 one format supports as a multisample texture.
std::vector<int> format_sample_counts(GLenum internal_format, GLenum fallback_limit) {
  std::vector<int> counts;
  if (gl_version() >= 42) {
    GLint n = 0;
    glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, internal_format, GL_NUM_SAMPLE_COUNTS, 1, &n);
    std::vector<GLint> list(size_t(std::max(n, 0)));
    if (n > 0)
      glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, internal_format, GL_SAMPLES, n, list.data());
    for (GLint c : list)
      if (c > 1) counts.push_back(c);
  } else {
    GLint limit = 0;
    glGetIntegerv(fallback_limit, &limit);
    for (int c = 2; c <= limit; ++c) counts.push_back(c);
  }
  std::sort(counts.begin(), counts.end());
  return counts;
}

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

GLuint make_multisample(GLenum internal_format, int samples, int w, int h) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, tex);
  glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, internal_format, w, h, GL_TRUE);
  return tex;
}

GLint texture_samples(GLuint tex) {
  GLint n = 0;
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, tex);
  glGetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &n);
  return n;
}

// Full-screen triangle; gl_FragCoord.xy is the framebuffer position (lower-left origin).
const char* kResolveVertex = R"GLSL(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
  gl_Position = vec4(p, 0.0, 1.0);
}
)GLSL";

// Sample 0's id, barycentrics and depth; the fraction of samples with an id.
const char* kResolveFragment = R"GLSL(#version 330 core
uniform usampler2DMS u_ids;
uniform sampler2DMS u_bary;
uniform sampler2DMS u_depth;
uniform int u_samples;
uniform uint u_background;
layout(location = 1) out uint o_id;
layout(location = 2) out vec2 o_bary;
layout(location = 3) out float o_coverage;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  o_id = texelFetch(u_ids, p, 0).r;
  o_bary = texelFetch(u_bary, p, 0).rg;
  gl_FragDepth = texelFetch(u_depth, p, 0).r;
  int covered = 0;
  for (int s = 0; s < u_samples; ++s) covered += texelFetch(u_ids, p, s).r != u_background ? 1 : 0;
  o_coverage = float(covered) / float(u_samples);
}
)GLSL";

}  // namespace

std::vector<int> supported_sample_counts(DepthFormat depth) {
  std::vector<int> counts = format_sample_counts(GL_RGBA32F, GL_MAX_COLOR_TEXTURE_SAMPLES);
  const std::pair<GLenum, GLenum> others[] = {
      {GL_R32UI, GL_MAX_INTEGER_SAMPLES},
      {GL_RG32F, GL_MAX_COLOR_TEXTURE_SAMPLES},
      {depth_format_enum(depth), GL_MAX_DEPTH_TEXTURE_SAMPLES}};
  for (auto [format, limit] : others) {
    const std::vector<int> c = format_sample_counts(format, limit);
    std::vector<int> both;
    std::set_intersection(counts.begin(), counts.end(), c.begin(), c.end(),
                          std::back_inserter(both));
    counts = std::move(both);
  }
  take_gl_errors("GPU renderer: sample counts");  // a query the driver does not know: no counts
  return counts;
}

std::vector<int> allowed_msaa_samples(DepthFormat depth) {
  std::vector<int> allowed = {1};
  for (int c : supported_sample_counts(depth)) {
    RenderSettings s;
    s.aa = AntiAliasing::msaa;
    s.samples = c;
    if (validate(s)) allowed.push_back(c);  // core's msaa: 4 or a square number
  }
  return allowed;
}

Status check_msaa_samples(int samples, DepthFormat depth) {
  const std::vector<int> allowed = allowed_msaa_samples(depth);
  if (std::find(allowed.begin(), allowed.end(), samples) != allowed.end()) return ok_status();
  return make_error("--samples: " + std::to_string(samples) +
                    " is not supported by the GPU's multisampling (GL_MAX_SAMPLES " +
                    std::to_string(max_samples()) + "); --algo gl --aa msaa takes " +
                    join(allowed));
}

void release_multisample_targets(MultisampleTargets& t) {
  if (t.fbo) glDeleteFramebuffers(1, &t.fbo);
  for (GLuint tex : {t.color, t.ids, t.bary, t.depth})
    if (tex) glDeleteTextures(1, &tex);
  t = MultisampleTargets{};
}

Status ensure_multisample_targets(MultisampleTargets& t, int width, int height, int samples,
                                  DepthFormat depth) {
  if (t.fbo && t.width == width && t.height == height && t.samples == samples &&
      t.depth_format == depth)
    return ok_status();
  release_multisample_targets(t);
  t.color = make_multisample(GL_RGBA32F, samples, width, height);
  t.ids = make_multisample(GL_R32UI, samples, width, height);
  t.bary = make_multisample(GL_RG32F, samples, width, height);
  t.depth = make_multisample(depth_format_enum(depth), samples, width, height);
  // GL may allocate more samples than asked for (sec. 8.8); the frame must have exactly N.
  for (GLuint tex : {t.color, t.ids, t.bary, t.depth})
    if (GLint n = texture_samples(tex); n != samples) {
      release_multisample_targets(t);
      take_gl_errors("");
      return make_error("--samples: " + std::to_string(samples) + ": the GPU allocated " +
                        std::to_string(n) + " samples per pixel instead");
    }
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glGenFramebuffers(1, &t.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, t.color,
                         0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D_MULTISAMPLE, t.ids, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D_MULTISAMPLE, t.bary,
                         0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, t.depth,
                         0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, buffers);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (std::string e = take_gl_errors("GPU renderer: creating the multisample targets");
      !e.empty()) {
    release_multisample_targets(t);
    return make_error(e + " (" + std::to_string(width) + "x" + std::to_string(height) + ", " +
                      std::to_string(samples) + " samples)");
  }
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release_multisample_targets(t);
    return make_error("GPU renderer: multisample framebuffer incomplete (status 0x" +
                      std::to_string(status) + ")");
  }
  t.width = width;
  t.height = height;
  t.samples = samples;
  t.depth_format = depth;
  return ok_status();
}

std::vector<Vec2> query_sample_positions(const MultisampleTargets& t) {
  std::vector<Vec2> positions(size_t(t.samples));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.fbo);
  for (int i = 0; i < t.samples; ++i)
    glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), &positions[size_t(i)].x);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  return positions;
}

Vec2 sample_offset_from_gl(Vec2 p, bool upper_left_origin) {
  return {p.x - 0.5f, upper_left_origin ? p.y - 0.5f : 0.5f - p.y};
}

std::vector<Vec2> recorded_sample_positions(const std::map<std::string, double>& extra) {
  std::vector<Vec2> positions;
  for (size_t i = 0;; ++i) {
    auto x = extra.find("gl_sample_" + std::to_string(i) + "_x"),
         y = extra.find("gl_sample_" + std::to_string(i) + "_y");
    if (x == extra.end() || y == extra.end()) return positions;
    positions.push_back({float(x->second), float(y->second)});
  }
}

bool recorded_upper_left_origin(const std::map<std::string, double>& extra) {
  auto it = extra.find("gl_upper_left_origin");
  return it != extra.end() && it->second != 0.0;
}

Expected<MultisampleResolve> MultisampleResolve::create() {
  auto program = link_program(kResolveVertex, kResolveFragment,
                              {"", "o_id", "o_bary", "o_coverage"}, "resolve");
  if (!program) return make_error(program.error());
  MultisampleResolve r;
  r.program_ = *program;
  glGenVertexArrays(1, &r.vao_);
  glUseProgram(r.program_);
  glUniform1i(glGetUniformLocation(r.program_, "u_ids"), 0);
  glUniform1i(glGetUniformLocation(r.program_, "u_bary"), 1);
  glUniform1i(glGetUniformLocation(r.program_, "u_depth"), 2);
  glUseProgram(0);
  if (std::string e = take_gl_errors("GPU renderer: resolve program"); !e.empty())
    return make_error(e);
  return r;
}

MultisampleResolve::MultisampleResolve(MultisampleResolve&& o) noexcept
    : program_(std::exchange(o.program_, 0)), vao_(std::exchange(o.vao_, 0)) {}

MultisampleResolve& MultisampleResolve::operator=(MultisampleResolve&& o) noexcept {
  std::swap(program_, o.program_);
  std::swap(vao_, o.vao_);
  return *this;
}

MultisampleResolve::~MultisampleResolve() {
  if (program_) glDeleteProgram(program_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

Status MultisampleResolve::resolve(const MultisampleTargets& from, GLuint fbo) const {
  // Colour: the blit's resolve (box filter of the linear float samples).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from.fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
  const GLenum color_only[] = {GL_COLOR_ATTACHMENT0};
  glDrawBuffers(1, color_only);
  glBlitFramebuffer(0, 0, from.width, from.height, 0, 0, from.width, from.height,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);

  // Ids, barycentrics, depth of sample 0 and the coverage fraction: a full-screen pass.
  const GLenum rest[] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3};
  glDrawBuffers(4, rest);
  glViewport(0, 0, from.width, from.height);
  glDisable(GL_MULTISAMPLE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
  glUseProgram(program_);
  glUniform1i(glGetUniformLocation(program_, "u_samples"), from.samples);
  glUniform1ui(glGetUniformLocation(program_, "u_background"), 0xFFFFFFFFu);
  const GLuint sources[] = {from.ids, from.bary, from.depth};
  for (int k = 0; k < 3; ++k) {
    glActiveTexture(GLenum(GL_TEXTURE0 + k));
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, sources[k]);
  }
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  for (int k = 2; k >= 0; --k) {
    glActiveTexture(GLenum(GL_TEXTURE0 + k));
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  }
  glUseProgram(0);
  glDepthFunc(GL_LESS);
  const GLenum all[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, all);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  if (std::string e = take_gl_errors("GPU renderer: multisample resolve"); !e.empty())
    return make_error(e);
  return ok_status();
}

}  // namespace rlab::gl
