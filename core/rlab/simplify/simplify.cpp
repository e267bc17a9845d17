// The collapse loop of quadric-error simplification (Garland & Heckbert 1997): see simplify.h.
#include <rlab/simplify/simplify.h>

#include <rlab/simplify/quadric.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace rlab::simp {

namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;
enum class Kind : uint8_t { interior, border, locked };
enum class Move : uint8_t { both, a_onto_b, b_onto_a };

struct Candidate {
  Move move;
  glm::dvec3 position;
  double cost;  // mean squared distance to the quadric's planes
};

struct HeapEntry {
  float cost;
  uint32_t a, b;
  uint32_t version_a, version_b;
  uint8_t option;  // index into the edge's candidates, cheapest first
  bool operator>(const HeapEntry& o) const { return cost > o.cost; }
};

uint64_t edge_key(uint32_t a, uint32_t b) {
  return a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
}

Status check_input(const Mesh& m, const SimplifyOptions& o, const std::vector<int>* material) {
  std::string name = "mesh '" + m.name + "'";
  if (m.indices.empty()) return make_error(name + ": no triangles to simplify");
  if (m.indices.size() % 3) return make_error(name + ": " + std::to_string(m.indices.size()) + " indices, not a multiple of 3");
  for (size_t i = 0; i < m.indices.size(); ++i)
    if (m.indices[i] >= m.positions.size())
      return make_error(name + ": index " + std::to_string(i) + " is " + std::to_string(m.indices[i]) + ", but there are " +
                        std::to_string(m.positions.size()) + " vertices");
  for (size_t i = 0; i < m.positions.size(); ++i)
    if (!std::isfinite(m.positions[i].x) || !std::isfinite(m.positions[i].y) || !std::isfinite(m.positions[i].z))
      return make_error(name + ": vertex " + std::to_string(i) + " has a non-finite position");
  if (!m.normals.empty() && m.normals.size() != m.positions.size())
    return make_error(name + ": " + std::to_string(m.normals.size()) + " normals for " + std::to_string(m.positions.size()) + " vertices");
  if (!m.uvs.empty() && m.uvs.size() != m.positions.size())
    return make_error(name + ": " + std::to_string(m.uvs.size()) + " uvs for " + std::to_string(m.positions.size()) + " vertices");
  if (material && material->size() != m.indices.size() / 3)
    return make_error(name + ": " + std::to_string(material->size()) + " triangle materials for " +
                      std::to_string(m.indices.size() / 3) + " triangles");
  if (!o.ratio && !o.target_triangles && !o.max_error) return make_error("simplify: no stop given (a ratio, a triangle count or an error)");
  if (o.ratio && !(*o.ratio > 0.0 && *o.ratio <= 1.0))
    return make_error("simplify: ratio " + std::to_string(*o.ratio) + " is not in (0, 1]");
  if (o.target_triangles && *o.target_triangles < 1) return make_error("simplify: a target of 0 triangles");
  if (o.max_error && !(*o.max_error >= 0.0 && std::isfinite(*o.max_error)))
    return make_error("simplify: error " + std::to_string(*o.max_error) + " is not a finite number >= 0");
  if (!(o.boundary_weight >= 0.0 && std::isfinite(o.boundary_weight))) return make_error("simplify: bad boundary weight");
  return ok_status();
}

// The working state of one simplification.
struct Simplifier {
  // Positions (welded vertices).
  std::vector<glm::dvec3> pos;
  std::vector<Quadric> quadric;
  std::vector<Kind> kind;
  std::vector<uint32_t> version;
  std::vector<uint8_t> alive_pos;
  std::vector<std::array<uint32_t, 2>> border_nbr;  // border vertices: the two border neighbours
  std::vector<std::vector<uint32_t>> tris_of;       // triangles at each position (some dead)
  // Wedges (the input vertices).
  std::vector<uint32_t> wedge_pos;
  std::vector<Vec3> normal;
  std::vector<Vec2> uv;
  // Triangles.
  std::vector<std::array<uint32_t, 3>> tri;  // wedges
  std::vector<uint8_t> alive_tri;
  std::vector<glm::dvec3> source_normal;  // unit normal of the input triangle
  size_t alive_count = 0;
  std::vector<HeapEntry> heap;
  // Scratch.
  std::vector<uint32_t> nbr_a, nbr_b, shared, opposite;
  std::vector<std::pair<uint32_t, uint32_t>> wedge_map;  // (removed wedge, kept wedge)

