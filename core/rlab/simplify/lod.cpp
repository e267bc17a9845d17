// Levels of detail: Luebke et al. 2003 ch. 4 (screen-space error), Funkhouser & Sequin 1993
// (the budget's benefit / cost greedy). The contract is in lod.h.
#include <rlab/simplify/lod.h>

#include <rlab/simplify/mesh_distance.h>
#include <rlab/simplify/simplify.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

namespace rlab::simp {

namespace {

bool same_geometry(const Mesh& a, const Mesh& b) {
  if (a.positions.size() != b.positions.size() || a.indices.size() != b.indices.size() || a.positions.empty())
    return false;
  const size_t mid = a.positions.size() / 2;
  return a.positions.front() == b.positions.front() && a.positions[mid] == b.positions[mid] &&
         a.positions.back() == b.positions.back() && a.indices == b.indices;
}

float max_scale(const Mat4& m) {
  return std::max({glm::length(Vec3(m[0])), glm::length(Vec3(m[1])), glm::length(Vec3(m[2]))});
}

Expected<LodChain> build_chain(const Mesh& mesh, const LodOptions& o) {
  LodChain chain;
  Aabb box;
  for (const Vec3& p : mesh.positions) box.extend(p);
  chain.center = box.center();
  chain.radius = 0.5f * glm::length(box.extent());
  const size_t n0 = mesh.indices.size() / 3;
  LodLevel base;
  base.mesh = mesh;
  base.triangles = n0;
  chain.levels.push_back(base);
  for (size_t k = 1; k < o.ratios.size(); ++k) {
    LodLevel level;
    level.ratio = o.ratios[k];
    const LodLevel& prev = chain.levels.back();
    const size_t target = std::max<size_t>(1, size_t(std::llround(o.ratios[k] * double(n0))));
    if (n0 < 8 || target >= prev.triangles) {
      level.mesh = prev.mesh;
      level.triangles = prev.triangles;
      level.error = prev.error;
      chain.levels.push_back(std::move(level));
      continue;
    }
    SimplifyOptions so;
    so.target_triangles = target;
    auto s = simplify(prev.mesh, so);
    if (!s) return make_error("level of detail " + std::to_string(k) + ": " + s.error());
    level.mesh = std::move(s->mesh);
    level.triangles = level.mesh.indices.size() / 3;
    level.quadric_error = s->error;
    auto d = mesh_distance(mesh, level.mesh, o.hausdorff_samples, o.threads);
    if (!d) return make_error("level of detail " + std::to_string(k) + ": " + d.error());
    // Hausdorff to level 0, never below the previous level's (a coarser level is no closer).
    level.error = std::max(d->hausdorff, prev.error);
    chain.levels.push_back(std::move(level));
  }
  return chain;
}

LodSelection summarize(const LodProblem& p, std::vector<int> level) {
  LodSelection s;
  s.level = std::move(level);
  for (size_t i = 0; i < p.size(); ++i) {
    const LodOption& o = p[i][size_t(s.level[i])];
    s.triangles += o.triangles;
    s.total_error_px += o.error_px;
    s.max_error_px = std::max(s.max_error_px, o.error_px);
  }
  return s;
}

}  // namespace

Expected<LodSet> build_lod_set(const Scene& scene, const LodOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.ratios.empty() || options.ratios.front() != 1.0)
    return make_error("levels of detail: the first ratio must be 1 (the mesh itself)");
  for (size_t k = 1; k < options.ratios.size(); ++k)
    if (!(options.ratios[k] > 0 && options.ratios[k] < options.ratios[k - 1]))
      return make_error("levels of detail: ratios must decrease within (0, 1]");
  LodSet set;
  std::vector<int> source_of_chain;  // the scene mesh each chain was built from
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const Mesh& m = scene.meshes[i];
    int found = -1;
    for (size_t c = 0; c < source_of_chain.size() && found < 0; ++c)
      if (same_geometry(scene.meshes[size_t(source_of_chain[c])], m)) found = int(c);
    if (found < 0) {
      auto chain = build_chain(m, options);
      if (!chain) return make_error(m.name + ": " + chain.error());
      set.chains.push_back(std::move(*chain));
      source_of_chain.push_back(int(i));
      found = int(set.chains.size()) - 1;
    }
    set.chain_of_object.push_back(found);
  }
  set.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return set;
}

double projected_error_px(double world_error, double distance, float fov_y_degrees, int image_height) {
  const double half = 0.5 * double(glm::radians(fov_y_degrees));
  return world_error / distance * double(image_height) / (2.0 * std::tan(half));
}

