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
// - The texture multiplies d, sampled bilinearly with repeat at the interpolated uv.
#include "shade_pass.h"

#include "texture.h"

#include <omp.h>

#include <chrono>

namespace rlab {

namespace {

struct MaterialParams {
  Vec3 d, s;
  float x;
  const ColorImage* texture;
};

MaterialParams material_params(const Scene& scene, const RenderSettings& settings, uint32_t m) {
  const Material& mat = scene.materials[m];
  return {settings.diffuse.value_or(mat.diffuse), settings.specular.value_or(mat.specular),
          settings.shininess.value_or(mat.shininess),
          mat.diffuse_texture >= 0 ? &scene.textures[size_t(mat.diffuse_texture)].texels : nullptr};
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

SurfacePoint surface_point(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                           const RenderSettings& settings, uint32_t triangle, Vec2 bary) {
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
  sp.normal = back ? -n : n;
  sp.uv = w.x * world.uvs[tri.x] + w.y * world.uvs[tri.y] + w.z * world.uvs[tri.z];
  MaterialParams m = material_params(scene, settings, world.triangle_material[triangle]);
  sp.diffuse = m.texture ? m.d * sample_bilinear(*m.texture, sp.uv) : m.d;
  sp.specular = m.s;
  sp.shininess = m.x;
  return sp;
}

ShadeContext::ShadeContext(const Scene& scene, const WorldGeometry& world, const Camera& camera,
                           const RenderSettings& settings)
    : scene_(scene),
      world_(world),
      camera_(camera),
      settings_(settings),
      setup_(shading_setup(scene, settings)),
      gouraud_(settings.normals == NormalMode::vertex && settings.shading != ShadingModel::flat_color) {
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  if (gouraud_) vertex_light_ = vertex_lighting(scene, world, camera, settings, setup_, threads);
}

Vec3 ShadeContext::shade(uint32_t triangle, Vec2 bary, uint32_t light_mask) const {
  SurfacePoint sp = surface_point(scene_, world_, camera_, settings_, triangle, bary);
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
  frame.color = ColorImage(frame.width, frame.height, scene.background);
  const int height = frame.height, width = frame.width;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 8)
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint32_t id = frame.ids.at(x, y);
      if (id == kBackgroundId) continue;
      uint32_t mask = visible_lights ? visible_lights->at(x, y) : ~0u;
      frame.color.at(x, y) = context.shade(id, frame.bary.at(x, y), mask);
    }
  }
  frame.times.shade_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace rlab
