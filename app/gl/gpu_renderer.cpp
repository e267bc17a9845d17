// GPU reference renderer (see gpu_renderer.h for the conventions it shares with core).
// Sources: OpenGL 4.5 core specification (sec. 13.6 coordinate transformations and
// glClipControl, 14.6.1 polygon facing, 17.4.3 clearing, 18.2 glReadPixels); OpenGL 4.6
// sec. 14.3.1 and 18.3.2 for multisampling and its resolve (multisample.h); Haeberli and
// Akeley 1990, "The accumulation buffer" for the supersampling passes (gpu_readback.cpp).
#include "gpu_renderer.h"

#include "gl_program.h"
#include "headless_context.h"
#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/shading/shade_pass.h>
#include "shaders.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace rlab::gl {

namespace {

// One expanded vertex, 84 bytes (shaders.cpp lists the attributes).
struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  float face_normal[3];
  float edge1[3], edge2[3];  // p1 - p0, p2 - p0 of the vertex's triangle
  float uv_edges[4];         // uv1 - uv0, uv2 - uv0
};
static_assert(sizeof(Vertex) == 84);

size_t program_index(NormalVariant n, Interpolation i, bool multisample) {
  return (multisample ? 6 : 0) + size_t(n) * 2 + (i == Interpolation::affine ? 1 : 0);
}

NormalVariant normal_variant(const RenderSettings& s) {
  if (s.shading == ShadingModel::flat_color) return NormalVariant::pixel;  // normals unused
  switch (s.normals) {
    case NormalMode::flat: return NormalVariant::flat;
    case NormalMode::vertex: return NormalVariant::gouraud;
    default: return NormalVariant::pixel;
  }
}

GLenum depth_internal_format(DepthFormat f) {
  switch (f) {
    case DepthFormat::unorm24: return GL_DEPTH_COMPONENT24;
    case DepthFormat::unorm16: return GL_DEPTH_COMPONENT16;
    default: return GL_DEPTH_COMPONENT32F;
  }
}

GLuint make_target(GLenum internal_format, GLenum format, GLenum type, int w, int h) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), w, h, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return tex;
}

Status check_camera(const Camera& c) { return validate(c); }

bool is_supersampled(const RenderSettings& s) {
  return s.aa == AntiAliasing::grid || s.aa == AntiAliasing::rotated || s.aa == AntiAliasing::jittered;
}
bool is_multisampled(const RenderSettings& s) { return s.aa == AntiAliasing::msaa && s.samples > 1; }

// Three vertices per triangle with the triangle's geometric normal
// Ng = normalize((p1 - p0) x (p2 - p0)), (0, 0, 1) when degenerate, and its position and
// uv edges, as core/rlab/shading/shade_pass.cpp computes them (the texture footprint).
std::vector<Vertex> expand_vertices(const WorldGeometry& world) {
  const size_t n = world.triangles.size();
  std::vector<Vertex> vertices(n * 3);
  for (size_t t = 0; t < n; ++t) {
    const glm::uvec3 tri = world.triangles[t];
    const Vec3 p0 = world.positions[tri.x], p1 = world.positions[tri.y], p2 = world.positions[tri.z];
    Vec3 ng = glm::cross(p1 - p0, p2 - p0);
    float len = glm::length(ng);
    ng = len > 0.0f ? ng / len : Vec3(0, 0, 1);
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const Vec2 uv0 = world.uvs[tri.x];
    const Vec4 uv_edges(world.uvs[tri.y] - uv0, world.uvs[tri.z] - uv0);
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = tri[k];
      Vertex& v = vertices[t * 3 + size_t(k)];
      std::memcpy(v.position, &world.positions[i], sizeof v.position);
      std::memcpy(v.normal, &world.normals[i], sizeof v.normal);
      std::memcpy(v.uv, &world.uvs[i], sizeof v.uv);
      std::memcpy(v.face_normal, &ng, sizeof v.face_normal);
      std::memcpy(v.edge1, &e1, sizeof v.edge1);
      std::memcpy(v.edge2, &e2, sizeof v.edge2);
      std::memcpy(v.uv_edges, &uv_edges, sizeof v.uv_edges);
    }
  }
  return vertices;
}

