#include <rlab/scene/scene.h>

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>

namespace rlab {

size_t triangle_count(const Scene& scene) {
  size_t n = 0;
  for (const Mesh& m : scene.meshes) n += m.indices.size() / 3;
  return n;
}

void compute_vertex_normals(Mesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), Vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    if (i0 >= mesh.positions.size() || i1 >= mesh.positions.size() || i2 >= mesh.positions.size())
      continue;
    // The unnormalised cross product has length 2 * area: area weighting for free.
    Vec3 n = glm::cross(mesh.positions[i1] - mesh.positions[i0],
                        mesh.positions[i2] - mesh.positions[i0]);
    mesh.normals[i0] += n;
    mesh.normals[i1] += n;
    mesh.normals[i2] += n;
  }
  for (Vec3& n : mesh.normals) {
    float len = glm::length(n);
    n = len > 0.0f && std::isfinite(len) ? n / len : Vec3(0, 0, 1);
  }
}

Status validate(const Scene& scene) {
  const std::string where = scene.name.empty() ? std::string("scene") : scene.name;
  for (size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const Mesh& m = scene.meshes[mi];
    std::string mesh_name = where + ": mesh " + std::to_string(mi) +
                            (m.name.empty() ? "" : " '" + m.name + "'");
    if (m.indices.size() % 3 != 0)
      return make_error(mesh_name + ": " + std::to_string(m.indices.size()) +
                        " indices is not a multiple of 3");
    for (size_t i = 0; i < m.positions.size(); ++i)
      if (!is_finite(m.positions[i]))
        return make_error(mesh_name + ": vertex " + std::to_string(i) +
                          " has a NaN or infinite coordinate");
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
      return make_error(mesh_name + ": " + std::to_string(m.normals.size()) + " normals for " +
                        std::to_string(m.positions.size()) + " positions");
    for (size_t i = 0; i < m.normals.size(); ++i)
      if (!is_finite(m.normals[i]))
        return make_error(mesh_name + ": normal " + std::to_string(i) + " is NaN or infinite");
    if (!m.uvs.empty() && m.uvs.size() != m.positions.size())
      return make_error(mesh_name + ": " + std::to_string(m.uvs.size()) +
                        " texture coordinates for " + std::to_string(m.positions.size()) +
                        " positions");
    for (size_t i = 0; i < m.uvs.size(); ++i)
      if (!std::isfinite(m.uvs[i].x) || !std::isfinite(m.uvs[i].y))
        return make_error(mesh_name + ": texture coordinate " + std::to_string(i) +
                          " is NaN or infinite");
    for (size_t i = 0; i < m.indices.size(); ++i)
      if (m.indices[i] >= m.positions.size())
        return make_error(mesh_name + ": triangle " + std::to_string(i / 3) + " has index " +
                          std::to_string(m.indices[i]) + " >= vertex count " +
                          std::to_string(m.positions.size()));
    if (m.material < 0 || size_t(m.material) >= scene.materials.size())
      return make_error(mesh_name + ": material " + std::to_string(m.material) +
                        " does not exist (" + std::to_string(scene.materials.size()) +
                        " materials)");
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(m.model[c][r]))
          return make_error(mesh_name + ": model matrix has a NaN or infinite entry");
  }
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& mat = scene.materials[i];
    for (int t : {mat.diffuse_texture, mat.normal_texture, mat.bump_texture})
      if (t >= 0 && size_t(t) >= scene.textures.size())
        return make_error(where + ": material " + std::to_string(i) + " uses texture " +
                          std::to_string(t) + " which does not exist");
    if (!std::isfinite(mat.bump_scale))
      return make_error(where + ": material " + std::to_string(i) + " has a NaN or infinite bump scale");
    if (!is_finite(mat.diffuse) || !is_finite(mat.specular) || !std::isfinite(mat.shininess))
      return make_error(where + ": material " + std::to_string(i) + " has a NaN or infinite value");
  }
  for (size_t i = 0; i < scene.textures.size(); ++i)
    if (scene.textures[i].texels.empty())
      return make_error(where + ": texture " + std::to_string(i) + " '" +
                        scene.textures[i].name + "' is empty");
  if (scene.lights.size() > kMaxLights)
    return make_error(where + ": " + std::to_string(scene.lights.size()) + " lights, at most " +
                      std::to_string(kMaxLights) + " are supported");
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    if (!is_finite(l.position) || !is_finite(l.direction) || !is_finite(l.intensity))
      return make_error(where + ": light " + std::to_string(i) + " has a NaN or infinite value");
    if (l.type == LightType::directional && glm::dot(l.direction, l.direction) == 0.0f)
      return make_error(where + ": directional light " + std::to_string(i) +
                        " has a zero direction");
  }
  return ok_status();
}

