// The GPU reference renderer (app/gl) against core's z-buffer: the same scene, camera and
// settings must give the same coverage and triangle ids (up to pixels the two fill rules /
// snapping decide differently), the same colour within 2/255 after sRGB encoding where
// both see the same triangle, and the same depth within a tolerance (see kDepthTolerance).
// Anti-aliasing: GPU msaa against the analytic coverage of half-covered edges and against
// core's msaa where the sample positions are the same; supersampling passes against core's;
// error against core's 16 x 16 reference falling with the samples. Trilinear filtering:
// the GPU's level of detail equals core's on every pixel of `checker`.
// Each case is reported as skipped (test_support.h) when no EGL context can be created.
#include "../test_support.h"

#include "cli_support.h"

#include "gl/gpu_renderer.h"
#include "gl/headless_context.h"
#include "gl/multisample.h"
#include "gl/photosphere_gl.h"

#include <rlab/base/render.h>
#include <rlab/image/metrics.h>
#include <rlab/panorama/photosphere.h>
#include <rlab/sampling/sampling.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>
#include <rlab/shading/shade_pass.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

namespace {

using namespace rlab;

// One context and renderer for the whole suite (contexts are cheap, shader compiles less so).
// Only a missing EGL context is a reason to skip: once a context exists, GpuRenderer::create()
// must succeed, and its failure is a failure of every case (gpu_available() REQUIREs it).
struct Gpu {
  std::unique_ptr<gl::HeadlessContext> context;
  std::unique_ptr<gl::GpuRenderer> renderer;
  std::string context_error;   // HeadlessContext::create()'s, when there is no context
  std::string renderer_error;  // GpuRenderer::create()'s, with a context
};

Gpu& gpu() {
  static Gpu g = [] {
    Gpu r;
    auto ctx = gl::HeadlessContext::create();
    if (!ctx) {
      r.context_error = ctx.error();
      return r;
    }
    r.context = std::move(*ctx);
    auto renderer = gl::GpuRenderer::create();
    if (!renderer) {
      r.renderer_error = renderer.error();
      return r;
    }
    r.renderer = std::move(*renderer);
    return r;
  }();
  return g;
}

// False (the case skips) only when no EGL context can be created; with a context, a renderer
// that fails to build is a failure of the calling case, with GpuRenderer::create()'s error.
bool gpu_available() {
  if (gpu().context == nullptr) return false;
  REQUIRE_MESSAGE(gpu().renderer != nullptr,
                  "an EGL context exists but GpuRenderer::create() failed: " << gpu().renderer_error);
  return true;
}
std::string no_gpu_reason() { return std::string("no GL context: ").append(gpu().context_error); }

// Per-pixel agreement of a GPU frame with a CPU frame.
struct Agreement {
  size_t pixels = 0;
  size_t covered = 0;          // covered in the CPU frame
  size_t coverage_diff = 0;    // covered in one frame only
  size_t id_diff = 0;          // covered in both, different triangles
  size_t same = 0;             // covered in both by the same triangle
  int color_max = 0;           // largest sRGB 8-bit code difference, any channel, on `stable`
  size_t stable = 0;           // `same` pixels whose colour is well conditioned (see compare)
  int sensitive_color_max = 0;   // the same on the other `same` pixels
  size_t sensitive_over = 0;     // of those, how many differ by more than 2 codes
  size_t skipped_affine_clipped = 0;  // affine + near-clipped: GL and core define it differently
  int background_color_max = 0;  // on pixels background in both
  double depth_max = 0;        // largest |d_gpu - d_cpu| on `same`
  double depth_ratio = 0;      // largest |d_gpu - d_cpu| / depth tolerance on `same`
  double bary_max = 0;         // largest barycentric difference on `same`
  double bary_ratio = 0;       // largest barycentric difference / bary tolerance
  int shade_max = 0;           // GPU colour vs core's shade_frame at the GPU's own (id, bary),
                               // on `same` pixels except minified texture (GL interpolates uv
                               // as its own varying, core as sum b_i uv_i: the float rounding
                               // of the two, times a minified texture's frequency, can cross a
                               // texel edge)

  double mismatch_fraction() const {
    return covered ? double(coverage_diff + id_diff) / double(covered) : double(coverage_diff);
  }
  std::string str() const {
    std::ostringstream s;
    s << "covered " << covered << "/" << pixels << ", coverage diff " << coverage_diff << ", id diff "
      << id_diff << " (" << 100.0 * mismatch_fraction() << "% of covered); colour max " << color_max
      << "/255 on " << stable << " stable px, " << sensitive_color_max << "/255 on " << (same - stable)
      << " sensitive px (" << sensitive_over << " > 2); background max " << background_color_max
      << "; depth max " << depth_max << " (" << depth_ratio << " x tolerance); bary max " << bary_max
      << " (" << bary_ratio << " x tolerance); same-point shading max " << shade_max << "/255";
    if (skipped_affine_clipped) s << "; " << skipped_affine_clipped << " px affine+clipped not compared";
    return s.str();
  }
};

// The analytic projection of one scene triangle (in double): for a pixel, the barycentrics
// (perspective-correct by 2D homogeneous rasterization, Olano and Greer 1997, valid for
// vertices behind the eye too; or screen-space affine), the window depth, and uv.
struct AnalyticTriangle {
  glm::dmat3 inv_m;         // inverse of the columns (x_i, y_i, w_i) of the clip vertices
  glm::dvec4 clip[3];
  glm::dvec2 uv[3];
  glm::dmat3 inv_screen;    // inverse of the columns (x_i / w_i, y_i / w_i, 1), affine mode
  bool clipped = false;     // some vertex has w < near: core and GL clip it
  int texture = -1;
};

struct Analytic {
  const Scene* scene;
  WorldGeometry world;
  glm::dmat4 view_projection;
  int width, height;
  bool reversed, affine;
  float near_plane;