// The Vertex layout as attributes 0..6 of the bound vertex array and buffer.
void set_vertex_attributes() {
  const GLsizei stride = sizeof(Vertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, uv)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, face_normal)));
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, edge1)));
  glEnableVertexAttribArray(5);
  glVertexAttribPointer(5, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, edge2)));
  glEnableVertexAttribArray(6);
  glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, uv_edges)));
}

// One texture: RGB32F, linear, image row 0 first, with its mip chain as levels 1.. (built
// here when the texture has none); its (mip levels, 0 repeat / 1 clamp) into levels_wrap.
Status upload_texture(const Texture& texture, GLint max_size, GLuint& name, Vec2& levels_wrap) {
  const ColorImage& img = texture.texels;
  if (img.width > max_size || img.height > max_size)
    return make_error("texture '" + texture.name + "': " + std::to_string(img.width) + "x" +
                      std::to_string(img.height) + " exceeds GL_MAX_TEXTURE_SIZE " + std::to_string(max_size));
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, img.width, img.height, 0, GL_RGB, GL_FLOAT, img.pixels.data());
  const std::vector<ColorImage> built =
      texture.mips.empty() ? build_mip_chain(img) : std::vector<ColorImage>{};
  const std::vector<ColorImage>& mips = texture.mips.empty() ? built : texture.mips;
  for (size_t k = 0; k < mips.size(); ++k)
    glTexImage2D(GL_TEXTURE_2D, GLint(k + 1), GL_RGB32F, mips[k].width, mips[k].height, 0, GL_RGB,
                 GL_FLOAT, mips[k].pixels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(mips.size()));
  levels_wrap = Vec2(float(mips.size() + 1), texture.wrap == Wrap::clamp ? 1.0f : 0.0f);
  return ok_status();
}

// The fixed state of a draw: the target, viewport, window origin and depth range, facing,
// culling and the depth test.
void set_fixed_state(const RenderSettings& settings, bool upper_left, bool has_clip_control, bool reversed,
                     bool multisample) {
  glViewport(0, 0, settings.width, settings.height);
  if (has_clip_control)
    glClipControl(upper_left ? GL_UPPER_LEFT : GL_LOWER_LEFT, reversed ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  if (multisample)
    glEnable(GL_MULTISAMPLE);  // coverage and depth per sample, one shader invocation per pixel
  else
    glDisable(GL_MULTISAMPLE);
  glDisable(GL_SAMPLE_SHADING);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glDisable(GL_DEPTH_CLAMP);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glDepthRange(0.0, 1.0);
  glFrontFace(GL_CCW);  // counter-clockwise in NDC = front (glClipControl keeps this)
  if (settings.cull_backfaces) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(reversed ? GL_GREATER : GL_LESS);
  glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
}

// Background colour, background id, (0, 0) barycentrics, far depth.
void clear_targets(const Vec3& background_color, bool reversed) {
  const float background[4] = {background_color.x, background_color.y, background_color.z, 1.0f};
  const GLuint background_id[4] = {kBackgroundId, 0, 0, 0};
  const float zero[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, background);
  glClearBufferuiv(GL_COLOR, 1, background_id);
  glClearBufferfv(GL_COLOR, 2, zero);
  const float clear_depth = reversed ? 0.0f : 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &clear_depth);
}

// A supersampling pass samples at pixel centre + subpixel_offset: core's setup subtracts
// the offset from window coordinates (x right, y down), i.e. NDC moves by
// (-2 dx / W, +2 dy / H), a translation applied after the projection.
Mat4 sample_view_projection(const Camera& cam, const RenderSettings& settings, bool reversed) {
  const float aspect = float(settings.width) / float(settings.height);
  Mat4 sample_shift(1.0f);
  sample_shift[3][0] = -2.0f * settings.subpixel_offset.x / float(settings.width);
  sample_shift[3][1] = 2.0f * settings.subpixel_offset.y / float(settings.height);
  const DepthConvention convention = reversed ? DepthConvention::reversed : DepthConvention::standard;
  return sample_shift * projection_matrix(cam, aspect, convention) * view_matrix(cam);
}

