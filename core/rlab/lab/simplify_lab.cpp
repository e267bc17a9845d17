// LAB11's readable quadric-error simplification (Garland & Heckbert 1997): see simplify_lab.h.
#include <rlab/lab/simplify_lab.h>

#include <rlab/base/render.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace rlab::lab {

Quadric reference_triangle_quadric(Vec3 p0, Vec3 p1, Vec3 p2) { return simp::triangle_quadric(p0, p1, p2); }

double reference_collapse_cost(const Quadric& q1, const Quadric& q2, const glm::dvec3& x) {
  Quadric q = q1;
  q += q2;
  return simp::quadric_mean_error(q, x);
}

glm::dvec3 reference_optimal_position(const Quadric& q, const glm::dvec3& a, const glm::dvec3& b) {
  return simp::optimal_position(q, a, b);
}

Quadric reference_boundary_quadric(Vec3 p0, Vec3 p1, Vec3 face_normal, double weight) {
  return simp::boundary_quadric(p0, p1, face_normal, weight);
}

Mesh weld_for_simplify(const Mesh& mesh) {
  Mesh out;
  out.name = mesh.name;
  out.material = mesh.material;
  out.model = mesh.model;
  std::map<std::array<uint32_t, 3>, uint32_t> index;  // a position's bits (-0 as +0) -> its vertex
  std::vector<uint32_t> remap(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    Vec3 p = mesh.positions[i] + Vec3(0.0f);
    std::array<uint32_t, 3> key;
    std::memcpy(key.data(), &p, sizeof p);
    auto [it, added] = index.try_emplace(key, uint32_t(out.positions.size()));
    if (added) out.positions.push_back(p);
    remap[i] = it->second;
  }
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    uint32_t a = remap[mesh.indices[t]], b = remap[mesh.indices[t + 1]], c = remap[mesh.indices[t + 2]];
    if (a != b && b != c && c != a) out.indices.insert(out.indices.end(), {a, b, c});
  }
  return out;
}

namespace {

enum class Kind { interior, border, locked };
enum class Move { both, a_onto_b, b_onto_a };

struct Candidate {
  double cost;
  uint32_t a, b;
  Move move;
  glm::dvec3 x;
};

// The mesh being simplified: positions with their quadrics, triangles as three positions.
struct Work {
  std::vector<glm::dvec3> pos;
  std::vector<Quadric> quadric;
  std::vector<Kind> kind;
  std::vector<std::array<uint32_t, 3>> tri;
  std::vector<bool> alive;
  std::vector<glm::dvec3> source_normal;       // each input triangle's unit normal
  std::vector<std::vector<uint32_t>> tris_at;  // triangles at each position (dead ones too)
  size_t alive_count = 0;

  bool has(uint32_t t, uint32_t v) const { return tri[t][0] == v || tri[t][1] == v || tri[t][2] == v; }