  AnalyticTriangle triangle(uint32_t id) const {
    AnalyticTriangle t;
    glm::uvec3 tri = world.triangles[id];
    glm::dmat3 m, s;
    for (int i = 0; i < 3; ++i) {
      t.clip[i] = view_projection * glm::dvec4(glm::dvec3(world.positions[tri[i]]), 1.0);
      t.uv[i] = glm::dvec2(world.uvs[tri[i]]);
      m[i] = glm::dvec3(t.clip[i].x, t.clip[i].y, t.clip[i].w);
      s[i] = glm::dvec3(t.clip[i].x / t.clip[i].w, t.clip[i].y / t.clip[i].w, 1.0);
      t.clipped |= t.clip[i].w < double(near_plane);
    }
    t.inv_m = glm::inverse(m);
    t.inv_screen = glm::inverse(s);
    t.texture = scene->materials[world.triangle_material[id]].diffuse_texture;
    return t;
  }
  // Barycentrics and window depth at window point (x, y) (row 0 at the top, continuous).
  void eval(const AnalyticTriangle& t, double x, double y, glm::dvec3& b, double& d) const {
    glm::dvec3 ndc(2.0 * x / width - 1.0, 1.0 - 2.0 * y / height, 1.0);
    glm::dvec3 q = t.inv_m * ndc;
    glm::dvec3 persp = q / (q.x + q.y + q.z);
    double z = 0, w = 0;
    for (int i = 0; i < 3; ++i) z += persp[i] * t.clip[i].z, w += persp[i] * t.clip[i].w;
    d = reversed ? z / w : 0.5 * z / w + 0.5;
    b = affine ? t.inv_screen * ndc : persp;
  }
};

Analytic make_analytic(const Scene& scene, const Camera& camera, const RenderSettings& s) {
  Analytic a;
  a.scene = &scene;
  a.world = flatten(scene);
  Camera c = effective_camera(camera, s);
  a.reversed = depth_is_reversed(s.depth);
  a.affine = s.interpolation == Interpolation::affine;
  a.width = s.width;
  a.height = s.height;
  a.near_plane = c.near_plane;
  a.view_projection = glm::dmat4(projection_matrix(c, float(s.width) / float(s.height),
                                                   a.reversed ? DepthConvention::reversed : DepthConvention::standard) *
                                 view_matrix(c));
  return a;
}

// Tolerances. Both renderers snap window coordinates to the same 1/256-pixel grid, but
// round independently (core: lround of its float window position; llvmpipe: its own float
// viewport transform), so a vertex may land one step (1/256 px) apart in x and in y. A
// plane through the three vertices then moves by at most (|f_x| + |f_y|) / 256 at a point
// inside the triangle (its barycentric weights sum to 1), for f the depth or a barycentric
// coordinate, with f_x, f_y its screen derivatives (here by central differences of the
// analytic function, in double). On top: float rounding, 8 ulp of 1 for depth (both
// evaluate d in float: ~2^-24 per operation) and 2e-5 for barycentrics (a handful of float
// operations on values <= 1, plus the perspective division); and one code of the unorm
// formats (both round d (2^bits - 1) to nearest, so a d near a code boundary may round
// either way).
// Colour is compared strictly (<= 2 codes) where it is well conditioned: the barycentric
// tolerance is below 1e-3 (the triangle spans more than ~4 pixels, so a 1/256-pixel
// shift cannot move the interpolated normal or position by more than 0.1%) and, if
// textured, the texture is not minified (uv footprint below one texel per pixel, where
// a shift of a few hundredths of a pixel cannot jump to an unrelated texel). The other
// pixels ("sensitive") are reported; see check_agreement.
Agreement compare(const Frame& cpu, const Frame& gpu, const Frame& same_point, const Scene& scene,
                  const Camera& camera,
                  const RenderSettings& settings) {
  REQUIRE(cpu.width == gpu.width);
  REQUIRE(cpu.height == gpu.height);
  const Analytic an = make_analytic(scene, camera, settings);
  const double scale = depth_scale(settings.depth);  // one stored code: 1 / (2^bits - 1)
  const double code = scale != 1.0 ? 1.0 / scale : 0.0;
  Agreement a;
  a.pixels = size_t(cpu.width) * size_t(cpu.height);
  uint32_t cached_id = kBackgroundId;
  AnalyticTriangle tri;
  for (int y = 0; y < cpu.height; ++y) {
    for (int x = 0; x < cpu.width; ++x) {
      uint32_t ic = cpu.ids.at(x, y), ig = gpu.ids.at(x, y);
      bool cc = ic != kBackgroundId, cg = ig != kBackgroundId;
      a.covered += cc;
      int diff = 0;
      for (int c = 0; c < 3; ++c)
        diff = std::max(diff, std::abs(int(encode_srgb8(cpu.color.at(x, y)[c])) -
                                       int(encode_srgb8(gpu.color.at(x, y)[c]))));
      if (!cc && !cg) {
        a.background_color_max = std::max(a.background_color_max, diff);
        continue;
      }
      if (cc != cg) {
        a.coverage_diff++;
        continue;
      }
      if (ic != ig) {
        a.id_diff++;
        continue;
      }
      a.same++;
      if (ic != cached_id) {
        tri = an.triangle(ic);
        cached_id = ic;
      }
      // Analytic derivatives at the pixel centre.
      const double px = x + 0.5, py = y + 0.5;
      glm::dvec3 bl, br, bu, bd;
      double dl, dr, du, dd;
      an.eval(tri, px - 1, py, bl, dl);
      an.eval(tri, px + 1, py, br, dr);
      an.eval(tri, px, py - 1, bu, du);
      an.eval(tri, px, py + 1, bd, dd);
      const double depth_tol =
          8.0 * std::ldexp(1.0, -24) + 0.5 * (std::abs(dr - dl) + std::abs(dd - du)) / 256.0 + code;
      const glm::dvec3 bgrad = 0.5 * (glm::abs(br - bl) + glm::abs(bd - bu));
      const double bary_tol = 2e-5 + std::max(bgrad.y, bgrad.z) / 256.0;

      const double ddiff = std::abs(double(cpu.depth.at(x, y)) - gpu.depth.at(x, y));
      a.depth_max = std::max(a.depth_max, ddiff);
      a.depth_ratio = std::max(a.depth_ratio, ddiff / depth_tol);
      if (an.affine && tri.clipped) {
        a.skipped_affine_clipped++;
        continue;
      }
      Vec2 db = glm::abs(cpu.bary.at(x, y) - gpu.bary.at(x, y));
      double bdiff = std::max(db.x, db.y);
      a.bary_max = std::max(a.bary_max, bdiff);
      a.bary_ratio = std::max(a.bary_ratio, bdiff / bary_tol);

      bool minified = false;
      if (tri.texture >= 0) {
        const ColorImage& tex = scene.textures[size_t(tri.texture)].texels;
        auto uv_at = [&](const glm::dvec3& b) { return b.x * tri.uv[0] + b.y * tri.uv[1] + b.z * tri.uv[2]; };
        glm::dvec2 ux = 0.5 * (uv_at(br) - uv_at(bl)), uy = 0.5 * (uv_at(bd) - uv_at(bu));
        double footprint = std::max(std::abs(ux.x) * tex.width + std::abs(ux.y) * tex.height,
                                    std::abs(uy.x) * tex.width + std::abs(uy.y) * tex.height);
        minified = footprint > 1.0;
      }
      int shade_diff = 0;
      for (int c = 0; c < 3; ++c)
        shade_diff = std::max(shade_diff, std::abs(int(encode_srgb8(same_point.color.at(x, y)[c])) -
                                                   int(encode_srgb8(gpu.color.at(x, y)[c]))));
      if (!minified) a.shade_max = std::max(a.shade_max, shade_diff);
      if (bary_tol < 1e-3 && !minified) {
        a.stable++;
        a.color_max = std::max(a.color_max, diff);
      } else {
        a.sensitive_color_max = std::max(a.sensitive_color_max, diff);
        a.sensitive_over += diff > 2;
      }
    }
  }
  return a;
}

struct Run {
  Frame cpu, gpu;
  Agreement agreement;
};

Run run_both(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  Run r;
  RenderSettings cpu_settings = settings;
  cpu_settings.algorithm = "zbuffer";
  auto cpu = rlab::render(scene, camera, cpu_settings);
  REQUIRE_MESSAGE(cpu.ok(), (cpu.ok() ? "" : cpu.error()));
  Status st = gpu().renderer->set_scene(scene);
  REQUIRE_MESSAGE(st.ok(), (st.ok() ? "" : st.error()));
  auto g = gpu().renderer->render(camera, settings);
  REQUIRE_MESSAGE(g.ok(), (g.ok() ? "" : g.error()));
  r.cpu = std::move(*cpu);
  r.gpu = std::move(*g);
  // Shading alone: core's shade pass at the GPU's visible points (its ids and barycentrics)
  // must give the GPU's colour (compare() checks it where the colour is well conditioned).
  Frame same_point = r.gpu;
  shade_frame(scene, flatten(scene), effective_camera(camera, settings), settings, same_point);
  r.agreement = compare(r.cpu, r.gpu, same_point, scene, camera, settings);
  return r;
}

// The acceptance bounds of the suite, checked on every comparison.
void check_agreement(const Agreement& a, const std::string& what) {
  INFO(what << ": " << a.str());
  MESSAGE(what << ": " << a.str());
  CHECK(a.mismatch_fraction() < 0.001);
  CHECK(a.color_max <= 2);
  CHECK(a.shade_max <= 2);
  // Sensitive pixels (sub-pixel triangles, minified or high-contrast textures) may differ
  // more: a barycentric difference within tolerance moves uv by up to ~0.05 texel on the
  // test floors, a full black-to-white step on a checker edge. A gross error (a flipped
  // texture, a wrong normal) would change most of them; 2% catches it.
  CHECK(double(a.sensitive_over) <= 0.02 * double(a.same));
  CHECK(a.background_color_max == 0);
  CHECK(a.depth_ratio <= 1.0);
  CHECK(a.bary_ratio <= 1.0);
}

std::string describe(const RenderSettings& s) {
  return std::string(to_string(s.shading)) + "/" + to_string(s.normals) + "/" + to_string(s.depth) + "/" +
         to_string(s.interpolation) + (s.cull_backfaces ? "/cull" : "") + " " + std::to_string(s.width) + "x" +
         std::to_string(s.height);
}

// Every combination of the settings the GPU path implements, a few at a time.
std::vector<RenderSettings> settings_matrix(int width, int height) {
  std::vector<RenderSettings> all;
  RenderSettings base;
  base.width = width;
  base.height = height;
  for (ShadingModel m : {ShadingModel::blinn_phong, ShadingModel::lambert, ShadingModel::flat_color})
    for (NormalMode n : {NormalMode::pixel, NormalMode::vertex, NormalMode::flat}) {
      if (m == ShadingModel::flat_color && n != NormalMode::pixel) continue;
      RenderSettings s = base;
      s.shading = m;
      s.normals = n;
      all.push_back(s);
    }
  for (DepthFormat d : {DepthFormat::unorm24, DepthFormat::unorm16, DepthFormat::float32_reversed}) {
    RenderSettings s = base;
    s.depth = d;
    all.push_back(s);
  }
  RenderSettings s = base;
  s.interpolation = Interpolation::affine;
  all.push_back(s);
  s = base;
  s.ambient = false;
  s.shininess = 8.0f;
  s.specular = Vec3(0.5f);
  s.diffuse = Vec3(0.3f, 0.6f, 0.9f);
  all.push_back(s);
  return all;
}

Scene lit_scene(const std::string& name) {
  Scene s;
  s.name = name;
  Material m;
  m.diffuse = {0.7f, 0.5f, 0.3f};
  m.specular = Vec3(0.4f);
  m.shininess = 24.0f;
  s.materials.push_back(m);
  Light key;
  key.type = LightType::point;
  key.position = {2.0f, 3.0f, 4.0f};
  key.intensity = Vec3(0.7f);
  Light fill;
  fill.type = LightType::directional;
  fill.direction = {-0.3f, -0.2f, -1.0f};
  fill.intensity = {0.2f, 0.25f, 0.3f};
  s.lights = {key, fill};
  s.ambient = Vec3(0.05f);
  return s;
}

}  // namespace

