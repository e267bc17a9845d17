// LAB01's and LAB02's readable path; see raycast_lab.h. Lecture 8, "Image-Order Rendering
// Pseudo-Code" and "Ordering Between Objects" (the line-of-sight test between two points).
#include <rlab/lab/raycast_lab.h>

#include <rlab/base/camera.h>
#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/raycast/raycast.h>
#include <rlab/shading/shade_pass.h>
#include <rlab/shading/shading.h>

#include <algorithm>

namespace rlab::lab {

bool reference_intersect(const rc::Ray& ray, const rc::TrianglePoints& tri, float tmax, float& t,
                         float& b1, float& b2) {
  return rc::intersect_watertight(rc::make_ray_data(ray), tri, tmax, t, b1, b2);
}

Vec3 reference_shadow_origin(Vec3 p, Vec3 n) { return rc::offset_ray_origin(p, n); }

namespace {

constexpr int kMaxShadowLights = 32;  // one bit each in the visibility mask (raycast.cpp's)

// The lecture's line-of-sight test between two points: is any triangle on the segment?
// (Any hit will do, so the loop stops at the first one.)
bool blocked(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray, IntersectFunction intersect) {
  for (const rc::TrianglePoints& tri : triangles) {
    float t, b1, b2;
    if (intersect(ray, tri, ray.tmax, t, b1, b2)) return true;
  }
  return false;
}

// Bit k set when light k is visible from the hit on `tri` (raycast.h, "Shadow rays"; the
// same steps as raycast.cpp's light_mask, with the table's functions).
uint32_t visible_lights(const std::vector<rc::TrianglePoints>& triangles, const Scene& scene,
                        const rc::TrianglePoints& tri, const rc::Hit& hit, Vec3 eye, const RaycastLab& table,
                        uint64_t& shadow_rays) {
  // The hit point and the unit geometric normal on the viewer's side.
  const Vec3 p = (1.0f - hit.b1 - hit.b2) * tri.p0 + hit.b1 * tri.p1 + hit.b2 * tri.p2;
  Vec3 ng = glm::cross(tri.p1 - tri.p0, tri.p2 - tri.p0);
  const float len = glm::length(ng);
  ng = len > 0.0f ? ng / len : Vec3(0, 0, 1);
  if (glm::dot(ng, eye - tri.p0) < 0.0f) ng = -ng;
  // The shadow ray's origin, moved off the surface (the student's LAB02.2).
  const Vec3 origin = table.shadow_origin(p, ng);
  uint32_t mask = ~0u;
  const int n = std::min<int>(int(scene.lights.size()), kMaxShadowLights);
  for (int k = 0; k < n; ++k) {
    const Light& light = scene.lights[size_t(k)];
    // A light behind the surface is blocked by the surface itself, without a ray.
    if (glm::dot(ng, direction_to_light(light, p)) <= 0.0f) {
      mask &= ~(1u << k);
      continue;
    }
    // The segment to a point light (t = 1 at the light), or the half-line toward a
    // directional one.
    rc::Ray r;
    r.origin = origin;
    if (light.type == LightType::point) {
      r.direction = light.position - origin;
      r.tmax = 1.0f;
    } else {
      r.direction = -glm::normalize(light.direction);
      r.tmax = kInfinity;
    }
    r.tmin = 0.0f;
    if (!(glm::dot(r.direction, r.direction) > 0.0f)) continue;
    ++shadow_rays;
    if (blocked(triangles, r, table.intersect)) mask &= ~(1u << k);
  }
  return mask;
}

}  // namespace

Expected<Frame> render_raycast_readable(const Scene& scene, const Camera& camera,
                                        const RenderSettings& settings, const RaycastLab& table) {
  if (!table.closest_hit || !table.intersect)
    return make_error("lab 01: the implementation has no closest_hit or intersect function");
  // Every triangle, in id order (the student's LAB01.1).
  auto prepare = [&table](const std::vector<rc::TrianglePoints>& triangles) -> PrimaryHitSearch {
    return [&table, &triangles](const rc::Ray& ray, int, int) {
      return table.closest_hit(triangles, ray, table.intersect);
    };
  };
  return render_primary_hits(scene, camera, settings, prepare, table);
}

Expected<Frame> render_primary_hits(const Scene& scene, const Camera& camera_in, const RenderSettings& settings,
                                    const std::function<PrimaryHitSearch(const std::vector<rc::TrianglePoints>&)>& prepare,
                                    const RaycastLab& table) {
  const auto start = Clock::now();
  RaycastLab lab = table;
  if (!lab.intersect) lab.intersect = reference_intersect;
  if (!lab.shadow_origin) lab.shadow_origin = reference_shadow_origin;
  // The scene as the ray caster sees it: world-space triangles, indexed by triangle id.
  const Camera camera = effective_camera(camera_in, settings);
  const WorldGeometry world = flatten(scene);
  const std::vector<rc::TrianglePoints> triangles = rc::triangle_points(world);
  const PrimaryHitSearch closest_hit = prepare(triangles);
  const int w = settings.width, h = settings.height;
  const rc::PrimaryRays rays = rc::primary_rays(camera, w, h);
  const bool reversed = depth_is_reversed(settings.depth);
  const Mat4 view_projection =
      projection_matrix(camera, float(w) / float(h),
                        reversed ? DepthConvention::reversed : DepthConvention::standard) *
      view_matrix(camera);

  Frame frame;
  frame.width = w;
  frame.height = h;
  frame.depth_clear = reversed ? 0.0f : 1.0f;
  frame.depth = DepthImage(w, h, frame.depth_clear);
  frame.ids = IdImage(w, h, kBackgroundId);
  frame.bary = Image<Vec2>(w, h, Vec2(0.0f));
  Image<uint32_t> visible;
  if (settings.shadows) visible = Image<uint32_t>(w, h, ~0u);
  uint64_t hits = 0, shadow_rays = 0;

  const auto trace_start = Clock::now();
  for (int y = 0; y < h; ++y) {      // for (each pixel in image)
    for (int x = 0; x < w; ++x) {
      // Ray R = computeRayPassingThroughPixel(x, y): through the pixel centre.
      const rc::Ray ray = rc::primary_ray(rays, float(x) + 0.5f + settings.subpixel_offset.x,
                                          float(y) + 0.5f + settings.subpixel_offset.y);
      // The closest triangle the ray hits (the student's function).
      const rc::Hit hit = closest_hit(ray, x, y);
      if (!hit.valid() || hit.triangle >= triangles.size()) continue;  // background
      // Record what the shading pass needs: which triangle, where on it, how deep.
      const rc::TrianglePoints& tri = triangles[hit.triangle];
      const Vec3 p = (1.0f - hit.b1 - hit.b2) * tri.p0 + hit.b1 * tri.p1 + hit.b2 * tri.p2;
      frame.ids.at(x, y) = hit.triangle;
      frame.bary.at(x, y) = {hit.b1, hit.b2};
      frame.depth.at(x, y) = rc::hit_window_depth(view_projection, p, settings.depth);
      ++hits;
      // Line of sight from the hit to each light (LAB02).
      if (settings.shadows)
        visible.at(x, y) = visible_lights(triangles, scene, tri, hit, camera.position, lab, shadow_rays);
    }
  }
  frame.times.raster_ms = ms_since(trace_start);
  // imageAtPixel(x, y) = triangleColorAtHitPoint(...): the shared shading pass.
  const auto shade_start = Clock::now();
  if (settings.shade) shade_frame(scene, world, camera, settings, frame, settings.shadows ? &visible : nullptr);
  frame.times.shade_ms = ms_since(shade_start);
  frame.counters.triangles_in = triangles.size();
  frame.counters.pixels_tested = uint64_t(w) * uint64_t(h);
  frame.counters.depth_passed = hits;
  frame.extra["primary_rays"] = double(uint64_t(w) * uint64_t(h));
  frame.extra["shadow_rays"] = double(shadow_rays);
  frame.times.total_ms = ms_since(start);
  return frame;
}

}  // namespace rlab::lab
