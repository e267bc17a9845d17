// Scene file loading: the extension picks the loader (glTF 2.0: gltf_loader.cpp; Wavefront
// OBJ: obj_loader.cpp; their texture images: image_file.cpp), then every scene is finished
// the same way (normals, default material and lights, validate()). The mappings
// (materials, lights, camera, texture coordinates) are documented in scene_io.h.
//
// Sources: Khronos glTF 2.0 specification; the Wavefront OBJ / MTL format descriptions
// (the loaders cite their sections).
#include <rlab/scene/scene_io.h>
#include <rlab/scene/scene_io_internal.h>

#include <cctype>
#include <filesystem>
#include <fstream>

namespace rlab {
namespace scene_io_detail {

std::string printable(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return s;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string one_line(const std::string& text) {
  std::string out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '.'))
      line.pop_back();
    size_t first = line.find_first_not_of(" \t");
    if (first != std::string::npos) {
      if (!out.empty()) out += "; ";
      out += line.substr(first);
    }
    start = end + 1;
  }
  return out;
}

void add_warnings(std::vector<std::string>* warnings, const std::string& path,
                  const std::string& text) {
  if (!warnings) return;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = one_line(text.substr(start, end - start));
    if (!line.empty()) warnings->push_back(path + ": " + line);
    start = end + 1;
  }
}

Expected<std::vector<unsigned char>> read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return make_error(path + ": cannot open");
  std::streamoff size = in.tellg();
  if (size < 0) return make_error(path + ": cannot read");
  if (uint64_t(size) >= kMaxFileBytes)
    return make_error(path + ": " + std::to_string(size) + " bytes is too large (limit 2 GiB)");
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    return make_error(path + ": read error");
  return bytes;
}

int default_material(Scene& scene, int& cached) {
  if (cached < 0) {
    Material m;
    m.name = "default";
    cached = int(scene.materials.size());
    scene.materials.push_back(m);
  }
  return cached;
}

Aabb world_bounds(const Scene& scene) {
  Aabb b;
  for (const Mesh& m : scene.meshes)
    for (const Vec3& p : m.positions)
      if (is_finite(p)) b.extend(Vec3(m.model * Vec4(p, 1.0f)));
  return b;
}

}  // namespace scene_io_detail

std::vector<Light> default_light_rig() {
  // Directions are the way the light travels (Light::direction): the key comes from the
  // upper right front, the fill from the left at about eye height, the rim from behind
  // and above, so silhouettes stay visible against the dark background.
  Light key, fill, rim;
  key.type = fill.type = rim.type = LightType::directional;
  key.direction = glm::normalize(Vec3(-1.0f, -1.2f, -1.0f));
  key.intensity = Vec3(0.90f, 0.88f, 0.84f);  // slightly warm
  fill.direction = glm::normalize(Vec3(1.0f, -0.2f, -0.6f));
  fill.intensity = Vec3(0.28f, 0.30f, 0.34f);  // slightly cool
  rim.direction = glm::normalize(Vec3(-0.2f, -0.8f, 1.0f));
  rim.intensity = Vec3(0.15f);
  return {key, fill, rim};
}

namespace {

using namespace scene_io_detail;
namespace fs = std::filesystem;

// The format by extension: 'g' glTF, 'b' GLB, 'o' OBJ; an error names the path otherwise.
Expected<char> scene_format(const std::string& path) {
  std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".gltf") return 'g';
  if (ext == ".glb") return 'b';
  if (ext == ".obj") return 'o';
  return make_error(path + ": unknown extension '" + ext + "' (expected .gltf, .glb or .obj)");
}

Expected<Scene> load_scene_bytes_impl(const std::string& path, char format, const unsigned char* bytes,
                                      size_t size, std::vector<std::string>* warnings) {
  if (size == 0) return make_error(path + ": empty file");
  if (uint64_t(size) >= kMaxFileBytes)
    return make_error(path + ": " + std::to_string(size) + " bytes is too large (limit 2 GiB)");
  Scene scene;
  scene.name = fs::path(path).filename().string();
  Status loaded = format == 'o' ? load_obj(path, bytes, size, scene, warnings)
                                : load_gltf(path, bytes, size, format == 'b', scene, warnings);
  if (!loaded) return Error{loaded.error()};

  // Finish: normals, default material and lights, then the checks every algorithm needs.
  if (triangle_count(scene) == 0) return make_error(path + ": contains no triangles");
  for (Mesh& m : scene.meshes)
    if (m.normals.empty()) compute_vertex_normals(m);
  if (scene.materials.empty()) {
    int unused = -1;
    default_material(scene, unused);
  }
  if (scene.lights.empty()) scene.lights = default_light_rig();
  Status valid = validate(scene);
  if (!valid) {
    // validate() names the scene (the file name); name the path as given instead.
    std::string message = valid.error();
    std::string prefix = scene.name + ": ";
    if (message.rfind(prefix, 0) == 0) message = path + ": " + message.substr(prefix.size());
    return make_error(message);
  }
  return scene;
}

Expected<Scene> load_scene_file_impl(const std::string& path, std::vector<std::string>* warnings) {
  std::error_code ec;
  fs::path p(path);
  if (path.empty()) return make_error("(empty path): no file name given");
  if (!fs::exists(p, ec)) return make_error(path + ": no such file");
  if (fs::is_directory(p, ec)) return make_error(path + ": is a directory, not a scene file");
  Expected<char> format = scene_format(path);
  if (!format) return Error{format.error()};
  auto bytes = read_file_bytes(path);
  if (!bytes) return Error{bytes.error()};
  return load_scene_bytes_impl(path, *format, bytes->data(), bytes->size(), warnings);
}

// Messages are one line and printable, whatever bytes the file's names hold.
Expected<Scene> finish_messages(Expected<Scene> scene, std::vector<std::string>* warnings,
                                size_t first_warning) {
  if (warnings)
    for (size_t i = first_warning; i < warnings->size(); ++i)
      (*warnings)[i] = printable(std::move((*warnings)[i]));
  if (!scene) return make_error(printable(scene.error()));
  return scene;
}

}  // namespace

Expected<Scene> load_scene_file(const std::string& path, std::vector<std::string>* warnings) {
  size_t first_warning = warnings ? warnings->size() : 0;
  return finish_messages(load_scene_file_impl(path, warnings), warnings, first_warning);
}

Expected<Scene> load_scene_memory(const std::string& name, const unsigned char* bytes, size_t size,
                                  std::vector<std::string>* warnings) {
  size_t first_warning = warnings ? warnings->size() : 0;
  if (name.empty()) return make_error("(empty name): no file name given");
  Expected<char> format = scene_format(name);
  if (!format) return finish_messages(Error{format.error()}, warnings, first_warning);
  return finish_messages(load_scene_bytes_impl(name, *format, bytes, size, warnings), warnings,
                         first_warning);
}

}  // namespace rlab
