// Resolving --scene: a built-in name or a .gltf / .glb / .obj file.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>

#include <string>
#include <vector>

namespace rlab::cli {

// Empty name: the default built-in scene. Warnings (e.g. a missing texture) are appended.
Expected<Scene> load_scene(const std::string& name_or_path, std::vector<std::string>* warnings);

// The scene's own camera, or one that frames it.
Camera scene_camera(const Scene& scene);

}  // namespace rlab::cli