  uint32_t p(uint32_t t, int i) const { return wedge_pos[tri[t][i]]; }
  bool has(uint32_t t, uint32_t q) const { return p(t, 0) == q || p(t, 1) == q || p(t, 2) == q; }
  bool is_border_edge(uint32_t a, uint32_t b) const {
    if (kind[a] == Kind::border) return border_nbr[a][0] == b || border_nbr[a][1] == b;
    if (kind[b] == Kind::border) return border_nbr[b][0] == a || border_nbr[b][1] == a;
    return false;  // both locked or interior: never collapsed along a border anyway
  }

  // The candidates of edge (a, b), cheapest first (empty: neither end may move).
  int candidates(uint32_t a, uint32_t b, Candidate out[3]) const {
    Quadric q = quadric[a];
    q += quadric[b];
    bool border = is_border_edge(a, b);
    auto can_move = [&](uint32_t v) {
      return kind[v] == Kind::interior || (kind[v] == Kind::border && border);
    };
    int n = 0;
    if (can_move(a) && can_move(b) && kind[a] == kind[b]) {
      glm::dvec3 x = optimal_position(q, pos[a], pos[b]);
      out[n++] = {Move::both, x, quadric_mean_error(q, x)};
    }
    if (can_move(a)) out[n++] = {Move::a_onto_b, pos[b], quadric_mean_error(q, pos[b])};
    if (can_move(b)) out[n++] = {Move::b_onto_a, pos[a], quadric_mean_error(q, pos[a])};
    std::stable_sort(out, out + n, [](const Candidate& x, const Candidate& y) { return x.cost < y.cost; });
    return n;
  }

  void push(uint32_t a, uint32_t b, int option) {
    Candidate c[3];
    int n = candidates(a, b, c);
    if (option >= n) return;
    heap.push_back({float(c[option].cost), a, b, version[a], version[b], uint8_t(option)});
    std::push_heap(heap.begin(), heap.end(), std::greater<>());
  }

