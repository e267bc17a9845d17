// LAB06's readable path; see painter_lab.h. Lecture 8, "Painter's Algorithm" and "Depth
// Cycles"; Newell, Newell and Sancha 1972; Tarjan 1972.
#include <rlab/lab/painter_lab.h>

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/painter/depth_cycles.h>
#include <rlab/painter/painter_frame.h>
#include <rlab/raster/pipeline.h>

#include <algorithm>
#include <numeric>

namespace rlab::lab {

std::vector<TriangleDepths> triangle_depths(const WorldGeometry& world, const Camera& camera) {
  const Vec3 eye = camera.position, forward = camera_forward(camera);
  std::vector<TriangleDepths> depths(world.triangles.size());
  for (size_t i = 0; i < depths.size(); ++i) {
    const glm::uvec3 tri = world.triangles[i];
    // w = (p - eye) . forward, as painter::depth_keys computes it.
    for (int k = 0; k < 3; ++k) depths[i].w[k] = glm::dot(world.positions[tri[k]] - eye, forward);
  }
  return depths;
}

std::vector<uint32_t> painter_order(const WorldGeometry& world, const Camera& camera, const PainterLab& table) {
  const std::vector<uint32_t> order = table.draw_order(triangle_depths(world, camera));
  const size_t n = world.triangles.size();
  std::vector<bool> seen(n, false);
  std::vector<uint32_t> safe;
  safe.reserve(std::min(order.size(), n));
  for (uint32_t i : order)
    if (i < n && !seen[i]) seen[i] = true, safe.push_back(i);
  return safe;
}

ReadableCycles readable_cycles(const raster::ScreenGeometry& original, const PainterLab& table, int threads) {
  // The nodes: the scene ids on screen, numbered densely in ascending order (a triangle clipped
  // by the near plane into pieces is one node).
  std::vector<uint32_t> id_of_node;
  for (const raster::ScreenTriangle& t : original.triangles) id_of_node.push_back(t.id);
  std::sort(id_of_node.begin(), id_of_node.end());
  id_of_node.erase(std::unique(id_of_node.begin(), id_of_node.end()), id_of_node.end());
  auto node_of = [&](uint32_t screen) {
    return uint32_t(std::lower_bound(id_of_node.begin(), id_of_node.end(), original.triangles[screen].id) -
                    id_of_node.begin());
  };

  // for each pair (A, B) whose projections overlap: which must be drawn first?
  std::vector<painter::ProjectedTriangle> projected(original.triangles.size());
  for (size_t i = 0; i < projected.size(); ++i) projected[i] = painter::projected(original.triangles[i]);
  ReadableCycles r;
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  for (const painter::OverlapPair& p : painter::overlapping_pairs(projected, original.width, original.height, threads)) {
    const uint32_t a = node_of(p.a), b = node_of(p.b);
    if (a == b) continue;  // two pieces of one triangle
    ++r.overlapping_pairs;
    const DrawnBefore before = table.drawn_before(p.relation);
    if (before.a_first) edges.push_back({a, b});
    if (before.b_first) edges.push_back({b, a});
    if (before.a_first && before.b_first)
      r.interpenetrating.push_back({std::min(id_of_node[a], id_of_node[b]), std::max(id_of_node[a], id_of_node[b])});
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::sort(r.interpenetrating.begin(), r.interpenetrating.end());
  r.interpenetrating.erase(std::unique(r.interpenetrating.begin(), r.interpenetrating.end()), r.interpenetrating.end());
  r.graph_edges = edges.size();

  // The cycles: the graph's strongly connected components of two or more triangles, as scene
  // ids, ascending, listed by their smallest id (nodes the table names out of range are dropped).
  const uint32_t nodes = uint32_t(id_of_node.size());
  for (const std::vector<uint32_t>& component : table.depth_cycles(nodes, edges)) {
    std::vector<uint32_t> ids;
    for (uint32_t v : component)
      if (v < nodes) ids.push_back(id_of_node[v]);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    if (ids.empty()) continue;
    r.triangles_in_cycles += ids.size();
    r.cycles.push_back(std::move(ids));
  }
  std::sort(r.cycles.begin(), r.cycles.end());
  return r;
}

Expected<Frame> render_painter_readable(const Scene& scene, const Camera& camera_in, const RenderSettings& settings,
                                        const PainterLab& table) {
  if (!table.draw_order || !table.drawn_before || !table.depth_cycles)
    return make_error("lab 06: the implementation lacks one of draw_order, drawn_before, depth_cycles");
  const Camera camera = effective_camera(camera_in, settings);
  const auto start = Clock::now();
  painter::PainterPlan plan;
  const auto flatten_start = Clock::now();
  const WorldGeometry world = flatten(scene);
  plan.extra["flatten_ms"] = ms_since(flatten_start);

  // Sort triangles by their depths: the student's draw order, farthest first.
  const auto sort_start = Clock::now();
  const std::vector<uint32_t> order = painter_order(world, camera, table);
  plan.extra["sort_ms"] = ms_since(sort_start);
  // The vertex stage in that order: geometry.triangles is the draw order itself.
  plan.geometry = raster::project_triangles(world, camera, settings, &order);
  plan.order.resize(plan.geometry.triangles.size());
  std::iota(plan.order.begin(), plan.order.end(), 0u);
  plan.plan_ms = ms_since(start);

  // Draw them in order, no depth test, then shade (the fast painter's drawing).
  const raster::ScreenGeometry original = raster::project_triangles(world, camera, settings);
  Frame frame = painter::finish_painter(plan, original, scene, world, camera, settings, /*analyze=*/false);

  // How right is the picture: the z-buffer's triangle at every pixel.
  painter::add_comparison(painter::compare_with_zbuffer(frame, plan.geometry, original, settings), frame);

  // Depth cycles with the table's drawn_before and depth_cycles, in render_painter's report.
  const auto cycles_start = Clock::now();
  const ReadableCycles found = readable_cycles(original, table, settings.threads);
  painter::CycleReport report;
  for (const std::vector<uint32_t>& ids : found.cycles) report.cycles.push_back({ids, {}});
  report.interpenetrating = found.interpenetrating;
  report.overlapping_pairs = found.overlapping_pairs;
  report.graph_edges = found.graph_edges;
  report.triangles_in_cycles = found.triangles_in_cycles;
  report.ms = ms_since(cycles_start);
  painter::add_cycle_report(original, report, settings, frame);
  return frame;
}

}  // namespace rlab::lab
