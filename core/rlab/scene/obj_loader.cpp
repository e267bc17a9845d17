// Wavefront OBJ + MTL loading through tinyobjloader 2.0 rc10. The mappings (materials,
// texture coordinates, triangulation) are documented in scene_io.h.
//
// Sources: the Wavefront OBJ and MTL file formats (Appendix B1 of the Advanced Visualizer
// manual).
//
// Robustness contract: the input is untrusted. Vertex lines are scanned for NaN and
// infinity first (tinyobjloader reads them as 0), its skin-weight lines are commented out
// (prepare_obj_text); face indices are checked against the
// attribute counts (tinyobjloader only warns) before a vertex is read.
#include <rlab/scene/scene_io_internal.h>

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

namespace rlab::scene_io_detail {
namespace {

namespace fs = std::filesystem;

struct ObjCorner {
  int v, vt, vn;
  bool operator==(const ObjCorner& o) const { return v == o.v && vt == o.vt && vn == o.vn; }
};
struct ObjCornerHash {
  size_t operator()(const ObjCorner& c) const {
    uint64_t h = uint64_t(uint32_t(c.v)) * 0x9E3779B97F4A7C15ull;
    h ^= uint64_t(uint32_t(c.vt)) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= uint64_t(uint32_t(c.vn)) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return size_t(h);
  }
};

// One output mesh (an OBJ shape's faces that share a material), with (v, vt, vn) dedup.
struct ObjMeshBuilder {
  Mesh mesh;
  std::unordered_map<ObjCorner, uint32_t, ObjCornerHash> corner_index;
  bool missing_normal = false;
  bool any_uv = false;

