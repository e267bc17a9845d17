// glTF 2.0 loading (.gltf with external or data-URI buffers, .glb) through tinygltf 2.7.
// The mappings (materials, lights, camera, texture coordinates) are documented in
// scene_io.h.
//
// Sources: Khronos glTF 2.0 specification, sec. 3.5 (nodes), 3.6 (buffers, buffer views,
// accessors and their bounds), 3.9 (materials), 4.4 (GLB); KHR_lights_punctual.
//
// Robustness contract: the input is untrusted. Every accessor is bounds-checked against
// its buffer view and buffer before a byte is read; GLB headers and chunk lengths are
// checked before tinygltf sees them; tinygltf never decodes images (a deferring callback
// keeps the encoded bytes, which are decoded here after their buffer view is checked).
#include <rlab/scene/scene_io_internal.h>

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <optional>

namespace rlab::scene_io_detail {
namespace {

namespace fs = std::filesystem;

// glTF nodes form a tree; deeper than this is a malformed (or hostile) file.
constexpr int kMaxNodeDepth = 1024;
constexpr size_t kMaxNodeVisits = size_t(1) << 20;

// Image callback for tinygltf: never decode (tinygltf would fail the whole load on one bad
// image, and it hands bufferView images over without checking the view against its
// buffer). URI images keep their encoded bytes; bufferView images are read later.
bool defer_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                 const unsigned char* bytes, int size, void*) {
  image->as_is = true;
  if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

const char* mode_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "points";
    case TINYGLTF_MODE_LINE:
      return "lines";
    case TINYGLTF_MODE_LINE_LOOP:
      return "line loop";
    case TINYGLTF_MODE_LINE_STRIP:
      return "line strip";
    case TINYGLTF_MODE_TRIANGLE_STRIP:
      return "triangle strip";
    case TINYGLTF_MODE_TRIANGLE_FAN:
      return "triangle fan";
    default:
      return "an unknown primitive mode";
  }
}

std::string component_name(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "byte";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "unsigned byte";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "unsigned short";
    case TINYGLTF_COMPONENT_TYPE_INT:
      return "int";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "unsigned int";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "float";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return "double";
    default:
      return "component type " + std::to_string(type);
  }
}

// A checked window onto an accessor's elements: element i starts at data + i * stride and
// has `components` values of `component_type`; every byte of it lies inside its buffer.
struct AccessorView {
  const unsigned char* data = nullptr;
  size_t stride = 0;
  size_t count = 0;
  int component_type = 0;
  int components = 0;
  bool normalized = false;
};

struct GltfLoader {
  const std::string& path;
  const tinygltf::Model& model;
  Scene& scene;
  std::vector<std::string>* warnings;

  GltfLoader(const std::string& p, const tinygltf::Model& m, Scene& s, std::vector<std::string>* w)
      : path(p), model(m), scene(s), warnings(w) {}

  int default_material_index = -1;
  std::vector<int> image_texture;  // glTF image -> Scene texture; -2 not tried, -1 failed
  std::vector<int> data_texture;   // the same for images read as data (normal maps), not sRGB
  std::optional<std::pair<int, Mat4>> camera_node;
  std::vector<std::pair<int, Mat4>> light_nodes;
  size_t visits = 0;
  bool warned_skin = false, warned_targets = false;
  // The first traversal only counts what the hierarchy instances (counting = true), against
  // kMaxSceneTriangles / kMaxSceneVertices, before any vertex is copied.
  bool counting = false;
  uint64_t instanced_triangles = 0, instanced_vertices = 0;

  Error fail(const std::string& what) const { return make_error(path + ": " + what); }
  void warn(const std::string& what) const {
    if (warnings) warnings->push_back(path + ": " + what);
  }