  // The positions around v, sorted.
  std::vector<uint32_t> neighbours(uint32_t v) const {
    std::vector<uint32_t> out;
    for (uint32_t t : tris_at[v])
      if (alive[t])
        for (uint32_t u : tri[t])
          if (u != v) out.push_back(u);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // Would moving v to x flip or flatten one of its triangles not on the edge (v, other)?
  bool folds(uint32_t v, uint32_t other, const glm::dvec3& x) const {
    for (uint32_t t : tris_at[v]) {
      if (!alive[t] || has(t, other)) continue;
      glm::dvec3 q[3], r[3];
      for (int i = 0; i < 3; ++i) q[i] = r[i] = pos[tri[t][i]];
      for (int i = 0; i < 3; ++i)
        if (tri[t][i] == v) r[i] = x;
      glm::dvec3 n0 = glm::cross(q[1] - q[0], q[2] - q[0]);
      glm::dvec3 n1 = glm::cross(r[1] - r[0], r[2] - r[0]);
      double longest = std::max({glm::dot(r[1] - r[0], r[1] - r[0]), glm::dot(r[2] - r[1], r[2] - r[1]),
                                 glm::dot(r[0] - r[2], r[0] - r[2])});
      if (!(glm::length(n1) > 1e-6 * longest) || glm::dot(n0, n1) <= 0.0 || glm::dot(source_normal[t], n1) <= 0.0)
        return true;
    }
    return false;
  }

  // Collapses c when legal (link condition, no fold); true when done.
  bool collapse(const Candidate& c) {
    uint32_t r = c.move == Move::b_onto_a ? c.b : c.a;  // removed
    uint32_t k = r == c.a ? c.b : c.a;                  // kept
    std::vector<uint32_t> shared, opposite;
    for (uint32_t t : tris_at[r])
      if (alive[t] && has(t, k)) {
        shared.push_back(t);
        for (uint32_t u : tri[t])
          if (u != r && u != k) opposite.push_back(u);
      }
    // Link condition: r and k have no common neighbour but the edge's opposite corners.
    std::vector<uint32_t> nr = neighbours(r), nk = neighbours(k), common;
    std::set_intersection(nr.begin(), nr.end(), nk.begin(), nk.end(), std::back_inserter(common));
    std::sort(opposite.begin(), opposite.end());
    opposite.erase(std::unique(opposite.begin(), opposite.end()), opposite.end());
    if (common.size() != opposite.size()) return false;
    if (folds(r, k, c.x) || (c.move == Move::both && folds(k, r, c.x))) return false;
    for (uint32_t t : shared) alive[t] = false, --alive_count;
    for (uint32_t t : tris_at[r])
      if (alive[t]) {
        for (uint32_t& u : tri[t])
          if (u == r) u = k;
        tris_at[k].push_back(t);
      }
    tris_at[r].clear();
    quadric[k] += quadric[r];
    pos[k] = c.x;
    return true;
  }
};

}  // namespace

Expected<LabSimplified> simplify_readable(const Mesh& input, double ratio, double boundary_weight,
                                          const SimplifyLab& table) {
  if (!(ratio > 0.0 && ratio <= 1.0)) return make_error("simplify: ratio " + std::to_string(ratio) + " is not in (0, 1]");
  for (const Vec3& p : input.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return make_error("mesh '" + input.name + "': a non-finite position");
  Mesh mesh = weld_for_simplify(input);
  if (mesh.indices.empty()) return make_error("mesh '" + input.name + "': no triangles to simplify");
  size_t nt = mesh.indices.size() / 3, np = mesh.positions.size();
  Work w;
  for (const Vec3& p : mesh.positions) w.pos.push_back(glm::dvec3(p));
  w.quadric.assign(np, Quadric{});
  w.kind.assign(np, Kind::interior);
  w.tris_at.resize(np);
  for (size_t t = 0; t < nt; ++t) {
    w.tri.push_back({mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]});
    for (uint32_t v : w.tri.back()) w.tris_at[v].push_back(uint32_t(t));
  }
  w.alive.assign(nt, true);
  w.alive_count = nt;

  // 1. Each position sums the area-weighted planes of its triangles (LAB11.1).
  for (size_t t = 0; t < nt; ++t) {
    const glm::dvec3 &a = w.pos[w.tri[t][0]], &b = w.pos[w.tri[t][1]], &c = w.pos[w.tri[t][2]];
    glm::dvec3 n = glm::cross(b - a, c - a);
    w.source_normal.push_back(glm::length(n) > 0 ? n / glm::length(n) : glm::dvec3(0.0));
    Quadric k = table.triangle_quadric(Vec3(a), Vec3(b), Vec3(c));
    for (uint32_t v : w.tri[t]) w.quadric[v] += k;
  }
  // 2. The edges, each named by the first triangle that has it, in its winding; a boundary
  //    edge (one triangle) adds its perpendicular constraint plane to both ends (LAB11.4).
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> edge_tris;
  std::vector<std::pair<uint32_t, uint32_t>> edges;  // (a, b) as first met
  for (uint32_t t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      uint32_t a = w.tri[t][i], b = w.tri[t][(i + 1) % 3];
      auto& list = edge_tris[{std::min(a, b), std::max(a, b)}];
      if (list.empty()) edges.push_back({a, b});
      list.push_back(t);
    }
  std::vector<int> boundary_edges(np, 0);
  for (auto [a, b] : edges) {
    const std::vector<uint32_t>& list = edge_tris[{std::min(a, b), std::max(a, b)}];
    if (list.size() >= 3) w.kind[a] = w.kind[b] = Kind::locked;  // non-manifold: never moves
    if (list.size() != 1) continue;
    Quadric k = table.boundary_quadric(Vec3(w.pos[a]), Vec3(w.pos[b]), Vec3(w.source_normal[list[0]]), boundary_weight);
    w.quadric[a] += k;
    w.quadric[b] += k;
    ++boundary_edges[a], ++boundary_edges[b];
  }
  // 3. Kinds: two boundary edges make a border vertex (it moves along the border only); one or
  //    three and more, a corner (locked).
  for (size_t v = 0; v < np; ++v)
    if (boundary_edges[v] == 2 && w.kind[v] != Kind::locked) w.kind[v] = Kind::border;
    else if (boundary_edges[v] != 0) w.kind[v] = Kind::locked;

  // 4. The loop: every edge's candidates, the cheapest legal one collapses.
  size_t target = std::max<size_t>(1, size_t(std::llround(ratio * double(nt))));
  LabSimplified out;
  double worst = 0;
  while (w.alive_count > target) {
    std::map<std::pair<uint32_t, uint32_t>, int> triangles_on;  // the live edges and their triangle counts
    std::vector<std::pair<uint32_t, uint32_t>> live;
    for (uint32_t t = 0; t < nt; ++t)
      if (w.alive[t])
        for (int i = 0; i < 3; ++i) {
          uint32_t a = w.tri[t][i], b = w.tri[t][(i + 1) % 3];
          if (triangles_on[{std::min(a, b), std::max(a, b)}]++ == 0) live.push_back({a, b});
        }
    std::vector<Candidate> candidates;
    for (auto [a, b] : live) {
      bool boundary = triangles_on[{std::min(a, b), std::max(a, b)}] == 1;
      auto can_move = [&](uint32_t v) { return w.kind[v] == Kind::interior || (w.kind[v] == Kind::border && boundary); };
      const Quadric &qa = w.quadric[a], &qb = w.quadric[b];
      if (can_move(a) && can_move(b) && w.kind[a] == w.kind[b]) {
        Quadric q = qa;
        q += qb;
        glm::dvec3 x = table.optimal_position(q, w.pos[a], w.pos[b]);  // LAB11.3
        candidates.push_back({table.collapse_cost(qa, qb, x), a, b, Move::both, x});  // LAB11.2
      }
      if (can_move(a)) candidates.push_back({table.collapse_cost(qa, qb, w.pos[b]), a, b, Move::a_onto_b, w.pos[b]});
      if (can_move(b)) candidates.push_back({table.collapse_cost(qa, qb, w.pos[a]), a, b, Move::b_onto_a, w.pos[a]});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& l, const Candidate& r) { return l.cost < r.cost; });
    bool collapsed = false;
    for (const Candidate& c : candidates)
      if (std::isfinite(c.cost) && w.collapse(c)) {
        worst = std::max(worst, c.cost);
        ++out.collapses;
        collapsed = true;
        break;
      }
    if (!collapsed) break;  // no legal collapse left
  }
  out.error = std::sqrt(worst);