// The uniforms that hold for the whole frame: eye, shading model, ambient, lights, texture
// filter and core's per-frame pixel footprint.
void set_frame_uniforms(GLuint program, const Camera& cam, const RenderSettings& settings, const Scene& scene) {
  auto loc = [program](const char* name) { return glGetUniformLocation(program, name); };
  glUniform3fv(loc("u_eye"), 1, &cam.position.x);
  glUniform1i(loc("u_model"), int(settings.shading));
  glUniform1i(loc("u_use_ambient"), settings.ambient ? 1 : 0);
  const Vec3 ambient = settings.ambient_color.value_or(scene.ambient);
  glUniform3fv(loc("u_ambient"), 1, &ambient.x);
  std::vector<Vec4> light(scene.lights.size());
  std::vector<Vec3> intensity(scene.lights.size());
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    // Directional: shading.h's -normalize(direction), computed here with the same glm call.
    light[i] = l.type == LightType::directional ? Vec4(-glm::normalize(l.direction), 1.0f)
                                                : Vec4(l.position, 0.0f);
    intensity[i] = l.intensity;
  }
  glUniform1i(loc("u_light_count"), GLint(light.size()));
  if (!light.empty()) {
    glUniform4fv(loc("u_light"), GLsizei(light.size()), &light[0].x);
    glUniform3fv(loc("u_light_intensity"), GLsizei(intensity.size()), &intensity[0].x);
  }
  glUniform1i(loc("u_texture"), 0);
  glUniform1i(loc("u_filter"), int(settings.texture_filter));
  const PixelFootprint footprint = pixel_footprint(cam, settings);  // core's, per frame
  glUniform3fv(loc("u_fp_eye"), 1, &footprint.eye.x);
  glUniform3fv(loc("u_fp_forward"), 1, &footprint.forward.x);
  glUniform3fv(loc("u_fp_step_x"), 1, &footprint.step_x.x);
  glUniform3fv(loc("u_fp_step_y"), 1, &footprint.step_y.x);
}

// GL's defaults for what draw() changed (clip control, provoking vertex, culling, depth func).
void restore_default_state(bool has_clip_control) {
  if (has_clip_control) glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // GL's default back
  glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
  glDisable(GL_CULL_FACE);
  glDepthFunc(GL_LESS);
}

}  // namespace

Expected<std::unique_ptr<GpuRenderer>> GpuRenderer::create(GpuOptions options) {
  if (!glGetString(GL_VERSION)) return make_error("GPU renderer: no current OpenGL context");
  int version = gl_version();
  if (version < 33)
    return make_error("GPU renderer: needs OpenGL 3.3 core, the context has " +
                      std::to_string(version / 10) + "." + std::to_string(version % 10));
  std::unique_ptr<GpuRenderer> r(new GpuRenderer());
  r->version_ = version;
  r->has_clip_control_ = version >= 45;
  r->upper_left_ = options.upper_left_origin && r->has_clip_control_;
  // Compile the single-sample variants now (the multisample ones on first use).
  for (NormalVariant n : {NormalVariant::flat, NormalVariant::gouraud, NormalVariant::pixel})
    for (Interpolation i : {Interpolation::perspective, Interpolation::affine})
      if (auto p = r->program(n, i, false); !p) return make_error(p.error());
  glGenVertexArrays(1, &r->vao_);
  glGenQueries(1, &r->samples_query_);
  if (std::string e = take_gl_errors("GPU renderer: create"); !e.empty()) return make_error(e);
  return r;
}

GpuRenderer::~GpuRenderer() {
  release_targets();
  release_multisample_targets(ms_);
  resolve_.reset();
  for (GLuint p : programs_)
    if (p) glDeleteProgram(p);
  if (!textures_.empty()) glDeleteTextures(GLsizei(textures_.size()), textures_.data());
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (samples_query_) glDeleteQueries(1, &samples_query_);
}

Expected<GLuint> GpuRenderer::program(NormalVariant n, Interpolation i, bool multisample) {
  GLuint& slot = programs_[program_index(n, i, multisample)];
  if (slot) return slot;
  // interpolateAtSample needs GLSL 4.00; a 3.3 context keeps the pixel-centre barycentrics.
  const bool sample0 = multisample && version_ >= 40;
  auto p = link_program(vertex_shader_source(n, i, sample0), fragment_shader_source(n, i, sample0),
                        {"o_color", "o_id", "o_bary"}, "scene");
  if (!p) return p;
  slot = *p;
  return slot;
}