TEST_CASE("gl headless context and renderer creation") {
  RLAB_SKIP_UNLESS(gpu().context != nullptr, no_gpu_reason());
  // With a context, the renderer (its shaders compiled and linked) must exist.
  REQUIRE_MESSAGE(gpu().renderer != nullptr, "GpuRenderer::create() failed: " << gpu().renderer_error);
  CHECK(gpu().context->make_current().ok());
  CHECK(!gpu().context->renderer_string().empty());
  CHECK(!gpu().context->version_string().empty());
  MESSAGE("GL_RENDERER: " << gpu().context->renderer_string() << ", GL_VERSION: " << gpu().context->version_string());
  CHECK(gpu().context->version() >= 33);
  CHECK(gpu().renderer->upper_left_origin() == (gpu().context->version() >= 45));
}

TEST_CASE("gl errors: no scene, too many lights, bad settings") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  auto fresh = gl::GpuRenderer::create();
  REQUIRE(fresh.ok());
  RenderSettings s;
  s.width = 16;
  s.height = 16;
  auto f = (*fresh)->render(Camera{}, s);
  REQUIRE(!f.ok());
  CHECK(f.error().find("no scene") != std::string::npos);

  Scene scene = lit_scene("many-lights");
  scene.meshes.push_back(make_triangle({-1, -1, 0}, {1, -1, 0}, {0, 1, 0}));
  scene.lights.assign(gl::kMaxLights + 1, Light{});
  Status st = (*fresh)->set_scene(scene);
  REQUIRE(!st.ok());
  CHECK(st.error().find("lights") != std::string::npos);

  scene.lights.resize(1);
  REQUIRE((*fresh)->set_scene(scene).ok());
  s.width = 0;
  f = (*fresh)->render(Camera{}, s);
  REQUIRE(!f.ok());
  CHECK(f.error().find("--width") != std::string::npos);
}

TEST_CASE("gl one triangle: hand-computed coverage, id, depth, colour") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  // Camera at the origin looking down -Z, 90 degree fov, square image: the plane z = -1
  // maps x, y in [-1, 1] onto the image. A triangle there covering the lower-left half
  // (below the diagonal from top-left to bottom-right) in flat-colour shading.
  Scene scene = lit_scene("triangle");
  scene.ambient = Vec3(0.0f);
  scene.materials[0].diffuse = Vec3(0.5f);
  scene.meshes.push_back(make_triangle({-2, -2, -1}, {2, -2, -1}, {-2, 2, -1}));
  Camera cam = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0f, 0.5f, 10.0f);
  RenderSettings s;
  s.width = 64;
  s.height = 64;
  s.shading = ShadingModel::flat_color;
  REQUIRE(gpu().renderer->set_scene(scene).ok());
  auto f = gpu().renderer->render(cam, s);
  REQUIRE(f.ok());
  // The hypotenuse x + y = 0 (NDC) runs through the centres of pixels (i, i) (row 0 at the
  // top): x_ndc + y_ndc = (x - y) / 32. It is the triangle's upper-right edge, neither a top
  // nor a left edge, so the top-left rule leaves those pixels out: covered iff x < y.
  // Window depth of z_eye = -1: d = f (w - n) / (w (f - n)) = 10 * 0.5 / 9.5.
  const float d = 10.0f * 0.5f / 9.5f;
  int wrong = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      bool inside = x < y;
      uint32_t id = f->ids.at(x, y);
      wrong += inside != (id == 0u);
      if (inside) {
        CHECK(f->depth.at(x, y) == doctest::Approx(d).epsilon(1e-6));
        CHECK(f->color.at(x, y).x == doctest::Approx(0.5f));
      } else {
        CHECK(id == kBackgroundId);
        CHECK(f->depth.at(x, y) == 1.0f);
        CHECK(f->color.at(x, y).x == doctest::Approx(scene.background.x));
      }
    }
  CHECK(wrong == 0);
  CHECK(f->depth_clear == 1.0f);
  CHECK(f->counters.triangles_in == 1);
  CHECK(f->counters.depth_passed == 64u * 63u / 2u);

  // Reversed-Z: the same pixels, d = n (f - w) / (w (f - n)) = 0.5 * 9 / 9.5, clear 0.
  s.depth = DepthFormat::float32_reversed;
  f = gpu().renderer->render(cam, s);
  REQUIRE(f.ok());
  CHECK(f->depth_clear == 0.0f);
  CHECK(f->depth.at(5, 40) == doctest::Approx(0.5f * 9.0f / 9.5f).epsilon(1e-6));
  CHECK(f->depth.at(40, 5) == 0.0f);

  // Back-face culling keeps the counter-clockwise (front) triangle ...
  s.depth = DepthFormat::float32;
  s.cull_backfaces = true;
  f = gpu().renderer->render(cam, s);
  REQUIRE(f.ok());
  CHECK(std::count(f->ids.pixels.begin(), f->ids.pixels.end(), 0u) == 64 * 63 / 2);
  // ... and removes it seen from behind. Without culling it is drawn: mirrored, so the
  // diagonal is now its upper-left edge, a left edge, and its 64 pixels are included.
  Camera behind = look_at({0, 0, -2}, {0, 0, -1}, {0, 1, 0}, 90.0f, 0.5f, 10.0f);
  s.depth = DepthFormat::float32;
  s.cull_backfaces = true;
  f = gpu().renderer->render(behind, s);
  REQUIRE(f.ok());
  CHECK(std::count(f->ids.pixels.begin(), f->ids.pixels.end(), kBackgroundId) == 64 * 64);
  s.cull_backfaces = false;
  f = gpu().renderer->render(behind, s);
  REQUIRE(f.ok());
  CHECK(std::count(f->ids.pixels.begin(), f->ids.pixels.end(), 0u) == 64 * 65 / 2);
}

