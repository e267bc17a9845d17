// Building small scenes and screen triangles for the rasterizer suites.
#pragma once

#include <rlab/base/render.h>
#include <rlab/raster/pipeline.h>
#include <rlab/scene/scene.h>

#include <array>
#include <cstring>
#include <vector>

namespace rlab::test {

// Two screen triangles equal field by field, bit for bit (memcmp of the whole struct would
// compare its padding).
inline bool same_screen_triangle(const raster::ScreenTriangle& a, const raster::ScreenTriangle& b) {
  return std::memcmp(a.x, b.x, sizeof a.x) == 0 && std::memcmp(a.y, b.y, sizeof a.y) == 0 &&
         std::memcmp(a.z, b.z, sizeof a.z) == 0 && std::memcmp(a.inv_w, b.inv_w, sizeof a.inv_w) == 0 &&
         std::memcmp(a.bary, b.bary, sizeof a.bary) == 0 && a.area2 == b.area2 && a.id == b.id &&
         a.min_x == b.min_x && a.max_x == b.max_x && a.min_y == b.min_y && a.max_y == b.max_y &&
         a.front_facing == b.front_facing;
}

// A scene of world-space triangles (one mesh, one grey Lambert material, one white
// directional light straight from the camera side).
inline Scene triangle_scene(const std::vector<Vec3>& corners) {
  Scene scene;
  scene.name = "test";
  Mesh mesh;
  mesh.positions = corners;
  for (uint32_t i = 0; i < corners.size(); ++i) mesh.indices.push_back(i);
  compute_vertex_normals(mesh);
  scene.meshes.push_back(mesh);
  scene.materials.push_back(Material{});
  scene.lights.push_back({LightType::directional, {}, {0, 0, -1}, Vec3(1.0f)});
  return scene;
}

// Settings that show only coverage and the material's d: flat colour, no ambient.
inline RenderSettings flat_settings(int width, int height) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.shading = ShadingModel::flat_color;
  s.ambient = false;
  return s;
}

// Screen triangles given directly in window coordinates (pixels), depth z each.
inline raster::ScreenGeometry window_triangles(const std::vector<std::array<Vec2, 3>>& tris,
                                               int width, int height, float z = 0.5f) {
  raster::ScreenGeometry g;
  g.width = width;
  g.height = height;
  for (uint32_t i = 0; i < tris.size(); ++i) {
    const float zs[3] = {z, z, z}, inv_w[3] = {1, 1, 1};
    const Vec3 bary[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    raster::ScreenTriangle t;
    if (raster::setup_screen_triangle(tris[i].data(), zs, inv_w, bary, i, width, height, t) &&
        t.min_x <= t.max_x && t.min_y <= t.max_y)
      g.triangles.push_back(t);
  }
  return g;
}

}  // namespace rlab::test
