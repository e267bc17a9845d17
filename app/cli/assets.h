// The course's assets (assets/ in the repository: meshes, later textures and panoramas),
// found from any working directory, so no user needs ../shared or a particular `cd`.
//
// Search order (the first folder that holds models/ wins):
//   1. $RLAB_ASSETS                        (a user's own copy)
//   2. <folder of the executable>/../../assets   (the build tree: build/bin/renderlab)
//   3. <folder of the executable>/../share/renderlab/assets   (an installed tree)
//   4. the source tree's assets/ as configured (RLAB_SOURCE_ASSETS, set by CMake)
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rlab::cli {

struct AssetModel {
  std::string name;  // the file name without extension, e.g. "stanford-bunny"
  std::string path;  // the .glb (or .gltf / .obj) in assets/models/
};

// The assets folder, or nullopt when none of the places above has one.
std::optional<std::string> assets_dir();

// Every mesh in assets/models, by name (a .glb is preferred over an .obj of the same name).
std::vector<AssetModel> asset_models();

// The path of the model called `name` (e.g. "stanford-bunny"), or nullopt.
std::optional<std::string> find_asset_model(const std::string& name);

}  // namespace rlab::cli
