// LAB03's readable path; see bvh_lab.h. Lecture 8, "Ray Tracing" (a 3D data structure for
// the quick elimination of triangles) over the pixel loop of "Image-Order Rendering
// Pseudo-Code" (lab 01's, raycast_lab.h).
#include <rlab/lab/bvh_lab.h>

#include <rlab/base/timing.h>
#include <rlab/lab/raycast_lab.h>
#include <rlab/raycast/intersect.h>

namespace rlab::lab {

bool BvhTraversal::triangle(uint32_t index, rc::Hit& best) const {
  ++counters_.triangles_tested;
  const uint32_t before = best.triangle;
  const float before_t = best.t;
  // The fast path's leaf step (bvh.cpp): watertight test within [tmin, best.t], then ray.h's tie rule.
  rc::intersect_closest<IntersectTest::watertight>(ray_, bvh_.triangles[index], bvh_.ids[index], best);
  return best.triangle != before || best.t != before_t;
}

float reference_ray_box(const rc::RayData& ray, Vec3 lo, Vec3 hi, float tmax) {
  return rc::ray_box(ray, lo, hi, tmax);
}

Expected<Frame> render_raycast_bvh_readable(const Scene& scene, const Camera& camera,
                                            const RenderSettings& settings_in, const BvhLab& table) {
  if (!table.ray_box || !table.closest_hit)
    return make_error("lab 03: the implementation has no ray_box or closest_hit function");
  RenderSettings settings = settings_in;
  settings.shadows = false;  // primary rays only: the lab is about the closest hit
  const int w = settings.width, h = settings.height;
  rc::Bvh bvh;
  BvhCounters total;
  DepthImage boxes_map(w, h, 0.0f), triangles_map(w, h, 0.0f);
  double build_ms = 0;

  // Build the tree once over the scene's triangles, then for each pixel's ray walk it with
  // the table's traversal (the student's LAB03.2 calling the student's LAB03.1).
  auto prepare = [&](const std::vector<rc::TrianglePoints>& triangles) -> PrimaryHitSearch {
    const auto build_start = Clock::now();
    rc::BvhBuildOptions options;
    options.threads = 1;  // the tree is the same for any thread count (bvh.h)
    bvh = rc::build_bvh(triangles, options);
    build_ms = ms_since(build_start);
    return [&](const rc::Ray& ray, int x, int y) {
      const rc::RayData data = rc::make_ray_data(ray);
      BvhCounters counters;
      const rc::Hit hit = table.closest_hit(BvhTraversal(bvh, data, table.ray_box, counters));
      total.nodes_visited += counters.nodes_visited;
      total.boxes_tested += counters.boxes_tested;
      total.triangles_tested += counters.triangles_tested;
      boxes_map.at(x, y) = float(counters.boxes_tested);
      triangles_map.at(x, y) = float(counters.triangles_tested);
      return hit;
    };
  };
  Expected<Frame> frame = render_primary_hits(scene, camera, settings, prepare, RaycastLab{});
  if (!frame) return frame;
  frame->times.setup_ms = build_ms;
  frame->maps["nodes"] = std::move(boxes_map);
  frame->maps["tests"] = std::move(triangles_map);
  frame->extra["nodes_visited"] = double(total.nodes_visited);
  frame->extra["node_tests"] = double(total.boxes_tested);
  frame->extra["triangle_tests"] = double(total.triangles_tested);
  frame->extra["build_ms"] = build_ms;
  frame->extra["tree_nodes"] = double(bvh.nodes.size());
  frame->extra["tree_depth"] = double(bvh.depth);
  return frame;
}

}  // namespace rlab::lab