  // The positions around v (not v), sorted, from its live triangles.
  void neighbours(uint32_t v, std::vector<uint32_t>& out) const {
    out.clear();
    for (uint32_t t : tris_of[v]) {
      if (!alive_tri[t]) continue;
      for (int i = 0; i < 3; ++i)
        if (p(t, i) != v) out.push_back(p(t, i));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  // Would moving the triangles of v (except those on the edge with `other`) to v at x flip or
  // degenerate one?
  bool folds(uint32_t v, uint32_t other, const glm::dvec3& x) const {
    for (uint32_t t : tris_of[v]) {
      if (!alive_tri[t] || has(t, other)) continue;
      glm::dvec3 q[3], r[3];
      for (int i = 0; i < 3; ++i) q[i] = r[i] = pos[p(t, i)];
      for (int i = 0; i < 3; ++i)
        if (p(t, i) == v) r[i] = x;
      glm::dvec3 n0 = glm::cross(q[1] - q[0], q[2] - q[0]);
      glm::dvec3 n1 = glm::cross(r[1] - r[0], r[2] - r[0]);
      double longest = std::max({glm::dot(r[1] - r[0], r[1] - r[0]), glm::dot(r[2] - r[1], r[2] - r[1]),
                                 glm::dot(r[0] - r[2], r[0] - r[2])});
      double len1 = glm::length(n1);
      if (!(len1 > 1e-6 * longest)) return true;      // (almost) degenerate
      if (glm::dot(n0, n1) <= 0.0) return true;        // turned by 90 degrees or more
      if (glm::dot(source_normal[t], n1) <= 0.0) return true;  // folded against its source
    }
    return false;
  }

  // Tries candidate `option` of (a, b); true when collapsed.
  bool collapse(uint32_t a, uint32_t b, const Candidate& c) {
    uint32_t r = c.move == Move::b_onto_a ? b : a;  // removed
    uint32_t k = r == a ? b : a;                    // kept
    // The triangles on the edge and their opposite positions.
    shared.clear();
    opposite.clear();
    for (uint32_t t : tris_of[r])
      if (alive_tri[t] && has(t, k)) {
        shared.push_back(t);
        for (int i = 0; i < 3; ++i)
          if (p(t, i) != r && p(t, i) != k) opposite.push_back(p(t, i));
      }
    if (shared.empty()) return false;  // no longer an edge
    std::sort(opposite.begin(), opposite.end());
    opposite.erase(std::unique(opposite.begin(), opposite.end()), opposite.end());
    // Link condition (Dey et al. 1999; Hoppe et al. 1993): the common neighbours of r and k
    // are exactly the opposite positions of the edge's triangles.
    neighbours(r, nbr_a);
    neighbours(k, nbr_b);
    size_t common = 0;
    for (size_t i = 0, j = 0; i < nbr_a.size() && j < nbr_b.size();) {
      if (nbr_a[i] < nbr_b[j]) ++i;
      else if (nbr_b[j] < nbr_a[i]) ++j;
      else ++common, ++i, ++j;
    }
    if (common != opposite.size()) return false;
    // Every wedge of r in use must meet a wedge of k in an edge triangle (a seam vertex moves
    // along its seam, each side onto its own side).
    wedge_map.clear();
    for (uint32_t t : tris_of[r]) {
      if (!alive_tri[t]) continue;
      for (int i = 0; i < 3; ++i) {
        uint32_t w = tri[t][i];
        if (wedge_pos[w] != r) continue;
        bool known = false;
        for (auto& m : wedge_map) known |= m.first == w;
        if (known) continue;
        uint32_t match = kNone;
        for (uint32_t s : shared)
          for (int j = 0; j < 3; ++j)
            if (tri[s][j] == w)
              for (int l = 0; l < 3; ++l)
                if (wedge_pos[tri[s][l]] == k) match = tri[s][l];
        if (match == kNone) return false;
        wedge_map.push_back({w, match});
      }
    }
    if (folds(r, k, c.position)) return false;
    if (c.move == Move::both && folds(k, r, c.position)) return false;

    // Apply.
    if (c.move == Move::both) {  // interpolate the matched wedges' attributes
      glm::dvec3 e = pos[r] - pos[k];
      double s = glm::dot(e, e) > 0 ? std::clamp(glm::dot(c.position - pos[k], e) / glm::dot(e, e), 0.0, 1.0) : 0.0;
      for (auto [wr, wk] : wedge_map) {
        if (!normal.empty()) {
          Vec3 n = glm::mix(normal[wk], normal[wr], float(s));
          float len = glm::length(n);
          normal[wk] = len > 0 ? n / len : normal[wk];
        }
        if (!uv.empty()) uv[wk] = glm::mix(uv[wk], uv[wr], float(s));
      }
    }
    for (uint32_t t : shared) alive_tri[t] = 0, --alive_count;
    for (uint32_t t : tris_of[r]) {
      if (!alive_tri[t]) continue;
      for (int i = 0; i < 3; ++i)
        for (auto [wr, wk] : wedge_map)
          if (tri[t][i] == wr) tri[t][i] = wk;
      tris_of[k].push_back(t);
    }
    std::vector<uint32_t>().swap(tris_of[r]);
    std::erase_if(tris_of[k], [&](uint32_t t) { return !alive_tri[t]; });
    // Border bookkeeping: r's border neighbours now border k.
    if (kind[r] == Kind::border) {
      for (uint32_t n : border_nbr[r]) {
        if (n == k) continue;
        if (kind[n] == Kind::border)
          for (uint32_t& m : border_nbr[n])
            if (m == r) m = k;
        if (kind[k] == Kind::border)
          for (uint32_t& m : border_nbr[k])
            if (m == r) m = n;
      }
    }
    quadric[k] += quadric[r];
    pos[k] = c.position;
    alive_pos[r] = 0;
    ++version[k];
    ++version[r];
    neighbours(k, nbr_b);
    for (uint32_t n : nbr_b) push(k, n, 0);
    return true;
  }
};

}  // namespace

Expected<SimplifiedMesh> simplify(const Mesh& mesh, const SimplifyOptions& options, const std::vector<int>* triangle_material) {
  if (Status st = check_input(mesh, options, triangle_material); !st) return make_error(st.error());
  SimplifiedMesh out;
  size_t n_in = mesh.indices.size() / 3;
  out.triangles_in = n_in;
  Aabb box;
  for (const Vec3& v : mesh.positions) box.extend(v);
  out.diagonal = glm::length(box.hi - box.lo);

  Simplifier S;
  // Weld bit-identical positions.
  {
    std::unordered_map<std::string, uint32_t> index;  // the 12 bytes of a position
    index.reserve(mesh.positions.size());
    S.wedge_pos.resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      Vec3 v = mesh.positions[i] + Vec3(0.0f);  // -0 -> +0
      auto [it, added] = index.emplace(std::string(reinterpret_cast<const char*>(&v), sizeof(Vec3)), uint32_t(S.pos.size()));
      if (added) S.pos.push_back(glm::dvec3(v));
      S.wedge_pos[i] = it->second;
    }
  }
  size_t np = S.pos.size();
  S.normal = mesh.normals;
  S.uv = mesh.uvs;
  std::vector<int> material;
  for (size_t t = 0; t < n_in; ++t) {
    std::array<uint32_t, 3> w = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    uint32_t a = S.wedge_pos[w[0]], b = S.wedge_pos[w[1]], c = S.wedge_pos[w[2]];
    if (a == b || b == c || c == a) {
      ++out.dropped_degenerate;
      continue;
    }
    S.tri.push_back(w);
    out.source_triangle.push_back(uint32_t(t));
    material.push_back(triangle_material ? (*triangle_material)[t] : mesh.material);
  }
  size_t nt = S.tri.size();
  S.alive_tri.assign(nt, 1);
  S.alive_count = nt;
  S.quadric.assign(np, Quadric{});
  S.kind.assign(np, Kind::interior);
  S.version.assign(np, 0);
  S.alive_pos.assign(np, 1);
  S.border_nbr.assign(np, {kNone, kNone});
  S.tris_of.assign(np, {});
  S.source_normal.resize(nt);
  for (uint32_t t = 0; t < nt; ++t) {
    glm::dvec3 q[3] = {S.pos[S.p(t, 0)], S.pos[S.p(t, 1)], S.pos[S.p(t, 2)]};
    glm::dvec3 n = glm::cross(q[1] - q[0], q[2] - q[0]);
    double len = glm::length(n);
    S.source_normal[t] = len > 0 ? n / len : glm::dvec3(0.0);
    Quadric fq = triangle_quadric(Vec3(q[0]), Vec3(q[1]), Vec3(q[2]));
    for (int i = 0; i < 3; ++i) {
      S.quadric[S.p(t, i)] += fq;
      S.tris_of[S.p(t, i)].push_back(t);
    }
  }
  // Edges: sorted (key, triangle, corner) so each position pair's triangles are adjacent.
  struct EdgeUse {
    uint64_t key;
    uint32_t t;
    uint8_t i;  // the edge from corner i to corner i + 1
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * nt);
  for (uint32_t t = 0; t < nt; ++t)
    for (uint8_t i = 0; i < 3; ++i) uses.push_back({edge_key(S.p(t, i), S.p(t, (i + 1) % 3)), t, i});
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key || (x.key == y.key && x.t < y.t); });
  std::vector<uint32_t> border_count(np, 0);
  std::vector<uint8_t> nonmanifold(np, 0);
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  for (size_t s = 0; s < uses.size();) {
    size_t e = s;
    while (e < uses.size() && uses[e].key == uses[s].key) ++e;
    uint32_t a = uint32_t(uses[s].key >> 32), b = uint32_t(uses[s].key);
    edges.push_back({a, b});
    bool border = false;
    if (e - s >= 3) {
      ++out.nonmanifold_edges;
      nonmanifold[a] = nonmanifold[b] = 1;
    } else if (e - s == 1) {
      border = true;
    } else {
      const EdgeUse &u = uses[s], &v = uses[s + 1];
      uint32_t u0 = S.tri[u.t][u.i], u1 = S.tri[u.t][(u.i + 1) % 3];
      uint32_t v0 = S.tri[v.t][v.i], v1 = S.tri[v.t][(v.i + 1) % 3];
      // Consistently wound neighbours traverse the edge in opposite directions: u0 ~ v1.
      bool opposite = S.wedge_pos[u0] == S.wedge_pos[v1];
      border = !opposite || u0 != v1 || u1 != v0 || material[u.t] != material[v.t];
    }
    if (border) {
      for (size_t j = s; j < e; ++j) {
        const EdgeUse& u = uses[j];
        Quadric bq = boundary_quadric(Vec3(S.pos[a]), Vec3(S.pos[b]), Vec3(S.source_normal[u.t]), options.boundary_weight);
        S.quadric[a] += bq;
        S.quadric[b] += bq;
      }
      for (auto [v, w] : {std::pair{a, b}, std::pair{b, a}}) {
        if (border_count[v] < 2) S.border_nbr[v][border_count[v]] = w;
        ++border_count[v];
      }
    }
    s = e;
  }
  for (uint32_t v = 0; v < np; ++v) {
    if (nonmanifold[v] || (border_count[v] != 0 && border_count[v] != 2)) S.kind[v] = Kind::locked;
    else if (border_count[v] == 2) S.kind[v] = Kind::border;
    out.locked_positions += S.kind[v] == Kind::locked;
  }
  for (auto [a, b] : edges) S.push(a, b, 0);

  // The stops.
  size_t target = 0;
  if (options.ratio) target = std::max<size_t>(1, size_t(std::llround(*options.ratio * double(n_in))));
  if (options.target_triangles) target = std::max(target, *options.target_triangles);
  double max_cost = options.max_error ? std::pow(*options.max_error * out.diagonal, 2) : INFINITY;
  double worst = 0;
  while (!S.heap.empty() && S.alive_count > target) {
    std::pop_heap(S.heap.begin(), S.heap.end(), std::greater<>());
    HeapEntry h = S.heap.back();
    S.heap.pop_back();
    if (!S.alive_pos[h.a] || !S.alive_pos[h.b] || S.version[h.a] != h.version_a || S.version[h.b] != h.version_b) continue;
    Candidate c[3];
    int n = S.candidates(h.a, h.b, c);
    if (h.option >= n) continue;
    if (c[h.option].cost > max_cost) break;  // the heap holds nothing cheaper
    if (S.collapse(h.a, h.b, c[h.option])) {
      ++out.collapses;
      worst = std::max(worst, c[h.option].cost);
    } else {
      S.push(h.a, h.b, h.option + 1);  // the next candidate of this edge, at its own cost
    }
  }
  out.error = out.diagonal > 0 ? std::sqrt(worst) / out.diagonal : 0.0;

  // The output: live triangles in input order, used wedges renumbered in order of use.
  out.mesh.name = mesh.name;
  out.mesh.material = mesh.material;
  out.mesh.model = mesh.model;
  std::vector<uint32_t> remap(mesh.positions.size(), kNone);
  std::vector<uint32_t> source;
  for (uint32_t t = 0; t < nt; ++t) {
    if (!S.alive_tri[t]) continue;
    for (uint32_t w : S.tri[t]) {
      if (remap[w] == kNone) {
        remap[w] = uint32_t(out.mesh.positions.size());
        out.mesh.positions.push_back(Vec3(S.pos[S.wedge_pos[w]]));
        if (!S.normal.empty()) out.mesh.normals.push_back(S.normal[w]);
        if (!S.uv.empty()) out.mesh.uvs.push_back(S.uv[w]);
      }
      out.mesh.indices.push_back(remap[w]);
    }
    source.push_back(out.source_triangle[t]);
    out.triangle_material.push_back(material[t]);
  }
  out.source_triangle = std::move(source);
  return out;
}