  // 5. The output: live triangles in input order, positions renumbered in order of use.
  out.mesh.name = mesh.name;
  out.mesh.material = mesh.material;
  out.mesh.model = mesh.model;
  std::vector<uint32_t> remap(np, UINT32_MAX);
  for (uint32_t t = 0; t < nt; ++t) {
    if (!w.alive[t]) continue;
    for (uint32_t v : w.tri[t]) {
      if (remap[v] == UINT32_MAX) remap[v] = uint32_t(out.mesh.positions.size()), out.mesh.positions.push_back(Vec3(w.pos[v]));
      out.mesh.indices.push_back(remap[v]);
    }
  }
  compute_vertex_normals(out.mesh);
  return out;
}

namespace {

// The lab's view re-renders every frame; a scene's simplification is kept per table.
struct CachedScene {
  std::string key;
  Scene scene;
  double triangles_in = 0, triangles_out = 0, error = 0;
};

std::string scene_key(const Scene& scene, const SimplifyLab& t) {
  std::string key;
  auto add = [&](const void* p, size_t n) { key.append(static_cast<const char*>(p), n); };
  add(&t, sizeof t);
  for (const Mesh& m : scene.meshes) {
    key += m.name;
    size_t n = m.indices.size();
    add(&n, sizeof n);
    if (!m.positions.empty()) add(m.positions.data(), sizeof(Vec3) * std::min<size_t>(m.positions.size(), 16));
    add(&m.model, sizeof m.model);
  }
  return key;
}

}  // namespace

Expected<Frame> render_simplify_lab(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                    const SimplifyLab& table) {
  static std::mutex mutex;
  static std::vector<CachedScene> cache;  // the last few
  std::string key = scene_key(scene, table);
  CachedScene entry;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const CachedScene& c : cache)
      if (c.key == key) entry = c;
  }
  if (entry.key.empty()) {
    entry.key = key;
    entry.scene = scene;
    for (Mesh& m : entry.scene.meshes) {
      entry.triangles_in += double(m.indices.size() / 3);
      Expected<LabSimplified> s = simplify_readable(m, kLabSimplifyRatio, kLabBoundaryWeight, table);
      if (!s) return make_error(s.error());
      Aabb box;
      for (const Vec3& p : m.positions) box.extend(p);
      double diagonal = glm::length(box.hi - box.lo);
      if (diagonal > 0) entry.error = std::max(entry.error, s->error / diagonal);
      m = std::move(s->mesh);
      entry.triangles_out += double(m.indices.size() / 3);
    }
    std::lock_guard<std::mutex> lock(mutex);
    cache.push_back(entry);
    if (cache.size() > 8) cache.erase(cache.begin());
  }
  RenderSettings s = settings;
  s.algorithm = "zbuffer";
  Expected<Frame> frame = render(entry.scene, camera, s);
  if (!frame) return frame;
  frame->extra["triangles_in"] = entry.triangles_in;
  frame->extra["triangles_out"] = entry.triangles_out;
  frame->extra["error"] = entry.error;
  return frame;
}

}  // namespace rlab::lab
