#include "render_json.h"

#include <cmath>
#include <fstream>
#include <iterator>

namespace rlab::cli {

using nlohmann::json;

namespace {
json vec(Vec3 v) { return json::array({v.x, v.y, v.z}); }
json matrix(const Mat4& m) {
  json a = json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a.push_back(m[c][r]);
  return a;
}
}  // namespace

json settings_json(const RenderSettings& s) {
  json j = {{"algorithm", s.algorithm},
            {"width", s.width},
            {"height", s.height},
            {"shading", to_string(s.shading)},
            {"ambient", s.ambient},
            {"normals", to_string(s.normals)},
            {"inside", to_string(s.inside)},
            {"depth", to_string(s.depth)},
            {"interpolation", to_string(s.interpolation)},
            {"cull_backfaces", s.cull_backfaces},
            {"painter_sort", to_string(s.painter_sort)},
            {"intersect", to_string(s.intersect)},
            {"shadows", s.shadows},
            {"aa", to_string(s.aa)},
            {"samples", s.samples},
            {"aa_seed", s.aa_seed},
            {"textures", s.textures},
            {"normal_maps", s.normal_maps},
            {"texture_filter", to_string(s.texture_filter)},
            {"threads", s.threads}};
  j["shininess"] = s.shininess ? json(*s.shininess) : json(nullptr);
  j["specular"] = s.specular ? vec(*s.specular) : json(nullptr);
  j["diffuse"] = s.diffuse ? vec(*s.diffuse) : json(nullptr);
  j["ambient_color"] = s.ambient_color ? vec(*s.ambient_color) : json(nullptr);
  j["near"] = s.near_plane ? json(*s.near_plane) : json(nullptr);
  j["far"] = s.far_plane ? json(*s.far_plane) : json(nullptr);
  if (s.aa == AntiAliasing::foveated) {
    j["gaze"] = s.gaze ? json::array({s.gaze->x, s.gaze->y}) : json(nullptr);
    j["fovea_degrees"] = s.fovea_degrees;
    j["fovea_ring_degrees"] = s.fovea_ring_degrees;
  }
  return j;
}

json camera_json(const Camera& c, const RenderSettings& s) {
  DepthConvention conv = depth_is_reversed(s.depth) ? DepthConvention::reversed : DepthConvention::standard;
  return {{"position", vec(c.position)},
          {"orientation_wxyz", json::array({c.orientation.w, c.orientation.x, c.orientation.y, c.orientation.z})},
          {"fov_y_degrees", c.fov_y_degrees},
          {"near", c.near_plane},
          {"far", c.far_plane},
          {"view_matrix", matrix(view_matrix(c))},
          {"projection_matrix", matrix(projection_matrix(c, float(s.width) / float(s.height), conv))}};
}

json frame_json(const Frame& f) {
  const Counters& k = f.counters;
  json j;
  j["times_ms"] = {{"vertex", f.times.vertex_ms}, {"setup", f.times.setup_ms},
                   {"raster", f.times.raster_ms}, {"shade", f.times.shade_ms},
                   {"total", f.times.total_ms}};
  j["counters"] = {{"triangles_in", k.triangles_in},
                   {"triangles_culled", k.triangles_culled},
                   {"triangles_degenerate", k.triangles_degenerate},
                   {"triangles_outside", k.triangles_outside},
                   {"triangles_clipped", k.triangles_clipped},
                   {"triangles_rasterized", k.triangles_rasterized},
                   {"pixels_tested", k.pixels_tested},
                   {"pixels_inside", k.pixels_inside},
                   {"depth_passed", k.depth_passed},
                   {"depth_failed", k.depth_failed},
                   {"pixels_covered", k.pixels_covered}};
  json extra = json::object();
  for (const auto& [name, value] : f.extra) extra[name] = value;
  j["extra"] = extra;
  return j;
}

Expected<Camera> parse_camera_json(const std::string& text, const std::string& path) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) return make_error(path + ": not valid JSON");
  if (j.is_object() && j.contains("camera")) j = j["camera"];
  if (!j.is_object()) return make_error(path + ": the camera is not a JSON object");
  try {
    Camera c;
    auto p = j.at("position");
    auto q = j.at("orientation_wxyz");
    if (!p.is_array() || !q.is_array() || p.size() != 3 || q.size() != 4)
      return make_error(path + ": camera position needs 3 numbers and orientation_wxyz 4");
    c.position = {p[0].get<float>(), p[1].get<float>(), p[2].get<float>()};
    Quat raw(q[0].get<float>(), q[1].get<float>(), q[2].get<float>(), q[3].get<float>());
    c.fov_y_degrees = j.at("fov_y_degrees").get<float>();
    c.near_plane = j.at("near").get<float>();
    c.far_plane = j.at("far").get<float>();
    float qlen = glm::length(raw);
    if (!is_finite(c.position) || !std::isfinite(qlen) || !std::isfinite(c.fov_y_degrees) ||
        !std::isfinite(c.near_plane) || !std::isfinite(c.far_plane))
      return make_error(path + ": camera has a NaN or infinite value");
    if (!(qlen > 0.0f)) return make_error(path + ": camera orientation_wxyz is the zero quaternion");
    c.orientation = glm::normalize(raw);
    if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
      return make_error(path + ": camera fov_y_degrees " + std::to_string(c.fov_y_degrees) + " is not in (0, 180)");
    if (!(c.near_plane > 0.0f && c.far_plane > c.near_plane))
      return make_error(path + ": camera needs 0 < near < far (near " + std::to_string(c.near_plane) + ", far " +
                        std::to_string(c.far_plane) + ")");
    return c;
  } catch (const json::exception& e) {
    return make_error(path + ": camera block is incomplete (" + std::string(e.what()) + ")");
  }
}

Expected<Camera> read_camera_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path + ": cannot open camera file");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_camera_json(text, path);
}

}  // namespace rlab::cli