Mesh merge_meshes(const Scene& scene, std::vector<int>& triangle_material) {
  Mesh merged;
  merged.name = scene.name;
  triangle_material.clear();
  for (const Mesh& m : scene.meshes) {
    uint32_t base = uint32_t(merged.positions.size());
    glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m.model)));
    for (size_t i = 0; i < m.positions.size(); ++i) {
      merged.positions.push_back(world_position(m.model, m.positions[i]));
      Vec3 n = m.normals.empty() ? Vec3(0.0f) : normal_matrix * m.normals[i];
      float len = glm::length(n);
      merged.normals.push_back(len > 0 ? n / len : Vec3(0, 0, 1));
      merged.uvs.push_back(m.uvs.empty() ? Vec2(0.0f) : m.uvs[i]);
    }
    for (uint32_t i : m.indices) merged.indices.push_back(base + i);
    triangle_material.insert(triangle_material.end(), m.indices.size() / 3, m.material);
  }
  if (!scene.meshes.empty()) merged.material = scene.meshes[0].material;
  return merged;
}

std::vector<Mesh> split_by_material(const SimplifiedMesh& s, std::vector<std::vector<uint32_t>>* source_triangle) {
  std::vector<int> order;
  for (int m : s.triangle_material)
    if (std::find(order.begin(), order.end(), m) == order.end()) order.push_back(m);
  std::vector<Mesh> meshes;
  if (source_triangle) source_triangle->clear();
  for (int m : order) {
    Mesh out;
    out.name = s.mesh.name + (order.size() > 1 ? "." + std::to_string(m) : "");
    out.material = m;
    out.model = s.mesh.model;
    std::vector<uint32_t> remap(s.mesh.positions.size(), kNone), sources;
    for (size_t t = 0; t < s.triangle_material.size(); ++t) {
      if (s.triangle_material[t] != m) continue;
      for (int i = 0; i < 3; ++i) {
        uint32_t w = s.mesh.indices[3 * t + i];
        if (remap[w] == kNone) {
          remap[w] = uint32_t(out.positions.size());
          out.positions.push_back(s.mesh.positions[w]);
          if (!s.mesh.normals.empty()) out.normals.push_back(s.mesh.normals[w]);
          if (!s.mesh.uvs.empty()) out.uvs.push_back(s.mesh.uvs[w]);
        }
        out.indices.push_back(remap[w]);
      }
      sources.push_back(s.source_triangle[t]);
    }
    meshes.push_back(std::move(out));
    if (source_triangle) source_triangle->push_back(std::move(sources));
  }
  return meshes;
}

}  // namespace rlab::simp