  Expected<AccessorView> view(int index, const std::string& what) const {
    if (index < 0 || size_t(index) >= model.accessors.size())
      return fail(what + " refers to accessor " + std::to_string(index) + ", which does not exist");
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    std::string name = what + " (accessor " + std::to_string(index) + ")";
    if (a.sparse.isSparse) return fail(name + " is a sparse accessor, which is not supported");
    int comp_size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    int comps = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    if (comp_size <= 0)
      return fail(name + " has unsupported component type " + std::to_string(a.componentType));
    if (comps <= 0) return fail(name + " has unsupported type " + std::to_string(a.type));
    if (a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size())
      return fail(name + " has no valid bufferView");
    const tinygltf::BufferView& bv = model.bufferViews[size_t(a.bufferView)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model.buffers.size())
      return fail("bufferView " + std::to_string(a.bufferView) + " refers to buffer " +
                  std::to_string(bv.buffer) + ", which does not exist");
    const tinygltf::Buffer& buf = model.buffers[size_t(bv.buffer)];
    size_t buf_size = buf.data.size();
    if (bv.byteOffset > buf_size || bv.byteLength > buf_size - bv.byteOffset)
      return fail("bufferView " + std::to_string(a.bufferView) + " (offset " +
                  std::to_string(bv.byteOffset) + ", length " + std::to_string(bv.byteLength) +
                  ") runs past the end of buffer " + std::to_string(bv.buffer) + " (" +
                  std::to_string(buf_size) + " bytes; truncated buffer?)");
    size_t elem = size_t(comp_size) * size_t(comps);
    size_t stride = bv.byteStride ? bv.byteStride : elem;
    if (stride < elem)
      return fail(name + ": byteStride " + std::to_string(stride) + " is smaller than its " +
                  std::to_string(elem) + "-byte elements");
    if (a.count > 0) {
      // Last byte read: byteOffset + (count - 1) * stride + elem <= byteLength, checked
      // without overflow.
      bool fits = a.byteOffset <= bv.byteLength && elem <= bv.byteLength - a.byteOffset &&
                  a.count - 1 <= (bv.byteLength - a.byteOffset - elem) / stride;
      if (!fits)
        return fail(name + ": " + std::to_string(a.count) + " elements of " + std::to_string(elem) +
                    " bytes (stride " + std::to_string(stride) + ", offset " +
                    std::to_string(a.byteOffset) + ") do not fit in bufferView " +
                    std::to_string(a.bufferView) + " of " + std::to_string(bv.byteLength) +
                    " bytes (truncated buffer?)");
    }
    AccessorView v;
    v.data = buf.data.data() + bv.byteOffset + a.byteOffset;
    v.stride = stride;
    v.count = a.count;
    v.component_type = a.componentType;
    v.components = comps;
    v.normalized = a.normalized;
    return v;
  }

  static float read_float(const unsigned char* p) {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }

  Expected<std::vector<Vec3>> read_vec3(int index, const std::string& what) const {
    auto v = view(index, what);
    if (!v) return Error{v.error()};
    if (v->component_type != TINYGLTF_COMPONENT_TYPE_FLOAT || v->components != 3)
      return fail(what + " must be float VEC3 (it is " + component_name(v->component_type) + " x" +
                  std::to_string(v->components) + ")");
    std::vector<Vec3> out(v->count);
    for (size_t i = 0; i < v->count; ++i) {
      const unsigned char* p = v->data + i * v->stride;
      out[i] = {read_float(p), read_float(p + 4), read_float(p + 8)};
    }
    return out;
  }

  Expected<std::vector<Vec2>> read_uv(int index, const std::string& what) const {
    auto v = view(index, what);
    if (!v) return Error{v.error()};
    int t = v->component_type;
    bool ok_type =
        t == TINYGLTF_COMPONENT_TYPE_FLOAT || ((t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) &&
                                               v->normalized);
    if (!ok_type || v->components != 2)
      return fail(what + " must be VEC2 of float or normalized unsigned byte/short (it is " +
                  std::string(v->normalized ? "normalized " : "") + component_name(t) + " x" +
                  std::to_string(v->components) + ")");
    std::vector<Vec2> out(v->count);
    for (size_t i = 0; i < v->count; ++i) {
      const unsigned char* p = v->data + i * v->stride;
      if (t == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        out[i] = {read_float(p), read_float(p + 4)};
      } else if (t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
        out[i] = {float(p[0]) / 255.0f, float(p[1]) / 255.0f};
      } else {
        uint16_t a, b;
        std::memcpy(&a, p, 2);
        std::memcpy(&b, p + 2, 2);
        out[i] = {float(a) / 65535.0f, float(b) / 65535.0f};
      }
    }
    return out;
  }

