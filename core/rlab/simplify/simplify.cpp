// The collapse loop of quadric-error simplification (Garland & Heckbert 1997): see simplify.h.
#include <rlab/simplify/simplify.h>

#include <rlab/base/simd_dispatch.h>
#include <rlab/simplify/quadric.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <span>


namespace rlab::simp {

namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;
enum class Kind : uint8_t { interior, border, locked };
enum class Move : uint8_t { both, a_onto_b, b_onto_a };

struct Candidate {
  Move move;
  glm::dvec3 position;
  double cost;   // the heap's order: error + the normal penalty
  double error;  // mean squared distance to the quadric's planes
};

// 16 bytes. Versions only grow, so version(a) + version(b) equals the sum stored at push time
// exactly when neither endpoint changed since.
struct HeapEntry {
  float cost;
  uint32_t a, b;
  uint32_t stamp_option;  // (version(a) + version(b)) << 2 | the candidate's index, cheapest first
  uint32_t stamp() const { return stamp_option >> 2; }
  int option() const { return int(stamp_option & 3); }
  bool operator>(const HeapEntry& o) const { return cost > o.cost; }
};

// A 4-ary min-heap on cost (children of i at 4 i + 1 .. 4 i + 4): half the depth of a binary
// heap, and a node's children share one or two cache lines, which is what a pop waits on.
struct MinHeap {
  std::vector<HeapEntry> v;
  bool empty() const { return v.empty(); }
  const HeapEntry& top() const { return v.front(); }
  void sift_down(size_t i) {
    HeapEntry e = v[i];
    size_t n = v.size();
    for (;;) {
      size_t first = 4 * i + 1;
      if (first >= n) break;
      size_t best = first;
      for (size_t c = first + 1; c < std::min(first + 4, n); ++c)
        if (v[c].cost < v[best].cost) best = c;
      if (!(v[best].cost < e.cost)) break;
      v[i] = v[best];
      i = best;
    }
    v[i] = e;
  }
  void push(const HeapEntry& e) {
    size_t i = v.size();
    v.push_back(e);
    while (i > 0) {
      size_t parent = (i - 1) / 4;
      if (!(e.cost < v[parent].cost)) break;
      v[i] = v[parent];
      i = parent;
    }
    v[i] = e;
  }
  // The smallest cost below the top (the top's children): what a replaced top competes with.
  float second_cost() const {
    float c = INFINITY;
    for (size_t i = 1; i < std::min<size_t>(5, v.size()); ++i) c = std::min(c, v[i].cost);
    return c;
  }
  // pop() then push(e) in one sift.
  void replace_top(const HeapEntry& e) {
    v.front() = e;
    sift_down(0);
  }
  HeapEntry pop() {
    HeapEntry top = v.front();
    v.front() = v.back();
    v.pop_back();
    if (!v.empty()) sift_down(0);
    return top;
  }
  void build() {
    for (size_t i = v.size() / 4 + 1; i-- > 0;)
      if (i < v.size()) sift_down(i);
  }
};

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
  // Positions (welded vertices), what a candidate's evaluation reads kept together (one
  // position's fields share 2 or 3 cache lines instead of 7 separate arrays).
  struct Vertex {
    Quadric quadric;
    uint32_t adj_begin = 0, adj_count = 0;  // its triangles: adj[adj_begin, + adj_count), dead ones included until walked
    std::array<uint32_t, 2> border_nbr{kNone, kNone};  // border vertices: the two border neighbours
    Kind kind = Kind::interior;
    Vec3 normal{0.0f};  // the normal of the position's first wedge (the normal penalty's)
  };
  double normal_weight = 0;
  bool prefetch = false;  // whether collapse prefetches (set for meshes of kPrefetchPositions or more)
  static constexpr size_t kPrefetchPositions = 8192;
  std::vector<Vertex> vx;
  // Apart, as a flip check reads them for every corner around a collapse: 24 bytes a
  // position, neighbours (Morton order) mostly in one cache line.
  std::vector<glm::dvec3> pos;
  // Apart, as they are read for every heap entry popped: 4 bytes a position.
  std::vector<uint32_t> version;
  std::vector<uint32_t> merged_into;  // union-find: a removed position's survivor, else itself
  // Wedges (the input vertices).
  std::vector<Vec3> normal;
  std::vector<Vec2> uv;
  // Corners: corner 3 t + i is triangle t's i-th; its wedge and position (cor[3 t].p = kNone:
  // triangle t is gone).
  struct Corner {
    uint32_t p;  // position
    uint32_t w;  // wedge
  };
  std::vector<Corner> cor;  // a triangle's three corners share one cache line (mostly)
  // The triangles at each position, contiguous: built once by a counting sort; a collapse
  // writes the kept position's merged list at the end (or extends it in place when it is
  // already last), so no walk follows pointers. Grows by about a valence per collapse.
  std::vector<uint32_t> adj;
  std::vector<Vec3> source_normal;  // unit normal of the input triangle (its sign is all that is read)
  size_t alive_count = 0;
  MinHeap heap;
  // Scratch.
  // A scratch list of triangles: a buffer that only grows and a count (resizing a vector to
  // each collapse's size zero-filled it every time before it was written).
  struct List {
    std::vector<uint32_t> buf;
    size_t n = 0;
    const uint32_t* begin() const { return buf.data(); }
    const uint32_t* end() const { return buf.data() + n; }
    size_t size() const { return n; }
    bool empty() const { return n == 0; }
    uint32_t* room(size_t m) {  // at least m slots
      if (buf.size() < m) buf.resize(std::max(m, 2 * buf.size()));
      return buf.data();
    }
  };
  List shared, tris_r, tris_k;
  List only_r, only_k;  // tris_r, tris_k without the edge's triangles
  std::vector<uint32_t> mark;  // per position, the link condition's (see collapse)
  uint32_t tick = 0;
  std::vector<std::pair<uint32_t, uint32_t>> wedge_map;  // (removed wedge, kept wedge)
  std::vector<std::pair<uint32_t, uint32_t>> shared_wedges;  // per edge triangle: (r's wedge, k's)

  // Empty again, capacity kept (see Workspace).
  void reset() {
    for (auto* v : {&version, &merged_into, &adj, &mark}) v->clear();
    for (List* l : {&shared, &tris_r, &tris_k, &only_r, &only_k}) l->n = 0;
    vx.clear(), pos.clear(), normal.clear(), uv.clear(), cor.clear(), source_normal.clear(), wedge_map.clear(), shared_wedges.clear();
    heap.v.clear();
    alive_count = 0, tick = 0;
  }

