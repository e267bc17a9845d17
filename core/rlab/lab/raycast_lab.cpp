// LAB01's readable path; see raycast_lab.h. Lecture 8, "Image-Order Rendering Pseudo-Code".
#include <rlab/lab/raycast_lab.h>

#include <rlab/base/camera.h>
#include <rlab/base/render.h>
#include <rlab/raycast/raycast.h>
#include <rlab/base/timing.h>
#include <rlab/shading/shade_pass.h>

namespace rlab::lab {

bool reference_intersect(const rc::Ray& ray, const rc::TrianglePoints& tri, float tmax, float& t,
                         float& b1, float& b2) {
  return rc::intersect_watertight(rc::make_ray_data(ray), tri, tmax, t, b1, b2);
}

Expected<Frame> render_raycast_readable(const Scene& scene, const Camera& camera_in,
                                        const RenderSettings& settings, const RaycastLab& table) {
  const auto start = Clock::now();
  if (!table.closest_hit || !table.intersect)
    return make_error("lab 01: the implementation has no closest_hit or intersect function");
  // The scene as the ray caster sees it: world-space triangles, indexed by triangle id.
  const Camera camera = effective_camera(camera_in, settings);
  const WorldGeometry world = flatten(scene);
  const std::vector<rc::TrianglePoints> triangles = rc::triangle_points(world);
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
  uint64_t hits = 0;

  const auto trace_start = Clock::now();
  for (int y = 0; y < h; ++y) {      // for (each pixel in image)
    for (int x = 0; x < w; ++x) {
      // Ray R = computeRayPassingThroughPixel(x, y): through the pixel centre.
      const rc::Ray ray = rc::primary_ray(rays, float(x) + 0.5f + settings.subpixel_offset.x,
                                          float(y) + 0.5f + settings.subpixel_offset.y);
      // The closest triangle the ray hits (the student's function).
      const rc::Hit hit = table.closest_hit(triangles, ray, table.intersect);
      if (!hit.valid() || hit.triangle >= triangles.size()) continue;  // background
      // Record what the shading pass needs: which triangle, where on it, how deep.
      const rc::TrianglePoints& tri = triangles[hit.triangle];
      const Vec3 p = (1.0f - hit.b1 - hit.b2) * tri.p0 + hit.b1 * tri.p1 + hit.b2 * tri.p2;
      frame.ids.at(x, y) = hit.triangle;
      frame.bary.at(x, y) = {hit.b1, hit.b2};
      frame.depth.at(x, y) = rc::hit_window_depth(view_projection, p, settings.depth);
      ++hits;
    }
  }
  frame.times.raster_ms = ms_since(trace_start);
  // imageAtPixel(x, y) = triangleColorAtHitPoint(...): the shared shading pass.
  const auto shade_start = Clock::now();
  if (settings.shade) shade_frame(scene, world, camera, settings, frame);
  frame.times.shade_ms = ms_since(shade_start);
  frame.counters.triangles_in = triangles.size();
  frame.counters.pixels_tested = uint64_t(w) * uint64_t(h);
  frame.counters.depth_passed = hits;
  frame.extra["primary_rays"] = double(uint64_t(w) * uint64_t(h));
  frame.times.total_ms = ms_since(start);
  return frame;
}

}  // namespace rlab::lab
