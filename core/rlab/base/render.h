// The one entry point: render(scene, camera, settings) -> Frame, for every algorithm.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>

#include <string>
#include <vector>

namespace rlab {

namespace rc {
class AccelCache;  // core/rlab/raycast/accel_cache.h
}

using RenderFunction = Expected<Frame> (*)(const Scene&, const Camera&, const RenderSettings&);
// The same frame with what it can reuse from earlier frames of the same geometry.
using CachedRenderFunction = Expected<Frame> (*)(const Scene&, const Camera&, const RenderSettings&, rc::AccelCache&);

struct AlgorithmInfo {
  const char* name;         // --algo value
  const char* description;  // one line for --help and the app
  RenderFunction render;
  CachedRenderFunction render_cached = nullptr;  // the ray casters with a tree: BVH, kd-tree
};

// Every CPU algorithm core offers, in display order. ("gl", the GPU reference, lives in app/.)
const std::vector<AlgorithmInfo>& algorithms();
const AlgorithmInfo* find_algorithm(const std::string& name);

// Validates scene and settings, applies near/far overrides to the camera, dispatches on
// settings.algorithm. The error names the problem (bad scene, bad setting, unknown algorithm).
Expected<Frame> render(const Scene& scene, const Camera& camera, const RenderSettings& settings);
// The same frame, bit for bit, for a sequence of frames of one scene: the ray casters take
// their BVH or kd-tree from `cache` and build it only when the scene's triangles changed
// (a supersampled frame builds it once for all its samples). Other algorithms ignore it.
Expected<Frame> render(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                       rc::AccelCache& cache);

// The camera actually used for settings (near/far overrides applied).
Camera effective_camera(const Camera& camera, const RenderSettings& settings);

}  // namespace rlab
