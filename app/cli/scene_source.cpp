#include "scene_source.h"

#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/scene_io.h>

#include <filesystem>

namespace rlab::cli {

Expected<Scene> load_scene(const std::string& name_or_path, std::vector<std::string>* warnings) {
  std::string name = name_or_path.empty() ? std::string(kDefaultSceneName) : name_or_path;
  for (const BuiltinSceneInfo& info : builtin_scenes())
    if (name == info.name) return make_builtin_scene(name);
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".gltf" || ext == ".glb" || ext == ".obj") return load_scene_file(name, warnings);
  std::string names;
  for (const BuiltinSceneInfo& info : builtin_scenes()) {
    if (!names.empty()) names += ", ";
    names += info.name;
  }
  return make_error("--scene: '" + name + "' is neither a built-in scene (" + names +
                    ") nor a .gltf, .glb or .obj file");
}

Camera scene_camera(const Scene& scene) {
  return scene.camera ? *scene.camera : framing_camera(scene);
}

}  // namespace rlab::cli