TEST_CASE("gl vs zbuffer: two triangles tiling the screen (shared diagonal through pixel centres)") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  // A square image and a quad exactly filling the view: the diagonal runs through every
  // pixel centre on it, where only the top-left rule decides which triangle owns it.
  Scene scene = lit_scene("tiles");
  scene.meshes.push_back(make_quad({-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}));
  Camera cam = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0f, 0.1f, 10.0f);
  for (int size : {64, 255, 256}) {
    RenderSettings s;
    s.width = size;
    s.height = size;
    Run r = run_both(scene, cam, s);
    check_agreement(r.agreement, "tiles " + describe(s));
    CHECK(r.agreement.coverage_diff == 0);
    CHECK(r.agreement.id_diff == 0);
    CHECK(r.agreement.covered == size_t(size) * size_t(size));
  }
}

TEST_CASE("gl vs zbuffer: quad, sphere, settings matrix") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  Scene quad = lit_scene("quad");
  quad.meshes.push_back(make_quad({-1.2f, -0.8f, 0}, {1.1f, -0.9f, 0.2f}, {1.0f, 0.9f, 0.1f}, {-1.1f, 0.7f, -0.1f}));
  Scene sphere = lit_scene("sphere");
  sphere.meshes.push_back(make_uv_sphere(1.0f, 48, 24));
  Camera cam = look_at({0.4f, 0.3f, 3.2f}, {0, 0, 0}, {0, 1, 0}, 45.0f, 0.5f, 20.0f);
  for (const Scene* scene : {&quad, &sphere})
    for (const RenderSettings& s : settings_matrix(320, 180)) {
      Run r = run_both(*scene, cam, s);
      check_agreement(r.agreement, scene->name + " " + describe(s));
    }
  // Inside the sphere: every pixel sees a back face (two-sided lighting, flipped normals).
  Camera inside = look_at({0, 0, 0.2f}, {0.3f, 0.1f, -1}, {0, 1, 0}, 70.0f, 0.05f, 10.0f);
  RenderSettings s;
  s.width = 200;
  s.height = 150;
  for (NormalMode n : {NormalMode::pixel, NormalMode::vertex, NormalMode::flat}) {
    s.normals = n;
    Run r = run_both(sphere, inside, s);
    check_agreement(r.agreement, "inside sphere " + describe(s));
    CHECK(r.agreement.covered == size_t(s.width) * size_t(s.height));
  }
}

TEST_CASE("gl vs zbuffer: near-plane clipping and textures") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  // A long textured floor from under the camera to far away: crosses the near plane
  // (clipped) and repeats the checker many times (bilinear + repeat).
  Scene floor = lit_scene("floor");
  Mesh plane = make_plane({40.0f, 40.0f}, {20.0f, 20.0f}, 4);
  floor.meshes.push_back(plane);
  floor.textures.push_back(make_checkerboard(64, 8, Vec3(0.9f), Vec3(0.1f, 0.2f, 0.6f)));
  floor.materials[0].diffuse_texture = 0;
  floor.materials[0].diffuse = Vec3(1.0f);
  // Eye 0.05 above the floor, below the near rectangle's half height (0.1 tan 30 = 0.058),
  // so the floor crosses the near plane inside the view: its triangles are clipped.
  Camera cam = look_at({0.3f, 0.05f, 0.2f}, {0.0f, 0.05f, -5.0f}, {0, 1, 0}, 60.0f, 0.1f, 50.0f);
  for (Interpolation interp : {Interpolation::perspective, Interpolation::affine}) {
    RenderSettings s;
    s.width = 320;
    s.height = 200;
    s.interpolation = interp;
    Run r = run_both(floor, cam, s);
    // Affine interpolation of a near-clipped triangle is defined differently: core
    // interpolates affinely over each clipped sub-triangle from clip-space-interpolated
    // vertex values; GL computes noperspective values at the new vertices so that they are
    // affine over the unclipped triangle's window projection. compare() skips and counts
    // those pixels.
    check_agreement(r.agreement, "textured floor " + describe(s));
    CHECK(r.cpu.counters.triangles_clipped > 0);
  }
}

TEST_CASE("gl vs zbuffer: built-in scenes") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  for (const BuiltinSceneInfo& info : builtin_scenes()) {
    auto scene = make_builtin_scene(info.name);
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
    Camera cam = scene->camera ? *scene->camera : framing_camera(*scene);
    RenderSettings s;
    s.width = 480;
    s.height = 270;
    if (std::string(info.name) == "zfight") {
      // Two floors 1e-4 of the eye height apart: with standard float depth both renderers
      // z-fight (the lab's point), each in its own float rounding, so ids disagree on many
      // pixels; report it, and check agreement with reversed-Z, which resolves the gap.
      Run r = run_both(*scene, cam, s);
      MESSAGE("builtin zfight " << describe(s) << " (z-fighting, not compared): " << r.agreement.str());
      // The fight exists in both: the upper floor is nearer along every ray, yet where the
      // depths round equal the lower floor (drawn first, kept by less-than) shows.
      const WorldGeometry world = flatten(*scene);
      const int lower = world.triangle_material[0];  // the lower floor is the first mesh
      for (const Frame* f : {&r.cpu, &r.gpu}) {
        size_t covered = 0, lower_shows = 0;
        for (uint32_t id : f->ids.pixels) {
          if (id == kBackgroundId) continue;
          covered++;
          lower_shows += world.triangle_material[id] == lower;
        }
        MESSAGE(std::string(f == &r.cpu ? "core" : "gpu") << ": the lower floor shows on " << lower_shows << " of " << covered << " px");
        CHECK(covered > 0);
        CHECK(lower_shows * 50 > covered);  // measured: 10% (core), 13% (llvmpipe)
      }
      s.depth = DepthFormat::float32_reversed;
    }
    Run r = run_both(*scene, cam, s);
    check_agreement(r.agreement, std::string("builtin ") + info.name + " " + describe(s));
  }
}

