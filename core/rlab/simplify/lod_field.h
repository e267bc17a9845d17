// The "lod-field" scene: many instances of a few meshes at many distances from the camera,
// where levels of detail matter (issue 15). Built from meshes the caller loads (core reads no
// asset folders: the CLI and app pass the course's bunny and spot).
//
// Contract: each source is scaled so its largest box extent is 1 world unit and stood on
// y = 0; `count` instances (sources alternating, a deterministic jitter in position and a turn
// about y) fill a wedge on a ground plane from 2 to 60 units in front of the camera at
// (0, 1.6, 3) looking down -z, widening with distance so every instance is in view at a
// 50-degree vertical field of view and 16:9.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>

#include <vector>

namespace rlab::simp {

inline constexpr int kLodFieldCount = 120;

// Errors: no sources, a source without triangles, count out of [1, 10000].
Expected<Scene> make_lod_field(const std::vector<Scene>& sources, int count = kLodFieldCount);

}  // namespace rlab::simp
