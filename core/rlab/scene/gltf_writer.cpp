// Binary glTF 2.0 from meshes through tinygltf's serializer: see gltf_writer.h.
#include <rlab/scene/gltf_writer.h>

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace rlab {

namespace {

// Appends bytes to the buffer at a 4-byte boundary (glTF 3.6.2.4: an accessor's offset is a
// multiple of its component size) and adds a view of them; returns the view's index.
template <class T>
int add_view(tinygltf::Model& model, const std::vector<T>& data, int target) {
  std::vector<unsigned char>& buf = model.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buf.size();
  view.byteLength = data.size() * sizeof(T);
  view.target = target;
  const size_t at = buf.size();
  buf.resize(at + view.byteLength);
  if (view.byteLength) std::memcpy(buf.data() + at, data.data(), view.byteLength);
  model.bufferViews.push_back(view);
  return int(model.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& model, int view, int component, int type, size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component;
  a.type = type;
  a.count = count;
  model.accessors.push_back(a);
  return int(model.accessors.size()) - 1;
}

// The loader's Blinn-Phong mapping (scene_io.h) inverted.
void set_material(tinygltf::Material& g, const Material& m) {
  g.name = m.name;
  g.pbrMetallicRoughness.baseColorFactor = {double(m.diffuse.x), double(m.diffuse.y), double(m.diffuse.z), 1.0};
  // x = 2 / alpha^2 - 2, alpha = roughness^2  =>  roughness = (2 / (x + 2))^(1/4).
  const double x = std::clamp(double(m.shininess), 1.0, 1000.0);
  const double roughness = std::pow(2.0 / (x + 2.0), 0.25);
  // s = (0.04 + 0.46 metallic)(1 - roughness); roughness < 1 for every x >= 1.
  const double s = double(m.specular.x);
  const double metallic = std::clamp((s / (1.0 - roughness) - 0.04) / 0.46, 0.0, 1.0);
  g.pbrMetallicRoughness.roughnessFactor = roughness;
  g.pbrMetallicRoughness.metallicFactor = metallic;
}

}  // namespace

Expected<Bytes> encode_glb(const std::vector<Mesh>& meshes, const std::vector<Material>& materials) {
  if (meshes.empty()) return make_error("glb: no meshes to write");
  for (const Mesh& m : meshes) {
    const std::string name = "glb: mesh '" + m.name + "'";
    if (m.positions.empty() || m.indices.empty()) return make_error(name + " has no triangles");
    if (m.indices.size() % 3) return make_error(name + ": " + std::to_string(m.indices.size()) + " indices, not a multiple of 3");
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
      return make_error(name + ": " + std::to_string(m.normals.size()) + " normals for " + std::to_string(m.positions.size()) + " vertices");
    if (!m.uvs.empty() && m.uvs.size() != m.positions.size())
      return make_error(name + ": " + std::to_string(m.uvs.size()) + " uvs for " + std::to_string(m.positions.size()) + " vertices");
    for (uint32_t i : m.indices)
      if (i >= m.positions.size())
        return make_error(name + ": index " + std::to_string(i) + ", but there are " + std::to_string(m.positions.size()) + " vertices");
    if (m.material < 0 || size_t(m.material) >= materials.size())
      return make_error(name + ": material " + std::to_string(m.material) + " of " + std::to_string(materials.size()));
  }
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "renderlab";
  model.buffers.resize(1);
  for (const Material& m : materials) {
    model.materials.emplace_back();
    set_material(model.materials.back(), m);
  }
  tinygltf::Scene scene;
  for (const Mesh& m : meshes) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = m.material;
    const int pos = add_accessor(model, add_view(model, m.positions, TINYGLTF_TARGET_ARRAY_BUFFER),
                                 TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, m.positions.size());
    Vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    for (const Vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    model.accessors[size_t(pos)].minValues = {double(lo.x), double(lo.y), double(lo.z)};
    model.accessors[size_t(pos)].maxValues = {double(hi.x), double(hi.y), double(hi.z)};
    prim.attributes["POSITION"] = pos;
    if (!m.normals.empty())
      prim.attributes["NORMAL"] = add_accessor(model, add_view(model, m.normals, TINYGLTF_TARGET_ARRAY_BUFFER),
                                               TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, m.normals.size());
    if (!m.uvs.empty())
      prim.attributes["TEXCOORD_0"] = add_accessor(model, add_view(model, m.uvs, TINYGLTF_TARGET_ARRAY_BUFFER),
                                                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, m.uvs.size());
    prim.indices = add_accessor(model, add_view(model, m.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, m.indices.size());
    tinygltf::Mesh gm;
    gm.name = m.name;
    gm.primitives.push_back(prim);
    model.meshes.push_back(gm);
    tinygltf::Node node;
    node.name = m.name;
    node.mesh = int(model.meshes.size()) - 1;
    if (m.model != Mat4(1.0f))
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) node.matrix.push_back(double(m.model[c][r]));  // column-major, as glTF
    model.nodes.push_back(node);
    scene.nodes.push_back(int(model.nodes.size()) - 1);
  }
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, stream, false, true)) return make_error("glb: tinygltf could not serialize the model");
  const std::string s = stream.str();
  return Bytes(s.begin(), s.end());
}

}  // namespace rlab