  uint32_t find(uint32_t v) {
    while (merged_into[v] != v) v = merged_into[v] = merged_into[merged_into[v]];  // path halving
    return v;
  }
  bool alive(uint32_t t) const { return cor[3 * t].p != kNone; }
  // (| rather than ||, and indices computed rather than chosen by branches: which corner holds
  // a position is as good as random, a missed branch each on the collapses' and the setup's
  // walks.)
  bool has(uint32_t t, uint32_t q) const { return (cor[3 * t].p == q) | (cor[3 * t + 1].p == q) | (cor[3 * t + 2].p == q); }
  // The corner of triangle t at position q (t has q).
  uint32_t corner_of(uint32_t t, uint32_t q) const { return 3 * t + (cor[3 * t + 1].p == q) + 2 * (cor[3 * t + 2].p == q); }
  bool is_border_edge(uint32_t a, uint32_t b) const {
    if (vx[a].kind == Kind::border) return vx[a].border_nbr[0] == b || vx[a].border_nbr[1] == b;
    if (vx[b].kind == Kind::border) return vx[b].border_nbr[0] == a || vx[b].border_nbr[1] == a;
    return false;  // both locked or interior: never collapsed along a border anyway
  }
  // The normal penalty: normal_weight |n_a - n_b|^2 |a - b|^2, a squared length like the
  // error, large where a collapse would stretch one normal over a crease.
  double normal_penalty(uint32_t a, uint32_t b) const {
    glm::dvec3 e = pos[a] - pos[b];
    Vec3 dn = vx[a].normal - vx[b].normal;
    return normal_weight * double(glm::dot(dn, dn)) * glm::dot(e, e);
  }
  // Whether v may move along an edge (border: the edge is on the border).
  bool can_move(uint32_t v, bool border) const { return vx[v].kind == Kind::interior || (vx[v].kind == Kind::border && border); }
  // Whether both ends of (a, b) may move: the candidate at the quadric's minimiser exists.
  bool both_move(uint32_t a, uint32_t b, bool border) const {
    return can_move(a, border) && can_move(b, border) && vx[a].kind == vx[b].kind;
  }
  // The candidates of edge (a, b), cheapest first (empty: neither end may move). first_only:
  // the cheapest alone (what the passes rank by): when both ends may move that is the
  // quadric's minimiser, whose error is below either end's (optimal_position's fallback is
  // the best of the ends and the midpoint), so the ends are not evaluated.
  int candidates(uint32_t a, uint32_t b, Candidate out[3], bool first_only = false) const {
    Quadric q = vx[a].quadric;
    q += vx[b].quadric;
    bool border = is_border_edge(a, b);
    double penalty = normal_penalty(a, b);
    int n = 0;
    if (both_move(a, b, border)) {
      glm::dvec3 x = optimal_position(q, pos[a], pos[b]);
      double err = quadric_mean_error(q, x);
      out[n++] = {Move::both, x, err + penalty, err};
      if (first_only) return 1;
    }
    if (can_move(a, border)) {
      double err = quadric_mean_error(q, pos[b]);
      out[n++] = {Move::a_onto_b, pos[b], err + penalty, err};
    }
    if (can_move(b, border)) {
      double err = quadric_mean_error(q, pos[a]);
      out[n++] = {Move::b_onto_a, pos[a], err + penalty, err};
    }
    for (int i = 1; i < n; ++i)  // insertion sort of at most 3, stable
      for (int j = i; j > 0 && out[j].cost < out[j - 1].cost; --j) std::swap(out[j], out[j - 1]);
    return n;
  }

  // The live triangles at v, into out, dropping dead ones from v's list on the way (without a
  // branch: a dead triangle is written and not counted).
  void triangles_at(uint32_t v, List& out) {
    uint32_t* o = out.room(vx[v].adj_count);  // at most that many
    uint32_t* list = adj.data() + vx[v].adj_begin;
    uint32_t n = vx[v].adj_count, m = 0;
    for (uint32_t i = 0; i < n; ++i) {
      uint32_t t = list[i];
      list[m] = t, o[m] = t;
      m += alive(t);
    }
    vx[v].adj_count = m;
    out.n = m;
  }

  // Would moving the triangles `tris` of v (none on the collapsing edge) to v at x flip or
  // degenerate one?
  bool folds(const List& tris, uint32_t v, const glm::dvec3& x) const {
    for (uint32_t t : tris) {
      // v's corner moved to x, by a select per corner: an index computed into r (as before)
      // kept q and r in memory, copied through the stack in pieces the loads then waited on
      // (a stalled store forwarding: a tenth of suzanne's time on one line).
      glm::dvec3 q[3], r[3];
      for (int i = 0; i < 3; ++i) {
        q[i] = pos[cor[3 * t + i].p];
        bool moved = cor[3 * t + i].p == v;
        r[i] = glm::dvec3(moved ? x.x : q[i].x, moved ? x.y : q[i].y, moved ? x.z : q[i].z);
      }
      glm::dvec3 n0 = glm::cross(q[1] - q[0], q[2] - q[0]);
      glm::dvec3 n1 = glm::cross(r[1] - r[0], r[2] - r[0]);
      double longest = std::max({glm::dot(r[1] - r[0], r[1] - r[0]), glm::dot(r[2] - r[1], r[2] - r[1]),
                                 glm::dot(r[0] - r[2], r[0] - r[2])});
      if (!(glm::dot(n1, n1) > 1e-12 * longest * longest)  // (almost) degenerate: |n1| <= 1e-6 longest
          || glm::dot(n0, n1) <= 0.0                 // turned by 90 degrees or more
          || glm::dot(glm::dvec3(source_normal[t]), n1) <= 0.0)  // folded against its source
        return true;
    }
    return false;
  }

