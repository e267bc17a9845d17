// Deferred shading of the visible samples with the shared shading function (shading.h).
//
// Conventions every algorithm (and the GPU reference) follows:
// - Two-sided lighting: the geometric normal Ng = normalize((p1 - p0) x (p2 - p0)); when
//   dot(Ng, eye - p) < 0 the triangle is seen from behind and the shading normal is
//   negated, so both faces are lit. (For a perspective camera this equals the screen-space
//   winding test, i.e. gl_FrontFacing.)
// - Flat normals: Ng. Per-pixel normals: the interpolated vertex normal, renormalised.
// - Gouraud (per-vertex) normals: the light sums sum_i I_i max(0, n.l_i) and
//   sum_i I_i max(0, n.b_i)^x are evaluated at the vertices (for n and for -n) and
//   interpolated perspective-correctly; d (possibly textured) and s multiply per pixel.
// - Textures (settings.textures on): the colour texture multiplies d; a normal map replaces
//   the per-pixel normal (tangent space, tangents per triangle from positions and uvs); a
//   bump map without a normal map tilts it (Blinn 1978). Filtering by
//   settings.texture_filter at the interpolated uv; trilinear takes its level from the
//   pixel's uv footprint (PixelFootprint). Gouraud shading lights the vertex normals, so
//   normal and bump maps only change per-pixel and flat shading.
#include <rlab/shading/shade_pass.h>

#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>
#include <rlab/shading/shade_cache.h>
#include <rlab/texture/texture.h>

#include <algorithm>
#include <limits>

