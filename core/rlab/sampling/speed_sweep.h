// Speed against accuracy for one view (lecture 8, "Aliasing", "Super Sampling"; issue 15,
// item 7): the alternatives of the current settings -- algorithms, anti-aliasing patterns
// and sample counts, uniform levels of detail when the scene has them -- each rendered a few
// times at the same scene, camera and size, as points (median frame time, error against the
// reference). The app's "Speed vs accuracy" window draws them; `renderlab bench quality` is
// the same measurement over fixed scenes.
//
// Reference: as the app's error panel and the quality bench take it, the z-buffer with the
// 16 x 16 ordered grid (256 samples per pixel), bilinear texture filtering, the edge-function
// inside test, float32 depth, perspective interpolation; size, shading, material overrides,
// near/far, culling and textures are the current settings' (sweep_reference_settings()). It
// is rendered once per sweep, at the full scene (level 0). Its own point is that render:
// error 0 by construction, its time the one render's.
//
// Numeric contract of a point:
//  - ms: the median over `rounds` renders of the wall time of render() (validation, the
//    algorithm, every supersampling pass and the resolve; the ray casters' tree taken from a
//    cache built by the first round, as the app's worker keeps it), in milliseconds;
//  - error: RMSE / PSNR of linear colour clamped to [0, 1] (image/metrics.h) against the
//    reference, over the whole image and over the reference's edge pixels (edge_mask of its
//    first-sample ids);
//  - counters: the frame's (summed over supersampling passes), a measure of work that does
//    not depend on the machine's load; triangles: the scene's triangles at that LOD level.
//
// Sources: Haeberli and Akeley 1990 (the accumulation buffer: one pass per sample); Luebke
// et al. 2003, "Level of Detail for 3D Graphics" (uniform levels). core: no printing.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/image/metrics.h>
#include <rlab/scene/scene.h>

#include <functional>
#include <string>
#include <vector>

namespace rlab {

// One alternative: full settings (algorithm, pattern, count) and a uniform LOD level.
struct SweepCandidate {
  std::string family;      // what the chart colours by: the algorithm, or "zbuffer LOD"
  RenderSettings settings;
  int lod_level = 0;       // 0: the scene itself; k: every object at its chain's level k
  bool reference = false;  // the reference's own point
  std::string label() const;  // "zbuffer rotated 4", "zbuffer none 1 LOD 2", "zbuffer grid 256 (reference)"
};

struct SweepOptions {
  // Algorithms (core's registry names). Missing ones are skipped.
  std::vector<std::string> algorithms{"zbuffer", "painter", "painter-bsp", "raycast-bvh"};
  // Patterns and counts for every algorithm.
  struct Pattern {
    AntiAliasing aa;
    int samples;
  };
  std::vector<Pattern> patterns{{AntiAliasing::none, 1},     {AntiAliasing::rotated, 4}, {AntiAliasing::grid, 4},
                                {AntiAliasing::jittered, 4}, {AntiAliasing::msaa, 4},    {AntiAliasing::grid, 16}};
  // LOD levels 1..lod_levels (z-buffer, the current pattern and none) when the scene has at
  // least lod_min_triangles triangles or include_lod is set; 0: none.
  int lod_levels = 4;
  size_t lod_min_triangles = 20000;
  bool include_lod = false;
  size_t lod_hausdorff_samples = 20000;  // per level, measuring its error (lod.h)
  int rounds = 3;  // renders per point (the median is taken)
};

// The settings of the reference of a view rendered with s (the contract above).
RenderSettings sweep_reference_settings(const RenderSettings& s);

// The alternatives of `current` in chart order: every algorithm x pattern, then the LOD
// levels (when with_lod), then `current` itself when the list does not hold it, then the
// reference. Algorithms not in core's registry are left out; so are painter-bsp and
// painter-newell above 200,000 triangles (their trees take minutes).
std::vector<SweepCandidate> sweep_candidates(const RenderSettings& current, int current_lod_level,
                                             const SweepOptions& options, size_t scene_triangles, bool with_lod);

// Index of the candidate the settings (and LOD level) are, or -1: same algorithm, pattern,
// count (and seed for jittered), LOD level; the reference matches its own settings only.
int find_candidate(const std::vector<SweepCandidate>& candidates, const RenderSettings& settings, int lod_level);

struct SweepReference {
  ColorImage color;
  IdImage ids;            // the first sample's
  Image<uint8_t> edges;   // edge_mask(ids)
  double ms = 0;          // wall time of its render()
  Counters counters;
};
Expected<SweepReference> render_sweep_reference(const Scene& scene, const Camera& camera, const RenderSettings& current);

struct SweepPoint {
  SweepCandidate candidate;
  double ms = 0;                 // median of the rounds
  std::vector<double> round_ms;  // each round, in order
  ErrorStats error, edge_error;
  Counters counters;             // of the last round's frame
  size_t triangles = 0;          // of the scene rendered
  std::string failed;            // the render's error, if it failed (no figures then)
};

// Renders `candidate` rounds times on `scene` (already at its LOD level) and measures it.
SweepPoint measure_candidate(const Scene& scene, const Camera& camera, const SweepCandidate& candidate,
                             const SweepReference& reference, int rounds);

struct SpeedSweep {
  std::vector<SweepPoint> points;  // in sweep_candidates() order
  int current = -1;                // the point of the current settings
  double reference_ms = 0;
  double lod_build_ms = 0;         // building the chains (when with LOD)
  int width = 0, height = 0;
};

// Progress: keep_going(done, total) after the reference and after each point (done counts
// the reference as one); false stops the sweep with the error "superseded".
using SweepProgress = std::function<bool(int done, int total)>;
// Each point as soon as it is measured (the reference's own point included), in order.
using SweepPointDone = std::function<void(const SweepPoint& point)>;

// The whole sweep for (scene, camera, current). current_lod_level: the view's uniform level
// (0 when LOD is off). Errors: bad scene, camera or settings (named), the reference failing,
// the LOD chains failing. A candidate that fails is kept with `failed` set.
Expected<SpeedSweep> run_speed_sweep(const Scene& scene, const Camera& camera, const RenderSettings& current,
                                     int current_lod_level, const SweepOptions& options,
                                     const SweepProgress& keep_going = {}, const SweepPointDone& on_point = {});

}  // namespace rlab