  Expected<std::vector<uint32_t>> read_indices(int index, const std::string& what) const {
    auto v = view(index, what);
    if (!v) return Error{v.error()};
    int t = v->component_type;
    if (v->components != 1 ||
        (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
         t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
      return fail(what + " must be SCALAR unsigned byte/short/int (it is " + component_name(t) +
                  " x" + std::to_string(v->components) + ")");
    std::vector<uint32_t> out(v->count);
    for (size_t i = 0; i < v->count; ++i) {
      const unsigned char* p = v->data + i * v->stride;
      if (t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
        out[i] = p[0];
      } else if (t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        uint16_t s;
        std::memcpy(&s, p, 2);
        out[i] = s;
      } else {
        std::memcpy(&out[i], p, 4);
      }
    }
    return out;
  }

  // The Scene texture of glTF image `source`, decoded once; -1 when it cannot be used.
  int texture_for_image(int source, const std::string& material_name, bool srgb = true) {
    if (source < 0 || size_t(source) >= model.images.size()) {
      warn("material '" + material_name + "' uses image " + std::to_string(source) +
           ", which does not exist; using its flat colour");
      return -1;
    }
    int& slot = (srgb ? image_texture : data_texture)[size_t(source)];
    if (slot != -2) return slot;
    slot = -1;
    const tinygltf::Image& img = model.images[size_t(source)];
    std::string label = img.uri.empty()
                            ? (img.name.empty() ? "image " + std::to_string(source) : img.name)
                            : img.uri.substr(0, std::min<size_t>(img.uri.size(), 64));
    const unsigned char* bytes = img.image.data();
    size_t size = img.image.size();
    if (img.bufferView >= 0) {
      bytes = nullptr;
      size = 0;
      if (size_t(img.bufferView) < model.bufferViews.size()) {
        const tinygltf::BufferView& bv = model.bufferViews[size_t(img.bufferView)];
        if (bv.buffer >= 0 && size_t(bv.buffer) < model.buffers.size()) {
          const tinygltf::Buffer& buf = model.buffers[size_t(bv.buffer)];
          if (bv.byteOffset <= buf.data.size() &&
              bv.byteLength <= buf.data.size() - bv.byteOffset) {
            bytes = buf.data.data() + bv.byteOffset;
            size = bv.byteLength;
          }
        }
      }
      if (!bytes) {
        warn("image '" + label + "': its bufferView runs past its buffer; material '" +
             material_name + "' uses its flat colour");
        return -1;
      }
    }
    if (size == 0) {
      warn("image '" + label + "' could not be loaded; material '" + material_name +
           "' uses its flat colour");
      return -1;
    }
    auto decoded = decode_srgb_image(bytes, size, srgb);
    if (!decoded) {
      warn("image '" + label + "': " + decoded.error() + "; material '" + material_name +
           "' uses its flat colour");
      return -1;
    }
    slot = add_texture(scene, path + ":" + label, std::move(decoded.value()));
    return slot;
  }

  // The glTF sampler's wrapS (CLAMP_TO_EDGE -> clamp; REPEAT and MIRRORED_REPEAT -> repeat).
  void apply_sampler(int gltf_texture, int scene_texture) {
    if (scene_texture < 0) return;
    int sampler = model.textures[size_t(gltf_texture)].sampler;
    if (sampler < 0 || size_t(sampler) >= model.samplers.size()) return;
    if (model.samplers[size_t(sampler)].wrapS == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE)
      scene.textures[size_t(scene_texture)].wrap = Wrap::clamp;
  }

  // glTF materials map one to one onto Scene::materials (see scene_io.h for the mapping).
  void load_materials() {
    image_texture.assign(model.images.size(), -2);
    data_texture.assign(model.images.size(), -2);
    for (size_t i = 0; i < model.materials.size(); ++i) {
      const tinygltf::Material& gm = model.materials[i];
      const tinygltf::PbrMetallicRoughness& pbr = gm.pbrMetallicRoughness;
      Material m;
      m.name = gm.name.empty() ? "material " + std::to_string(i) : gm.name;
      Vec3 base(1.0f);
      if (pbr.baseColorFactor.size() >= 3)
        base = Vec3(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                    float(pbr.baseColorFactor[2]));
      m.diffuse = base;
      float metallic = std::clamp(float(pbr.metallicFactor), 0.0f, 1.0f);
      float roughness = std::clamp(float(pbr.roughnessFactor), 0.0f, 1.0f);
      float alpha = roughness * roughness;
      // alpha -> 0 (a mirror) would give an infinite exponent: the clamp keeps 1000.
      float x = alpha > 0.0f ? 2.0f / (alpha * alpha) - 2.0f : kMaxShininess;
      m.shininess = std::clamp(std::isfinite(x) ? x : kMaxShininess, kMinShininess, kMaxShininess);
      m.specular = Vec3((0.04f + (0.5f - 0.04f) * metallic) * (1.0f - roughness));
      if (pbr.baseColorTexture.index >= 0) {
        int t = pbr.baseColorTexture.index;
        if (size_t(t) >= model.textures.size()) {
          warn("material '" + m.name + "' uses texture " + std::to_string(t) +
               ", which does not exist; using its flat colour");
        } else {
          if (pbr.baseColorTexture.texCoord != 0)
            warn("material '" + m.name + "' uses TEXCOORD_" +
                 std::to_string(pbr.baseColorTexture.texCoord) + "; TEXCOORD_0 is used instead");
          m.diffuse_texture = texture_for_image(model.textures[size_t(t)].source, m.name);
          apply_sampler(t, m.diffuse_texture);
        }
      }
      if (gm.normalTexture.index >= 0) {  // tangent space, glTF convention (texture.h)
        int t = gm.normalTexture.index;
        if (size_t(t) >= model.textures.size())
          warn("material '" + m.name + "' uses normal texture " + std::to_string(t) +
               ", which does not exist; using its geometric normals");
        else
          m.normal_texture = texture_for_image(model.textures[size_t(t)].source, m.name, false);
        if (m.normal_texture >= 0) apply_sampler(t, m.normal_texture);
      }
      scene.materials.push_back(m);
    }
  }

  Status load_primitive(int mesh_index, size_t prim_index, const Mat4& world) {
    const tinygltf::Mesh& gm = model.meshes[size_t(mesh_index)];
    const tinygltf::Primitive& prim = gm.primitives[prim_index];
    std::string where = "mesh " + std::to_string(mesh_index) +
                        (gm.name.empty() ? "" : " '" + gm.name + "'") + " primitive " +
                        std::to_string(prim_index);
    if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES)
      return fail(where + " uses " + mode_name(prim.mode) + " (mode " + std::to_string(prim.mode) +
                  "); only triangles (mode 4) are supported");
    if (!prim.targets.empty() && !warned_targets) {
      warned_targets = true;
      warn(where + ": morph targets are ignored");
    }
    auto attr = [&](const char* name) {
      auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    int pos_acc = attr("POSITION");
    if (pos_acc < 0) return fail(where + " has no POSITION attribute");

    Mesh mesh;
    mesh.name = (gm.name.empty() ? "mesh " + std::to_string(mesh_index) : gm.name) +
                (gm.primitives.size() > 1 ? "#" + std::to_string(prim_index) : "");
    mesh.model = world;
    {
      auto p = read_vec3(pos_acc, where + " POSITION");
      if (!p) return Error{p.error()};
      mesh.positions = std::move(p.value());
    }
    size_t n = mesh.positions.size();
    if (int a = attr("NORMAL"); a >= 0) {
      auto v = read_vec3(a, where + " NORMAL");
      if (!v) return Error{v.error()};
      if (v->size() != n)
        return fail(where + ": " + std::to_string(v->size()) + " normals for " + std::to_string(n) +
                    " positions");
      mesh.normals = std::move(v.value());
    }
    if (int a = attr("TEXCOORD_0"); a >= 0) {
      auto v = read_uv(a, where + " TEXCOORD_0");
      if (!v) return Error{v.error()};
      if (v->size() != n)
        return fail(where + ": " + std::to_string(v->size()) + " texture coordinates for " +
                    std::to_string(n) + " positions");
      mesh.uvs = std::move(v.value());
    }
    if (prim.indices >= 0) {
      auto idx = read_indices(prim.indices, where + " indices");
      if (!idx) return Error{idx.error()};
      mesh.indices = std::move(idx.value());
      for (size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= n)
          return fail(where + ": index " + std::to_string(i) + " is " +
                      std::to_string(mesh.indices[i]) + ", but there are only " +
                      std::to_string(n) + " vertices");
    } else {
      if (n > std::numeric_limits<uint32_t>::max()) return fail(where + ": too many vertices");
      mesh.indices.resize(n);
      for (size_t i = 0; i < n; ++i) mesh.indices[i] = uint32_t(i);
    }
    if (mesh.indices.size() % 3 != 0)
      return fail(where + ": " + std::to_string(mesh.indices.size()) +
                  (prim.indices >= 0 ? " indices" : " vertices (non-indexed)") +
                  " is not a multiple of 3");
    if (prim.material >= 0) {
      if (size_t(prim.material) >= model.materials.size())
        return fail(where + " uses material " + std::to_string(prim.material) +
                    ", which does not exist");
      mesh.material = prim.material;
    } else {
      mesh.material = default_material(scene, default_material_index);
    }
    scene.meshes.push_back(std::move(mesh));
    return ok_status();
  }

  // The elements an accessor declares (0 when it does not exist: load_primitive reports it).
  uint64_t declared_count(int accessor) const {
    if (accessor < 0 || size_t(accessor) >= model.accessors.size()) return 0;
    return uint64_t(model.accessors[size_t(accessor)].count);
  }

  // Adds one instance of mesh `mesh_index` to the running totals; an error once over a cap.
  // The accessors are bounds-checked first (view()), so a count the buffers cannot hold gets
  // that message, and the caps only ever meet real, instanced data.
  Status count_instance(int mesh_index, const std::string& where) {
    const tinygltf::Mesh& gm = model.meshes[size_t(mesh_index)];
    for (size_t p = 0; p < gm.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = gm.primitives[p];
      std::string prim_where = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
      auto it = prim.attributes.find("POSITION");
      uint64_t positions = 0, corners = 0;
      if (it != prim.attributes.end()) {
        auto v = view(it->second, prim_where + " POSITION");
        if (!v) return Error{v.error()};
        positions = corners = v->count;
      }
      if (prim.indices >= 0) {
        auto v = view(prim.indices, prim_where + " indices");
        if (!v) return Error{v.error()};
        corners = v->count;
      }
      instanced_vertices += positions;
      instanced_triangles += corners / 3;
      if (instanced_triangles > kMaxSceneTriangles || instanced_vertices > kMaxSceneVertices) {
        bool tris = instanced_triangles > kMaxSceneTriangles;
        return fail(where + ": the scene instances more than " +
                    std::to_string(tris ? kMaxSceneTriangles : kMaxSceneVertices) +
                    (tris ? " triangles" : " vertices") + " (mesh " + std::to_string(mesh_index) +
                    " declares " + std::to_string(corners / 3) + " triangles and " +
                    std::to_string(positions) + " vertices), more than this loader holds");
      }
    }
    return ok_status();
  }

  static Mat4 local_matrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
      Mat4 m;
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = float(node.matrix[size_t(c * 4 + r)]);
      return m;  // glTF matrices are column-major, as GLM's
    }
    Mat4 t(1.0f), r(1.0f), s(1.0f);
    if (node.translation.size() == 3)
      t[3] = Vec4(float(node.translation[0]), float(node.translation[1]),
                  float(node.translation[2]), 1.0f);
    if (node.rotation.size() == 4) {
      // glTF stores (x, y, z, w); glm::quat's constructor takes (w, x, y, z).
      Quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
             float(node.rotation[2]));
      r = glm::mat4_cast(q);
    }
    if (node.scale.size() == 3) {
      s[0][0] = float(node.scale[0]);
      s[1][1] = float(node.scale[1]);
      s[2][2] = float(node.scale[2]);
    }
    return t * r * s;
  }

  Status visit(int node_index, const Mat4& parent, std::vector<char>& on_path, int depth) {
    if (node_index < 0 || size_t(node_index) >= model.nodes.size())
      return fail("node " + std::to_string(node_index) + " does not exist");
    if (on_path[size_t(node_index)])
      return fail("the node hierarchy has a cycle through node " + std::to_string(node_index));
    if (depth > kMaxNodeDepth)
      return fail("the node hierarchy is deeper than " + std::to_string(kMaxNodeDepth));
    if (++visits > kMaxNodeVisits) return fail("too many node instances");
    const tinygltf::Node& node = model.nodes[size_t(node_index)];
    std::string where =
        "node " + std::to_string(node_index) + (node.name.empty() ? "" : " '" + node.name + "'");
    if (!node.matrix.empty() && node.matrix.size() != 16)
      return fail(where + ": matrix has " + std::to_string(node.matrix.size()) +
                  " entries, not 16");
    if ((!node.translation.empty() && node.translation.size() != 3) ||
        (!node.rotation.empty() && node.rotation.size() != 4) ||
        (!node.scale.empty() && node.scale.size() != 3))
      return fail(where + ": translation/rotation/scale has the wrong number of entries");
    Mat4 world = parent * local_matrix(node);

    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= model.meshes.size())
        return fail(where + " refers to mesh " + std::to_string(node.mesh) +
                    ", which does not exist");
      if (node.skin >= 0 && !warned_skin) {
        warned_skin = true;
        warn(where + ": skinning is ignored (the mesh is loaded in its bind pose)");
      }
      const tinygltf::Mesh& gm = model.meshes[size_t(node.mesh)];
      if (counting) {
        if (Status s = count_instance(node.mesh, where); !s) return s;
      } else {
        for (size_t p = 0; p < gm.primitives.size(); ++p)
          if (Status s = load_primitive(node.mesh, p, world); !s) return s;
      }
    }
    if (node.camera >= 0 && !counting) {
      if (size_t(node.camera) >= model.cameras.size())
        return fail(where + " refers to camera " + std::to_string(node.camera) +
                    ", which does not exist");
      if (!camera_node && model.cameras[size_t(node.camera)].type == "perspective")
        camera_node = std::make_pair(node.camera, world);
    }
    if (auto it = node.extensions.find("KHR_lights_punctual");
        !counting && it != node.extensions.end()) {
      const tinygltf::Value& ext = it->second;
      int light = -1;
      if (ext.IsObject() && ext.Has("light") && ext.Get("light").IsNumber())
        light = ext.Get("light").GetNumberAsInt();
      if (light < 0 || size_t(light) >= model.lights.size())
        warn(where + ": KHR_lights_punctual refers to a light that does not exist; ignored");
      else
        light_nodes.emplace_back(light, world);
    }
    on_path[size_t(node_index)] = 1;
    for (int child : node.children)
      if (Status s = visit(child, world, on_path, depth + 1); !s) return s;
    on_path[size_t(node_index)] = 0;
    return ok_status();
  }

  Status load_nodes() {
    std::vector<int> roots;
    if (model.defaultScene >= 0) {
      if (size_t(model.defaultScene) >= model.scenes.size())
        return fail("the default scene " + std::to_string(model.defaultScene) + " does not exist");
      roots = model.scenes[size_t(model.defaultScene)].nodes;
    } else {
      // No default scene: every node that is nobody's child.
      std::vector<char> is_child(model.nodes.size(), 0);
      for (const tinygltf::Node& node : model.nodes)
        for (int c : node.children)
          if (c >= 0 && size_t(c) < model.nodes.size()) is_child[size_t(c)] = 1;
      for (size_t i = 0; i < model.nodes.size(); ++i)
        if (!is_child[i]) roots.push_back(int(i));
    }
    std::vector<char> on_path(model.nodes.size(), 0);
    for (bool count_first : {true, false}) {
      counting = count_first;
      visits = 0;
      for (int r : roots)
        if (Status s = visit(r, Mat4(1.0f), on_path, 0); !s) return s;
    }
    return ok_status();
  }

  void load_camera(const Aabb& bounds) {
    if (!camera_node) return;
    const tinygltf::PerspectiveCamera& pc = model.cameras[size_t(camera_node->first)].perspective;
    const Mat4& m = camera_node->second;
    Camera cam;
    cam.position = Vec3(m[3]);
    // Rotation part with the node's scale removed.
    Mat3 r(m);
    bool ok = true;
    for (int c = 0; c < 3; ++c) {
      float len = glm::length(r[c]);
      if (!(len > 0.0f) || !std::isfinite(len))
        ok = false;
      else
        r[c] /= len;
    }
    cam.orientation = ok ? glm::normalize(glm::quat_cast(r)) : Quat(1, 0, 0, 0);
    float yfov = float(pc.yfov);
    if (!(yfov > 0.0f && yfov < kPi)) {
      warn("camera " + std::to_string(camera_node->first) + ": yfov " + std::to_string(pc.yfov) +
           " is not in (0, pi); using 45 degrees");
      yfov = glm::radians(45.0f);
    }
    cam.fov_y_degrees = glm::degrees(yfov);
    float radius = bounds.empty() ? 1.0f : std::max(0.5f * glm::length(bounds.extent()), 1e-3f);
    cam.near_plane = pc.znear > 0.0 ? float(pc.znear) : 0.01f * radius;
    if (pc.zfar > pc.znear && pc.zfar > 0.0) {
      cam.far_plane = float(pc.zfar);
    } else {
      // Infinite projection in glTF: twice the distance to the farthest box corner.
      float far_dist = 0.0f;
      if (!bounds.empty())
        for (int i = 0; i < 8; ++i) {
          Vec3 corner((i & 1) ? bounds.hi.x : bounds.lo.x, (i & 2) ? bounds.hi.y : bounds.lo.y,
                      (i & 4) ? bounds.hi.z : bounds.lo.z);
          far_dist = std::max(far_dist, glm::length(corner - cam.position));
        }
      cam.far_plane = std::max(2.0f * far_dist, 100.0f * cam.near_plane);
    }
    scene.camera = cam;
  }

  void load_lights(const Aabb& bounds) {
    Vec3 center = bounds.empty() ? Vec3(0.0f) : bounds.center();
    float radius = bounds.empty() ? 1.0f : std::max(0.5f * glm::length(bounds.extent()), 1e-3f);
    for (const auto& [index, m] : light_nodes) {
      const tinygltf::Light& gl = model.lights[size_t(index)];
      std::string name =
          "light " + std::to_string(index) + (gl.name.empty() ? "" : " '" + gl.name + "'");
      Vec3 color(1.0f);
      if (gl.color.size() >= 3)
        color = Vec3(float(gl.color[0]), float(gl.color[1]), float(gl.color[2]));
      Vec3 power = color * float(gl.intensity);
      Light light;
      if (gl.type == "directional") {
        light.type = LightType::directional;
        Vec3 dir = Vec3(m * Vec4(0, 0, -1, 0));
        float len = glm::length(dir);
        if (!(len > 0.0f) || !std::isfinite(len)) {
          warn(name + ": degenerate node transform; light ignored");
          continue;
        }
        light.direction = dir / len;
        light.intensity = power;
      } else if (gl.type == "point" || gl.type == "spot") {
        if (gl.type == "spot") warn(name + ": spot light loaded as a point light (no cone)");
        light.type = LightType::point;
        light.position = Vec3(m[3]);
        float d = std::max(glm::length(light.position - center), 0.01f * radius);
        light.intensity = power / (d * d);
      } else {
        warn(name + ": unknown light type '" + gl.type + "'; ignored");
        continue;
      }
      scene.lights.push_back(light);
    }
  }
};