  uint32_t corner(const tinyobj::attrib_t& a, const tinyobj::index_t& i) {
    ObjCorner key{i.vertex_index, i.texcoord_index, i.normal_index};
    auto [it, inserted] = corner_index.try_emplace(key, uint32_t(mesh.positions.size()));
    if (!inserted) return it->second;
    size_t v = size_t(i.vertex_index);
    mesh.positions.push_back({a.vertices[3 * v], a.vertices[3 * v + 1], a.vertices[3 * v + 2]});
    if (i.normal_index >= 0) {
      size_t n = size_t(i.normal_index);
      mesh.normals.push_back({a.normals[3 * n], a.normals[3 * n + 1], a.normals[3 * n + 2]});
    } else {
      missing_normal = true;
      mesh.normals.push_back(Vec3(0.0f));
    }
    if (i.texcoord_index >= 0) {
      size_t t = size_t(i.texcoord_index);
      // OBJ's v points up; ours (glTF's) points down.
      mesh.uvs.push_back({a.texcoords[2 * t], 1.0f - a.texcoords[2 * t + 1]});
      any_uv = true;
    } else {
      mesh.uvs.push_back(Vec2(0.0f));
    }
    return it->second;
  }
};

// tinyobjloader's number parser accumulates an exponent in an int, checked against
// INT_MAX / 10 before each digit but not after adding it: "1e2147483648" overflows
// (undefined behaviour, found by fuzz_obj). An exponent of 10 or more significant digits
// (after a digit or '.' of the mantissa) is refused before it is parsed; any such number is
// infinite or zero as a float anyway.
bool has_overlong_exponent(const std::string& text, size_t begin, size_t end) {
  for (size_t i = begin + 1; i < end; ++i) {
    if ((text[i] != 'e' && text[i] != 'E') ||
        !(std::isdigit(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.'))
      continue;
    size_t j = i + 1;
    if (j < end && (text[j] == '+' || text[j] == '-')) ++j;
    while (j < end && text[j] == '0') ++j;
    size_t digits = 0;
    while (j < end && std::isdigit(static_cast<unsigned char>(text[j]))) ++j, ++digits;
    if (digits >= 10) return true;
  }
  return false;
}

// One pass over the lines as tinyobjloader splits them (at \n, \r\n or a lone \r; leading
// blanks skipped), before it parses them:
//  - it reads "nan" and "inf" as 0 (its number parser knows digits only), so a vertex
//    written with them would load as a silently wrong, finite point: an error naming the line;
//  - its "vw" lines (skin weights, which we do not use) convert a float joint id to int
//    unchecked (undefined behaviour past 2^31: found by fuzz_obj): turned into comments;
//  - number lines (v, vt, vn, vp, t; every MTL line but newmtl) with an exponent it would
//    overflow: an error naming the line.
// `mtl`: the text is an MTL file (no vertex checks; numbers on every line but newmtl).
Status prepare_obj_text(const std::string& path, std::string& text, bool mtl = false) {
  size_t number = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find_first_of("\r\n", start);
    if (end == std::string::npos) end = text.size();
    ++number;
    size_t p = text.find_first_not_of(" \t", start);
    if (p != std::string::npos && p < end) {
      auto word = [&](const char* w) {
        size_t n = std::strlen(w);
        return text.compare(p, n, w) == 0 && (p + n == end || text[p + n] == ' ' || text[p + n] == '\t');
      };
      bool numbers = mtl ? !word("newmtl")
                         : word("v") || word("vt") || word("vn") || word("vp") || word("t");
      if (!mtl && word("vw")) {
        text[p] = '#';
        numbers = false;
      } else if (!mtl && word("v")) {
        for (size_t i = p + 2; i < end; ++i) {
          char c = char(std::tolower(static_cast<unsigned char>(text[i])));
          if (c == 'n' || c == 'i')  // the first letter of nan or inf: no other OBJ number has one
            return make_error(path + ": line " + std::to_string(number) +
                              ": vertex has a NaN or infinite coordinate");
          if (c == '#') break;
        }
      }
      if (numbers && has_overlong_exponent(text, p, end))
        return make_error(path + ": line " + std::to_string(number) +
                          ": a number's exponent has 10 or more digits");
    }
    start = end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
  }
  return ok_status();
}

// tinyobjloader's output for one file, faces not yet triangulated.
struct ObjFile {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
};

// MTL files for tinyobjloader, relative to the OBJ's folder: only a regular file, read whole
// under kMaxFileBytes (its own reader would follow "mtllib /dev/zero" forever, and it splits
// the folder at ':').
struct MtlFileReader : tinyobj::MaterialReader {
  fs::path folder;
  explicit MtlFileReader(fs::path f) : folder(std::move(f)) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* names, std::string* warn, std::string* err) override {
    const fs::path file = fs::path(name).is_absolute() || folder.empty() ? fs::path(name) : folder / name;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      if (warn) *warn += "material file " + file.string() + " not found or not a regular file\n";
      return false;
    }
    auto bytes = read_file_bytes(file.string());
    if (!bytes) {
      if (warn) *warn += bytes.error() + "\n";
      return false;
    }
    std::string text(bytes->begin(), bytes->end());
    if (Status s = prepare_obj_text(file.string(), text, /*mtl=*/true); !s) {
      if (warn) *warn += s.error() + "\n";
      return false;
    }
    std::istringstream in(text);
    tinyobj::LoadMtl(names, materials, &in, warn, err);
    return true;
  }
};

// Parses the file and its MTL files (relative to `folder`). tinyobjloader's warnings are
// passed on, except the index-range ones: check_face_indices reports those as errors,
// naming the face.
Status parse_obj(const std::string& path, const std::string& text, const fs::path& folder,
                 ObjFile& obj, std::vector<std::string>* warnings) {
  std::string warn, err;
  std::istringstream in(text);
  MtlFileReader mtl_reader(folder);
  // triangulate = false: we triangulate (and check every index) ourselves, since
  // tinyobjloader silently drops quads with bad indices and keeps bad triangles.
  bool ok = tinyobj::LoadObj(&obj.attrib, &obj.shapes, &obj.materials, &warn, &err, &in,
                             &mtl_reader, /*triangulate=*/false, /*default_vcols_fallback=*/false);
  if (!ok) {
    std::string why = one_line(err);
    return make_error(path + ": " + (why.empty() ? "cannot parse OBJ" : why));
  }
  std::string kept;
  size_t start = 0;
  while (start < warn.size()) {
    size_t end = warn.find('\n', start);
    if (end == std::string::npos) end = warn.size();
    std::string line = warn.substr(start, end - start);
    if (line.find("indices out of bounds") == std::string::npos) kept += line + "\n";
    start = end + 1;
  }
  add_warnings(warnings, path, kept + err);
  return ok_status();
}

// The MTL texture maps of one OBJ file, each image file read once (per sRGB / data use).
// map_Kd: sRGB colour; norm (tangent-space normal map) and bump / map_Bump (height, -bm
// scale): data, read without sRGB decoding. A file that fails: a warning, no map (-1).
struct ObjTextureMaps {
  const std::string& path;  // the OBJ file, for messages
  const fs::path& folder;   // relative map names are relative to it
  Scene& scene;
  std::vector<std::string>* warnings;
  std::map<std::string, int> texture_of_file;  // file name (+ "#data") -> texture, -1 failed

