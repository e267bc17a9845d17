#include "lod_render.h"

#include <algorithm>
#include <chrono>

namespace rlab::cli {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

LodMode lod_mode(const std::string& lod, double error_px, double budget_ms) {
  LodMode m;
  m.error_px = error_px;
  if (budget_ms > 0) {
    m.kind = LodMode::budget;
    m.budget_ms = budget_ms;
  } else if (lod == "auto") {
    m.kind = LodMode::by_error;
  } else if (!lod.empty()) {
    m.kind = LodMode::fixed;
    m.level = std::stoi(lod);
  }
  return m;
}

std::string to_string(const LodMode& m) {
  switch (m.kind) {
    case LodMode::off: return "off";
    case LodMode::fixed: return "level " + std::to_string(m.level);
    case LodMode::by_error: return "auto";
    case LodMode::budget: return "budget";
  }
  return "off";
}

Expected<LodRenderer> make_lod_renderer(const Scene& scene, const FrameTimer* timer, int levels) {
  LodRenderer r;
  simp::LodOptions options;
  options.ratios = {1.0};
  for (int k = 1; k < std::max(levels, 1); ++k) options.ratios.push_back(options.ratios.back() / 2);
  auto set = simp::build_lod_set(scene, options);
  if (!set) return make_error(scene.name + ": " + set.error());
  r.set = std::move(*set);
  r.work = scene;
  r.applied.assign(scene.meshes.size(), 0);
  if (!timer) return r;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<size_t> triangles;
  std::vector<double> ms;
  const int coarsest = int(options.ratios.size()) - 1;
  // The three coarsest levels: where the budget decides (a line through level 0 as well is
  // bent by the full scene's super-linear cost: lod-field 559 ms at 4.5M, 25 ms at 282k).
  for (int level : {std::max(coarsest - 2, 0), std::max(coarsest - 1, 0), coarsest}) {
    std::vector<int> uniform(scene.meshes.size(), level);
    simp::apply_lod(scene, r.set, uniform, r.work, &r.applied);
    r.applied = uniform;
    // Three frames per level, the fastest kept: the first frame of a scene pays for
    // first-touch page faults and caches (lod-field: 158 ms against 29 ms at 282k triangles).
    double best = 0;
    for (int i = 0; i < 3; ++i) {
      auto t = (*timer)(r.work);
      if (!t) return make_error(t.error());
      best = i == 0 ? *t : std::min(best, *t);
    }
    triangles.push_back(triangle_count(r.work));
    ms.push_back(best);
  }
  auto cost = simp::fit_cost_model(triangles, ms);
  if (!cost) return make_error(scene.name + ": " + cost.error());
  r.cost = *cost;
  r.has_cost = true;
  r.calibrate_ms = ms_since(t0);
  return r;
}

void select_lod(LodRenderer& r, const Scene& scene, const Camera& camera, int image_height, const LodMode& mode) {
  const auto t0 = std::chrono::steady_clock::now();
  const simp::LodProblem p = simp::lod_problem(scene, r.set, camera, image_height);
  switch (mode.kind) {
    case LodMode::off: r.selection = simp::select_uniform(p, 0); break;
    case LodMode::fixed: r.selection = simp::select_uniform(p, mode.level); break;
    case LodMode::by_error: r.selection = simp::select_by_error(p, mode.error_px); break;
    case LodMode::budget: r.selection = simp::select_by_budget(p, r.cost, mode.budget_ms); break;
  }
  simp::apply_lod(scene, r.set, r.selection.level, r.work, &r.applied);
  r.applied = r.selection.level;
  r.select_ms = ms_since(t0);
}

}  // namespace rlab::cli
