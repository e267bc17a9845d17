// render.json: every setting, the image size, the camera (its parameters and its view and
// projection matrices, 16 numbers each, column-major as GLM stores them), timings and
// counters. `--camera render.json` reads the camera block back, so a render can be repeated.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>

#include <nlohmann/json.hpp>

#include <string>

namespace rlab::cli {

nlohmann::json settings_json(const RenderSettings& settings);
nlohmann::json camera_json(const Camera& camera, const RenderSettings& settings);
nlohmann::json frame_json(const Frame& frame);  // timings, counters, extra

// Reads the "camera" block of a render.json (or a bare camera object). Errors name the file:
// not JSON, a missing or non-numeric field, NaN or infinity, a zero quaternion, a field of
// view outside (0, 180) degrees, not 0 < near < far.
Expected<Camera> read_camera_file(const std::string& path);
// The same from the file's text; `path` starts every message.
Expected<Camera> parse_camera_json(const std::string& text, const std::string& path);

}  // namespace rlab::cli