void GpuRenderer::release_targets() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  GLuint tex[] = {color_tex_, id_tex_, bary_tex_, depth_tex_, coverage_tex_};
  for (GLuint t : tex)
    if (t) glDeleteTextures(1, &t);
  fbo_ = color_tex_ = id_tex_ = bary_tex_ = depth_tex_ = coverage_tex_ = 0;
  target_width_ = target_height_ = 0;
}

Status GpuRenderer::set_scene(const Scene& scene) {
  if (Status st = validate(scene); !st) return st;
  if (scene.lights.size() > size_t(kMaxLights))
    return make_error((scene.name.empty() ? std::string("scene") : scene.name) + ": " +
                      std::to_string(scene.lights.size()) + " lights, the GPU renderer supports at most " +
                      std::to_string(kMaxLights));
  const WorldGeometry world = flatten(scene);
  const size_t n = world.triangles.size();
  if (n * 3 > size_t(std::numeric_limits<GLint>::max()))
    return make_error("scene: " + std::to_string(n) + " triangles are too many for one vertex buffer");

  // Expand to three vertices per triangle, with the triangle's normal and edges.
  const std::vector<Vertex> vertices = expand_vertices(world);

  // One draw per run of consecutive triangles with the same material.
  draws_.clear();
  for (size_t t = 0; t < n;) {
    size_t end = t + 1;
    while (end < n && world.triangle_material[end] == world.triangle_material[t]) ++end;
    draws_.push_back({GLint(t * 3), GLsizei((end - t) * 3), uint32_t(t), world.triangle_material[t]});
    t = end;
  }

  // Upload the vertices.
  glBindVertexArray(vao_);
  if (!vbo_) glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STATIC_DRAW);
  set_vertex_attributes();
  glBindVertexArray(0);

  // Upload the textures: RGB32F, linear, image row 0 first (uv (0, 0) = top-left, as
  // core/rlab/texture/texture.h), with core's mip chain as levels 1.. (built here when the scene
  // has none); sampled with texelFetch, so GL's filtering state is irrelevant.
  if (!textures_.empty()) glDeleteTextures(GLsizei(textures_.size()), textures_.data());
  textures_.assign(scene.textures.size(), 0);
  texture_levels_wrap_.assign(scene.textures.size(), Vec2(1.0f, 0.0f));
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    if (Status st = upload_texture(scene.textures[i], max_size, textures_[i], texture_levels_wrap_[i]); !st)
      return st;
  }
  glBindTexture(GL_TEXTURE_2D, 0);

  scene_ = Scene{};
  scene_.name = scene.name;
  scene_.materials = scene.materials;
  scene_.lights = scene.lights;
  scene_.ambient = scene.ambient;
  scene_.background = scene.background;
  triangle_count_ = n;
  has_scene_ = true;
  if (std::string e = take_gl_errors("GPU renderer: uploading the scene"); !e.empty()) return make_error(e);
  return ok_status();
}

Status GpuRenderer::ensure_targets(int width, int height, DepthFormat depth) {
  GLint max_size = 0, max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  max_size = std::min({max_size, max_viewport[0], max_viewport[1]});
  if (width > max_size || height > max_size)
    return make_error("--width/--height: " + std::to_string(width) + "x" + std::to_string(height) +
                      " exceeds the GPU's limit of " + std::to_string(max_size) + " per side");
  if (fbo_ && width == target_width_ && height == target_height_ && depth == target_depth_)
    return ok_status();
  release_targets();
  color_tex_ = make_target(GL_RGBA32F, GL_RGBA, GL_FLOAT, width, height);
  id_tex_ = make_target(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, width, height);
  bary_tex_ = make_target(GL_RG32F, GL_RG, GL_FLOAT, width, height);
  depth_tex_ = make_target(depth_internal_format(depth), GL_DEPTH_COMPONENT, GL_FLOAT, width, height);
  coverage_tex_ = make_target(GL_R32F, GL_RED, GL_FLOAT, width, height);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_tex_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, id_tex_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, bary_tex_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT3, GL_TEXTURE_2D, coverage_tex_, 0);  // msaa resolve only
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_tex_, 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, buffers);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (std::string e = take_gl_errors("GPU renderer: creating the render targets"); !e.empty()) {
    release_targets();
    return make_error(e + " (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  }
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release_targets();
    return make_error("GPU renderer: framebuffer incomplete (status 0x" + std::to_string(status) + ")");
  }
  target_width_ = width;
  target_height_ = height;
  target_depth_ = depth;
  return ok_status();
}

