// `renderlab bench raycast-failures`: pictures of the two robustness failures of ray casting
// for docs/raycast.md.
// - Leaks (Woop, Benthin, Wald 2013): rays from the centre of a closed sphere aimed exactly at
//   its vertices and at points on its edges, plotted by direction (equirectangular): red where
//   Moller-Trumbore lets the ray through the mesh, green where it hits; the watertight test
//   beside it.
// - Shadow acne (Wachter and Binder 2019, Ray Tracing Gems ch. 6): a sphere 10^6 units from the
//   origin under one directional light, ray cast with shadow rays started exactly on the
//   surface (left: the surface shadows itself in speckles) and from the offset origin (right).
#include "bench.h"

#include <rlab/image/image.h>
#include <rlab/raycast/raycast.h>
#include <rlab/scene/procedural.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <filesystem>

namespace rlab::bench {

namespace {

using namespace rlab::rc;

std::vector<TrianglePoints> world_triangles(const Mesh& m) {
  std::vector<TrianglePoints> t;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3)
    t.push_back({Vec3(m.model * Vec4(m.positions[m.indices[i]], 1)), Vec3(m.model * Vec4(m.positions[m.indices[i + 1]], 1)),
                 Vec3(m.model * Vec4(m.positions[m.indices[i + 2]], 1))});
  return t;
}

// Direction -> pixel of a W x H equirectangular map (longitude across, latitude down).
std::pair<int, int> equirect(Vec3 d, int w, int h) {
  d = glm::normalize(d);
  float lon = std::atan2(d.x, -d.z), lat = std::asin(std::clamp(d.y, -1.0f, 1.0f));
  int x = std::clamp(int((lon / (2 * kPi) + 0.5f) * float(w)), 0, w - 1);
  int y = std::clamp(int((0.5f - lat / kPi) * float(h)), 0, h - 1);
  return {x, y};
}

ColorImage leak_map(const Bvh& bvh, const std::vector<Vec3>& targets, bool watertight, size_t& leaks) {
  const int w = 720, h = 360;
  ColorImage img(w, h, Vec3(0.02f));
  leaks = 0;
  for (const Vec3& target : targets) {
    Ray r;
    r.origin = Vec3(1e-3f, -2e-3f, 1.5e-3f);  // near, not at, the centre: generic rays
    r.direction = target - r.origin;
    RayStats s;
    bool hit = watertight ? bvh_closest<IntersectTest::watertight>(bvh, make_ray_data(r), s).valid()
                          : bvh_closest<IntersectTest::moller>(bvh, make_ray_data(r), s).valid();
    leaks += !hit;
    auto [x, y] = equirect(target, w, h);
    if (hit) {
      if (img.at(x, y).x < 0.5f) img.at(x, y) = Vec3(0.05f, 0.45f, 0.1f);
      continue;
    }
    for (int dy = -1; dy <= 1; ++dy)  // a leak: a 3 x 3 red dot over everything
      for (int dx = -1; dx <= 1; ++dx)
        img.at(std::clamp(x + dx, 0, w - 1), std::clamp(y + dy, 0, h - 1)) = Vec3(1.0f, 0.05f, 0.05f);
  }
  return img;
}

ColorImage acne_render(const Bvh& bvh, const std::vector<TrianglePoints>& tris, Vec3 eye, Vec3 centre,
                       Vec3 to_light, bool offset, size_t& self_shadowed) {
  const int w = 320, h = 240;
  ColorImage img(w, h, Vec3(0.02f));
  // Rays from the camera basis (an unprojection with near 0.1 and far 1e7 would lose them).
  Camera cam = look_at(eye, centre, {0, 1, 0}, 30.0f);
  const float tan_half = std::tan(glm::radians(15.0f)), aspect = float(w) / float(h);
  self_shadowed = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float sx = (2.0f * (float(x) + 0.5f) / float(w) - 1.0f) * tan_half * aspect;
      const float sy = (1.0f - 2.0f * (float(y) + 0.5f) / float(h)) * tan_half;
      Ray primary;
      primary.origin = eye;
      primary.direction = glm::normalize(camera_forward(cam) + sx * camera_right(cam) + sy * camera_up(cam));
      RayStats s;
      Hit hit = bvh_closest<IntersectTest::watertight>(bvh, make_ray_data(primary), s);
      if (!hit.valid()) continue;
      const TrianglePoints& t = tris[hit.triangle];
      Vec3 p = (1.0f - hit.b1 - hit.b2) * t.p0 + hit.b1 * t.p1 + hit.b2 * t.p2;
      Vec3 n = glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
      if (glm::dot(n, eye - t.p0) < 0.0f) n = -n;
      float lambert = std::max(0.0f, glm::dot(n, to_light));
      bool lit = lambert > 0.0f;
      if (lit) {
        Ray shadow;
        shadow.origin = offset ? offset_ray_origin(p, n) : p;
        shadow.direction = to_light;
        lit = !bvh_any<IntersectTest::watertight>(bvh, make_ray_data(shadow), s);
        self_shadowed += !lit;
      }
      img.at(x, y) = Vec3(0.04f) + Vec3(0.9f, 0.85f, 0.75f) * (lit ? lambert : 0.0f);
    }
  return img;
}

