// Resolving --scene: a built-in name or a .gltf / .glb / .obj file.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>

#include <string>
#include <vector>

namespace rlab::cli {

// The field of bunnies and spot cows for levels of detail (core/rlab/simplify/lod_field.h),
// built from the course's meshes (so not among core's built-in scenes).
inline constexpr const char* kLodFieldName = "lod-field";
Expected<Scene> load_lod_field(std::vector<std::string>* warnings);

// Empty name: the default built-in scene. Warnings (e.g. a missing texture) are appended.
Expected<Scene> load_scene(const std::string& name_or_path, std::vector<std::string>* warnings);

// The scene's own camera, or one that frames it.
Camera scene_camera(const Scene& scene);

}  // namespace rlab::cli