  // Tries candidate c of (a, b); true when collapsed.
  bool collapse(uint32_t a, uint32_t b, const Candidate& c) {
    uint32_t r = c.move == Move::b_onto_a ? b : a;  // removed
    uint32_t k = r == a ? b : a;                    // kept
    // The live triangles at both ends, gathered once (the lists are walked once each), and
    // the triangles on the edge. Link condition (Dey et al. 1999; Hoppe et al. 1993): the
    // common neighbours of r and k are exactly the opposite positions of the edge's triangles
    // (those are common neighbours by definition, so: no other). With a mark per position (no
    // neighbour lists, no sort): mark == tick, a neighbour of r; tick + 1, an opposite one.
    if (tick >= 0xFFFFFFF0u) std::fill(mark.begin(), mark.end(), 0u), tick = 0;
    tick += 2;
    // Prefetches (results unchanged): on the bunny the collapses, in cost order all over the
    // mesh, waited on memory, mostly for the triangles (their corners, their source normals
    // read by the fold check) and the neighbours' positions. Each is asked for a step before
    // it is read: k's list while r's is walked, r's triangles' normals and corners' places
    // while the link condition runs. Only for meshes beyond the caches (`prefetch`): on
    // suzanne, whose working set stays in them, they were 2 % of the time for nothing.
    if (prefetch) __builtin_prefetch(adj.data() + vx[k].adj_begin);
    triangles_at(r, tris_r);
    // (shared and only_r written through pointers, counted without a branch.)
    uint32_t* to_shared = shared.room(tris_r.size());
    uint32_t* to_only = only_r.room(tris_r.size());
    uint32_t n_shared = 0, n_only = 0;
    for (uint32_t t : tris_r) {
      const Corner* q = &cor[3 * t];
      if (prefetch) {
        __builtin_prefetch(&source_normal[t]);
        for (int i = 0; i < 3; ++i) __builtin_prefetch(&pos[q[i].p]);
      }
      for (int i = 0; i < 3; ++i) mark[q[i].p] = tick;
      bool on_edge = has(t, k);
      to_shared[n_shared] = t, n_shared += on_edge;
      to_only[n_only] = t, n_only += !on_edge;
    }
    shared.n = n_shared, only_r.n = n_only;
    if (shared.empty()) return false;  // no longer an edge
    for (uint32_t t : shared)
      for (int i = 0; i < 3; ++i) mark[cor[3 * t + i].p] = tick + 1;  // r and k too: skipped below
    triangles_at(k, tris_k);
    to_only = only_k.room(tris_k.size());
    n_only = 0;
    for (uint32_t t : tris_k) {
      if (prefetch && c.move == Move::both) __builtin_prefetch(&source_normal[t]);
      for (int i = 0; i < 3; ++i)
        if (mark[cor[3 * t + i].p] == tick) return false;  // a common neighbour off the edge
      to_only[n_only] = t, n_only += !has(t, r);
    }
    only_k.n = n_only;
    // Every wedge of r in use must meet a wedge of k in an edge triangle (a seam vertex moves
    // along its seam, each side onto its own side).
    // (A wedge belongs to one position: a corner with r's wedge w is r's corner.) The edge
    // triangles' (r's wedge, k's wedge), read once.
    shared_wedges.clear();
    for (uint32_t s : shared) {
      shared_wedges.push_back({cor[corner_of(s, r)].w, cor[corner_of(s, k)].w});
    }
    wedge_map.clear();
    uint32_t last = kNone;  // the wedge just mapped (mostly r has one wedge, or runs of one)
    for (uint32_t t : tris_r) {
      uint32_t w = cor[corner_of(t, r)].w;
      if (w == last) continue;
      last = w;
      bool known = false;
      for (auto& m : wedge_map) known |= m.first == w;
      if (known) continue;
      uint32_t match = kNone;  // k's wedge in the last edge triangle where r has w
      for (auto [sr, sk] : shared_wedges)
        if (sr == w) match = sk;
      if (match == kNone) return false;
      wedge_map.push_back({w, match});
    }
    if (folds(only_r, r, c.position)) return false;
    if (c.move == Move::both && folds(only_k, k, c.position)) return false;

    // Apply. s: where the new place falls along k -> r (for Move::both).
    double s = 0;
    if (c.move == Move::both) {  // interpolate the matched wedges' attributes
      glm::dvec3 e = pos[r] - pos[k];
      s = glm::dot(e, e) > 0 ? std::clamp(glm::dot(c.position - pos[k], e) / glm::dot(e, e), 0.0, 1.0) : 0.0;
      for (auto [wr, wk] : wedge_map) {
        if (!normal.empty()) {
          Vec3 n = glm::mix(normal[wk], normal[wr], float(s));
          float len = glm::length(n);
          normal[wk] = len > 0 ? n / len : normal[wk];
        }
        if (!uv.empty()) uv[wk] = glm::mix(uv[wk], uv[wr], float(s));
      }
    }
    for (uint32_t t : shared) cor[3 * t].p = kNone, --alive_count;
    // r's corners move to k (new wedge and position); k's list becomes its live triangles
    // then r's, at the end of adj (k's list extended in place when it is already last).
    // (Sized once and written through a pointer: no growth check per triangle.)
    Vertex& K = vx[k];
    size_t begin = K.adj_begin + K.adj_count == adj.size() ? K.adj_begin : adj.size();
    adj.resize(std::max(adj.size(), begin + only_k.size() + only_r.size()));
    uint32_t* list = adj.data() + begin;
    uint32_t m = 0;
    for (uint32_t t : only_k) list[m++] = t;
    for (uint32_t t : only_r) {
      Corner& cr = cor[corner_of(t, r)];
      for (auto [wr, wk] : wedge_map)
        if (cr.w == wr) cr.w = wk;
      cr.p = k;
      list[m++] = t;
    }
    adj.resize(begin + m);
    K.adj_begin = uint32_t(begin), K.adj_count = m;
    vx[r].adj_count = 0;
    // Border bookkeeping: r's border neighbours now border k.
    if (vx[r].kind == Kind::border) {
      for (uint32_t n : vx[r].border_nbr) {
        if (n == k) continue;
        if (vx[n].kind == Kind::border)
          for (uint32_t& m : vx[n].border_nbr)
            if (m == r) m = k;
        if (vx[k].kind == Kind::border)
          for (uint32_t& m : vx[k].border_nbr)
            if (m == r) m = n;
      }
    }
    if (c.move == Move::both) {
      Vec3 nn = glm::mix(vx[k].normal, vx[r].normal, float(s));
      if (glm::dot(nn, nn) > 0) vx[k].normal = glm::normalize(nn);  // (|nn| > 0, without its square root)
    }
    vx[k].quadric += vx[r].quadric;
    pos[k] = c.position;
    ++version[k];
    merged_into[r] = k;  // the heap's entries naming r now mean k (found when popped)
    return true;
  }
};

// The classic order (G&H sec. 5): one global min-heap of every edge's cheapest candidate, lazy
// invalidation. Returns the largest error of the collapses done.
double collapse_by_heap(Simplifier& S, size_t target, double max_cost, size_t& collapses) {
  double worst = 0;
  for (HeapEntry& h : S.heap.v) {
    Candidate c[3];
    int n = S.candidates(h.a, h.b, c);
    h.cost = n ? float(c[0].cost) : INFINITY;
  }
  std::erase_if(S.heap.v, [](const HeapEntry& h) { return h.cost == INFINITY; });  // neither end may move
  S.heap.build();
  while (!S.heap.empty() && S.alive_count > target) {
    const HeapEntry h = S.heap.top();  // stays on top until decided (collapse() leaves the heap alone)
    // Lazy invalidation: an entry whose endpoints changed since it was pushed (a version moved
    // on, or an endpoint was merged away) is evaluated again and put back; only an up-to-date
    // entry collapses. Edges survive collapses (r's edges become k's), so the entries of r's
    // edges stand for the new edges of k.
    uint32_t a = S.find(h.a), b = S.find(h.b);
    if (a == b) {
      S.heap.pop();
      continue;
    }
    Candidate c[3];
    int n = S.candidates(a, b, c);
    int option = h.option();
    const uint32_t stamp = S.version[a] + S.version[b];
    if (a != h.a || b != h.b || stamp != h.stamp()) {
      // Stale: collapse now only if its fresh cost still comes first, else put it back.
      if (n == 0) {
        S.heap.pop();
        continue;
      }
      option = 0;
      if (float(c[0].cost) > S.heap.second_cost()) {
        S.heap.replace_top({float(c[0].cost), a, b, stamp << 2});
        continue;
      }
    }
    if (option >= n) {
      S.heap.pop();
      continue;
    }
    if (c[option].error > max_cost) break;  // (nearly: the order includes the normal penalty)
    if (S.collapse(a, b, c[option])) {
      S.heap.pop();
      ++collapses;
      worst = std::max(worst, c[option].error);
    } else if (option + 1 < n) {  // the next candidate of this edge, at its own cost
      S.heap.replace_top({float(c[option + 1].cost), a, b, stamp << 2 | uint32_t(option + 1)});
    } else {
      S.heap.pop();
    }
  }
  return worst;
}