Status GpuRenderer::draw(const Camera& camera, const RenderSettings& settings, GLuint target, bool multisample) {
  const bool reversed = depth_is_reversed(settings.depth);
  if (reversed && !has_clip_control_)
    return make_error("--depth reversed: the GPU renderer needs OpenGL 4.5 (glClipControl)");

  // Fixed state: the window origin and depth range, facing, culling, depth test.
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  set_fixed_state(settings, upper_left_, has_clip_control_, reversed, multisample);

  // Clear: background colour, background id, (0, 0) barycentrics, far depth.
  clear_targets(scene_.background, reversed);

  // Per-frame uniforms: the view-projection shifted to the sample position, the lights.
  const Camera cam = effective_camera(camera, settings);
  const Mat4 view_projection = sample_view_projection(cam, settings, reversed);
  auto linked = this->program(normal_variant(settings), settings.interpolation, multisample);
  if (!linked) return make_error(linked.error());
  const GLuint program = *linked;
  glUseProgram(program);
  auto loc = [program](const char* name) { return glGetUniformLocation(program, name); };
  glUniformMatrix4fv(loc("u_view_projection"), 1, GL_FALSE, &view_projection[0][0]);
  set_frame_uniforms(program, cam, settings, scene_);
  const GLint loc_diffuse = loc("u_diffuse"), loc_specular = loc("u_specular"),
              loc_shininess = loc("u_shininess"), loc_has_texture = loc("u_has_texture"),
              loc_id_base = loc("u_id_base"), loc_levels = loc("u_levels"), loc_wrap = loc("u_wrap");

  // Draw the material runs in scene triangle order.
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vao_);
  for (const Draw& d : draws_) {
    const Material& m = scene_.materials[d.material];
    const Vec3 diffuse = settings.diffuse.value_or(m.diffuse);
    const Vec3 specular = settings.specular.value_or(m.specular);
    glUniform3fv(loc_diffuse, 1, &diffuse.x);
    glUniform3fv(loc_specular, 1, &specular.x);
    glUniform1f(loc_shininess, settings.shininess.value_or(m.shininess));
    const bool textured = m.diffuse_texture >= 0 && settings.textures;
    glUniform1i(loc_has_texture, textured ? 1 : 0);
    glBindTexture(GL_TEXTURE_2D, textured ? textures_[size_t(m.diffuse_texture)] : 0);
    const Vec2 lw = textured ? texture_levels_wrap_[size_t(m.diffuse_texture)] : Vec2(1.0f, 0.0f);
    glUniform1i(loc_levels, int(lw.x));
    glUniform1i(loc_wrap, int(lw.y));
    glUniform1ui(loc_id_base, d.first_triangle);
    glDrawArrays(GL_TRIANGLES, d.first_vertex, d.vertex_count);
  }
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  restore_default_state(has_clip_control_);
  if (std::string e = take_gl_errors("GPU renderer: draw"); !e.empty()) return make_error(e);
  return ok_status();
}

Status GpuRenderer::draw_frame(const Camera& camera, const RenderSettings& settings) {
  if (!is_multisampled(settings)) return draw(camera, settings, fbo_, false);
  if (Status st = draw(camera, settings, ms_.fbo, true); !st) return st;
  return resolve_->resolve(ms_, fbo_);  // draw() left GL's default clip control
}

Status GpuRenderer::prepare(const Camera& camera, const RenderSettings& settings) {
  if (!has_scene_) return make_error("GPU renderer: no scene (call set_scene first)");
  if (Status st = validate(settings); !st) return st;
  if (Status st = check_camera(effective_camera(camera, settings)); !st) return st;
  if (Status st = ensure_targets(settings.width, settings.height, settings.depth); !st) return st;
  if (!is_multisampled(settings)) return ok_status();
  if (Status st = check_msaa_samples(settings.samples, settings.depth); !st) return st;
  if (Status st = ensure_multisample_targets(ms_, settings.width, settings.height, settings.samples, settings.depth); !st)
    return st;
  if (!resolve_) {
    auto r = MultisampleResolve::create();
    if (!r) return make_error(r.error());
    resolve_ = std::make_unique<MultisampleResolve>(std::move(*r));
  }
  sample_positions_ = query_sample_positions(ms_);
  return ok_status();
}

