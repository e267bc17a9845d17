#include "scene_source.h"

#include "assets.h"

#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/scene_io.h>
#include <rlab/simplify/lod_field.h>

#include <filesystem>

namespace rlab::cli {

Expected<Scene> load_lod_field(std::vector<std::string>* warnings) {
  std::vector<Scene> sources;
  for (const char* model : {"stanford-bunny", "spot"}) {
    std::optional<std::string> path = find_asset_model(model);
    if (!path) return make_error(std::string("--scene lod-field: needs assets/models/") + model + " (set RLAB_ASSETS)");
    auto scene = load_scene_file(*path, warnings);
    if (!scene) return make_error("--scene lod-field: " + scene.error());
    scene->name = model;
    sources.push_back(std::move(*scene));
  }
  return simp::make_lod_field(sources);
}

Expected<Scene> load_scene(const std::string& name_or_path, std::vector<std::string>* warnings) {
  std::string name = name_or_path.empty() ? std::string(kDefaultSceneName) : name_or_path;
  for (const BuiltinSceneInfo& info : builtin_scenes())
    if (name == info.name) return make_builtin_scene(name);
  if (name == kLodFieldName) return load_lod_field(warnings);
  if (name.rfind(kDenseSizedPrefix, 0) == 0) return make_builtin_scene(name);
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".gltf" || ext == ".glb" || ext == ".obj") return load_scene_file(name, warnings);
  if (std::optional<std::string> path = find_asset_model(name)) return load_scene_file(*path, warnings);
  std::string names;
  for (const BuiltinSceneInfo& info : builtin_scenes()) names += (names.empty() ? "" : ", ") + std::string(info.name);
  std::string models;
  for (const AssetModel& m : asset_models()) models += (models.empty() ? "" : ", ") + m.name;
  return make_error("--scene: '" + name + "' is neither a built-in scene (" + names + ", " + kLodFieldName + ", dense:N), a mesh in assets/models (" +
                    (models.empty() ? std::string("no assets folder found; set RLAB_ASSETS") : models) +
                    ") nor a .gltf, .glb or .obj file");
}

Camera scene_camera(const Scene& scene) {
  return scene.camera ? *scene.camera : framing_camera(scene);
}

}  // namespace rlab::cli
