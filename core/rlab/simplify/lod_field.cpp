#include <rlab/simplify/lod_field.h>

#include <rlab/scene/procedural.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace rlab::simp {

namespace {

// A deterministic value in [0, 1) (an integer hash, so the field is the same everywhere).
float hash01(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return float(x >> 8) / float(1u << 24);
}

}  // namespace

Expected<Scene> make_lod_field(const std::vector<Scene>& sources, int count) {
  if (sources.empty()) return make_error("lod-field: no source meshes");
  if (count < 1 || count > 10000) return make_error("lod-field: count " + std::to_string(count) + " is out of [1, 10000]");
  Scene s;
  s.name = "lod-field";
  // Materials and textures of every source, their indices shifted; each source's placement
  // (unit size, standing on y = 0) as a matrix.
  std::vector<int> material_offset;
  std::vector<Mat4> normalize;
  for (const Scene& src : sources) {
    Aabb box;
    for (const Mesh& m : src.meshes)
      for (const Vec3& p : m.positions) box.extend(world_position(m.model, p));
    if (box.empty()) return make_error("lod-field: source '" + src.name + "' has no triangles");
    const Vec3 e = box.extent();
    const float scale = 1.0f / std::max({e.x, e.y, e.z});
    const Vec3 c = box.center();
    normalize.push_back(glm::scale(Mat4(1.0f), Vec3(scale)) * glm::translate(Mat4(1.0f), Vec3(-c.x, -box.lo.y, -c.z)));
    material_offset.push_back(int(s.materials.size()));
    const int texture_offset = int(s.textures.size());
    for (Material m : src.materials) {
      for (int* t : {&m.diffuse_texture, &m.normal_texture, &m.bump_texture})
        if (*t >= 0) *t += texture_offset;
      s.materials.push_back(m);
    }
    for (const Texture& t : src.textures) s.textures.push_back(t);
  }
  Material ground;
  ground.name = "ground";
  ground.diffuse = Vec3(0.35f, 0.42f, 0.3f);
  s.materials.push_back(ground);
  Mesh plane = make_plane({160.0f, 160.0f});
  plane.name = "ground";
  plane.material = int(s.materials.size()) - 1;
  plane.model = glm::translate(Mat4(1.0f), Vec3(0.0f, 0.0f, -50.0f));
  s.meshes.push_back(plane);
  // The wedge: instance i at depth 2 + 58 * sqrt(t) (denser near the eye, where each one
  // covers more pixels), across +-0.5 of the depth (inside the 16:9 view at 50 degrees).
  for (int i = 0; i < count; ++i) {
    const size_t k = size_t(i) % sources.size();
    const float t = (float(i) + hash01(uint32_t(3 * i + 1))) / float(count);
    const float depth = 2.0f + 58.0f * std::sqrt(t);
    const float x = (hash01(uint32_t(3 * i + 2)) * 2.0f - 1.0f) * 0.5f * depth;
    const float turn = hash01(uint32_t(3 * i + 3)) * 6.2831853f;
    const Mat4 place = glm::translate(Mat4(1.0f), Vec3(x, 0.0f, 3.0f - depth)) *
                       glm::rotate(Mat4(1.0f), turn, Vec3(0, 1, 0)) * normalize[k];
    for (const Mesh& m : sources[k].meshes) {
      Mesh copy = m;
      copy.name = sources[k].name + " " + std::to_string(i) + (sources[k].meshes.size() > 1 ? "/" + m.name : "");
      copy.model = place * m.model;
      copy.material = m.material + material_offset[k];
      s.meshes.push_back(std::move(copy));
    }
  }
  Light sun;
  sun.type = LightType::directional;
  sun.direction = glm::normalize(Vec3(-0.5f, -1.0f, -0.4f));
  sun.intensity = Vec3(1.0f, 0.95f, 0.85f);
  s.lights.push_back(sun);
  Light fill = sun;
  fill.direction = glm::normalize(Vec3(0.6f, -0.5f, 0.7f));
  fill.intensity = Vec3(0.2f, 0.24f, 0.32f);
  s.lights.push_back(fill);
  s.ambient = Vec3(0.06f);
  s.background = Vec3(0.45f, 0.6f, 0.8f);
  s.camera = look_at({0.0f, 1.6f, 3.0f}, {0.0f, 0.0f, -14.0f}, {0, 1, 0}, 50.0f, 0.1f, 200.0f);
  return s;
}

}  // namespace rlab::simp
