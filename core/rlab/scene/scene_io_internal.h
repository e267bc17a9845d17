// The pieces the scene-file loaders share (scene_io.cpp, gltf_loader.cpp, obj_loader.cpp,
// image_file.cpp). Internal to core: not included outside core/rlab/scene/.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rlab::scene_io_detail {

// tinygltf takes sizes as unsigned int; 2 GiB is far above any lab scene.
inline constexpr uint64_t kMaxFileBytes = uint64_t(1) << 31;
// What one loaded scene may hold, over every instance of every mesh (glTF nodes may share a
// mesh: a few hundred bytes of hierarchy can instance it a million times). 2^25 is over three
// times the 10-million-triangle scenes the renderers are sized for; a Mesh costs about 32
// bytes a vertex and 12 a triangle, so the cap keeps a scene near 2 GiB.
inline constexpr uint64_t kMaxSceneTriangles = uint64_t(1) << 25;
inline constexpr uint64_t kMaxSceneVertices = uint64_t(1) << 25;
// Blinn-Phong exponent range for loaded materials (glTF's mapping and OBJ's Ns).
inline constexpr float kMinShininess = 1.0f;
inline constexpr float kMaxShininess = 1000.0f;

// The loaders, one per format (gltf_loader.cpp, obj_loader.cpp). They fill `scene` (meshes,
// materials, textures, camera, lights); load_scene_file() does the rest (normals, defaults,
// validate()). Errors name the path.
// `bytes` is the whole file (non-empty, under kMaxFileBytes); `path` names it in messages
// and its folder holds the relative resources.
Status load_gltf(const std::string& path, const unsigned char* bytes, size_t size, bool binary,
                 Scene& scene, std::vector<std::string>* warnings);
Status load_obj(const std::string& path, const unsigned char* bytes, size_t size, Scene& scene,
                std::vector<std::string>* warnings);

// Messages are one line: names from the file (mesh, material, image) may hold any byte.
std::string printable(std::string s);
std::string lower(std::string s);
// Multi-line library messages joined into one line: "a; b".
std::string one_line(const std::string& text);
// Each non-empty line of a library's warning text as one warning "path: line".
void add_warnings(std::vector<std::string>* warnings, const std::string& path,
                  const std::string& text);
// The whole file; errors ("path: cannot open", too large, read error) name the path.
Expected<std::vector<unsigned char>> read_file_bytes(const std::string& path);
// The index of a Material{} named "default", added to the scene on first use (cached).
int default_material(Scene& scene, int& cached);
// World-space bounds of the scene's finite vertex positions.
Aabb world_bounds(const Scene& scene);

// image_file.cpp: texture images.
// 8-bit or 16-bit sRGB-encoded image bytes (PNG, JPEG, ... as stb_image reads them) to a
// linear texture (srgb false: data textures, normal and bump maps, keep code / max).
// Returns an error message (no file prefix) on failure.
Expected<ColorImage> decode_srgb_image(const unsigned char* bytes, size_t size, bool srgb = true);
// Appends a texture with these texels and its mipmaps to the scene; returns its index.
int add_texture(Scene& scene, std::string name, ColorImage texels);

}  // namespace rlab::scene_io_detail
