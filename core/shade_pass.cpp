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
#include "shade_pass.h"

#include "texture.h"

#include <omp.h>

#include <chrono>
#include <limits>

namespace rlab {

namespace {

struct MaterialParams {
  Vec3 d, s;
  float x;
  TextureView color, normal, bump;  // level0 == nullptr: none
  float bump_scale;
};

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
          texture_view(scene, settings, mat.normal_texture, built),
          texture_view(scene, settings, mat.bump_texture, built), mat.bump_scale};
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

// The uv change from the shaded point p = eye + w d0 (dot(d0, forward) = 1) to where the
// ray eye + t (d0 + step) meets the triangle's plane (normal n): that point minus p is
// w (dot(n, d0) step - dot(n, step) d0) / dot(n, d0 + step), written so that no large
// coordinates cancel (uv of 100 and more on long floors). false when the ray meets the
// plane behind the eye or not at all.
bool uv_step(Vec3 d0, float w, Vec3 step, Vec3 e1, Vec3 e2, Vec3 n, Vec2 uv0, Vec2 uv1, Vec2 uv2,
             Vec2& duv) {
  const float nd0 = glm::dot(n, d0), ns = glm::dot(n, step), nd1 = nd0 + ns;
  if (!(nd0 * nd1 > 0.0f)) return false;
  const Vec3 dq = (w / nd1) * (nd0 * step - ns * d0);
  const float nn = glm::dot(n, n);
  const float b1 = glm::dot(glm::cross(dq, e2), n) / nn, b2 = glm::dot(glm::cross(e1, dq), n) / nn;
  duv = b1 * (uv1 - uv0) + b2 * (uv2 - uv0);
  return std::isfinite(duv.x) && std::isfinite(duv.y);
}

using VertexLight = ShadeContext::VertexLight;

// Per-vertex light sums for Gouraud shading: [0] with the vertex normal, [1] with -normal.
std::vector<VertexLight> vertex_lighting(const Scene& scene, const WorldGeometry& world,
                                         const Camera& camera, const RenderSettings& settings,
                                         const ShadingSetup& setup, int threads) {
  std::vector<float> shininess(world.positions.size(), 1.0f);
  for (size_t t = 0; t < world.triangles.size(); ++t) {
    float x = material_params(scene, settings, world.triangle_material[t]).x;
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
  return {camera.position, camera_forward(camera),
          camera_right(camera) * (2.0f * t * aspect / float(settings.width)),
          camera_up(camera) * (-2.0f * t / float(settings.height))};
}

namespace {

SurfacePoint surface_point_impl(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                                const RenderSettings& settings, uint32_t triangle, Vec2 bary,
                                const PixelFootprint& footprint, const MipChains* built) {
  const glm::uvec3 tri = world.triangles[triangle];
  const Vec3 w{1.0f - bary.x - bary.y, bary.x, bary.y};
  const Vec3 p0 = world.positions[tri.x], p1 = world.positions[tri.y], p2 = world.positions[tri.z];
  SurfacePoint sp;
  sp.position = w.x * p0 + w.y * p1 + w.z * p2;
  sp.view = glm::normalize(camera.position - sp.position);
  Vec3 ng = glm::cross(p1 - p0, p2 - p0);
  float len = glm::length(ng);
  ng = len > 0.0f ? ng / len : Vec3(0, 0, 1);
  bool back = glm::dot(ng, camera.position - p0) < 0.0f;
  Vec3 n = ng;
  if (settings.normals != NormalMode::flat) {
    n = w.x * world.normals[tri.x] + w.y * world.normals[tri.y] + w.z * world.normals[tri.z];
    float nl = glm::length(n);
    n = nl > 0.0f ? n / nl : ng;
  }
  const Vec2 uv0 = world.uvs[tri.x], uv1 = world.uvs[tri.y], uv2 = world.uvs[tri.z];
  sp.uv = w.x * uv0 + w.y * uv1 + w.z * uv2;
  MaterialParams m = material_params(scene, settings, world.triangle_material[triangle], built);
  sp.diffuse = m.d;
  if (m.color.level0 || m.normal.level0 || m.bump.level0) {
    // Texture footprint: uv at the next pixel centres right and down on this plane.
    if (settings.texture_filter == TextureFilter::trilinear) {
      const Vec3 d = sp.position - footprint.eye;
      const float depth = glm::dot(d, footprint.forward);
      const Vec3 d0 = d / depth;
      const Vec3 e1 = p1 - p0, e2 = p2 - p0, nr = glm::cross(e1, e2);
      const Vec2 inf(std::numeric_limits<float>::infinity());
      if (!(depth > 0.0f) ||
          !uv_step(d0, depth, footprint.step_x, e1, e2, nr, uv0, uv1, uv2, sp.duv_dx))
        sp.duv_dx = inf;
      if (!(depth > 0.0f) ||
          !uv_step(d0, depth, footprint.step_y, e1, e2, nr, uv0, uv1, uv2, sp.duv_dy))
        sp.duv_dy = inf;
    }
    auto lambda = [&](const TextureView& t) {
      return mip_lambda(sp.duv_dx, sp.duv_dy, t.level0->width, t.level0->height);
    };
    const TextureFilter filter = settings.texture_filter;
    if (m.color.level0) {
      const float l = lambda(m.color);
      sp.diffuse = m.d * sample_texture(m.color, sp.uv, l, filter);
      sp.mip_level = mip_level_used(m.color, l, filter);
    }
    if (m.normal.level0 || m.bump.level0) {
      const SurfaceTangents tangents = triangle_tangents(p0, p1, p2, uv0, uv1, uv2);
      if (m.normal.level0)
        n = apply_normal_map(n, tangents, sample_texture(m.normal, sp.uv, lambda(m.normal), filter));
      else
        n = apply_bump(n, tangents, height_gradient(m.bump, sp.uv, lambda(m.bump), filter, m.bump_scale));
    }
  }
  sp.normal = back ? -n : n;
  sp.specular = m.s;
  sp.shininess = m.x;
  return sp;
}

}  // namespace

SurfacePoint surface_point(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                           const RenderSettings& settings, uint32_t triangle, Vec2 bary) {
  const MipChains built = missing_mips(scene, settings);
  return surface_point_impl(scene, world, camera, settings, triangle, bary,
                            pixel_footprint(camera, settings), &built);
}

ShadeContext::ShadeContext(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                           const RenderSettings& settings)
    : scene_(scene),
      world_(world),
      camera_(camera),
      settings_(settings),
      setup_(shading_setup(scene, settings)),
      footprint_(pixel_footprint(camera, settings)),
      mips_(missing_mips(scene, settings)),
      gouraud_(settings.normals == NormalMode::vertex && settings.shading != ShadingModel::flat_color) {
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  if (gouraud_) vertex_light_ = vertex_lighting(scene, world, camera, settings, setup_, threads);
}

Vec3 ShadeContext::shade(uint32_t triangle, Vec2 bary, uint32_t light_mask) const {
  SurfacePoint sp = surface_point_impl(scene_, world_, camera_, settings_, triangle, bary, footprint_, &mips_);
  if (!gouraud_)
    return rlab::shade(setup_, sp.position, sp.normal, sp.view, sp.diffuse, sp.specular,
                       sp.shininess, light_mask);
  const glm::uvec3 tri = world_.triangles[triangle];
  const Vec3 w{1.0f - bary.x - bary.y, bary.x, bary.y};
  const Vec3 p0 = world_.positions[tri.x];
  int side = glm::dot(glm::cross(world_.positions[tri.y] - p0, world_.positions[tri.z] - p0),
                      camera_.position - p0) < 0.0f;
  const VertexLight &a = vertex_light_[tri.x], &b = vertex_light_[tri.y], &c = vertex_light_[tri.z];
  Vec3 diffuse = w.x * a.diffuse[side] + w.y * b.diffuse[side] + w.z * c.diffuse[side];
  Vec3 specular = w.x * a.specular[side] + w.y * b.specular[side] + w.z * c.specular[side];
  return (setup_.use_ambient ? setup_.ambient : Vec3(0.0f)) + sp.diffuse * diffuse +
         sp.specular * specular;
}

void shade_frame(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                 const RenderSettings& settings, Frame& frame,
                 const Image<uint32_t>* visible_lights) {
  auto t0 = std::chrono::steady_clock::now();
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  const ShadeContext context(scene, world, camera, settings);
  frame.color = ColorImage::uninitialized(frame.width, frame.height);  // every pixel written below
  const int height = frame.height, width = frame.width;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 8)
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint32_t id = frame.ids.at(x, y);
      if (id == kBackgroundId) {
        frame.color.at(x, y) = scene.background;
        continue;
      }
      uint32_t mask = visible_lights ? visible_lights->at(x, y) : ~0u;
      frame.color.at(x, y) = context.shade(id, frame.bary.at(x, y), mask);
    }
  }
  frame.times.shade_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace rlab