// GLB layout (glTF 2.0 sec. 4.4), all little-endian uint32: header {magic 'glTF', version 2,
// length}, then chunks {length, type, data[length]}, JSON first, then an optional BIN.
// Checked here so a truncated file gets a message that says so.
Status check_glb(const std::string& path, const unsigned char* data, size_t size) {
  auto u32 = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, data + at, 4);
    return v;
  };
  if (size < 12)
    return make_error(path + ": truncated .glb: " + std::to_string(size) +
                      " bytes, shorter than the 12-byte header");
  if (std::memcmp(data, "glTF", 4) != 0)
    return make_error(path + ": not a binary glTF file (magic is not 'glTF')");
  if (u32(4) != 2)
    return make_error(path + ": binary glTF version " + std::to_string(u32(4)) +
                      " is not supported (only 2)");
  uint64_t length = u32(8);
  if (length > size)
    return make_error(path + ": truncated .glb: the header says " + std::to_string(length) +
                      " bytes, the file has " + std::to_string(size));
  if (length < 20) return make_error(path + ": truncated .glb: no JSON chunk");
  uint64_t json_len = u32(12);
  if (u32(16) != 0x4E4F534Au) return make_error(path + ": the first .glb chunk is not JSON");
  if (json_len == 0 || 20 + json_len > length)
    return make_error(path + ": truncated .glb: the JSON chunk (" + std::to_string(json_len) +
                      " bytes) runs past the end of the file");
  uint64_t at = 20 + ((json_len + 3) & ~uint64_t(3));
  if (at + 8 <= length) {
    uint64_t bin_len = u32(size_t(at));
    if (at + 8 + bin_len > length)
      return make_error(path + ": truncated .glb: the BIN chunk (" + std::to_string(bin_len) +
                        " bytes) runs past the end of the file");
  } else if (at < length && 20 + json_len != length) {
    return make_error(path + ": truncated .glb: incomplete chunk header after the JSON chunk");
  }
  return ok_status();
}