TEST_CASE("gl vs zbuffer: back-face culling") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  // The GPU culls what GL calls back faces (clockwise in NDC; the hand-computed case above
  // checks that the front triangle survives). Core must cull the same triangles.
  Scene sphere = lit_scene("sphere");
  sphere.meshes.push_back(make_uv_sphere(1.0f, 48, 24));
  Scene quad = lit_scene("quad");
  quad.meshes.push_back(make_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}));
  Camera cam = look_at({0.4f, 0.3f, 3.2f}, {0, 0, 0}, {0, 1, 0}, 45.0f, 0.5f, 20.0f);
  RenderSettings s;
  s.width = 320;
  s.height = 180;
  s.cull_backfaces = true;
  for (const Scene* scene : {&quad, &sphere}) {
    Run r = run_both(*scene, cam, s);
    CHECK(r.gpu.ids.at(160, 90) != kBackgroundId);  // the front of the quad / sphere
    check_agreement(r.agreement, scene->name + " " + describe(s));
  }
}

TEST_CASE("gl vs zbuffer: the course's meshes") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  for (const char* file : {"stanford-bunny.glb", "spot.glb", "suzanne.glb", "cow.glb", "fandisk.glb"}) {
    std::string path = test::asset_model(file);
    auto scene = load_scene_file(path);
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
    Camera cam = scene->camera ? *scene->camera : framing_camera(*scene);
    for (const RenderSettings& s : {settings_matrix(640, 360)[0], settings_matrix(640, 360)[1],
                                    settings_matrix(640, 360)[8]}) {
      Run r = run_both(*scene, cam, s);
      check_agreement(r.agreement, std::string(file) + " " + describe(s));
    }
  }
}

TEST_CASE("gl render_headless one-shot") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  Scene scene = lit_scene("one-shot");
  scene.meshes.push_back(make_uv_sphere(1.0f, 16, 8));
  Camera cam = look_at({0, 0, 4}, {0, 0, 0});
  RenderSettings s;
  s.width = 96;
  s.height = 64;
  auto f = gl::render_headless(scene, cam, s);
  // The suite's own context is current on this thread; render_headless makes another one
  // current, so restore ours for the following cases.
  REQUIRE(gpu().context->make_current().ok());
  REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
  CHECK(f->width == 96);
  CHECK(f->ids.at(48, 32) != kBackgroundId);
  CHECK(f->ids.at(0, 0) == kBackgroundId);
  s.far_plane = -1.0f;
  auto bad = gl::render_headless(scene, cam, s);
  CHECK(!bad.ok());
}

// ---------------------------------------------------------------------------------------
// Multisampling and supersampling on the GPU (app/gl/multisample.h), and the trilinear
// level of detail against core's (shaders.cpp texture_lambda).

namespace {

// GL's sample offsets of an msaa frame in core's convention, and whether they are core's
// msaa pattern for the same count.
std::vector<Vec2> gl_offsets(const Frame& f) {
  std::vector<Vec2> out;
  for (Vec2 p : gl::recorded_sample_positions(f.extra))
    out.push_back(gl::sample_offset_from_gl(p, gl::recorded_upper_left_origin(f.extra)));
  return out;
}
bool same_offsets(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (glm::length(a[i] - b[i]) > 1e-6f) return false;
  return true;
}

Expected<Frame> gpu_render(const Scene& scene, const Camera& cam, const RenderSettings& s) {
  if (Status st = gpu().renderer->set_scene(scene); !st) return make_error(st.error());
  return gpu().renderer->render(cam, s);
}

// Largest sRGB code difference over channels; counts of covered same-id pixels over 2 codes.
struct CodeDiff {
  size_t compared = 0, over = 0, over_odd_rows = 0, over_odd_columns = 0;
  int max = 0;
};
CodeDiff code_diff_same_ids(const Frame& a, const Frame& b) {
  CodeDiff d;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (a.ids.at(x, y) == kBackgroundId || a.ids.at(x, y) != b.ids.at(x, y)) continue;
      int diff = 0;
      for (int c = 0; c < 3; ++c)
        diff = std::max(diff, std::abs(int(encode_srgb8(a.color.at(x, y)[c])) - int(encode_srgb8(b.color.at(x, y)[c]))));
      d.compared++;
      d.max = std::max(d.max, diff);
      if (diff > 2) {
        d.over++;
        d.over_odd_rows += y % 2;
        d.over_odd_columns += x % 2;
      }
    }
  return d;
}

// Mean and max |a - b| over channels of linear colour clamped to [0, 1], where mask is set.
struct LinearDiff {
  double mean = 0, max = 0;
  size_t pixels = 0;
};
LinearDiff linear_diff(const ColorImage& a, const ColorImage& b, const Image<uint8_t>& mask) {
  LinearDiff d;
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    if (!mask.pixels[i]) continue;
    d.pixels++;
    for (int c = 0; c < 3; ++c) {
      double e = std::abs(double(std::clamp(a.pixels[i][c], 0.0f, 1.0f)) - std::clamp(b.pixels[i][c], 0.0f, 1.0f));
      sum += e;
      d.max = std::max(d.max, e);
    }
  }
  d.mean = d.pixels ? sum / double(3 * d.pixels) : 0.0;
  return d;
}

}  // namespace

TEST_CASE("gl msaa: supported sample counts, GL's sample positions, unsupported counts refused") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const std::vector<int> allowed = gl::allowed_msaa_samples(DepthFormat::float32);
  std::string list;
  for (int n : allowed) list += " " + std::to_string(n);
  MESSAGE("GL_MAX_SAMPLES " << max_samples << "; --algo gl --aa msaa takes" << list);
  REQUIRE(allowed.front() == 1);
  for (int n : allowed) CHECK(n <= std::max(max_samples, 1));

  Scene scene = lit_scene("msaa-counts");
  scene.meshes.push_back(make_uv_sphere(1.0f, 16, 8));
  Camera cam = look_at({0, 0, 4}, {0, 0, 0});
  RenderSettings s;
  s.width = 64;
  s.height = 48;
  s.aa = AntiAliasing::msaa;
  // Every allowed count renders with exactly that many GL sample positions, each in the
  // pixel; core's pattern for 4 is the rotated grid, compared here.
  for (int n : allowed) {
    if (n == 1) continue;
    s.samples = n;
    auto f = gpu_render(scene, cam, s);
    REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
    const std::vector<Vec2> positions = gl::recorded_sample_positions(f->extra);
    REQUIRE(positions.size() == size_t(n));
    std::ostringstream text;
    for (Vec2 p : positions) {
      CHECK(p.x >= 0.0f);
      CHECK(p.x < 1.0f);
      CHECK(p.y >= 0.0f);
      CHECK(p.y < 1.0f);
      text << " (" << p.x << ", " << p.y << ")";
    }
    const bool same = same_offsets(gl_offsets(*f), sample_positions(AntiAliasing::msaa, n, 1));
    MESSAGE(n << " samples: GL_SAMPLE_POSITION" << text.str() << "; core's msaa pattern: " << std::string(same ? "the same" : "different"));
    CHECK(f->extra.at("samples") == double(n));
    CHECK(f->maps.count("coverage") == 1);
  }
  // One sample: core's 1 x 1 grid, the plain frame with a 0/1 coverage map.
  s.samples = 1;
  auto one = gpu_render(scene, cam, s);
  REQUIRE(one.ok());
  RenderSettings plain = s;
  plain.aa = AntiAliasing::none;
  auto none = gpu_render(scene, cam, plain);
  REQUIRE(none.ok());
  CHECK(one->color.pixels == none->color.pixels);
  CHECK(one->ids.pixels == none->ids.pixels);
  CHECK(one->extra.at("samples") == 1.0);
  CHECK(one->maps.at("coverage").at(32, 24) == 1.0f);  // the sphere
  CHECK(one->maps.at("coverage").at(0, 0) == 0.0f);
  // A count the GPU cannot do (the first square core accepts that the GPU does not offer).
  int unsupported = 0;
  for (int n : {4, 9, 16, 25, 36, 64, 256})
    if (std::find(allowed.begin(), allowed.end(), n) == allowed.end()) {
      unsupported = n;
      break;
    }
  REQUIRE(unsupported > 0);
  s.samples = unsupported;
  auto bad = gpu_render(scene, cam, s);
  REQUIRE(!bad.ok());
  MESSAGE("refused: " << bad.error());
  CHECK(bad.error().rfind("--samples: " + std::to_string(unsupported) + " ", 0) == 0);
  CHECK(bad.error().find("takes 1") != std::string::npos);
  CHECK(bad.error().find('\n') == std::string::npos);

  // The command line: one error line, exit code 1, no output folder.
  const auto dir = test::temp_dir("gl_msaa_refused");
  std::filesystem::remove_all(dir);
  auto run = test::run_renderlab("render --scene cycle --algo gl --aa msaa --samples " + std::to_string(unsupported) +
                                 " --width 64 --height 36 --out " + dir.string());
  CHECK(run.exit_code == 1);
  CHECK(test::line_count(run.err) == 1);
  CHECK(run.err.find("renderlab: error: --samples: " + std::to_string(unsupported)) == 0);
  CHECK(!std::filesystem::exists(dir));
}