LodProblem lod_problem(const Scene& scene, const LodSet& set, const Camera& camera, int image_height) {
  LodProblem p(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const LodChain& chain = set.chains[size_t(set.chain_of_object[i])];
    const Mat4& model = scene.meshes[i].model;
    const float scale = max_scale(model);
    const Vec3 center = world_position(model, chain.center);
    const double d = std::max(double(glm::length(center - camera.position)) - double(chain.radius * scale),
                              double(camera.near_plane));
    for (const LodLevel& level : chain.levels)
      p[i].push_back({level.triangles, projected_error_px(level.error * scale, d, camera.fov_y_degrees, image_height)});
  }
  return p;
}

Expected<LodCostModel> fit_cost_model(const std::vector<size_t>& triangles, const std::vector<double>& ms) {
  const size_t n = triangles.size();
  if (n != ms.size() || n < 2) return make_error("cost model: needs two or more (triangles, ms) frames");
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) mx += double(triangles[i]) / double(n), my += ms[i] / double(n);
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < n; ++i) {
    const double dx = double(triangles[i]) - mx;
    sxx += dx * dx;
    sxy += dx * (ms[i] - my);
  }
  if (sxx <= 0) return make_error("cost model: the frames must differ in triangle count");
  LodCostModel c;
  c.ms_per_triangle = std::max(0.0, sxy / sxx);
  c.base_ms = std::max(0.0, my - c.ms_per_triangle * mx);
  return c;
}

LodSelection select_uniform(const LodProblem& p, int level) {
  std::vector<int> l(p.size());
  for (size_t i = 0; i < p.size(); ++i) l[i] = std::clamp(level, 0, int(p[i].size()) - 1);
  return summarize(p, std::move(l));
}

LodSelection select_by_error(const LodProblem& p, double threshold_px) {
  std::vector<int> l(p.size(), 0);
  for (size_t i = 0; i < p.size(); ++i)
    for (int k = int(p[i].size()) - 1; k > 0; --k)
      if (p[i][size_t(k)].error_px <= threshold_px) {
        l[i] = k;
        break;
      }
  return summarize(p, std::move(l));
}

LodSelection select_by_budget(const LodProblem& p, const LodCostModel& cost, double budget_ms) {
  std::vector<int> l(p.size());
  size_t triangles = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    l[i] = int(p[i].size()) - 1;
    triangles += p[i].back().triangles;
  }
  // Candidates: object i one level finer, by error decrease per added ms (ties: the smaller
  // object index). A refinement that does not fit is dropped: that object stays where it is.
  struct Step {
    double value;
    size_t object;
    bool operator<(const Step& o) const { return value < o.value || (value == o.value && object > o.object); }
  };
  auto step_of = [&](size_t i) {
    const LodOption& now = p[i][size_t(l[i])];
    const LodOption& finer = p[i][size_t(l[i] - 1)];
    const double added = cost.ms_per_triangle * (double(finer.triangles) - double(now.triangles));
    const double gain = now.error_px - finer.error_px;
    return Step{added > 0 ? gain / added : std::numeric_limits<double>::infinity(), i};
  };
  std::priority_queue<Step> heap;
  for (size_t i = 0; i < p.size(); ++i)
    if (l[i] > 0) heap.push(step_of(i));
  while (!heap.empty()) {
    const size_t i = heap.top().object;
    heap.pop();
    const size_t finer = p[i][size_t(l[i] - 1)].triangles, now = p[i][size_t(l[i])].triangles;
    const size_t next = triangles + finer - now;
    if (cost.predict(next) > budget_ms) continue;
    triangles = next;
    --l[i];
    if (l[i] > 0) heap.push(step_of(i));
  }
  LodSelection best = summarize(p, std::move(l));
  // Greedy on non-convex error curves can lose to a uniform level: keep the better.
  size_t levels = 0;
  for (const auto& o : p) levels = std::max(levels, o.size());
  for (int k = 0; k < int(levels); ++k) {
    LodSelection u = select_uniform(p, k);
    if (cost.predict(u.triangles) <= budget_ms && u.total_error_px < best.total_error_px) best = std::move(u);
  }
  best.predicted_ms = cost.predict(best.triangles);
  best.over_budget = best.predicted_ms > budget_ms;
  return best;
}

void apply_lod(const Scene& scene, const LodSet& set, const std::vector<int>& level, Scene& out,
               const std::vector<int>* previous) {
  if (out.meshes.size() != scene.meshes.size()) previous = nullptr;
  out.meshes.resize(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const LodChain& chain = set.chains[size_t(set.chain_of_object[i])];
    const int k = std::clamp(i < level.size() ? level[i] : 0, 0, int(chain.levels.size()) - 1);
    if (previous && i < previous->size() && (*previous)[i] == k) continue;
    Mesh& m = out.meshes[i];
    m = chain.levels[size_t(k)].mesh;
    m.name = scene.meshes[i].name;
    m.model = scene.meshes[i].model;
    m.material = scene.meshes[i].material;
  }
}

}  // namespace rlab::simp
