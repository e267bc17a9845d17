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

using RenderFunction = Expected<Frame> (*)(const Scene&, const Camera&, const RenderSettings&);

struct AlgorithmInfo {
  const char* name;         // --algo value
  const char* description;  // one line for --help and the app
  RenderFunction render;
};

// Every CPU algorithm core offers, in display order. ("gl", the GPU reference, lives in app/.)
const std::vector<AlgorithmInfo>& algorithms();
const AlgorithmInfo* find_algorithm(const std::string& name);

// Validates scene and settings, applies near/far overrides to the camera, dispatches on
// settings.algorithm. The error names the problem (bad scene, bad setting, unknown algorithm).
Expected<Frame> render(const Scene& scene, const Camera& camera, const RenderSettings& settings);

// The camera actually used for settings (near/far overrides applied).
Camera effective_camera(const Camera& camera, const RenderSettings& settings);

}  // namespace rlab
