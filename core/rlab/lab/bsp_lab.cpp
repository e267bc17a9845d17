// LAB07's readable path; see bsp_lab.h. Fuchs, Kedem and Naylor 1980 (the tree and its
// in-order walk from the eye); lecture 8, "Painter's Algorithm" (paint back to front).
#include <rlab/lab/bsp_lab.h>

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/painter/painter_frame.h>
#include <rlab/painter/pieces.h>
#include <rlab/raster/pipeline.h>

#include <string>

namespace rlab::lab {

std::vector<uint32_t> bsp_order_readable(const painter::BspTree& tree, Vec3 eye, const BspLab& table) {
  return table.back_to_front(tree, eye, table.eye_in_front);
}

Expected<Frame> render_painter_bsp_readable(const Scene& scene, const Camera& camera_in,
                                            const RenderSettings& settings_in, const BspLab& table) {
  const auto start = Clock::now();
  if (!table.eye_in_front || !table.back_to_front)
    return make_error("lab 07: the implementation lacks one of eye_in_front, back_to_front");
  const Camera camera = effective_camera(camera_in, settings_in);
  RenderSettings settings = settings_in;
  settings.threads = 1;  // serial: the picture is the same for any thread count

  // The tree over the scene's triangles, spanning ones split (core's build, FKN's planes).
  const WorldGeometry world = flatten(scene);
  Expected<painter::BspTree> tree = painter::build_bsp(world);
  if (!tree) return make_error(tree.error());

  // The student's walk from the eye: piece indices, back to front.
  const auto walk_start = Clock::now();
  const std::vector<uint32_t> pieces = bsp_order_readable(*tree, camera.position, table);
  const double walk_ms = ms_since(walk_start);
  for (uint32_t k : pieces)
    if (k >= tree->pieces.size())
      return make_error("lab 07: back_to_front returned piece " + std::to_string(k) + ", but the tree has only " +
                        std::to_string(tree->pieces.size()) + " pieces");

  // The pieces on screen (their ids and barycentrics those of their scene triangles), in
  // that order: a piece the near plane clips is drawn as its screen triangles, one after
  // the other; a piece outside the view or culled draws nothing.
  painter::PieceGeometry geometry = painter::project_pieces(tree->pieces, camera, settings);
  painter::PainterPlan plan;
  plan.order = painter::screen_order(geometry, pieces);
  plan.geometry = std::move(geometry.screen);
  plan.extra["bsp_build_ms"] = tree->build_ms;
  plan.extra["traverse_ms"] = walk_ms;
  plan.extra["bsp_nodes"] = double(tree->nodes.size());
  plan.extra["bsp_depth"] = double(tree->depth);
  plan.extra["bsp_pieces"] = double(tree->pieces.size());
  plan.extra["pieces_drawn"] = double(pieces.size());
  plan.plan_ms = ms_since(start);

  // Paint in that order with no depth test (each piece over what is already there), shade,
  // and count the pixels where the z-buffer sees another triangle (wrong_pixels).
  const raster::ScreenGeometry original = raster::project_triangles(world, camera, settings);
  return painter::finish_painter(std::move(plan), original, scene, world, camera, settings);
}

}  // namespace rlab::lab
