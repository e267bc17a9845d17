// Levels of detail: a chain of simplified meshes per object, chosen per frame by projected
// screen-space error (Luebke, Reddy, Cohen, Varshney, Watson, Huebner 2003, "Level of Detail
// for 3D Graphics", ch. 4, screen-space error) or within a frame-time budget at the least
// total error (Funkhouser & Sequin 1993, "Adaptive display algorithm for interactive frame
// rates during visualization of complex virtual environments", SIGGRAPH 93: benefit / cost).
//
// Numeric contract:
//  - A chain's level 0 is the mesh itself (error 0); level k is simplify(level k-1) to
//    ratios[k] of level 0's triangles. Its error is the *measured* symmetric Hausdorff
//    distance to level 0 (mesh_distance.h, sampled: a lower bound close to the true one), in
//    the mesh's model units; the simplifier's quadric-derived error is smaller (1.5-10x on the
//    course meshes) and would let a "1 px" level show more than a pixel.
//  - An object (a scene mesh) has a bounding sphere (its model-space box centre, half the
//    diagonal) and a chain; the world error is the model error times the model matrix's
//    largest column length (its largest scale).
//  - Projected error in pixels: e_px = e_world / d * H / (2 tan(fov_y / 2)), H the image height
//    in pixels, d the distance from the eye to the sphere's nearest point, at least the near
//    plane (an eye inside the sphere sees the error at the near plane: the finest level).
//  - Selection by threshold: per object the coarsest level with e_px <= threshold (level 0
//    always qualifies). Threshold 0: level 0 everywhere.
//  - Budget: the cost model predicts a frame as base_ms + ms_per_triangle * triangles drawn.
//    Greedy (Funkhouser & Sequin): all objects at their coarsest level, then repeatedly the
//    one refinement (an object one level finer) with the largest error decrease per added
//    millisecond that still fits the budget. The result is also compared with every uniform
//    level that fits, and the better one (less total e_px) kept, so it is never worse than a
//    uniform choice of the same or lower cost. When even all-coarsest exceeds the budget, it
//    is returned with over_budget set.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>

#include <vector>

namespace rlab::simp {

struct LodLevel {
  Mesh mesh;             // model space, same material and model as the source
  size_t triangles = 0;
  double ratio = 1;      // of level 0's triangles, as asked
  double error = 0;      // measured Hausdorff distance to level 0, model units
  double quadric_error = 0;  // the simplifier's own (relative to the diagonal), for reports
};

struct LodChain {
  std::vector<LodLevel> levels;  // finest (0, the mesh itself) to coarsest
  Vec3 center{0.0f};             // model-space bounding sphere
  float radius = 0;
};

struct LodOptions {
  std::vector<double> ratios{1.0, 0.5, 0.25, 0.125, 0.0625};  // first must be 1
  size_t hausdorff_samples = 20000;
  int threads = 0;
};

// The chains of a scene: one per distinct mesh (meshes with the same indices, vertex count and
// first, middle and last position share one: instances; names and models may differ), and per scene mesh
// (an object) the chain it uses.
struct LodSet {
  std::vector<LodChain> chains;
  std::vector<int> chain_of_object;  // per scene mesh
  double build_ms = 0;               // wall time of building the chains
};

// Errors: bad ratios, a mesh the simplifier refuses (named). Meshes too small to simplify
// (under 8 triangles) get one level per ratio, all the mesh itself.
Expected<LodSet> build_lod_set(const Scene& scene, const LodOptions& options = {});

// One object's options for the selection: per level, its triangles and projected error.
struct LodOption {
  size_t triangles = 0;
  double error_px = 0;
};
using LodProblem = std::vector<std::vector<LodOption>>;  // [object][level], finest first

// e_px = e_world / d * H / (2 tan(fov_y / 2)) (the contract above).
double projected_error_px(double world_error, double distance, float fov_y_degrees, int image_height);

// The problem of a frame: every object's levels with their projected errors.
LodProblem lod_problem(const Scene& scene, const LodSet& set, const Camera& camera, int image_height);

struct LodCostModel {
  double base_ms = 0;          // the frame without triangles: clears, per-pixel work
  double ms_per_triangle = 0;
  double predict(size_t triangles) const { return base_ms + ms_per_triangle * double(triangles); }
};

// Least squares through measured (triangles, ms) frames; at least two distinct counts.
// A negative fitted slope or base is clamped to 0 (noise on a fast machine).
Expected<LodCostModel> fit_cost_model(const std::vector<size_t>& triangles, const std::vector<double>& ms);

struct LodSelection {
  std::vector<int> level;   // per object
  size_t triangles = 0;
  double total_error_px = 0;  // sum over objects
  double max_error_px = 0;
  double predicted_ms = 0;    // budget mode only
  bool over_budget = false;
};

LodSelection select_uniform(const LodProblem& p, int level);  // clamped to each chain's length
LodSelection select_by_error(const LodProblem& p, double threshold_px);
LodSelection select_by_budget(const LodProblem& p, const LodCostModel& cost, double budget_ms);

// out.meshes := every object's selected level (model, material, name of the scene's mesh);
// the rest of out is left alone: copy the scene into it once (textures are not re-copied per
// frame). previous (optional): the levels out already holds; objects at the same level are
// not copied again.
void apply_lod(const Scene& scene, const LodSet& set, const std::vector<int>& level, Scene& out,
               const std::vector<int>* previous = nullptr);

}  // namespace rlab::simp
