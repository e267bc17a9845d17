// The speed-against-accuracy sweep of one view (contract in speed_sweep.h).
#include <rlab/sampling/speed_sweep.h>

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/raycast/accel_cache.h>
#include <rlab/simplify/lod.h>

#include <algorithm>
#include <cstdio>

namespace rlab {

namespace {

constexpr size_t kMaxTreePainterTriangles = 200000;

bool same_pattern(const RenderSettings& a, const RenderSettings& b) {
  return a.aa == b.aa && a.samples == b.samples && (a.aa != AntiAliasing::jittered || a.aa_seed == b.aa_seed);
}

SweepCandidate make_candidate(const std::string& family, const RenderSettings& base, const std::string& algorithm,
                              AntiAliasing aa, int samples, int lod_level) {
  SweepCandidate c;
  c.family = family;
  c.settings = base;
  c.settings.algorithm = algorithm;
  c.settings.aa = aa;
  c.settings.samples = samples;
  c.lod_level = lod_level;
  return c;
}

// The scene at uniform level `level` (0: a copy of the scene).
Scene scene_at_level(const Scene& scene, const simp::LodSet* set, const Camera& camera, int height, int level) {
  Scene out = scene;
  if (level > 0 && set) {
    const simp::LodSelection sel = simp::select_uniform(simp::lod_problem(scene, *set, camera, height), level);
    simp::apply_lod(scene, *set, sel.level, out);
  }
  return out;
}

}  // namespace

std::string SweepCandidate::label() const {
  std::string s = settings.algorithm + " " + to_string(settings.aa) + " " + std::to_string(settings.samples);
  if (lod_level > 0) s += " LOD " + std::to_string(lod_level);
  if (reference) s += " (reference)";
  return s;
}

RenderSettings sweep_reference_settings(const RenderSettings& s) {
  RenderSettings r = s;
  r.algorithm = "zbuffer";
  r.aa = AntiAliasing::grid;
  r.samples = kMaxSamples;
  r.aa_seed = 1;
  r.texture_filter = TextureFilter::bilinear;
  r.inside = InsideTest::edge_function;
  r.depth = DepthFormat::float32;
  r.interpolation = Interpolation::perspective;
  r.intersect = IntersectTest::watertight;
  r.shadows = false;
  r.painter_sort = PainterSort::farthest;
  r.subpixel_offset = Vec2(0.0f);
  r.shade = true;
  r.footprint_scale = 1.0f;
  return r;
}

std::vector<SweepCandidate> sweep_candidates(const RenderSettings& current, int current_lod_level,
                                             const SweepOptions& options, size_t scene_triangles, bool with_lod) {
  std::vector<SweepCandidate> out;
  for (const std::string& algorithm : options.algorithms) {
    if (!find_algorithm(algorithm)) continue;
    const bool tree_painter = algorithm == "painter-bsp" || algorithm == "painter-newell";
    if (tree_painter && scene_triangles > kMaxTreePainterTriangles) continue;
    for (const SweepOptions::Pattern& p : options.patterns)
      out.push_back(make_candidate(algorithm, current, algorithm, p.aa, p.samples, 0));
  }
  if (with_lod) {
    // The z-buffer at each level, with no anti-aliasing and with the current pattern.
    std::vector<SweepOptions::Pattern> lod_patterns{{AntiAliasing::none, 1}};
    if (current.aa != AntiAliasing::none) lod_patterns.push_back({current.aa, current.samples});
    for (int level = 1; level <= options.lod_levels; ++level)
      for (const SweepOptions::Pattern& p : lod_patterns)
        out.push_back(make_candidate("zbuffer LOD", current, "zbuffer", p.aa, p.samples, level));
  }
  if (find_candidate(out, current, current_lod_level) < 0 && find_algorithm(current.algorithm)) {
    SweepCandidate c;
    c.family = current.algorithm + (current_lod_level > 0 ? " LOD" : "");
    c.settings = current;
    c.lod_level = current_lod_level;
    out.push_back(c);
  }
  SweepCandidate ref;
  ref.family = "reference";
  ref.settings = sweep_reference_settings(current);
  ref.reference = true;
  out.push_back(ref);
  return out;
}

int find_candidate(const std::vector<SweepCandidate>& candidates, const RenderSettings& settings, int lod_level) {
  for (size_t i = 0; i < candidates.size(); ++i) {
    const SweepCandidate& c = candidates[i];
    if (c.reference) continue;
    if (c.settings.algorithm == settings.algorithm && same_pattern(c.settings, settings) && c.lod_level == lod_level)
      return int(i);
  }
  return -1;
}

Expected<SweepReference> render_sweep_reference(const Scene& scene, const Camera& camera, const RenderSettings& current) {
  const RenderSettings settings = sweep_reference_settings(current);
  const auto t0 = Clock::now();
  Expected<Frame> frame = render(scene, camera, settings);
  if (!frame) return make_error("speed sweep: the reference (zbuffer grid 256): " + frame.error());
  SweepReference ref;
  ref.ms = ms_since(t0);
  ref.color = std::move(frame->color);
  ref.ids = std::move(frame->ids);
  ref.edges = edge_mask(ref.ids);
  ref.counters = frame->counters;
  return ref;
}

SweepPoint measure_candidate(const Scene& scene, const Camera& camera, const SweepCandidate& candidate,
                             const SweepReference& reference, int rounds) {
  SweepPoint p;
  p.candidate = candidate;
  p.triangles = triangle_count(scene);
  rc::AccelCache cache;  // the ray casters' tree: built in the first round, reused after
  Frame last;
  for (int r = 0; r < std::max(1, rounds); ++r) {
    const auto t0 = Clock::now();
    Expected<Frame> frame = render(scene, camera, candidate.settings, cache);
    const double ms = ms_since(t0);
    if (!frame) {
      p.failed = frame.error();
      return p;
    }
    p.round_ms.push_back(ms);
    last = std::move(frame).value();
  }
  std::vector<double> sorted = p.round_ms;
  std::sort(sorted.begin(), sorted.end());
  p.ms = sorted[sorted.size() / 2];
  if (last.color.width != reference.color.width || last.color.height != reference.color.height) {
    p.failed = "speed sweep: " + candidate.label() + " rendered a different size than the reference";
    return p;
  }
  p.error = color_error(last.color, reference.color);
  p.edge_error = color_error(last.color, reference.color, &reference.edges);
  p.counters = last.counters;
  return p;
}

Expected<SpeedSweep> run_speed_sweep(const Scene& scene, const Camera& camera, const RenderSettings& current,
                                     int current_lod_level, const SweepOptions& options,
                                     const SweepProgress& keep_going, const SweepPointDone& on_point) {
  if (Status st = validate(current); !st) return make_error(st.error());
  if (Status st = validate(scene); !st) return make_error(st.error());
  if (options.rounds < 1 || options.rounds > 100)
    return make_error("speed sweep: rounds " + std::to_string(options.rounds) + " is not in 1..100");
  const size_t triangles = triangle_count(scene);
  const bool with_lod = options.lod_levels > 0 && (options.include_lod || triangles >= options.lod_min_triangles ||
                                                   current_lod_level > 0);
  SpeedSweep sweep;
  sweep.width = current.width;
  sweep.height = current.height;
  const std::vector<SweepCandidate> candidates =
      sweep_candidates(current, current_lod_level, options, triangles, with_lod);
  const int total = int(candidates.size()) + 1;
  auto stop = [&](int done) { return keep_going && !keep_going(done, total); };

  Expected<SweepReference> reference = render_sweep_reference(scene, camera, current);
  if (!reference) return make_error(reference.error());
  sweep.reference_ms = reference->ms;
  if (stop(1)) return make_error("superseded");

  simp::LodSet set;
  if (with_lod) {
    simp::LodOptions lod_options;
    lod_options.hausdorff_samples = options.lod_hausdorff_samples;
    Expected<simp::LodSet> built = simp::build_lod_set(scene, lod_options);
    if (!built) return make_error("speed sweep: the LOD chains: " + built.error());
    set = std::move(*built);
    sweep.lod_build_ms = set.build_ms;
  }
  const Camera view = effective_camera(camera, current);
  int level_built = -1;
  Scene level_scene;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const SweepCandidate& c = candidates[i];
    SweepPoint p;
    if (c.reference) {
      // The reference's own point: its render, measured against itself.
      p.candidate = c;
      p.ms = reference->ms;
      p.round_ms = {reference->ms};
      p.error = color_error(reference->color, reference->color);
      p.edge_error = color_error(reference->color, reference->color, &reference->edges);
      p.counters = reference->counters;
      p.triangles = triangles;
    } else if (c.lod_level == 0) {
      p = measure_candidate(scene, camera, c, *reference, options.rounds);
    } else {
      if (level_built != c.lod_level) {
        level_scene = scene_at_level(scene, with_lod ? &set : nullptr, view, current.height, c.lod_level);
        level_built = c.lod_level;
      }
      p = measure_candidate(level_scene, camera, c, *reference, options.rounds);
    }
    if (on_point) on_point(p);
    sweep.points.push_back(std::move(p));
    if (stop(int(i) + 2)) return make_error("superseded");
  }
  sweep.current = find_candidate(candidates, current, current_lod_level);
  return sweep;
}

}  // namespace rlab