size_t count_degenerate_triangles(const Scene& scene) {
  size_t n = 0;
  for (const Mesh& m : scene.meshes)
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
      n += glm::cross(b - a, c - a) == Vec3(0.0f);
    }
  return n;
}

WorldGeometry flatten(const Scene& scene) {
  WorldGeometry world;
  size_t vertex_total = 0, triangle_total = 0;
  for (const Mesh& m : scene.meshes) {
    vertex_total += m.positions.size();
    triangle_total += m.indices.size() / 3;
  }
  // Sized once and written by index: push_back's capacity checks kept the loops from
  // being tight (bunny: 0.63 -> 0.34 ms).
  world.positions.resize(vertex_total);
  world.normals.resize(vertex_total);
  world.uvs.resize(vertex_total);
  world.triangles.resize(triangle_total);
  world.triangle_material.resize(triangle_total);

  size_t v = 0, f = 0;
  for (const Mesh& m : scene.meshes) {
    const uint32_t base = uint32_t(v);
    Mat3 normal_matrix = glm::inverseTranspose(Mat3(m.model));
    Mesh computed;
    const std::vector<Vec3>* normals = &m.normals;
    if (m.normals.empty()) {
      computed.positions = m.positions;
      computed.indices = m.indices;
      compute_vertex_normals(computed);
      normals = &computed.normals;
    }
    for (size_t i = 0; i < m.positions.size(); ++i, ++v) {
      const Vec3 p = world_position(m.model, m.positions[i]);
      world.positions[v] = p;
      world.bounds.extend(p);
      const Vec3 n = normal_matrix * (*normals)[i];
      const float len = glm::length(n);
      world.normals[v] = len > 0.0f ? n / len : Vec3(0, 0, 1);
      world.uvs[v] = m.uvs.empty() ? Vec2(0.0f) : m.uvs[i];
    }
    const uint32_t* index = m.indices.data();
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3, ++f) {
      world.triangles[f] = glm::uvec3(base + index[t], base + index[t + 1], base + index[t + 2]);
      world.triangle_material[f] = uint32_t(m.material);
    }
  }
  return world;
}

Camera framing_camera(const Scene& scene, float fov_y_degrees) {
  Aabb bounds;
  for (const Mesh& m : scene.meshes)
    for (const Vec3& p : m.positions) bounds.extend(Vec3(m.model * Vec4(p, 1.0f)));
  if (bounds.empty()) return look_at({0, 0, 5}, {0, 0, 0});
  Vec3 center = bounds.center();
  float radius = std::max(0.5f * glm::length(bounds.extent()), 1e-3f);
  float distance = radius / std::sin(0.5f * glm::radians(fov_y_degrees)) * 1.05f;
  Vec3 dir = glm::normalize(Vec3(0.35f, 0.3f, 1.0f));
  Vec3 eye = center + dir * distance;
  return look_at(eye, center, {0, 1, 0}, fov_y_degrees, std::max(distance - radius * 1.5f, distance * 1e-3f),
                 distance + radius * 1.5f);
}

}  // namespace rlab
