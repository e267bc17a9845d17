#include "render.h"

#include "zbuffer.h"

namespace rlab {

const std::vector<AlgorithmInfo>& algorithms() {
  // Later algorithms register here: one line each, in display order.
  static const std::vector<AlgorithmInfo> kAlgorithms = {
      {"zbuffer", "object order: rasterize every triangle, keep the nearest per pixel (depth buffer)",
       render_zbuffer},
  };
  return kAlgorithms;
}

const AlgorithmInfo* find_algorithm(const std::string& name) {
  for (const AlgorithmInfo& a : algorithms())
    if (name == a.name) return &a;
  return nullptr;
}

Camera effective_camera(const Camera& camera, const RenderSettings& settings) {
  Camera c = camera;
  if (settings.near_plane) c.near_plane = *settings.near_plane;
  if (settings.far_plane) c.far_plane = *settings.far_plane;
  return c;
}

Expected<Frame> render(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  if (Status st = validate(settings); !st) return make_error(st.error());
  if (Status st = validate(scene); !st) return make_error(st.error());
  Camera c = effective_camera(camera, settings);
  if (!(c.near_plane > 0 && c.far_plane > c.near_plane && std::isfinite(c.far_plane)))
    return make_error("camera: near " + std::to_string(c.near_plane) + " and far " +
                      std::to_string(c.far_plane) + " must satisfy 0 < near < far");
  if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
    return make_error("camera: vertical field of view " + std::to_string(c.fov_y_degrees) +
                      " must be in (0, 180) degrees");
  if (!is_finite(c.position)) return make_error("camera: position is NaN or infinite");
  const AlgorithmInfo* algo = find_algorithm(settings.algorithm);
  if (!algo) {
    std::string names;
    for (const AlgorithmInfo& a : algorithms()) {
      if (!names.empty()) names += '|';
      names += a.name;
    }
    return make_error("--algo: unknown algorithm '" + settings.algorithm + "' (expected " + names + ")");
  }
  return algo->render(scene, c, settings);
}

}  // namespace rlab
