// Fuzz target: the camera block of a render.json as `--camera FILE` reads it
// (app/cli/render_json.cpp, parse_camera_json). A camera comes out only when it is usable
// (finite, unit orientation, 0 < fov < 180, 0 < near < far), and it survives the round trip
// through camera_json, which writes render.json; otherwise a one-line error naming the file.
#include "cli/render_json.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string name = "render.json";
  const std::string text(reinterpret_cast<const char*>(data), size);
  rlab::Expected<rlab::Camera> camera = rlab::cli::parse_camera_json(text, name);
  if (!camera) {
    if (camera.error().rfind(name + ": ", 0) != 0) std::abort();
    return 0;
  }
  const rlab::Camera& c = *camera;
  if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f) || !(c.near_plane > 0.0f) ||
      !(c.far_plane > c.near_plane) || !(std::abs(glm::length(c.orientation) - 1.0f) < 1e-5f))
    std::abort();
  rlab::RenderSettings settings;
  const std::string written = nlohmann::json{{"camera", rlab::cli::camera_json(c, settings)}}.dump();
  rlab::Expected<rlab::Camera> again = rlab::cli::parse_camera_json(written, name);
  if (!again || again->position != c.position || again->fov_y_degrees != c.fov_y_degrees ||
      again->near_plane != c.near_plane || again->far_plane != c.far_plane ||
      !(glm::length(glm::vec4(again->orientation.x - c.orientation.x, again->orientation.y - c.orientation.y,
                              again->orientation.z - c.orientation.z, again->orientation.w - c.orientation.w)) < 1e-6f))
    std::abort();
  return 0;
}