ColorImage side_by_side(const ColorImage& a, const ColorImage& b) {
  ColorImage out(a.width + b.width + 4, a.height, Vec3(1.0f));
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) out.at(x, y) = a.at(x, y);
    for (int x = 0; x < b.width; ++x) out.at(a.width + 4 + x, y) = b.at(x, y);
  }
  return out;
}

}  // namespace

int bench_raycast_failures(const std::vector<std::string>& args) {
  std::string out = "docs/images";
  if (args.size() == 2 && args[0] == "--out") out = args[1];
  else if (!args.empty()) {
    std::printf("usage: renderlab bench raycast-failures [--out DIR]   (writes raycast_leaks.png, raycast_acne.png)\n");
    return args[0] == "--help" ? 0 : 2;
  }
  std::filesystem::create_directories(out);

  // Leaks: a closed uv sphere, rays at every vertex and at 3 points on every edge.
  Mesh sphere = make_uv_sphere(1.0f, 48, 24);
  std::vector<TrianglePoints> tris = world_triangles(sphere);
  std::vector<Vec3> targets;
  for (const TrianglePoints& t : tris) {
    const Vec3 v[3] = {t.p0, t.p1, t.p2};
    for (int k = 0; k < 3; ++k) {
      targets.push_back(v[k]);
      for (int j = 1; j <= 3; ++j) targets.push_back(glm::mix(v[k], v[(k + 1) % 3], float(j) / 4.0f));
    }
  }
  Bvh bvh = build_bvh(tris);
  size_t moller_leaks = 0, watertight_leaks = 0;
  ColorImage moller = leak_map(bvh, targets, false, moller_leaks);
  ColorImage watertight = leak_map(bvh, targets, true, watertight_leaks);
  Status st = write_png_srgb(out + "/raycast_leaks.png", side_by_side(moller, watertight));
  if (!st) {
    std::fprintf(stderr, "renderlab: error: %s\n", st.error().c_str());
    return 1;
  }
  std::printf("leaks: %zu rays at vertices and edges of a %zu-triangle sphere: Moller-Trumbore %zu, watertight %zu -> %s/raycast_leaks.png\n",
              targets.size(), tris.size(), moller_leaks, watertight_leaks, out.c_str());

  // Acne: the sphere 10^6 units away (radius 1000).
  const Vec3 centre = glm::normalize(Vec3(1, 0.6f, -0.8f)) * 1e6f;
  Mesh far_sphere = make_uv_sphere(1000.0f, 64, 32);
  far_sphere.model = glm::translate(Mat4(1.0f), centre);
  std::vector<TrianglePoints> far_tris = world_triangles(far_sphere);
  Bvh far_bvh = build_bvh(far_tris);
  const Vec3 eye = centre + Vec3(0.0f, 1000.0f, 4500.0f);
  const Vec3 to_light = glm::normalize(Vec3(0.6f, 0.7f, 0.4f));
  size_t acne_without = 0, acne_with = 0;
  ColorImage without = acne_render(far_bvh, far_tris, eye, centre, to_light, false, acne_without);
  ColorImage with = acne_render(far_bvh, far_tris, eye, centre, to_light, true, acne_with);
  st = write_png_srgb(out + "/raycast_acne.png", side_by_side(without, with));
  if (!st) {
    std::fprintf(stderr, "renderlab: error: %s\n", st.error().c_str());
    return 1;
  }
  std::printf("acne: sphere at 1e6, lit pixels shadowed by their own surface: %zu without the origin offset, %zu with it -> %s/raycast_acne.png\n",
              acne_without, acne_with, out.c_str());
  return 0;
}

}  // namespace rlab::bench