Status GpuRenderer::render_to_textures(const Camera& camera, const RenderSettings& settings) {
  if (is_supersampled(settings))
    return make_error(std::string("--aa ") + to_string(settings.aa) +
                      ": the GPU renders supersampling patterns through render(), not into textures");
  if (Status st = prepare(camera, settings); !st) return st;
  return draw_frame(camera, settings);
}

Expected<Frame> GpuRenderer::render(const Camera& camera, const RenderSettings& settings, int frames) {
  frames = std::max(frames, 1);
  if (is_supersampled(settings)) return render_supersampled(camera, settings, frames);
  // Warm-up: the first draw with a new state makes llvmpipe JIT-compile its shaders and
  // allocate its tiles; it is not timed. Its GL_SAMPLES_PASSED gives depth_passed.
  glBeginQuery(GL_SAMPLES_PASSED, samples_query_);
  Status st = render_to_textures(camera, settings);
  glEndQuery(GL_SAMPLES_PASSED);
  if (!st) return make_error(st.error());
  GLuint samples = 0;
  glGetQueryObjectuiv(samples_query_, GL_QUERY_RESULT, &samples);

  // Timed frames: glFinish before (nothing queued) and after (all work done), median.
  std::vector<double> times;
  times.reserve(size_t(frames));
  for (int f = 0; f < frames; ++f) {
    glFinish();
    auto t0 = Clock::now();
    if (Status s = draw_frame(camera, settings); !s) return make_error(s.error());
    glFinish();
    times.push_back(ms_since(t0));
  }
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  const size_t m = sorted.size();
  const double median = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);

  Frame frame = read_frame(settings, is_multisampled(settings));
  if (std::string e = take_gl_errors("GPU renderer: readback"); !e.empty()) return make_error(e);
  if (settings.aa == AntiAliasing::msaa && settings.samples == 1) {
    // One sample at the pixel centre (core's 1 x 1 grid): no multisampling, core's outputs.
    DepthImage coverage(frame.width, frame.height);
    for (size_t i = 0; i < coverage.pixels.size(); ++i) coverage.pixels[i] = frame.ids.pixels[i] != kBackgroundId;
    frame.maps["coverage"] = std::move(coverage);
    frame.extra["samples"] = 1.0;
  }
  if (is_multisampled(settings)) {
    frame.extra["samples"] = double(settings.samples);
    frame.extra["gl_upper_left_origin"] = upper_left_ ? 1.0 : 0.0;
    for (size_t i = 0; i < sample_positions_.size(); ++i) {
      frame.extra["gl_sample_" + std::to_string(i) + "_x"] = double(sample_positions_[i].x);
      frame.extra["gl_sample_" + std::to_string(i) + "_y"] = double(sample_positions_[i].y);
    }
  }
  frame.counters.triangles_in = triangle_count_;
  frame.counters.depth_passed = samples;
  frame.times.total_ms = median;
  frame.extra["gl_frames"] = double(frames);
  frame.extra["gl_min_ms"] = sorted.front();
  return frame;
}

Expected<Frame> render_headless(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                int frames) {
  if (Status st = validate(settings); !st) return make_error(st.error());
  if (Status st = validate(scene); !st) return make_error(st.error());
  if (Status st = check_camera(effective_camera(camera, settings)); !st) return make_error(st.error());
  auto context = HeadlessContext::create();
  if (!context) return make_error(context.error());
  Expected<Frame> frame = make_error("");
  {
    auto renderer = GpuRenderer::create();
    if (!renderer) return make_error(renderer.error());
    if (Status st = (*renderer)->set_scene(scene); !st) return make_error(st.error());
    frame = (*renderer)->render(camera, settings, frames);
  }  // the renderer goes before its context
  return frame;
}

}  // namespace rlab::gl
