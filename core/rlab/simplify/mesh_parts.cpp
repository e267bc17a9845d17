// A scene's meshes merged into one world-space mesh with a material per triangle, and a
// simplified mesh split back into one mesh per material (simplify.h).
#include <rlab/simplify/simplify.h>

#include <algorithm>

namespace rlab::simp {

namespace {
constexpr uint32_t kNone = 0xFFFFFFFFu;
}

Mesh merge_meshes(const Scene& scene, std::vector<int>& triangle_material) {
  Mesh merged;
  merged.name = scene.name;
  triangle_material.clear();
  for (const Mesh& m : scene.meshes) {
    uint32_t base = uint32_t(merged.positions.size());
    glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m.model)));
    for (size_t i = 0; i < m.positions.size(); ++i) {
      merged.positions.push_back(world_position(m.model, m.positions[i]));
      Vec3 n = m.normals.empty() ? Vec3(0.0f) : normal_matrix * m.normals[i];
      float len = glm::length(n);
      merged.normals.push_back(len > 0 ? n / len : Vec3(0, 0, 1));
      merged.uvs.push_back(m.uvs.empty() ? Vec2(0.0f) : m.uvs[i]);
    }
    for (uint32_t i : m.indices) merged.indices.push_back(base + i);
    triangle_material.insert(triangle_material.end(), m.indices.size() / 3, m.material);
  }
  if (!scene.meshes.empty()) merged.material = scene.meshes[0].material;
  return merged;
}

std::vector<Mesh> split_by_material(const SimplifiedMesh& s, std::vector<std::vector<uint32_t>>* source_triangle) {
  std::vector<int> order;
  for (int m : s.triangle_material)
    if (std::find(order.begin(), order.end(), m) == order.end()) order.push_back(m);
  std::vector<Mesh> meshes;
  if (source_triangle) source_triangle->clear();
  for (int m : order) {
    Mesh out;
    out.name = s.mesh.name;
    if (order.size() > 1) out.name.append(".").append(std::to_string(m));
    out.material = m;
    out.model = s.mesh.model;
    std::vector<uint32_t> remap(s.mesh.positions.size(), kNone), sources;
    for (size_t t = 0; t < s.triangle_material.size(); ++t) {
      if (s.triangle_material[t] != m) continue;
      for (int i = 0; i < 3; ++i) {
        uint32_t w = s.mesh.indices[3 * t + i];
        if (remap[w] == kNone) {
          remap[w] = uint32_t(out.positions.size());
          out.positions.push_back(s.mesh.positions[w]);
          if (!s.mesh.normals.empty()) out.normals.push_back(s.mesh.normals[w]);
          if (!s.mesh.uvs.empty()) out.uvs.push_back(s.mesh.uvs[w]);
        }
        out.indices.push_back(remap[w]);
      }
      sources.push_back(s.source_triangle[t]);
    }
    meshes.push_back(std::move(out));
    if (source_triangle) source_triangle->push_back(std::move(sources));
  }
  return meshes;
}

}  // namespace rlab::simp