TEST_CASE("gl msaa: render.json records GL's sample positions next to core's pattern") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  const std::vector<int> allowed = gl::allowed_msaa_samples(DepthFormat::float32);
  RLAB_SKIP_UNLESS(std::find(allowed.begin(), allowed.end(), 4) != allowed.end(),
                   "the GPU has no 4-sample multisampling");
  const auto dir = test::temp_dir("gl_msaa_json");
  auto run = test::run_renderlab("render --scene cycle --algo gl --aa msaa --samples 4 --width 96 --height 54 --out " +
                                 dir.string());
  REQUIRE_MESSAGE(run.exit_code == 0, run.err);
  std::ifstream in(dir / "render.json");
  nlohmann::json j = nlohmann::json::parse(in);
  REQUIRE(j.contains("multisample"));
  const nlohmann::json& m = j["multisample"];
  CHECK(m["samples"] == 4);
  REQUIRE(m["gl_sample_positions"].size() == 4);
  REQUIRE(m["offsets"].size() == 4);
  REQUIRE(m["core_msaa_offsets"].size() == 4);
  // The offsets are GL's positions moved to the pixel centre (y down with the upper-left
  // origin), and core's pattern is the rotated grid.
  for (int i = 0; i < 4; ++i) {
    CHECK(m["offsets"][i][0].get<double>() == doctest::Approx(m["gl_sample_positions"][i][0].get<double>() - 0.5));
    CHECK(std::abs(m["core_msaa_offsets"][i][0].get<double>()) < 0.5);
  }
  CHECK(m["core_msaa_offsets"][0][0].get<double>() == doctest::Approx(-0.125));
  CHECK(m["core_msaa_offsets"][0][1].get<double>() == doctest::Approx(-0.375));
  MESSAGE("render.json multisample: " << m.dump());
}

TEST_CASE("gl msaa: a half-covered analytic edge resolves to 0.5 in linear colour") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  const std::vector<int> allowed = gl::allowed_msaa_samples(DepthFormat::float32);
  RLAB_SKIP_UNLESS(allowed.size() >= 2, "the GPU has no multisampling");
  // Camera at the origin looking down -Z, 90 degrees, 64 x 64: the plane z = -1 maps
  // NDC = (x, y) and window (32 (x + 1), 32 (1 - y)). A white flat-colour rectangle on black
  // whose left edge runs through the centres of column 32 (x = 1/64) and whose top edge
  // through the centres of row 20 (y = 1 - 41/64): a sample at offset (dx, dy) from a pixel
  // centre on those lines is covered iff dx > 0 (column 32) or dy > 0 (row 20).
  Scene scene = lit_scene("edge");
  scene.background = Vec3(0.0f);
  scene.ambient = Vec3(0.0f);
  scene.materials[0].diffuse = Vec3(1.0f);
  const float left = 1.0f / 64.0f, top = 1.0f - 41.0f / 64.0f;
  scene.meshes.push_back(make_quad({left, -3, -1}, {3, -3, -1}, {3, top, -1}, {left, top, -1}));
  Camera cam = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0f, 0.5f, 10.0f);
  // The lower-left window origin renders the image upside down in the framebuffer, so GL's
  // pattern (the same in framebuffer coordinates) is mirrored in the image: the analytic
  // coverage from gl_offsets() (which accounts for it) must hold there too.
  auto lower_left = gl::GpuRenderer::create(gl::GpuOptions{false});
  REQUIRE(lower_left.ok());
  REQUIRE((*lower_left)->set_scene(scene).ok());
  REQUIRE(gpu().renderer->set_scene(scene).ok());
  for (gl::GpuRenderer* renderer : {gpu().renderer.get(), lower_left->get()}) {
    for (int n : allowed) {
      if (n == 1) continue;
      RenderSettings s;
      s.width = 64;
      s.height = 64;
      s.shading = ShadingModel::flat_color;
      s.aa = AntiAliasing::msaa;
      s.samples = n;
      auto f = renderer->render(cam, s);
      REQUIRE(f.ok());
      const std::vector<Vec2> offsets = gl_offsets(*f);
      REQUIRE(offsets.size() == size_t(n));
      // The analytic coverage of pixel (x, y): the fraction of its sample points inside.
      auto expected = [&](int x, int y) {
        int inside = 0;
        for (Vec2 o : offsets) {
          const float wx = float(x) + 0.5f + o.x, wy = float(y) + 0.5f + o.y;
          REQUIRE(wx != 32.5f);  // no sample exactly on an edge (the fill rule would decide)
          REQUIRE(wy != 20.5f);
          inside += wx > 32.5f && wy > 20.5f;
        }
        return float(inside) / float(n);
      };
      double worst = 0;
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          const float e = expected(x, y);
          worst = std::max(worst, double(std::abs(f->color.at(x, y).x - e)));
          CHECK(f->maps.at("coverage").at(x, y) == doctest::Approx(e));
          // Ids: sample 0's triangle (background where sample 0 is outside).
          const Vec2 o0 = offsets[0];
          const bool s0 = float(x) + 0.5f + o0.x > 32.5f && float(y) + 0.5f + o0.y > 20.5f;
          CHECK((f->ids.at(x, y) != kBackgroundId) == s0);
        }
      MESSAGE(n << " samples, " << std::string(renderer->upper_left_origin() ? "upper" : "lower")
                << "-left origin: largest |resolved - analytic coverage| " << worst);
      CHECK(worst < 1e-6);
      if (n == 4 && same_offsets(offsets, sample_positions(AntiAliasing::msaa, 4, 1))) {
        // The rotated grid has 2 of its 4 samples on each side of a line through the centre.
        CHECK(f->color.at(32, 40).x == 0.5f);
        CHECK(f->color.at(50, 20).x == 0.5f);
        CHECK(f->color.at(32, 20).x == 0.25f);  // the corner: one sample right and below
        CHECK(encode_srgb8(f->color.at(32, 40).x) == 188);  // linear 0.5, not sRGB code 128
      }
    }
  }
}

