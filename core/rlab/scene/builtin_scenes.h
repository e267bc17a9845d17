// The procedural scenes the lectures and labs use, by name (`renderlab scenes` lists them).
// Each is small enough to read in one screen of builtin_scenes.cpp and sets its own
// camera (framed for a 16:9 image, near/far fitted to the scene), lights, ambient L_a and
// materials. All are deterministic.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rlab {

struct BuiltinSceneInfo {
  const char* name;
  const char* description;  // one line: what the scene teaches
};

// In display order; the default scene comes first.
const std::vector<BuiltinSceneInfo>& builtin_scenes();

// The scene called `name`; an unknown name is an error that lists the known ones. Besides
// the listed names, "dense:N" (N triangles, or Nk / NM) is the dense terrain with about N
// triangles (2 * round(sqrt(N / 2))^2), up to builtin::kMaxDenseTriangles: the scale tests.
Expected<Scene> make_builtin_scene(const std::string& name);
inline constexpr const char* kDenseSizedPrefix = "dense:";

inline constexpr const char* kDefaultSceneName = "showcase";

// Design numbers of the scenes that the tests (and docs) check against the geometry.
namespace builtin {
// zfight: two floors kZfightGap apart under a camera kZfightEyeHeight above them, so
// along any view ray the two hits differ by the relative depth kZfightGap / eye height.
inline constexpr float kZfightEyeHeight = 2.0f;
inline constexpr float kZfightGap = 2e-4f;     // 1e-4 of the eye height
inline constexpr float kZfightNear = 0.02f;    // the (deliberately small) near plane
inline constexpr float kZfightFar = 1600.0f;
// checker: the floor texture and how often it repeats per side of the floor.
inline constexpr int kCheckerTextureSize = 256;
inline constexpr int kCheckerTextureSquares = 8;  // per side of the texture
inline constexpr float kCheckerUvRepeat = 50.0f;  // tiles along the 400 m floor: 1 m squares
// dense: terrain grid and seed.
inline constexpr int kDenseCells = 256;  // 2 * 256^2 = 131072 triangles
inline constexpr uint32_t kDenseSeed = 20240917u;
// dense:N: at most 2^25 triangles (33.5 million, the file loaders' limit too; about 1 GB of
// mesh and as much again flattened).
inline constexpr uint64_t kMaxDenseTriangles = uint64_t(1) << 25;
}  // namespace builtin

}  // namespace rlab
