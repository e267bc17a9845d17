// Levels of detail around a renderer (core/rlab/simplify/lod.h): the chains built once per
// scene, the cost model fitted from measured frames (budget mode only), and per frame the
// selection applied to a working copy of the scene. Shared by `renderlab render`, `renderlab
// bench lod-scene` and the app's LOD section.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>
#include <rlab/simplify/lod.h>

#include <functional>
#include <string>

namespace rlab::cli {

struct LodMode {
  enum Kind { off, fixed, by_error, budget } kind = off;
  int level = 0;            // fixed
  double error_px = 1.0;    // by_error
  double budget_ms = 11.1;  // budget
};

// From --lod auto|N, --lod-error, --frame-budget (the budget wins over --lod).
LodMode lod_mode(const std::string& lod, double error_px, double budget_ms);
std::string to_string(const LodMode& mode);

// Times one frame of a scene in ms (the cost model's unit: the caller's clock).
using FrameTimer = std::function<Expected<double>(const Scene&)>;

struct LodRenderer {
  simp::LodSet set;
  simp::LodCostModel cost;
  bool has_cost = false;
  double calibrate_ms = 0;   // wall time of the calibration frames
  Scene work;                // the scene with the selected levels (apply_lod)
  simp::LodSelection selection;
  double select_ms = 0;      // the last selection, wall, apply_lod's copies included
  std::vector<int> applied;  // the levels r.work holds (only changed objects are copied)
};

// The chains' depth for render, the app and bench lod-scene: 100 % down to 0.2 % by halvings.
// A far object a few pixels tall meets 1 px only at 0.4-0.2 %; with 5 levels (down to 6.25 %)
// the lod-field's far objects were most of the frame (36 FPS at auto 1 px against 104 with 10).
inline constexpr int kLodLevels = 10;

// Builds the chains (levels halvings from 100 %); with timer, fits the cost model from frames
// at the three coarsest uniform levels (the fastest of three each).
Expected<LodRenderer> make_lod_renderer(const Scene& scene, const FrameTimer* timer, int levels = kLodLevels);

// Selects the levels for camera and image height, then fills r.work. off: level 0.
void select_lod(LodRenderer& r, const Scene& scene, const Camera& camera, int image_height, const LodMode& mode);

}  // namespace rlab::cli