// The same greedy order by passes (the scheme of meshoptimizer's meshopt_simplify, Kapoulkine,
// meshoptimizer/src/simplifier.cpp): each pass evaluates every live edge once, sorts the
// candidates by cost and collapses them cheapest first, skipping any edge with an end already
// touched in this pass. A candidate whose ends are untouched is exactly up to date (its cost
// reads only its two positions: quadrics, places, kinds, border neighbours, normals), so no
// collapse is ever made on a stale cost, as with the heap; what differs is only that the new
// edges a collapse makes wait for the next pass. To stay close to the heap's order a pass
// ends at 1.5 times the cost of the candidate that would reach the target were every
// collapse possible (once a sixth of the triangles to remove are gone: a pass always makes
// progress). A corner's edge cost is kept across passes while neither end is touched (exact),
// so a pass after the first evaluates only the edges around the last pass's collapses. Flat
// arrays, sequential sweeps and one radix sort per pass instead of a heap sifted on every
// stale entry: 1.2-1.8x less CPU time than the heap on the course meshes, with the same setup
// (docs/simplify.md).
// The setup's edge search: per position x, the edge (a, x) from a < x being walked.
struct EdgeSlot {
  uint32_t stamp = kNone;  // the a it belongs to
  uint32_t count = 0;      // triangles on (a, x)
  uint32_t corner = 0;     // where (a, x) starts in its first triangle
  uint32_t other = kNone;  // its second triangle
};

struct PassEntry {
  float cost;
  uint32_t a, b;
};

// Working arrays kept per thread between calls, cleared but not freed: on a virtual machine a
// fresh page costs ~10 us (16 MB zeroed: 40 ms of CPU time), which was a third of the bunny's
// time when every call allocated its ~16 MB anew. Meshes above 4M triangles give theirs back.
struct Workspace {
  Simplifier S;
  std::vector<uint32_t> wedge_pos, tri_source, start, fill, border_count, remap, live;
  std::vector<uint32_t> edge_count, edge_other, found;
  std::vector<EdgeSlot> edge_slot;
  std::vector<uint32_t> touched, hist, live_tris, to_evaluate;
  std::vector<uint64_t> keys, keys_tmp;  // the Morton sort's, then each pass's sort_by_cost's
  std::vector<std::pair<uint32_t, uint32_t>> tri_order, tri_sorted;
  std::vector<uint8_t> nonmanifold, locked;
  std::vector<Kind> kinds;  // per position, Simplifier::Vertex::kind (fixed by the setup) in one byte
  std::vector<int> material;
  std::vector<PassEntry> entries, sorted;
  std::vector<float> corner_cost;
  std::vector<Vec3> normals;
};

// Sort entries[0, n) by cost: an LSD radix sort on the float's bits (non-negative floats order
// as their bits do), bits 9 to 30: the exponent and the top 14 bits of the mantissa (costs
// within a relative 6e-5 of each other keep the order of the sweep). The keys are sorted as
// their offsets from the smallest (the same order), in as many digits of equal width as the
// offsets' bits need, the count of digits chosen by a cost model: a digit is a read and scatter
// of every entry (~4 cycles each, chained where neighbours share a bucket) plus a table to
// clear and sum (~2 cycles a bucket); large meshes keep two digits of at most 11, small ones
// mostly use narrower or fewer digits than the fixed three of 8 before. What moves through the
// digits is (offset, index) in 8 bytes, the entries (12 bytes) once at the end, so the walk
// reads them in sequence (moving the entries through every digit was 2 % more of suzanne's
// time); each digit's histogram is counted in one read of the entries. entries and sorted, and
// pairs and pairs_tmp (scratch), may swap.
void sort_by_cost(std::vector<PassEntry>& entries, std::vector<PassEntry>& sorted, size_t n, std::vector<uint32_t>& hist,
                  std::vector<uint64_t>& pairs, std::vector<uint64_t>& pairs_tmp) {
  auto key = [](const PassEntry& e) {
    uint32_t bits;
    std::memcpy(&bits, &e.cost, 4);
    return bits >> 9;  // 22 bits (the sign bit is 0)
  };
  uint32_t lo = 0xFFFFFFFFu, hi = 0;
  for (size_t i = 0; i < n; ++i) lo = std::min(lo, key(entries[i])), hi = std::max(hi, key(entries[i]));
  const int bits = std::max(1, int(std::bit_width(hi - lo)));  // 1 .. 22
  int digits = 1;
  double best = INFINITY;
  for (int d = 1; d <= 3; ++d) {
    int w = (bits + d - 1) / d;
    if (w > 11) continue;  // tables of at most 2048
    double cost = d * (4.0 * double(n) + 2.0 * double(1u << w));
    if (cost < best) best = cost, digits = d;
  }
  const int width = (bits + digits - 1) / digits;
  const uint32_t buckets = 1u << width, mask = buckets - 1;
  hist.assign(size_t(digits) * buckets, 0u);
  pairs.resize(n), pairs_tmp.resize(n);
  for (size_t i = 0; i < n; ++i) {
    uint32_t k = key(entries[i]) - lo;
    pairs[i] = uint64_t(k) << 32 | i;
    for (int d = 0; d < digits; ++d) ++hist[size_t(d) * buckets + ((k >> (d * width)) & mask)];
  }
  for (int d = 0; d < digits; ++d) {
    uint32_t* h = hist.data() + size_t(d) * buckets;
    for (uint32_t b = 0, sum = 0; b < buckets; ++b) std::swap(h[b], sum), sum += h[b];
    for (size_t i = 0; i < n; ++i) pairs_tmp[h[(pairs[i] >> (32 + d * width)) & mask]++] = pairs[i];
    std::swap(pairs, pairs_tmp);
  }
  for (size_t i = 0; i < n; ++i) sorted[i] = entries[uint32_t(pairs[i])];
  std::swap(entries, sorted);
}

