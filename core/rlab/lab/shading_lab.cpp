// LAB04's readable path; see shading_lab.h. Lecture 8, "Lambertian Shading", "Blinn-Phong
// Shading", "Ambient Shading".
#include <rlab/lab/shading_lab.h>

#include <rlab/base/camera.h>
#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/raster/zbuffer.h>
#include <rlab/shading/shade_cache.h>
#include <rlab/shading/shading.h>

namespace rlab::lab {

ShadingTerms reference_terms() {
  return {lambert_factor, halfway_vector, blinn_phong_factor, direction_to_light};
}

namespace {

// Gouraud shading (settings.normals = vertex), as shade_pass.cpp's vertex_lighting: at every
// vertex, for its normal ([0]) and the negated one ([1]), the light sums
// sum_i I_i max(0, n . l_i) and sum_i I_i max(0, n . b_i)^x, here with the table's shade()
// (d = 1, s = 0 for the first, d = 0, s = 1 for the second: 1 I and 0 I are exact, and the
// zeros added change no bit).
std::vector<ShadeContext::VertexLight> vertex_sums(const Scene& scene, const WorldGeometry& world,
                                                    const Camera& camera, const RenderSettings& settings,
                                                    const ShadingLab& table) {
  // x per vertex: the last triangle's material that uses it, as the fast pass takes it.
  std::vector<float> shininess(world.positions.size(), 1.0f);
  for (size_t t = 0; t < world.triangles.size(); ++t) {
    const float x = settings.shininess.value_or(scene.materials[world.triangle_material[t]].shininess);
    shininess[world.triangles[t].x] = shininess[world.triangles[t].y] = shininess[world.triangles[t].z] = x;
  }
  const bool specular = settings.shading == ShadingModel::blinn_phong;
  const ShadingTerms terms = table.terms();
  std::vector<ShadeContext::VertexLight> sums(world.positions.size());
  for (size_t i = 0; i < world.positions.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      ShadePoint q;
      q.p = world.positions[i];
      q.n = side == 0 ? world.normals[i] : -world.normals[i];
      q.v = glm::normalize(camera.position - q.p);
      q.x = shininess[i];
      q.d = Vec3(1.0f), q.s = Vec3(0.0f);
      sums[i].diffuse[side] = table.shade(q, Vec3(0.0f), scene.lights, terms);
      q.d = Vec3(0.0f), q.s = Vec3(1.0f);
      sums[i].specular[side] = specular ? table.shade(q, Vec3(0.0f), scene.lights, terms) : Vec3(0.0f);
    }
  }
  return sums;
}

}  // namespace

Expected<Frame> render_shading_readable(const Scene& scene, const Camera& camera_in,
                                        const RenderSettings& settings, const ShadingLab& table) {
  const auto start = Clock::now();
  if (!table.lambert || !table.halfway || !table.blinn_phong || !table.to_light || !table.shade)
    return make_error("lab 04: the implementation lacks one of lambert, halfway, blinn_phong, to_light, shade");

  // Visibility: which triangle each pixel sees and where on it (ids, barycentrics, depth).
  RenderSettings visibility = settings;
  visibility.algorithm = "zbuffer";
  visibility.aa = AntiAliasing::none;
  visibility.samples = 1;
  visibility.shade = false;
  Expected<Frame> rendered = render(scene, camera_in, visibility);
  if (!rendered) return make_error(rendered.error());
  Frame frame = std::move(*rendered);
  if (!settings.shade) return frame;

  // What every pixel shares: the scene as the shade pass sees it, the ambient term, the lights.
  const auto shade_start = Clock::now();
  const Camera camera = effective_camera(camera_in, settings);
  const WorldGeometry world = flatten(scene);
  const ShadeContext context(scene, world, camera, settings, false);  // surface points only
  const Vec3 ambient = settings.ambient ? settings.ambient_color.value_or(scene.ambient) : Vec3(0.0f);
  const ShadingTerms terms = table.terms();
  const bool gouraud = settings.normals == NormalMode::vertex && settings.shading != ShadingModel::flat_color;
  const std::vector<ShadeContext::VertexLight> sums =
      gouraud ? vertex_sums(scene, world, camera, settings, table) : std::vector<ShadeContext::VertexLight>{};

  frame.color = ColorImage(frame.width, frame.height, scene.background);
  ShadeContext::TriangleCache cache;
  for (int y = 0; y < frame.height; ++y) {  // for (each pixel in image)
    for (int x = 0; x < frame.width; ++x) {
      const uint32_t id = frame.ids.at(x, y);
      if (id == kBackgroundId) continue;  // the background colour
      // The visible point: p, n (facing the eye), v, and the material's d (textured), s, x.
      context.prepare(cache, id);
      const Vec2 bary = frame.bary.at(x, y);
      const SurfacePoint sp = context.surface_point(cache, bary);
      Vec3& color = frame.color.at(x, y);
      if (settings.shading == ShadingModel::flat_color) {
        color = ambient + sp.diffuse;  // no lighting at all
      } else if (gouraud) {
        // L = L_a + d (the interpolated diffuse sum) + s (the interpolated specular sum).
        const Vec3 w{1.0f - bary.x - bary.y, bary.x, bary.y};
        const int side = cache.back;
        const ShadeContext::VertexLight &a = sums[cache.tri.x], &b = sums[cache.tri.y], &c = sums[cache.tri.z];
        const Vec3 diffuse = w.x * a.diffuse[side] + w.y * b.diffuse[side] + w.z * c.diffuse[side];
        const Vec3 specular = w.x * a.specular[side] + w.y * b.specular[side] + w.z * c.specular[side];
        color = ambient + sp.diffuse * diffuse + sp.specular * specular;
      } else {
        // L = L_a + sum over the lights of the diffuse and the specular terms (the student's).
        ShadePoint q;
        q.p = sp.position, q.n = sp.normal, q.v = sp.view;
        q.d = sp.diffuse;
        q.s = settings.shading == ShadingModel::blinn_phong ? sp.specular : Vec3(0.0f);
        q.x = sp.shininess;
        color = table.shade(q, ambient, scene.lights, terms);
      }
    }
  }
  frame.times.shade_ms = ms_since(shade_start);
  frame.times.total_ms = ms_since(start);
  return frame;
}

}  // namespace rlab::lab