TEST_CASE("gl msaa vs zbuffer msaa: the same sample positions give the same edge pixels") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  const std::vector<int> allowed = gl::allowed_msaa_samples(DepthFormat::float32);
  for (const char* name : {"cycle", "shading", "checker"}) {
    auto scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    Camera cam = scene->camera ? *scene->camera : framing_camera(*scene);
    for (int n : allowed) {
      if (n == 1) continue;
      RenderSettings s;
      s.width = 480;
      s.height = 270;
      s.aa = AntiAliasing::msaa;
      s.samples = n;
      auto g = gpu_render(*scene, cam, s);
      REQUIRE(g.ok());
      if (!same_offsets(gl_offsets(*g), sample_positions(AntiAliasing::msaa, n, 1))) {
        MESSAGE(std::string(name) << " msaa " << n << ": GL's sample positions are not core's; not compared");
        continue;
      }
      RenderSettings cs = s;
      cs.algorithm = "zbuffer";
      auto c = rlab::render(*scene, cam, cs);
      REQUIRE(c.ok());
      // Visibility of sample 0 (ids) as in the single-sample comparison; the colour on
      // edge pixels (mixed coverage) and elsewhere.
      const IdMismatch ids = compare_ids(c->ids, g->ids);
      const Image<uint8_t> edges = edge_mask(c->ids);
      Image<uint8_t> interior = edges;
      for (auto& v : interior.pixels) v = !v;
      const LinearDiff e = linear_diff(g->color, c->color, edges), i = linear_diff(g->color, c->color, interior);
      const ErrorStats rmse = color_error(g->color, c->color);
      MESSAGE(std::string(name) << " msaa " << n << " gl vs zbuffer: ids differ on " << ids.differing << " + " << ids.coverage_differs
                   << " of " << ids.covered_both << " px; edge px " << e.pixels << ": mean |diff| " << e.mean << ", max "
                   << e.max << "; other px mean " << i.mean << ", max " << i.max << "; RMSE " << rmse.rmse);
      CHECK(double(ids.differing + ids.coverage_differs) < 0.001 * double(ids.covered_both));
      // Measured on llvmpipe 480x270 (cycle, shading, checker): edge mean <= 4.3e-5, other
      // mean <= 3.5e-5, RMSE <= 2.8e-4 (a few samples on edges decided differently by the
      // two fill rules; float rounding of the trilinear lookups on checker); ~10x margin.
      CHECK(e.mean < 5e-4);
      CHECK(i.mean < 3e-4);
      CHECK(rmse.rmse < 2e-3);
    }
  }
}

TEST_CASE("gl anti-aliasing: error against the 16x16 reference falls with the samples (cycle)") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  auto scene = make_builtin_scene("cycle");
  REQUIRE(scene.ok());
  Camera cam = scene->camera ? *scene->camera : framing_camera(*scene);
  RenderSettings s;
  s.width = 320;
  s.height = 180;
  RenderSettings ref = s;
  ref.aa = AntiAliasing::grid;
  ref.samples = 256;
  auto reference = rlab::render(*scene, cam, ref);
  REQUIRE(reference.ok());
  const Image<uint8_t> edges = edge_mask(reference->ids);
  auto error_of = [&](AntiAliasing aa, int n) {
    RenderSettings g = s;
    g.aa = aa;
    g.samples = n;
    auto f = gpu_render(*scene, cam, g);
    REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
    const ErrorStats whole = color_error(f->color, reference->color), edge = color_error(f->color, reference->color, &edges);
    MESSAGE("cycle gl " << std::string(to_string(aa)) << " " << n << ": RMSE " << whole.rmse << ", edge RMSE " << edge.rmse);
    return whole.rmse;
  };
  double previous = error_of(AntiAliasing::none, 1);
  for (int n : gl::allowed_msaa_samples(DepthFormat::float32)) {
    if (n == 1) continue;
    const double e = error_of(AntiAliasing::msaa, n);
    CHECK(e < 0.6 * previous);  // measured 320x180, 1 -> 4 samples: 0.0174 -> 0.0067
    previous = e;
  }
  // Supersampling by passes at core's positions: falls as well, grid 2x2 -> 4x4.
  const double grid4 = error_of(AntiAliasing::grid, 4), grid16 = error_of(AntiAliasing::grid, 16);
  CHECK(grid16 < 0.6 * grid4);  // measured 0.0061 -> 0.0022
}

TEST_CASE("gl supersampling passes vs zbuffer: core's positions, the same average") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  for (const char* name : {"cycle", "checker"}) {
    auto scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    Camera cam = scene->camera ? *scene->camera : framing_camera(*scene);
    for (auto [aa, n] : {std::pair{AntiAliasing::grid, 4}, std::pair{AntiAliasing::rotated, 4},
                         std::pair{AntiAliasing::jittered, 9}}) {
      RenderSettings s;
      s.width = 320;
      s.height = 180;
      s.aa = aa;
      s.samples = n;
      auto g = gpu_render(*scene, cam, s);
      REQUIRE(g.ok());
      RenderSettings cs = s;
      cs.algorithm = "zbuffer";
      auto c = rlab::render(*scene, cam, cs);
      REQUIRE(c.ok());
      const IdMismatch ids = compare_ids(c->ids, g->ids);
      const ErrorStats rmse = color_error(g->color, c->color);
      Image<uint8_t> all(s.width, s.height, 1);
      const LinearDiff d = linear_diff(g->color, c->color, all);
      const auto& cov_g = g->maps.at("coverage").pixels;
      const auto& cov_c = c->maps.at("coverage").pixels;
      double cov_max = 0;
      for (size_t i = 0; i < cov_g.size(); ++i) cov_max = std::max(cov_max, double(std::abs(cov_g[i] - cov_c[i])));
      MESSAGE(std::string(name) << " " << std::string(to_string(aa)) << " " << n << " gl passes vs zbuffer: RMSE " << rmse.rmse << ", mean |diff| "
                   << d.mean << ", ids differ on " << ids.differing + ids.coverage_differs << " px, coverage max diff "
                   << cov_max);
      CHECK(g->extra.at("samples") == double(n));
      CHECK(double(ids.differing + ids.coverage_differs) < 0.001 * double(ids.covered_both));
      // Measured: cycle RMSE <= 1.2e-8 (the same passes, summed in the same order), checker
      // (trilinear, per-sample footprint 1 / sqrt(N)) RMSE <= 1.7e-4, mean <= 5.9e-5; with
      // the whole pixel's footprint in the GPU passes checker gives RMSE 0.022-0.028.
      CHECK(d.mean < 3e-4);
      CHECK(rmse.rmse < 1e-3);
    }
  }
}