namespace rlab {

namespace {

using MipChains = std::vector<std::vector<ColorImage>>;

TextureView texture_view(const Scene& scene, const RenderSettings& settings, int index,
                         const MipChains* built) {
  if (index < 0 || !settings.textures) return {};
  const Texture& t = scene.textures[size_t(index)];
  const bool own = !t.mips.empty() || !built || (*built)[size_t(index)].empty();
  return {&t.texels, own ? &t.mips : &(*built)[size_t(index)], t.wrap};
}

MaterialParams material_params(const Scene& scene, const RenderSettings& settings, uint32_t m,
                               const MipChains* built = nullptr) {
  const Material& mat = scene.materials[m];
  return {settings.diffuse.value_or(mat.diffuse), settings.specular.value_or(mat.specular),
          settings.shininess.value_or(mat.shininess),
          texture_view(scene, settings, mat.diffuse_texture, built),
          texture_view(scene, settings, settings.normal_maps ? mat.normal_texture : -1, built),
          texture_view(scene, settings, settings.normal_maps ? mat.bump_texture : -1, built), mat.bump_scale};
}

// Mip chains for the textures that came without one (a frame's worth of work; loaders and
// generators call build_mipmaps so this is rarely needed).
MipChains missing_mips(const Scene& scene, const RenderSettings& settings) {
  MipChains chains(scene.textures.size());
  if (!settings.textures || settings.texture_filter != TextureFilter::trilinear) return chains;
  for (size_t i = 0; i < scene.textures.size(); ++i)
    if (scene.textures[i].mips.empty()) chains[i] = build_mip_chain(scene.textures[i].texels);
  return chains;
}

using VertexLight = ShadeContext::VertexLight;

// Per-vertex light sums for Gouraud shading: [0] with the vertex normal, [1] with -normal.
std::vector<VertexLight> vertex_lighting(const std::vector<MaterialParams>& materials,
                                         const WorldGeometry& world, const Camera& camera,
                                         const ShadingSetup& setup, int threads) {
  std::vector<float> shininess(world.positions.size(), 1.0f);
  for (size_t t = 0; t < world.triangles.size(); ++t) {
    float x = materials[world.triangle_material[t]].x;
    shininess[world.triangles[t].x] = shininess[world.triangles[t].y] =
        shininess[world.triangles[t].z] = x;
  }
  std::vector<VertexLight> light(world.positions.size());
  const int64_t n = int64_t(world.positions.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t i = 0; i < n; ++i) {
    Vec3 p = world.positions[size_t(i)];
    Vec3 v = glm::normalize(camera.position - p);
    VertexLight& out = light[size_t(i)];
    for (int side = 0; side < 2; ++side) {
      Vec3 normal = side == 0 ? world.normals[size_t(i)] : -world.normals[size_t(i)];
      out.diffuse[side] = out.specular[side] = Vec3(0.0f);
      for (int k = 0; k < setup.light_count; ++k) {
        const Light& l = setup.lights[k];
        Vec3 dir = direction_to_light(l, p);
        out.diffuse[side] += l.intensity * lambert_factor(normal, dir);
        if (setup.model == ShadingModel::blinn_phong)
          out.specular[side] += l.intensity * blinn_phong_factor(normal, halfway_vector(dir, v),
                                                                 shininess[size_t(i)]);
      }
    }
  }
  return light;
}

}  // namespace

ShadingSetup shading_setup(const Scene& scene, const RenderSettings& settings) {
  ShadingSetup setup;
  setup.model = settings.shading;
  setup.use_ambient = settings.ambient;
  setup.ambient = settings.ambient_color.value_or(scene.ambient);
  setup.lights = scene.lights.data();
  setup.light_count = int(scene.lights.size());
  return setup;
}

PixelFootprint pixel_footprint(const Camera& camera, const RenderSettings& settings) {
  const float t = std::tan(0.5f * glm::radians(camera.fov_y_degrees));
  const float aspect = float(settings.width) / float(settings.height);
  const float k = settings.footprint_scale;
  return {camera.position, camera_forward(camera),
          camera_right(camera) * (k * 2.0f * t * aspect / float(settings.width)),
          camera_up(camera) * (k * -2.0f * t / float(settings.height))};
}

namespace {

// uv change to the neighbour pixel along step k (0: right, 1: down); +infinity when the
// neighbour's ray meets the plane behind the eye or not at all (beyond the horizon).
Vec2 uv_step(const ShadeContext::TriangleCache& t, int k, float w, float nd0, float dg1, float dg2) {
  const float ns = t.ns[k], nd1 = nd0 + ns;
  const Vec2 inf(std::numeric_limits<float>::infinity());
  if (!(nd0 * nd1 > 0.0f)) return inf;
  const float scale = w / nd1;
  const float b1 = scale * (nd0 * t.sg1[k] - ns * dg1), b2 = scale * (nd0 * t.sg2[k] - ns * dg2);
  const Vec2 duv = b1 * (t.uv1 - t.uv0) + b2 * (t.uv2 - t.uv0);
  return std::isfinite(duv.x) && std::isfinite(duv.y) ? duv : inf;
}

}  // namespace

void ShadeContext::prepare(TriangleCache& t, uint32_t triangle) const {
  if (t.id == triangle) return;
  t.id = triangle;
  t.tri = world_.triangles[triangle];
  t.p0 = world_.positions[t.tri.x];
  t.p1 = world_.positions[t.tri.y];
  t.p2 = world_.positions[t.tri.z];
  const Vec3 e1 = t.p1 - t.p0, e2 = t.p2 - t.p0;
  t.n = glm::cross(e1, e2);
  const float len = glm::length(t.n);
  t.ng = len > 0.0f ? t.n / len : Vec3(0, 0, 1);
  t.back = glm::dot(t.ng, camera_.position - t.p0) < 0.0f;
  t.uv0 = world_.uvs[t.tri.x];
  t.uv1 = world_.uvs[t.tri.y];
  t.uv2 = world_.uvs[t.tri.z];
  t.m = materials_[world_.triangle_material[triangle]];
  t.textured = t.m.color.level0 || t.m.normal.level0 || t.m.bump.level0;
  if (t.m.normal.level0 || t.m.bump.level0)
    t.tangents = triangle_tangents(t.p0, t.p1, t.p2, t.uv0, t.uv1, t.uv2);
  const float nn = glm::dot(t.n, t.n);
  t.g1 = glm::cross(e2, t.n) / nn;
  t.g2 = glm::cross(t.n, e1) / nn;
  const Vec3 steps[2] = {footprint_.step_x, footprint_.step_y};
  for (int k = 0; k < 2; ++k) {
    t.ns[k] = glm::dot(t.n, steps[k]);
    t.sg1[k] = glm::dot(steps[k], t.g1);
    t.sg2[k] = glm::dot(steps[k], t.g2);
  }
}

void ShadeContext::footprint(const TriangleCache& t, Vec3 p, Vec2& duv_dx, Vec2& duv_dy) const {
  const Vec3 d = p - footprint_.eye;
  const float depth = glm::dot(d, footprint_.forward);
  if (!(depth > 0.0f)) {
    duv_dx = duv_dy = Vec2(std::numeric_limits<float>::infinity());
    return;
  }
  const Vec3 d0 = d / depth;
  const float nd0 = glm::dot(t.n, d0), dg1 = glm::dot(d0, t.g1), dg2 = glm::dot(d0, t.g2);
  duv_dx = uv_step(t, 0, depth, nd0, dg1, dg2);
  duv_dy = uv_step(t, 1, depth, nd0, dg1, dg2);
}

SurfacePoint ShadeContext::surface_point(const TriangleCache& t, Vec2 bary) const {
  const Vec3 w{1.0f - bary.x - bary.y, bary.x, bary.y};
  SurfacePoint sp;
  sp.position = w.x * t.p0 + w.y * t.p1 + w.z * t.p2;
  sp.view = glm::normalize(camera_.position - sp.position);
  Vec3 n = t.ng;
  if (settings_.normals != NormalMode::flat) {
    n = w.x * world_.normals[t.tri.x] + w.y * world_.normals[t.tri.y] + w.z * world_.normals[t.tri.z];
    const float nl = glm::length(n);
    n = nl > 0.0f ? n / nl : t.ng;
  }
  sp.uv = w.x * t.uv0 + w.y * t.uv1 + w.z * t.uv2;
  sp.diffuse = t.m.d;
  if (t.textured) {
    const TextureFilter filter = settings_.texture_filter;
    if (filter == TextureFilter::trilinear) footprint(t, sp.position, sp.duv_dx, sp.duv_dy);
    auto lambda = [&](const TextureView& tex) {
      return mip_lambda(sp.duv_dx, sp.duv_dy, tex.level0->width, tex.level0->height);
    };
    if (t.m.color.level0) {
      const float l = lambda(t.m.color);
      sp.diffuse = t.m.d * sample_texture(t.m.color, sp.uv, l, filter);
      sp.mip_level = mip_level_used(t.m.color, l, filter);
    }
    if (t.m.normal.level0)
      n = apply_normal_map(n, t.tangents, sample_texture(t.m.normal, sp.uv, lambda(t.m.normal), filter));
    else if (t.m.bump.level0)
      n = apply_bump(n, t.tangents, height_gradient(t.m.bump, sp.uv, lambda(t.m.bump), filter, t.m.bump_scale));
  }
  sp.normal = t.back ? -n : n;
  sp.specular = t.m.s;
  sp.shininess = t.m.x;
  return sp;
}

SurfacePoint surface_point(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                           const RenderSettings& settings, uint32_t triangle, Vec2 bary) {
  const ShadeContext context(scene, world, camera, settings, false);
  ShadeContext::TriangleCache cache;
  context.prepare(cache, triangle);
  return context.surface_point(cache, bary);
}

ShadeContext::ShadeContext(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                           const RenderSettings& settings, bool vertex_lighting)
    : scene_(scene),
      world_(world),
      camera_(camera),
      settings_(settings),
      setup_(shading_setup(scene, settings)),
      footprint_(pixel_footprint(camera, settings)),
      mips_(missing_mips(scene, settings)),
      gouraud_(settings.normals == NormalMode::vertex && settings.shading != ShadingModel::flat_color) {
  // Once per material, not once per triangle prepare() meets (mips_ is final here).
  for (uint32_t m = 0; m < uint32_t(scene.materials.size()); ++m)
    materials_.push_back(material_params(scene, settings, m, &mips_));
  const int threads = thread_count(settings.threads);
  if (gouraud_ && vertex_lighting)
    vertex_light_ = rlab::vertex_lighting(materials_, world, camera, setup_, threads);
}

ShadeContext::~ShadeContext() = default;

Vec3 ShadeContext::shade(uint32_t triangle, Vec2 bary, uint32_t light_mask) const {
  TriangleCache cache;
  prepare(cache, triangle);
  return shade(cache, bary, light_mask);
}

Vec3 ShadeContext::shade(const TriangleCache& t, Vec2 bary, uint32_t light_mask) const {
  return light(t, surface_point(t, bary), bary, light_mask);
}

Vec3 ShadeContext::light(const TriangleCache& t, const SurfacePoint& sp, Vec2 bary, uint32_t light_mask) const {
  if (!gouraud_)
    return rlab::shade(setup_, sp.position, sp.normal, sp.view, sp.diffuse, sp.specular,
                       sp.shininess, light_mask);
  const Vec3 w{1.0f - bary.x - bary.y, bary.x, bary.y};
  const int side = t.back;
  const VertexLight &a = vertex_light_[t.tri.x], &b = vertex_light_[t.tri.y], &c = vertex_light_[t.tri.z];
  Vec3 diffuse = w.x * a.diffuse[side] + w.y * b.diffuse[side] + w.z * c.diffuse[side];
  Vec3 specular = w.x * a.specular[side] + w.y * b.specular[side] + w.z * c.specular[side];
  return (setup_.use_ambient ? setup_.ambient : Vec3(0.0f)) + sp.diffuse * diffuse +
         sp.specular * specular;
}

void shade_rows(const ShadeContext& context, Frame& frame, int y0, int y1,
                const Image<uint32_t>* visible_lights) {
  const int width = frame.width;
  const Vec3 background = context.background();
  ShadeContext::TriangleCache cache;
  for (int y = y0; y <= y1; ++y) {
    const uint32_t* ids = &frame.ids.at(0, y);
    const Vec2* bary = &frame.bary.at(0, y);
    Vec3* color = &frame.color.at(0, y);
    for (int x = 0; x < width;) {
      const uint32_t id = ids[x];
      int end = x + 1;  // the run of pixels that see the same triangle
      while (end < width && ids[end] == id) ++end;
      if (id == kBackgroundId) {
        std::fill(color + x, color + end, background);
      } else {
        context.prepare(cache, id);
        if (visible_lights || !context.shade_span(cache, bary + x, end - x, color + x))
          for (int i = x; i < end; ++i)
            color[i] = context.shade(cache, bary[i], visible_lights ? visible_lights->at(i, y) : ~0u);
      }
      x = end;
    }
  }
}

namespace {
}  // namespace

BandShader::BandShader(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                       const RenderSettings& settings, Frame& frame, int width, int height)
    : context_(scene, world, camera, settings),
      frame_(frame),
      threads_(thread_count(settings.threads)) {
  frame.color = ColorImage::uninitialized(width, height);  // every pixel shaded by a band
}

std::function<void(int, int)> BandShader::band_done() {
  return [this](int y0, int y1) {
    const auto t = Clock::now();
    shade_rows(context_, frame_, y0, y1);
    ns_ += ns_since(t);
  };
}

void BandShader::finish(Frame& frame) const {
  frame.times.shade_ms = double(ns_.load()) / 1e6 / double(threads_);
  frame.times.raster_ms = std::max(0.0, frame.times.raster_ms - frame.times.shade_ms);
}

void shade_frame(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                 const RenderSettings& settings, Frame& frame,
                 const Image<uint32_t>* visible_lights) {
  auto t0 = Clock::now();
  const int threads = thread_count(settings.threads);
  const ShadeContext context(scene, world, camera, settings);
  frame.color = ColorImage::uninitialized(frame.width, frame.height);  // every pixel written below
  const int height = frame.height;
  constexpr int kBlockRows = 8;
  const int blocks = (height + kBlockRows - 1) / kBlockRows;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int block = 0; block < blocks; ++block)
    shade_rows(context, frame, block * kBlockRows, std::min(height, (block + 1) * kBlockRows) - 1,
               visible_lights);
  frame.times.shade_ms = ms_since(t0);
}

}  // namespace rlab