// tinygltf (nlohmann json + its own Value conversion) recurses once per nesting level: a
// file nested a few thousand levels deep overflows the stack. glTF needs about 10 levels.
constexpr int kMaxJsonDepth = 256;

Status check_json_depth(const std::string& path, const unsigned char* text, size_t size) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (size_t i = 0; i < size; ++i) {
    unsigned char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        return make_error(path + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                          " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return ok_status();
}

}  // namespace

Status load_gltf(const std::string& path, const unsigned char* data, size_t size, bool binary,
                 Scene& scene, std::vector<std::string>* warnings) {
  if (binary) {
    if (Status s = check_glb(path, data, size); !s) return s;
    uint32_t json_len;
    std::memcpy(&json_len, data + 12, 4);
    if (Status s = check_json_depth(path, data + 20, json_len); !s) return s;
  } else {
    if (Status s = check_json_depth(path, data, size); !s) return s;
  }

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(defer_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  std::string base_dir = fs::path(path).parent_path().string();
  bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(size), base_dir)
                   : loader.LoadASCIIFromString(&model, &err, &warn,
                                                reinterpret_cast<const char*>(data),
                                                unsigned(size), base_dir);
  add_warnings(warnings, path, warn);
  if (!ok) {
    std::string why = one_line(err);
    return make_error(path + ": " + (why.empty() ? "cannot parse glTF" : why));
  }
  for (const std::string& ext : model.extensionsRequired)
    if (ext != "KHR_lights_punctual")
      return make_error(path + ": requires glTF extension " + ext + ", which is not supported");

  GltfLoader g(path, model, scene, warnings);
  g.load_materials();
  if (Status s = g.load_nodes(); !s) return s;
  Aabb bounds = world_bounds(scene);
  g.load_camera(bounds);
  g.load_lights(bounds);
  return ok_status();
}

}  // namespace rlab::scene_io_detail