// The sweep's edges whose ends both move, evaluated EdgeLanes::kLanes at a time by
// edge_lanes_solve (quadric.h): the minimiser's cost as Simplifier::candidates computes it,
// to the bit. A lane whose solve is refused (optimal_position's fallback: about 1 in 300 on
// suzanne, most of them on fandisk's flat faces) is evaluated alone.
struct EdgeBatch {
  int n = 0;
  uint32_t corner[EdgeLanes::kLanes], a[EdgeLanes::kLanes], b[EdgeLanes::kLanes];
  double penalty[EdgeLanes::kLanes];
  EdgeLanes lanes;
  void add(const Simplifier& S, uint32_t c, uint32_t va, uint32_t vb) {
    Quadric q = S.vx[va].quadric;
    q += S.vx[vb].quadric;
    lanes.set(n, q, S.pos[va], S.pos[vb]);
    corner[n] = c, a[n] = va, b[n] = vb, penalty[n] = S.normal_penalty(va, vb);
    ++n;
  }
  void evaluate(const Simplifier& S, float* corner_cost) {
    if (n == 0) return;
    for (int l = n; l < EdgeLanes::kLanes; ++l) lanes.set(l, Quadric{}, S.pos[a[0]], S.pos[b[0]]);  // unused lanes
    bool solved[EdgeLanes::kLanes];
    double error[EdgeLanes::kLanes];
    edge_lanes_solve(lanes, solved, error);
    for (int l = 0; l < n; ++l) {
      Candidate c[3];
      corner_cost[corner[l]] = solved[l] ? float(error[l] + penalty[l])
                               : S.candidates(a[l], b[l], c, true) ? float(c[0].cost) : -1.0f;
    }
    n = 0;
  }
};

double collapse_by_passes(Workspace& W, size_t target, double max_cost, size_t& collapses) {
  using Entry = PassEntry;
  Simplifier& S = W.S;
  auto& entries = W.entries;
  auto& sorted = W.sorted;
  auto& touched = W.touched;
  auto& locked = W.locked;
  auto& hist = W.hist;
  locked.assign(S.vx.size(), 0);
  auto& kinds = W.kinds;
  kinds.resize(S.vx.size());
  for (size_t v = 0; v < S.vx.size(); ++v) kinds[v] = S.vx[v].kind;
  touched.clear();
  size_t nt = S.cor.size() / 3;
  // Each corner's edge's cost (to the next corner) as last evaluated, -1: no candidate. It
  // stays exact while neither end is touched: only the ends touched in the last pass are
  // evaluated again.
  auto& corner_cost = W.corner_cost;
  corner_cost.resize(3 * nt);
  bool first_pass = true;
  auto& live_tris = W.live_tris;  // the triangles alive at the last sweep, in order
  auto& to_evaluate = W.to_evaluate;
  live_tris.resize(nt), to_evaluate.resize(3 * nt);
  size_t live_count = 0;
  entries.resize(3 * nt);  // room for every corner
  sorted.resize(3 * nt);
  double worst = 0;
  while (S.alive_count > target) {
    // Every live edge once: an interior edge from its triangle where it runs from the lower
    // position to the higher (its other triangle runs it the other way); a border edge from
    // each of its triangles (a duplicate is skipped below once either end is touched).
    // In three walks, none with a branch on the data (which triangles died and which corners
    // touch a touched end are as good as random; a missed branch a corner was most of the
    // sweep): the live triangles (in triangle order, the list shrinking with them), the
    // corners to evaluate again, then the entries in triangle and corner order.
    size_t n_live = 0;
    if (first_pass)
      for (uint32_t t = 0; t < nt; ++t) live_tris[n_live++] = t;
    else
      for (size_t j = 0; j < live_count; ++j) live_tris[n_live] = live_tris[j], n_live += S.alive(live_tris[j]);
    live_count = n_live;
    // A corner due again gets -1 (no candidate) at once when it runs its edge from the higher
    // position to the lower and neither end is on a border (the edge is seen from its other
    // triangle), or both ends are locked; the others are evaluated below.
    size_t n_eval = 0;
    for (size_t j = 0; j < n_live; ++j) {
      const Simplifier::Corner* q = &S.cor[3 * live_tris[j]];
      uint32_t c0 = 3 * live_tris[j];
      for (int i = 0; i < 3; ++i) {
        uint32_t a = q[i].p, b = q[(i + 1) % 3].p;
        bool due = first_pass | locked[a] | locked[b];
        Kind ka = kinds[a], kb = kinds[b];
        bool maybe = ((a < b) | (ka == Kind::border) | (kb == Kind::border)) & !((ka == Kind::locked) & (kb == Kind::locked));
        float& cost = corner_cost[c0 + i];
        cost = due ? -1.0f : cost;
        to_evaluate[n_eval] = c0 + uint32_t(i), n_eval += due & maybe;
      }
    }
    // Two batches in turn: one is solved once the other is full, so the solve's vector loads
    // read lanes written long before (loads over a batch just written, lane by lane, waited for
    // the stores to leave the store buffer: 2-3 % of suzanne's time).
    EdgeBatch batches[2];
    int filling = 0;
    for (size_t j = 0; j < n_eval; ++j) {
      uint32_t corner = to_evaluate[j];
      uint32_t a = S.cor[corner].p, b = S.cor[corner - corner % 3 + (corner % 3 + 1) % 3].p;
      bool border = S.is_border_edge(a, b);
      if (a > b && !border) continue;  // (-1 already) a border vertex's edge off the border
      if (S.both_move(a, b, border)) {  // (about 9 in 10 on the course meshes)
        EdgeBatch& batch = batches[filling];
        batch.add(S, corner, a, b);
        if (batch.n == EdgeLanes::kLanes) {
          filling ^= 1;
          batches[filling].evaluate(S, corner_cost.data());  // the older one (empties it)
        }
        continue;
      }
      Candidate c[3];
      corner_cost[corner] = S.candidates(a, b, c, true) ? float(c[0].cost) : -1.0f;
    }
    batches[0].evaluate(S, corner_cost.data()), batches[1].evaluate(S, corner_cost.data());
    size_t count = 0;  // entries[0, count) this pass
    for (size_t j = 0; j < n_live; ++j) {
      uint32_t t = live_tris[j];
      const Simplifier::Corner* q = &S.cor[3 * t];
      for (int i = 0; i < 3; ++i) {
        float cost = corner_cost[3 * t + i];
        entries[count] = {cost, q[i].p, q[(i + 1) % 3].p};
        count += cost >= 0;  // (kept or not without a branch)
      }
    }
    for (uint32_t v : touched) locked[v] = 0;
    touched.clear();
    first_pass = false;
    if (count == 0) break;
    size_t n = count;
    sort_by_cost(entries, sorted, n, hist, W.keys, W.keys_tmp);
    size_t to_remove = S.alive_count - target, removed = 0;
    size_t edge_goal = to_remove / 2;  // most collapses remove two triangles
    float cost_goal = edge_goal < n ? 1.5f * entries[edge_goal].cost : INFINITY;
    size_t done = 0;
    for (size_t i = 0; i < n; ++i) {
      const Entry& e = entries[i];
      if (S.alive_count <= target) break;
      if (e.cost > cost_goal && removed > to_remove / 6) break;
      if (locked[e.a] || locked[e.b]) continue;
      auto attempt = [&](const Candidate& x) {
        if (x.error > max_cost) return false;
        size_t before = S.alive_count;
        if (!S.collapse(e.a, e.b, x)) return false;
        removed += before - S.alive_count;
        worst = std::max(worst, x.error);
        ++collapses, ++done;
        locked[e.a] = locked[e.b] = 1;
        touched.push_back(e.a), touched.push_back(e.b);
        return true;
      };
      // As evaluated above (both ends are untouched): the cheapest first, the other options
      // (the half-edge collapses) only when it is refused, each if within this pass's goal.
      Candidate c[3];
      int m = S.candidates(e.a, e.b, c, true);
      bool tried_both = false;
      if (m == 1 && c[0].move == Move::both) {
        if (attempt(c[0])) continue;
        tried_both = true;
        m = S.candidates(e.a, e.b, c);
      }
      for (int o = 0; o < m; ++o) {
        if (tried_both && c[o].move == Move::both) continue;
        if ((o > 0 || tried_both) && float(c[o].cost) > cost_goal) break;  // a later option waits for its turn
        if (attempt(c[o])) break;
      }
    }
    if (done == 0) break;  // (locked stays: the next pass re-evaluates the touched ends)
  }
  return worst;
}