TEST_CASE("gl trilinear: the level of detail is core's on every row and column (checker)") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  auto scene = make_builtin_scene("checker");
  REQUIRE(scene.ok());
  Camera cam = scene->camera ? *scene->camera : framing_camera(*scene);
  for (auto [w, h] : {std::pair{480, 270}, std::pair{317, 203}}) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.texture_filter = TextureFilter::trilinear;
    RenderSettings cs = s;
    cs.algorithm = "zbuffer";
    auto c = rlab::render(*scene, cam, cs);
    REQUIRE(c.ok());
    auto g = gpu_render(*scene, cam, s);
    REQUIRE(g.ok());
    const CodeDiff d = code_diff_same_ids(*c, *g);
    MESSAGE("checker trilinear " << w << "x" << h << ": " << d.over << " of " << d.compared
                                 << " covered px differ by more than 2/255 (" << d.over_odd_rows << " on odd rows, "
                                 << d.over_odd_columns << " on odd columns), max " << d.max << "/255");
    // Before (lambda from dFdx / dFdy, level sizes from textureSize(u_texture, level)):
    // 480x270 had 1271 such pixels of 77759 (1223 on odd rows, up to 132/255 off), 317x203
    // 898 of 38672. Now (core's analytic footprint, level sizes from level 0): 0 of both,
    // max 1/255. The bound leaves room for lambda or uv rounding across a level or texel
    // boundary differently in float on another driver.
    CHECK(double(d.over) <= 1e-3 * double(d.compared));
    CHECK(d.max <= 16);
    CHECK(d.compared > size_t(w * h / 3));
  }
  // Multisampling shades once per pixel with the same footprint: the same agreement.
  if (gl::allowed_msaa_samples(DepthFormat::float32).size() > 1) {
    RenderSettings s;
    s.width = 480;
    s.height = 270;
    s.aa = AntiAliasing::msaa;
    s.samples = 4;
    auto g = gpu_render(*scene, cam, s);
    REQUIRE(g.ok());
    if (same_offsets(gl_offsets(*g), sample_positions(AntiAliasing::msaa, 4, 1))) {
      RenderSettings cs = s;
      cs.algorithm = "zbuffer";
      auto c = rlab::render(*scene, cam, cs);
      REQUIRE(c.ok());
      const CodeDiff d = code_diff_same_ids(*c, *g);
      MESSAGE("checker trilinear msaa 4: " << d.over << " of " << d.compared << " px differ by more than 2/255, max "
                                           << d.max);
      CHECK(double(d.over) <= 2e-3 * double(d.compared));
    }
  }
}

TEST_CASE("gl msaa vs zbuffer msaa: sample 0's depth in every depth format") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  const std::vector<int> allowed = gl::allowed_msaa_samples(DepthFormat::float32);
  RLAB_SKIP_UNLESS(std::find(allowed.begin(), allowed.end(), 4) != allowed.end(),
                   "the GPU has no 4-sample multisampling");
  auto scene = make_builtin_scene("cycle");
  REQUIRE(scene.ok());
  Camera cam = scene->camera ? *scene->camera : framing_camera(*scene);
  RenderSettings s;
  s.width = 320;
  s.height = 180;
  s.aa = AntiAliasing::msaa;
  s.samples = 4;
  // Sample 0's depth, resolved through gl_FragDepth into every format, against core's msaa
  // (its first sample) on pixels where both see the same triangle.
  for (DepthFormat d : {DepthFormat::float32, DepthFormat::unorm24, DepthFormat::unorm16, DepthFormat::float32_reversed}) {
    s.depth = d;
    auto g = gpu_render(*scene, cam, s);
    REQUIRE_MESSAGE(g.ok(), (g.ok() ? "" : g.error()));
    if (!same_offsets(gl_offsets(*g), sample_positions(AntiAliasing::msaa, 4, 1))) return;
    RenderSettings cs = s;
    cs.algorithm = "zbuffer";
    auto c = rlab::render(*scene, cam, cs);
    REQUIRE(c.ok());
    double depth_max = 0;
    size_t same = 0;
    for (size_t i = 0; i < c->ids.pixels.size(); ++i) {
      if (c->ids.pixels[i] == kBackgroundId || c->ids.pixels[i] != g->ids.pixels[i]) {
        if (c->ids.pixels[i] == kBackgroundId && g->ids.pixels[i] == kBackgroundId) CHECK(g->depth.pixels[i] == g->depth_clear);
        continue;
      }
      ++same;
      depth_max = std::max(depth_max, double(std::abs(c->depth.pixels[i] - g->depth.pixels[i])));
    }
    const ErrorStats rmse = color_error(g->color, c->color);
    MESSAGE("cycle msaa 4 depth " << std::string(to_string(d)) << ": " << same << " px, largest depth difference "
                                  << depth_max << ", colour RMSE " << rmse.rmse);
    CHECK(same > 4000);
    // Measured: 3.9e-6 (float32, unorm24, reversed: the two renderers' vertex snapping, as
    // without multisampling), 1.5e-5 (unorm16: one code).
    CHECK(depth_max <= (d == DepthFormat::unorm16 ? 2.0 / 65535.0 : 0.0) + 2e-5);
    CHECK(rmse.rmse < 2e-3);
  }
}


// The photosphere's fragment-shader lookup (app/gl/photosphere_gl.h) against core's CPU lookup:
// the same rays, levels and filters, so the pictures differ only by the GPU's filtering
// weights (8 bits of sub-texel position in llvmpipe) and float rounding.
TEST_CASE("gl photosphere: the GPU lookup equals the CPU one (seam, poles, magnified): smooth channels within 1 code, hard edges within 0.05 texel") {
  RLAB_SKIP_UNLESS(gpu_available(), no_gpu_reason());
  // Red: a hard checker of 16 texels (where the GPU's fixed-point filter weights show);
  // green and blue: smooth ramps (where a wrong ray, u, v or level would show).
  ColorImage image(1024, 512);
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 1024; ++i)
      image.at(i, j) = Vec3(float((i / 16 + j / 16) % 2), 0.5f + 0.5f * std::sin(i * 0.05f), float(j) / 511.0f);
  Expected<pano::Panorama> panorama = pano::make_panorama(image);
  REQUIRE(panorama.ok());
  auto gpu_photosphere = gl::GpuPhotosphere::create();
  REQUIRE_MESSAGE(gpu_photosphere.ok(), (gpu_photosphere.ok() ? "" : gpu_photosphere.error()));
  REQUIRE((*gpu_photosphere)->set_panorama(*panorama).ok());
  RenderSettings s;
  s.width = 320;
  s.height = 180;
  for (const Camera& camera : {look_at(Vec3(0), {0, 0, -1}), look_at(Vec3(0), {0.1f, 0, 1}),  // the seam
                               look_at(Vec3(0), {0, 1, 0.02f}, {0, 0, -1}, 100.0f),           // a pole
                               look_at(Vec3(0), {1, -0.3f, 0}, {0, 1, 0}, 20.0f)}) {          // magnified
    Expected<Frame> cpu = pano::render_photosphere(*panorama, camera, s);
    Expected<Frame> gpu = (*gpu_photosphere)->render(camera, s);
    REQUIRE(cpu.ok());
    REQUIRE_MESSAGE(gpu.ok(), (gpu.ok() ? "" : gpu.error()));
    float red_linear = 0.0f;
    int smooth_codes = 0;
    for (size_t i = 0; i < cpu->color.pixels.size(); ++i) {
      const Vec3 a = cpu->color.pixels[i], b = gpu->color.pixels[i];
      red_linear = std::max(red_linear, std::abs(a.x - b.x));
      for (int c = 1; c < 3; ++c) smooth_codes = std::max(smooth_codes, std::abs(int(encode_srgb8(a[c])) - int(encode_srgb8(b[c]))));
    }
    INFO("smooth channels: largest difference " << smooth_codes << " sRGB codes; the checker: " << red_linear
                                                << " in linear light across a 0 -> 1 edge");
    CHECK(smooth_codes <= 1);
    // Across a 0 -> 1 edge the difference is the GPU's position error in texels: llvmpipe's
    // atan and acos are accurate to about 1.5e-4 rad (measured: 0.025 texels of this
    // 1024-wide panorama), its filter weights to 8 bits (1/256). Half a tenth of a texel bounds both.
    CHECK(red_linear <= 0.05f);
  }
  gpu_photosphere->reset();  // while the suite's context is current
}
