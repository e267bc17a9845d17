// Wavefront OBJ + MTL text from meshes: see obj_writer.h.
#include <rlab/scene/obj_writer.h>

#include <cstdio>

namespace rlab {

namespace {

template <class... Args>
void append(std::string& s, const char* format, Args... args) {
  char line[160];
  std::snprintf(line, sizeof line, format, args...);
  s += line;
}

std::string material_name(const std::vector<Material>& materials, int m) {
  std::string name = m >= 0 && size_t(m) < materials.size() && !materials[size_t(m)].name.empty()
                         ? materials[size_t(m)].name
                         : "material" + std::to_string(m);
  for (char& c : name)
    if (c == ' ' || c == '\t') c = '_';
  return name + "_" + std::to_string(m);  // unique even when two materials share a name
}

}  // namespace

ObjText encode_obj(const std::vector<Mesh>& meshes, const std::vector<Material>& materials,
                   const std::string& mtl_file_name) {
  ObjText out;
  out.obj = "# written by renderlab\nmtllib " + mtl_file_name + "\n";
  std::vector<int> used;
  size_t base = 1;  // OBJ indices are 1-based and global
  for (const Mesh& m : meshes) {
    out.obj += "o " + (m.name.empty() ? std::string("mesh") : m.name) + "\n";
    glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m.model)));
    for (const Vec3& p : m.positions) {
      Vec3 w = world_position(m.model, p);
      append(out.obj, "v %.9g %.9g %.9g\n", double(w.x), double(w.y), double(w.z));
    }
    for (size_t i = 0; i < m.positions.size(); ++i) {
      Vec2 uv = m.uvs.empty() ? Vec2(0.0f) : m.uvs[i];
      append(out.obj, "vt %.9g %.9g\n", double(uv.x), 1.0 - double(uv.y));
    }
    for (size_t i = 0; i < m.positions.size(); ++i) {
      Vec3 n = m.normals.empty() ? Vec3(0, 0, 1) : normal_matrix * m.normals[i];
      float len = glm::length(n);
      n = len > 0 ? n / len : Vec3(0, 0, 1);
      append(out.obj, "vn %.9g %.9g %.9g\n", double(n.x), double(n.y), double(n.z));
    }
    out.obj += "usemtl " + material_name(materials, m.material) + "\n";
    bool known = false;
    for (int u : used) known |= u == m.material;
    if (!known) used.push_back(m.material);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      out.obj += "f";
      for (int i = 0; i < 3; ++i) {
        std::string k = std::to_string(base + m.indices[t + size_t(i)]);
        out.obj += " " + k + "/" + k + "/" + k;
      }
      out.obj += "\n";
    }
    base += m.positions.size();
  }
  out.mtl = "# written by renderlab\n";
  for (int m : used) {
    Material mat = m >= 0 && size_t(m) < materials.size() ? materials[size_t(m)] : Material{};
    out.mtl += "newmtl " + material_name(materials, m) + "\n";
    append(out.mtl, "Kd %.9g %.9g %.9g\n", double(mat.diffuse.x), double(mat.diffuse.y), double(mat.diffuse.z));
    append(out.mtl, "Ks %.9g %.9g %.9g\n", double(mat.specular.x), double(mat.specular.y), double(mat.specular.z));
    append(out.mtl, "Ns %.9g\n", double(mat.shininess));
  }
  return out;
}

}  // namespace rlab