// The simplification of a checked input, compiled for AVX-512, AVX2 and the baseline with
// everything it calls in this file inlined (simd_dispatch.h): the same bits from each clone
// (no FMA contraction, exactly rounded SIMD), 10-12 % less CPU time from the AVX-512 one on
// suzanne, most of it from 32 vector registers for the scalar double arithmetic (fewer spills).
RLAB_VECTORISED_WIDE void simplify_checked(const Mesh& mesh, const SimplifyOptions& options, const std::vector<int>* triangle_material,
                                           SimplifiedMesh& out) {
  size_t n_in = mesh.indices.size() / 3;
  out.triangles_in = n_in;
  Aabb box;
  for (const Vec3& v : mesh.positions) box.extend(v);
  out.diagonal = glm::length(box.hi - box.lo);

  thread_local Workspace workspace;
  Workspace& W = workspace;
  Simplifier& S = W.S;
  S.reset();
  // Weld bit-identical positions (-0 counts as +0) and number them in Morton order (the
  // Z-order curve through the bounding box, 10 bits an axis; the vertices sorted by code,
  // then by their bits, so equal positions are neighbours): positions near in space are near
  // in memory, and so are the triangles, sorted below by their first position. Every sweep
  // and every collapse reads the positions around one place; in the input's order (the
  // bunny's triangles span ~4000 vertices on average) nearly every read missed the cache.
  auto& wedge_pos = W.wedge_pos;
  wedge_pos.assign(mesh.positions.size(), 0);
  {
    size_t nv = mesh.positions.size();
    auto spread = [](uint32_t v) {  // 10 bits to every third bit
      v &= 1023u;
      v = (v | (v << 16)) & 0x030000FFu;
      v = (v | (v << 8)) & 0x0300F00Fu;
      v = (v | (v << 4)) & 0x030C30C3u;
      v = (v | (v << 2)) & 0x09249249u;
      return v;
    };
    Vec3 extent = box.hi - box.lo;
    float scale = 1023.0f / std::max({extent.x, extent.y, extent.z, 1e-30f});
    // Sorted as 64-bit keys (code, vertex); then each run of one code (a few vertices) by the
    // position's bits, so equal positions are neighbours (and stay in vertex order).
    auto& keys = W.keys;
    keys.resize(nv);
    auto p = [&](size_t i) { return mesh.positions[i] + Vec3(0.0f); };
    for (size_t i = 0; i < nv; ++i) {
      glm::uvec3 cell = glm::uvec3(glm::clamp((p(i) - box.lo) * scale, Vec3(0.0f), Vec3(1023.0f)));
      uint64_t morton = spread(cell.x) | spread(cell.y) << 1 | spread(cell.z) << 2;
      keys[i] = morton << 32 | i;
    }
    {  // sorted by code: an LSD radix sort of the 30-bit codes, 3 digits of 10 bits (stable, and
       // the keys start in vertex order: the order of std::sort on (code, vertex), faster)
      auto& tmp = W.keys_tmp;
      tmp.resize(nv);
      uint32_t hist[3][1024] = {};
      for (uint64_t k : keys)
        for (int d = 0; d < 3; ++d) ++hist[d][(k >> (32 + 10 * d)) & 1023u];
      for (int d = 0; d < 3; ++d) {
        for (uint32_t i = 0, sum = 0; i < 1024; ++i) std::swap(hist[d][i], sum), sum += hist[d][i];
        for (uint64_t k : keys) tmp[hist[d][(k >> (32 + 10 * d)) & 1023u]++] = k;
        std::swap(keys, tmp);
      }
    }
    auto bits = [&](uint64_t k) {
      std::array<uint32_t, 3> b;
      Vec3 v = p(uint32_t(k));
      std::memcpy(b.data(), &v, 12);
      return b;
    };
    for (size_t i = 0, j; i < nv; i = j) {
      for (j = i + 1; j < nv && keys[j] >> 32 == keys[i] >> 32;) ++j;
      for (size_t m = i + 1; m < j; ++m)  // insertion sort (stable; a run is a few vertices)
        for (size_t l = m; l > i && bits(keys[l]) < bits(keys[l - 1]); --l) std::swap(keys[l], keys[l - 1]);
    }
    S.vx.reserve(nv);
    for (size_t i = 0; i < nv; ++i) {
      uint32_t v = uint32_t(keys[i]);
      if (i == 0 || bits(keys[i]) != bits(keys[i - 1])) {
        S.vx.emplace_back();
        S.pos.push_back(glm::dvec3(p(v)));
        if (!mesh.normals.empty()) S.vx.back().normal = mesh.normals[v];  // the lowest vertex's
      }
      wedge_pos[v] = uint32_t(S.vx.size() - 1);
    }
  }
  size_t np = S.vx.size();
  S.prefetch = np >= Simplifier::kPrefetchPositions;
  S.normal = mesh.normals;
  S.normal_weight = mesh.normals.empty() ? 0.0 : options.normal_weight;
  S.uv = mesh.uvs;
  auto& material = W.material;
  material.clear();
  S.cor.reserve(3 * n_in);
  auto& tri_source = W.tri_source;  // per triangle (in our order): the input triangle
  tri_source.clear();
  // The triangles in the order of their lowest position (stable: input order among equals);
  // source_triangle maps them back, and the output lists them in input order again.
  auto& tri_order = W.tri_order;  // (lowest position, input triangle)
  tri_order.resize(n_in);  // (sized once, written through a pointer; the same below)
  size_t kept = 0;
  for (size_t t = 0; t < n_in; ++t) {
    uint32_t a = wedge_pos[mesh.indices[3 * t]], b = wedge_pos[mesh.indices[3 * t + 1]], c = wedge_pos[mesh.indices[3 * t + 2]];
    if (a == b || b == c || c == a) {
      ++out.dropped_degenerate;
      continue;
    }
    tri_order[kept++] = {std::min({a, b, c}), uint32_t(t)};
  }
  tri_order.resize(kept);
  {  // a counting sort by the lowest position (stable)
    auto& start = W.start;
    start.assign(np + 1, 0);
    for (auto [lowest, t] : tri_order) ++start[lowest + 1];
    for (size_t v = 0; v < np; ++v) start[v + 1] += start[v];
    W.tri_sorted.resize(tri_order.size());
    for (auto e : tri_order) W.tri_sorted[start[e.first]++] = e;
  }
  S.cor.resize(3 * kept), tri_source.resize(kept), material.resize(kept);
  for (size_t i = 0; i < kept; ++i) {
    uint32_t t = W.tri_sorted[i].second;
    uint32_t w[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    for (int j = 0; j < 3; ++j) S.cor[3 * i + j] = {wedge_pos[w[j]], w[j]};
    tri_source[i] = t;
    material[i] = triangle_material ? (*triangle_material)[t] : mesh.material;
  }
  uint32_t nt = uint32_t(kept);
  S.alive_count = nt;
  S.version.assign(np, 0);
  S.mark.assign(np, 0);
  S.merged_into.resize(np);
  for (uint32_t v = 0; v < np; ++v) S.merged_into[v] = v;
  // The triangles at each position (a counting sort, in triangle order); room for the merged
  // lists the collapses append.
  // Counted in a compact array (start[v] .. start[v + 1] while setting up), copied into the
  // positions at the end.
  auto& start = W.start;
  start.assign(np + 1, 0);
  for (uint32_t c = 0; c < 3 * nt; ++c) ++start[S.cor[c].p + 1];
  for (size_t v = 0; v < np; ++v) start[v + 1] += start[v];
  S.adj.reserve(6 * size_t(nt) + 64);
  S.adj.resize(3 * size_t(nt));
  {
    auto& fill = W.fill;
    fill.assign(start.begin(), start.end() - 1);
    for (uint32_t c = 0; c < 3 * nt; ++c) S.adj[fill[S.cor[c].p]++] = c / 3;
  }
  for (uint32_t v = 0; v < np; ++v) S.vx[v].adj_begin = start[v], S.vx[v].adj_count = start[v + 1] - start[v];
  S.source_normal.resize(nt);
  for (uint32_t t = 0; t < nt; ++t) {
    glm::dvec3 q[3] = {S.pos[S.cor[3 * t].p], S.pos[S.cor[3 * t + 1].p], S.pos[S.cor[3 * t + 2].p]};
    glm::dvec3 n = glm::cross(q[1] - q[0], q[2] - q[0]);
    double len = glm::length(n);
    S.source_normal[t] = len > 0 ? Vec3(n / len) : Vec3(0.0f);
    // triangle_quadric(q0, q1, q2) from the normal just computed (the same arithmetic).
    Quadric fq = len > 0 ? plane_quadric(n / len, q[0], 0.5 * len) : Quadric{};
    for (int i = 0; i < 3; ++i) S.vx[S.cor[3 * t + i].p].quadric += fq;
  }
  auto& border_count = W.border_count;
  auto& nonmanifold = W.nonmanifold;
  border_count.assign(np, 0);
  nonmanifold.assign(np, 0);
  const bool heap_order = options.order == CollapseOrder::heap;
  if (heap_order) S.heap.v.reserve(3 * size_t(nt) / 2 + 16);
  // Edges: each found once, from its lower position a: the triangles at a (in triangle
  // order) name each neighbour x > a, and the first of them on (a, x) is the edge's lowest
  // triangle. A slot per position (stamped with a, so not cleared between positions) counts the triangles on
  // (a, x) and keeps the first two; the count and the second triangle go to the corner of the
  // lowest triangle where the edge starts. (Searching the half-edges out of both ends for
  // each corner instead was a third of the setup: a branch missed about once an edge.)
  auto& slot = W.edge_slot;
  slot.assign(np, EdgeSlot{});
  auto& edge_count = W.edge_count;  // per corner: the triangles on its edge, 0 unless the edge's first corner
  auto& edge_other = W.edge_other;  // per such corner: the edge's second triangle (kNone: none)
  edge_count.assign(3 * size_t(nt), 0);
  edge_other.resize(3 * size_t(nt));
  auto& found = W.found;
  for (uint32_t a = 0; a < np; ++a) {
    found.clear();
    for (uint32_t j = start[a]; j < start[a + 1]; ++j) {
      uint32_t t = S.adj[j];
      const Simplifier::Corner* q = &S.cor[3 * t];
      int ia = (q[1].p == a) + 2 * (q[2].p == a);
      // (a, next) starts at a's corner, (prev, a) at prev's.
      for (auto [x, c] : {std::pair{q[(ia + 1) % 3].p, 3 * t + uint32_t(ia)}, std::pair{q[(ia + 2) % 3].p, 3 * t + uint32_t(ia + 2) % 3}}) {
        if (x < a) continue;  // found from x
        EdgeSlot& e = slot[x];
        if (e.stamp != a) {
          e = {a, 1, c, kNone};
          found.push_back(x);
        } else {
          if (e.count == 1) e.other = t;
          ++e.count;
        }
      }
    }
    for (uint32_t x : found) edge_count[slot[x].corner] = slot[x].count, edge_other[slot[x].corner] = slot[x].other;
  }
  for (uint32_t t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      uint32_t on_count = edge_count[3 * t + i];
      if (on_count == 0) continue;  // found from another corner
      uint32_t a = S.cor[3 * t + i].p, b = S.cor[3 * t + (i + 1) % 3].p;
      // The triangles on the edge, in triangle order (as the quadrics are summed): the first
      // two (all that is read of a non-manifold edge is its count).
      uint32_t on_edge[2] = {t, edge_other[3 * t + i]};
      bool border = false;
      if (on_count >= 3) {
        ++out.nonmanifold_edges;
        nonmanifold[a] = nonmanifold[b] = 1;
      } else if (on_count == 1) {
        border = true;
      } else {
        uint32_t u = on_edge[0] == t ? on_edge[1] : on_edge[0];
        int j = (S.cor[3 * u + 1].p == a) + 2 * (S.cor[3 * u + 2].p == a);
        // Consistently wound neighbours run the edge in opposite directions: b -> a in u.
        bool opposite = S.cor[3 * u + (j + 2) % 3].p == b;
        int jb = opposite ? (j + 2) % 3 : (j + 1) % 3;
        border = !opposite || S.cor[3 * u + j].w != S.cor[3 * t + i].w || S.cor[3 * u + jb].w != S.cor[3 * t + (i + 1) % 3].w ||
                 material[u] != material[t];
      }
      if (border) {
        for (uint32_t u : std::span(on_edge, on_count)) {
          Quadric bq = boundary_quadric(Vec3(S.pos[a]), Vec3(S.pos[b]), Vec3(S.source_normal[u]), options.boundary_weight);
          S.vx[a].quadric += bq;
          S.vx[b].quadric += bq;
        }
        for (auto [v, w] : {std::pair{a, b}, std::pair{b, a}}) {
          if (border_count[v] < 2) S.vx[v].border_nbr[border_count[v]] = w;
          ++border_count[v];
        }
      }
      if (heap_order) S.heap.v.push_back({0.0f, a, b, 0});  // evaluated once the kinds are known
    }
  for (uint32_t v = 0; v < np; ++v) {
    if (nonmanifold[v] || (border_count[v] != 0 && border_count[v] != 2)) S.vx[v].kind = Kind::locked;
    else if (border_count[v] == 2) S.vx[v].kind = Kind::border;
    out.locked_positions += S.vx[v].kind == Kind::locked;
  }

  // The stops.
  size_t target = 0;
  if (options.ratio) target = std::max<size_t>(1, size_t(std::llround(*options.ratio * double(n_in))));
  if (options.target_triangles) target = std::max(target, *options.target_triangles);
  double max_cost = options.max_error ? std::pow(*options.max_error * out.diagonal, 2) : INFINITY;
  double worst = options.order == CollapseOrder::heap ? collapse_by_heap(S, target, max_cost, out.collapses)
                                                      : collapse_by_passes(W, target, max_cost, out.collapses);
  out.error = out.diagonal > 0 ? std::sqrt(worst) / out.diagonal : 0.0;

  // The output: live triangles in input order, used wedges renumbered in order of use.
  out.mesh.name = mesh.name;
  out.mesh.material = mesh.material;
  out.mesh.model = mesh.model;
  auto& remap = W.remap;
  auto& live = W.live;
  remap.assign(mesh.positions.size(), kNone);
  live.assign(n_in, kNone);  // per input triangle: its live triangle, in input order without a sort
  for (uint32_t t = 0; t < nt; ++t)
    if (S.alive(t)) live[tri_source[t]] = t;
  std::erase(live, kNone);
  out.mesh.indices.reserve(3 * live.size());
  {  // the used wedges, counted first: each output array sized once (no growth copies)
    size_t used = 0;
    for (uint32_t t : live)
      for (int i = 0; i < 3; ++i) {
        uint32_t w = S.cor[3 * t + i].w;
        used += remap[w] == kNone;
        remap[w] = 0;
      }
    for (uint32_t t : live)
      for (int i = 0; i < 3; ++i) remap[S.cor[3 * t + i].w] = kNone;
    out.mesh.positions.reserve(used);
    if (!S.normal.empty()) out.mesh.normals.reserve(used);
    if (!S.uv.empty()) out.mesh.uvs.reserve(used);
  }
  out.source_triangle.reserve(live.size());
  out.triangle_material.reserve(live.size());
  for (uint32_t t : live) {
    for (int i = 0; i < 3; ++i) {
      uint32_t w = S.cor[3 * t + i].w;
      if (remap[w] == kNone) {
        remap[w] = uint32_t(out.mesh.positions.size());
        out.mesh.positions.push_back(Vec3(S.pos[S.cor[3 * t + i].p]));
        if (!S.normal.empty()) out.mesh.normals.push_back(S.normal[w]);
        if (!S.uv.empty()) out.mesh.uvs.push_back(S.uv[w]);
      }
      out.mesh.indices.push_back(remap[w]);
    }
    out.source_triangle.push_back(tri_source[t]);
    out.triangle_material.push_back(material[t]);
  }
  // Normals: recomputed when the input's are the area-weighted ones (what the loaders compute
  // for a file without normals), so the level is shaded as its file would be; else kept.
  bool recompute = options.normals == NormalMode::recompute;
  if (options.normals == NormalMode::automatic && !mesh.normals.empty()) {
    // compute_vertex_normals' sums (scene.cpp), without copying the mesh.
    auto face_normal = [&](size_t t) {
      uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
      return glm::cross(mesh.positions[i1] - mesh.positions[i0], mesh.positions[i2] - mesh.positions[i0]);
    };
    auto matches = [&](size_t i, Vec3 sum) {
      float len = glm::length(sum);
      Vec3 n = len > 0.0f && std::isfinite(len) ? sum / len : Vec3(0, 0, 1);
      return glm::dot(mesh.normals[i], n) > 0.9999f;
    };
    // Vertex 0 first, its sum from one scan of the indices (the same adds in the same order): a
    // mesh with normals of its own mostly fails there, before the sums of every vertex.
    Vec3 first(0.0f);
    for (size_t t = 0; t < n_in; ++t)
      for (int i = 0; i < 3; ++i)
        if (mesh.indices[3 * t + i] == 0) first += face_normal(t);
    recompute = matches(0, first);
    if (recompute) {
      auto& computed = W.normals;
      computed.assign(mesh.positions.size(), Vec3(0.0f));
      for (size_t t = 0; t < n_in; ++t) {
        Vec3 n = face_normal(t);
        for (int i = 0; i < 3; ++i) computed[mesh.indices[3 * t + i]] += n;
      }
      for (size_t i = 1; i < mesh.normals.size() && recompute; ++i) recompute = matches(i, computed[i]);
    }
  }
  if (recompute && !out.mesh.normals.empty()) {
    out.mesh.normals.clear();
    compute_vertex_normals(out.mesh);
  }
  out.normals_recomputed = recompute && !out.mesh.normals.empty();
  if (nt > (1u << 22)) workspace = Workspace{};  // a huge mesh's arrays are not kept
}

}  // namespace

Expected<SimplifiedMesh> simplify(const Mesh& mesh, const SimplifyOptions& options, const std::vector<int>* triangle_material) {
  if (Status st = check_input(mesh, options, triangle_material); !st) return make_error(st.error());
  SimplifiedMesh out;
  simplify_checked(mesh, options, triangle_material, out);
  return out;
}

}  // namespace rlab::simp