  int load(std::string name, const std::string& material, const char* statement, bool srgb,
           const char* fallback) {
    std::replace(name.begin(), name.end(), '\\', '/');
    fs::path tex_path = fs::path(name).is_absolute() ? fs::path(name) : folder / name;
    std::string key = tex_path.string();
    auto it = texture_of_file.find(key + (srgb ? "" : "#data"));
    if (it != texture_of_file.end()) return it->second;
    int index = -1;
    Expected<ColorImage> image = make_error("not read");
    if (srgb) {
      image = read_image_linear(key);
    } else {
      auto bytes = read_file_bytes(key);
      image = bytes ? decode_srgb_image(bytes->data(), bytes->size(), false)
                    : Expected<ColorImage>(make_error(bytes.error()));
      if (!image && bytes) image = make_error(key + ": " + image.error());
    }
    if (!image) {
      if (warnings)
        warnings->push_back(path + ": material '" + material + "': " + statement + ": " +
                            image.error() + "; " + fallback);
    } else if (image->width > kMaxImageSide || image->height > kMaxImageSide) {
      if (warnings)
        warnings->push_back(path + ": material '" + material + "': " + statement + " " + key +
                            " is larger than " + std::to_string(kMaxImageSide) +
                            " pixels per side; " + fallback);
    } else {
      index = add_texture(scene, key, std::move(image.value()));
    }
    texture_of_file.emplace(key + (srgb ? "" : "#data"), index);
    return index;
  }
};

// MTL Kd -> d, Ks -> s, Ns -> x (clamped; not a number: 32), maps through `maps`.
Material obj_material(const tinyobj::material_t& om, ObjTextureMaps& maps) {
  Material m;
  m.name = om.name;
  m.diffuse = Vec3(om.diffuse[0], om.diffuse[1], om.diffuse[2]);
  m.specular = Vec3(om.specular[0], om.specular[1], om.specular[2]);
  float ns = float(om.shininess);
  m.shininess = std::isfinite(ns) ? std::clamp(ns, kMinShininess, kMaxShininess) : 32.0f;
  if (!om.diffuse_texname.empty())
    m.diffuse_texture =
        maps.load(om.diffuse_texname, m.name, "map_Kd", true, "using its flat colour Kd");
  if (!om.normal_texname.empty())
    m.normal_texture =
        maps.load(om.normal_texname, m.name, "norm", false, "using its geometric normals");
  if (!om.bump_texname.empty()) {
    m.bump_texture =
        maps.load(om.bump_texname, m.name, "bump", false, "using its geometric normals");
    float bm = float(om.bump_texopt.bump_multiplier);
    m.bump_scale = std::isfinite(bm) ? bm : 1.0f;
  }
  return m;
}

// Every index of face `face_number` (1-based over the file) inside the attribute arrays.
// tinyobjloader has made indices 0-based (relative ones resolved): reported 1-based.
Status check_face_indices(const std::string& path, size_t face_number, const tinyobj::index_t* idx,
                          size_t count, const tinyobj::attrib_t& attrib) {
  const long long nv = (long long)(attrib.vertices.size() / 3);
  const long long nt = (long long)(attrib.texcoords.size() / 2);
  const long long nn = (long long)(attrib.normals.size() / 3);
  auto bad = [&](const char* what, const char* plural, int index, long long n) {
    std::string has =
        index >= 0 ? std::string(" has ") + what + " index " + std::to_string(index + 1)
                   : std::string(" has a ") + what + " index outside 1.." + std::to_string(n);
    return make_error(path + ": face " + std::to_string(face_number) + has + ", but the file has " +
                      std::to_string(n) + " " + (n == 1 ? what : plural));
  };
  for (size_t k = 0; k < count; ++k) {
    const tinyobj::index_t& i = idx[k];
    if (i.vertex_index < 0 || i.vertex_index >= nv)
      return bad("vertex", "vertices", i.vertex_index, nv);
    if (i.texcoord_index < -1 || i.texcoord_index >= nt)
      return bad("texture coordinate", "texture coordinates", i.texcoord_index, nt);
    if (i.normal_index < -1 || i.normal_index >= nn)
      return bad("normal", "normals", i.normal_index, nn);
  }
  return ok_status();
}

// Triangulates one face of 3..255 checked corners into b: a quad along its shorter
// diagonal (better for non-planar quads), a larger polygon as a fan from its first vertex
// (convex polygons assumed).
void add_face(ObjMeshBuilder& b, const tinyobj::attrib_t& attrib, const tinyobj::index_t* idx,
              size_t count) {
  uint32_t c[255];
  for (size_t k = 0; k < count; ++k) c[k] = b.corner(attrib, idx[k]);
  auto tri = [&](size_t i, size_t j, size_t k) {
    b.mesh.indices.insert(b.mesh.indices.end(), {c[i], c[j], c[k]});
  };
  if (count == 4) {
    const auto& p = b.mesh.positions;
    float d02 = glm::dot(p[c[2]] - p[c[0]], p[c[2]] - p[c[0]]);
    float d13 = glm::dot(p[c[3]] - p[c[1]], p[c[3]] - p[c[1]]);
    if (!(d13 < d02)) {
      tri(0, 1, 2);
      tri(0, 2, 3);
    } else {
      tri(0, 1, 3);
      tri(1, 2, 3);
    }
  } else {
    for (size_t k = 1; k + 1 < count; ++k) tri(0, k, k + 1);
  }
}

// One OBJ shape -> one mesh per material it uses (in first-use order), appended to the
// scene. face_number counts faces over the whole file (1-based, for messages);
// default_index caches the default material.
Status add_shape(const std::string& path, const ObjFile& obj, const tinyobj::shape_t& shape,
                 size_t& face_number, int& default_index, Scene& scene) {
  const tinyobj::mesh_t& sm = shape.mesh;
  size_t corners = 0;
  for (unsigned char c : sm.num_face_vertices) corners += c;
  if (corners != sm.indices.size())
    return make_error(path + ": shape '" + shape.name +
                      "' has a face with more than 255 vertices (not supported)");
  std::vector<std::pair<int, ObjMeshBuilder>> builders;  // by material, first-use order
  size_t offset = 0;
  for (size_t f = 0; f < sm.num_face_vertices.size(); ++f) {
    ++face_number;
    size_t count = sm.num_face_vertices[f];
    const tinyobj::index_t* idx = sm.indices.data() + offset;
    offset += count;
    if (Status s = check_face_indices(path, face_number, idx, count, obj.attrib); !s) return s;
    if (count < 3) continue;
    int mat = f < sm.material_ids.size() ? sm.material_ids[f] : -1;
    if (mat < 0 || size_t(mat) >= obj.materials.size()) mat = -1;
    auto it = std::find_if(builders.begin(), builders.end(),
                           [&](const auto& b) { return b.first == mat; });
    if (it == builders.end()) {
      builders.emplace_back(mat, ObjMeshBuilder{});
      it = builders.end() - 1;
    }
    add_face(it->second, obj.attrib, idx, count);
  }
  for (auto& [mat, b] : builders) {
    b.mesh.name = shape.name.empty() ? "shape" : shape.name;
    if (builders.size() > 1 && mat >= 0) b.mesh.name += ":" + obj.materials[size_t(mat)].name;
    b.mesh.material = mat >= 0 ? mat : default_material(scene, default_index);
    if (b.missing_normal) b.mesh.normals.clear();  // computed for the whole mesh later
    if (!b.any_uv) b.mesh.uvs.clear();
    scene.meshes.push_back(std::move(b.mesh));
  }
  return ok_status();
}

}  // namespace

Status load_obj(const std::string& path, const unsigned char* bytes, size_t size, Scene& scene,
                std::vector<std::string>* warnings) {
  // Check the file, then parse it.
  std::string text(reinterpret_cast<const char*>(bytes), size);
  if (Status st = prepare_obj_text(path, text); !st) return st;
  const fs::path folder = fs::path(path).parent_path();
  ObjFile obj;
  if (Status st = parse_obj(path, text, folder, obj, warnings); !st) return st;

  // Materials and their textures.
  ObjTextureMaps maps{path, folder, scene, warnings, {}};
  for (const tinyobj::material_t& om : obj.materials)
    scene.materials.push_back(obj_material(om, maps));

  // Faces: check, triangulate, deduplicate.
  int default_index = -1;
  size_t face_number = 0;
  for (const tinyobj::shape_t& shape : obj.shapes)
    if (Status st = add_shape(path, obj, shape, face_number, default_index, scene); !st) return st;
  return ok_status();
}

}  // namespace rlab::scene_io_detail
