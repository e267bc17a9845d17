// The 4-wide BVH: collapse of the binary SAH tree and SSE traversal (Wald, Benthin,
// Boulos 2008; Dammertz, Hanika, Keller 2008). See bvh4.h for the layout and the numeric
// contract: every lane computes what bvh.h's ray_box and intersect.h's tests compute, with
// the same operations in the same order.
#include <rlab/raycast/bvh4.h>

#include <rlab/base/timing.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include <immintrin.h>

namespace rlab::rc {

namespace {

float half_area(const BvhNode& n) {
  const Vec3 e = n.hi - n.lo;
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

struct Collapser {
  const Bvh& bin;
  Bvh4& out;
  int depth = 0;

  uint32_t leaf(const BvhNode& n) {
    const uint32_t first = uint32_t(out.blocks.size());
    const uint32_t count = n.count;
    const uint32_t blocks = (count + 3) / 4;
    for (uint32_t b = 0; b < blocks; ++b) {
      TriBlock4 block;
      for (int lane = 0; lane < 4; ++lane) {
        const uint32_t k = 4 * b + uint32_t(lane);
        // An unused lane repeats the leaf's first triangle (finite numbers) and is masked.
        const uint32_t i = n.first + (k < count ? k : 0);
        const TrianglePoints& t = bin.triangles[i];
        const Vec3* p[3] = {&t.p0, &t.p1, &t.p2};
        for (int v = 0; v < 3; ++v)
          for (int a = 0; a < 3; ++a) block.p[v][a][lane] = (*p[v])[a];
        block.id[lane] = k < count ? bin.ids[i] : 0xFFFFFFFFu;
      }
      out.blocks.push_back(block);
    }
    return Bvh4::kLeafBit | (first << 4) | (blocks - 1);
  }

  // Emits the 4-wide node of binary inner node `b` and its subtree; returns its index.
  uint32_t inner(uint32_t b, int level) {
    depth = std::max(depth, level);
    const uint32_t index = uint32_t(out.nodes.size());
    out.nodes.push_back({});
    uint32_t c[4] = {bin.nodes[b].first, bin.nodes[b].first + 1, 0, 0};
    int n = 2;
    while (n < 4) {
      // Open the inner child of largest surface area (the one most rays enter).
      int pick = -1;
      float area = -1.0f;
      for (int i = 0; i < n; ++i)
        if (bin.nodes[c[i]].count == 0 && half_area(bin.nodes[c[i]]) > area) {
          area = half_area(bin.nodes[c[i]]);
          pick = i;
        }
      if (pick < 0) break;
      const uint32_t opened = c[pick];
      c[pick] = bin.nodes[opened].first;
      c[n++] = bin.nodes[opened].first + 1;
    }
    uint32_t child[4] = {Bvh4::kEmpty, Bvh4::kEmpty, Bvh4::kEmpty, Bvh4::kEmpty};
    for (int i = 0; i < n; ++i) {
      const BvhNode& cn = bin.nodes[c[i]];
      child[i] = cn.count > 0 ? leaf(cn) : inner(c[i], level + 1);
    }
    Bvh4Node& node = out.nodes[index];  // (the vector grew meanwhile)
    std::memset(node.bounds, 0, sizeof(node.bounds));  // unused slots: masked by kEmpty
    for (int i = 0; i < n; ++i) {
      const BvhNode& cn = bin.nodes[c[i]];
      for (int a = 0; a < 3; ++a) {
        node.bounds[a][0][i] = cn.lo[a];
        node.bounds[a][1][i] = cn.hi[a];
      }
    }
    std::memcpy(node.child, child, sizeof(child));
    return index;
  }
};

}  // namespace

Bvh4 collapse_bvh4(const Bvh& bvh) {
  const auto t0 = Clock::now();
  Bvh4 out;
  out.triangle_count = bvh.ids.size();
  if (bvh.ids.empty()) return out;  // no nodes: every ray misses
  out.nodes.reserve(bvh.nodes.size() / 2 + 1);
  out.blocks.reserve(bvh.ids.size() / 2 + 1);
  Collapser c{bvh, out};
  const BvhNode& root = bvh.nodes[0];
  if (root.count > 0) {
    // A root leaf: one node whose only child is that leaf, with the root's box.
    Bvh4Node node{};
    node.child[0] = c.leaf(root);
    node.child[1] = node.child[2] = node.child[3] = Bvh4::kEmpty;
    for (int a = 0; a < 3; ++a) {
      node.bounds[a][0][0] = root.lo[a];
      node.bounds[a][1][0] = root.hi[a];
    }
    out.nodes.push_back(node);
  } else {
    c.inner(0, 0);
  }
  out.depth = c.depth;
  out.nodes.shrink_to_fit();
  out.blocks.shrink_to_fit();
  out.build_ms = ms_since(t0);
  return out;
}

Bvh4 build_bvh4(const std::vector<TrianglePoints>& triangles, const BvhBuildOptions& options) {
  const Bvh bvh = build_bvh(triangles, options);
  Bvh4 out = collapse_bvh4(bvh);
  out.build_ms += bvh.build_ms;
  return out;
}

namespace {

// Set bits of a 4-bit lane mask (std::popcount is a library call without -mpopcnt).
inline uint32_t lanes(int mask) { return (0x4332322132212110ull >> (4 * (mask & 0xF))) & 0xF; }

// The ray broadcast to four lanes, once per ray.
struct Ray4 {
  __m128 o[3], inv[3], d[3];
  __m128 tmin;
  int near_[3];  // 0: the near slab is lo (inv_dir >= 0), 1: hi
};

inline Ray4 broadcast(const RayData& r) {
  Ray4 q;
  for (int a = 0; a < 3; ++a) {
    q.o[a] = _mm_set1_ps(r.origin[a]);
    q.inv[a] = _mm_set1_ps(r.inv_dir[a]);
    q.d[a] = _mm_set1_ps(r.direction[a]);
    q.near_[a] = r.inv_dir[a] < 0.0f ? 1 : 0;
  }
  q.tmin = _mm_set1_ps(r.tmin);
  return q;
}

// bvh.h's ray_box_interval on four boxes. Returns the mask of boxes hit; tn their entry
// distances. With inv_dir_a > 0, (lo - o) inv <= (hi - o) inv after rounding (rounding is
// monotonic), so picking the near slab by the sign gives exactly min(t0, t1).
inline int box4(const Bvh4Node& n, const RayData& r, const Ray4& q, float limit, __m128& tn) {
  constexpr float kRobust = 1.0f + 2.0f * (3.0f * 0x1p-24f) / (1.0f - 3.0f * 0x1p-24f);
  __m128 tf;
  if (!r.parallel) [[likely]] {
    __m128 tnear[3], tfar[3];
    for (int a = 0; a < 3; ++a) {
      tnear[a] = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.bounds[a][q.near_[a]]), q.o[a]), q.inv[a]);
      tfar[a] = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.bounds[a][1 - q.near_[a]]), q.o[a]), q.inv[a]);
    }
    tn = _mm_max_ps(_mm_max_ps(tnear[0], tnear[1]), _mm_max_ps(tnear[2], q.tmin));
    tf = _mm_min_ps(_mm_min_ps(tfar[0], tfar[1]), _mm_min_ps(tfar[2], _mm_set1_ps(limit)));
    tf = _mm_mul_ps(tf, _mm_set1_ps(kRobust));
    return _mm_movemask_ps(_mm_cmple_ps(tn, tf));
  }
  // Parallel to some axis: that axis keeps the range when lo <= o <= hi (boundary in).
  __m128 inside = _mm_castsi128_ps(_mm_set1_epi32(-1));
  tn = q.tmin;
  tf = _mm_set1_ps(limit);
  for (int a = 0; a < 3; ++a) {
    const __m128 lo = _mm_load_ps(n.bounds[a][0]), hi = _mm_load_ps(n.bounds[a][1]);
    if (r.inv_dir[a] == 0.0f) {
      inside = _mm_and_ps(inside, _mm_and_ps(_mm_cmpge_ps(q.o[a], lo), _mm_cmple_ps(q.o[a], hi)));
      continue;
    }
    const __m128 t0 = _mm_mul_ps(_mm_sub_ps(lo, q.o[a]), q.inv[a]);
    const __m128 t1 = _mm_mul_ps(_mm_sub_ps(hi, q.o[a]), q.inv[a]);
    tn = _mm_max_ps(tn, _mm_min_ps(t0, t1));
    tf = _mm_min_ps(tf, _mm_max_ps(t0, t1));
  }
  tf = _mm_mul_ps(tf, _mm_set1_ps(kRobust));
  return _mm_movemask_ps(_mm_and_ps(inside, _mm_cmple_ps(tn, tf)));
}

// The lanes of a block that are real triangles.
inline int valid_lanes(const TriBlock4& b) {
  const __m128i id = _mm_load_si128(reinterpret_cast<const __m128i*>(b.id));
  return ~_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(id, _mm_set1_epi32(-1)))) & 0xF;
}

inline __m128 load(const float* p) { return _mm_load_ps(p); }

// intersect_watertight on four triangles: mask of the lanes hit in [tmin, tmax].
inline int tri4_watertight(const TriBlock4& b, const RayData& r, const Ray4& q, float tmax, int valid, __m128& t,
                           __m128& b1, __m128& b2) {
  const int kx = r.kx, ky = r.ky, kz = r.kz;
  const __m128 sx = _mm_set1_ps(r.sx), sy = _mm_set1_ps(r.sy), sz = _mm_set1_ps(r.sz);
  // Vertices relative to the ray origin, sheared.
  const __m128 akz = _mm_sub_ps(load(b.p[0][kz]), q.o[kz]);
  const __m128 bkz = _mm_sub_ps(load(b.p[1][kz]), q.o[kz]);
  const __m128 ckz = _mm_sub_ps(load(b.p[2][kz]), q.o[kz]);
  __m128 ax = _mm_sub_ps(_mm_sub_ps(load(b.p[0][kx]), q.o[kx]), _mm_mul_ps(sx, akz));
  __m128 ay = _mm_sub_ps(_mm_sub_ps(load(b.p[0][ky]), q.o[ky]), _mm_mul_ps(sy, akz));
  __m128 bx = _mm_sub_ps(_mm_sub_ps(load(b.p[1][kx]), q.o[kx]), _mm_mul_ps(sx, bkz));
  __m128 by = _mm_sub_ps(_mm_sub_ps(load(b.p[1][ky]), q.o[ky]), _mm_mul_ps(sy, bkz));
  __m128 cx = _mm_sub_ps(_mm_sub_ps(load(b.p[2][kx]), q.o[kx]), _mm_mul_ps(sx, ckz));
  __m128 cy = _mm_sub_ps(_mm_sub_ps(load(b.p[2][ky]), q.o[ky]), _mm_mul_ps(sy, ckz));
  __m128 u = _mm_sub_ps(_mm_mul_ps(cx, by), _mm_mul_ps(cy, bx));
  __m128 v = _mm_sub_ps(_mm_mul_ps(ax, cy), _mm_mul_ps(ay, cx));
  __m128 w = _mm_sub_ps(_mm_mul_ps(bx, ay), _mm_mul_ps(by, ax));
  const __m128 zero = _mm_setzero_ps();
  const int on_edge =
      _mm_movemask_ps(_mm_or_ps(_mm_or_ps(_mm_cmpeq_ps(u, zero), _mm_cmpeq_ps(v, zero)), _mm_cmpeq_ps(w, zero))) &
      valid;
  if (on_edge) [[unlikely]] {
    // The lanes with an edge function exactly 0: all three again in double (intersect.h).
    alignas(16) float fax[4], fay[4], fbx[4], fby[4], fcx[4], fcy[4], fu[4], fv[4], fw[4];
    _mm_store_ps(fax, ax), _mm_store_ps(fay, ay), _mm_store_ps(fbx, bx), _mm_store_ps(fby, by);
    _mm_store_ps(fcx, cx), _mm_store_ps(fcy, cy);
    _mm_store_ps(fu, u), _mm_store_ps(fv, v), _mm_store_ps(fw, w);
    for (int l = 0; l < 4; ++l)
      if (on_edge & (1 << l)) watertight_edges_double(fax[l], fay[l], fbx[l], fby[l], fcx[l], fcy[l], fu[l], fv[l], fw[l]);
    u = load(fu), v = load(fv), w = load(fw);
  }
  const __m128 neg = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(u, zero), _mm_cmplt_ps(v, zero)), _mm_cmplt_ps(w, zero));
  const __m128 pos = _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(u, zero), _mm_cmpgt_ps(v, zero)), _mm_cmpgt_ps(w, zero));
  const __m128 det = _mm_add_ps(_mm_add_ps(u, v), w);
  const __m128 reject = _mm_or_ps(_mm_and_ps(neg, pos), _mm_cmpeq_ps(det, zero));
  if ((~_mm_movemask_ps(reject) & valid) == 0) return 0;
  const __m128 az = _mm_mul_ps(sz, akz), bz = _mm_mul_ps(sz, bkz), cz = _mm_mul_ps(sz, ckz);
  const __m128 tt = _mm_add_ps(_mm_add_ps(_mm_mul_ps(u, az), _mm_mul_ps(v, bz)), _mm_mul_ps(w, cz));
  const __m128 inv_det = _mm_div_ps(_mm_set1_ps(1.0f), det);
  const __m128 th = _mm_mul_ps(tt, inv_det);
  const __m128 in_range = _mm_and_ps(_mm_cmpge_ps(th, q.tmin), _mm_cmple_ps(th, _mm_set1_ps(tmax)));
  const int hit = _mm_movemask_ps(_mm_andnot_ps(reject, in_range)) & valid;
  if (hit) {
    t = th;
    b1 = _mm_mul_ps(v, inv_det);
    b2 = _mm_mul_ps(w, inv_det);
  }
  return hit;
}

// intersect_moller on four triangles (glm's cross and dot: dot = (x + y) + z).
inline int tri4_moller(const TriBlock4& b, const RayData& r, const Ray4& q, float tmax, int valid, __m128& t,
                       __m128& b1, __m128& b2) {
  (void)r;
  const __m128 p0[3] = {load(b.p[0][0]), load(b.p[0][1]), load(b.p[0][2])};
  __m128 e1[3], e2[3], tv[3];
  for (int a = 0; a < 3; ++a) {
    e1[a] = _mm_sub_ps(load(b.p[1][a]), p0[a]);
    e2[a] = _mm_sub_ps(load(b.p[2][a]), p0[a]);
    tv[a] = _mm_sub_ps(q.o[a], p0[a]);
  }
  auto cross = [](const __m128* x, const __m128* y, __m128* out) {
    out[0] = _mm_sub_ps(_mm_mul_ps(x[1], y[2]), _mm_mul_ps(y[1], x[2]));
    out[1] = _mm_sub_ps(_mm_mul_ps(x[2], y[0]), _mm_mul_ps(y[2], x[0]));
    out[2] = _mm_sub_ps(_mm_mul_ps(x[0], y[1]), _mm_mul_ps(y[0], x[1]));
  };
  auto dot = [](const __m128* x, const __m128* y) {
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(x[0], y[0]), _mm_mul_ps(x[1], y[1])), _mm_mul_ps(x[2], y[2]));
  };
  __m128 pvec[3], qvec[3];
  cross(q.d, e2, pvec);
  const __m128 det = dot(e1, pvec);
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  __m128 ok = _mm_cmpneq_ps(det, zero);
  const __m128 inv_det = _mm_div_ps(one, det);
  const __m128 u = _mm_mul_ps(dot(tv, pvec), inv_det);
  ok = _mm_and_ps(ok, _mm_and_ps(_mm_cmpge_ps(u, zero), _mm_cmple_ps(u, one)));
  if ((_mm_movemask_ps(ok) & valid) == 0) return 0;
  cross(tv, e1, qvec);
  const __m128 v = _mm_mul_ps(dot(q.d, qvec), inv_det);
  ok = _mm_and_ps(ok, _mm_and_ps(_mm_cmpge_ps(v, zero), _mm_cmple_ps(_mm_add_ps(u, v), one)));
  const __m128 th = _mm_mul_ps(dot(e2, qvec), inv_det);
  ok = _mm_and_ps(ok, _mm_and_ps(_mm_cmpge_ps(th, q.tmin), _mm_cmple_ps(th, _mm_set1_ps(tmax))));
  const int hit = _mm_movemask_ps(ok) & valid;
  if (hit) {
    t = th;
    b1 = u;
    b2 = v;
  }
  return hit;
}

template <IntersectTest Test>
inline int tri4(const TriBlock4& b, const RayData& r, const Ray4& q, float tmax, int valid, __m128& t, __m128& b1,
                __m128& b2) {
  if constexpr (Test == IntersectTest::moller)
    return tri4_moller(b, r, q, tmax, valid, t, b1, b2);
  else
    return tri4_watertight(b, r, q, tmax, valid, t, b1, b2);
}

// Each inner node visited pushes at most 3 entries and the tree is at most as deep as the
// binary one (< 128 levels, bvh.cpp).
constexpr int kStackSize = 3 * 128 + 4;

// best_block, best_lane: where the closest hit was found (closest hits only).
// Inlined into its callers: `best` then lives in registers, and the Hit returned in
// registers is not re-read from the stack right after four-byte stores of its fields (a
// store-forwarding stall at the end of every ray, measurable on primary rays that miss).
template <IntersectTest Test, bool AnyHit>
[[gnu::always_inline]] inline bool traverse4(const Bvh4& bvh, const RayData& ray, Hit& best, RayStats& stats, const TriBlock4*& best_block,
               int& best_lane) {
  if (bvh.nodes.empty()) return false;
  struct Entry {
    uint32_t ref;
    float t;
  };
  Entry stack[kStackSize];
  int sp = 0;
  const Ray4 q = broadcast(ray);
  const Bvh4Node* nodes = bvh.nodes.data();
  const TriBlock4* blocks = bvh.blocks.data();
  uint32_t current = 0;
  for (;;) {
    if (!(current & Bvh4::kLeafBit)) {
      const Bvh4Node& node = nodes[current];
      const __m128i child = _mm_load_si128(reinterpret_cast<const __m128i*>(node.child));
      const int present = ~_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(child, _mm_set1_epi32(-1)))) & 0xF;
      stats.node_tests += lanes(present);
      __m128 tn;
      int mask = box4(node, ray, q, best.t * kPruneMargin, tn) & present;
      if (mask != 0) {
        alignas(16) float t[4];
        _mm_store_ps(t, tn);
        int first = std::countr_zero(unsigned(mask));
        mask &= mask - 1;
        if (mask == 0) {
          current = node.child[first];
          continue;
        }
        // Two or more: sort by entry distance, push the far ones (farthest deepest).
        Entry hit[4];
        int n = 0;
        hit[n++] = {node.child[first], t[first]};
        while (mask) {
          const int i = std::countr_zero(unsigned(mask));
          mask &= mask - 1;
          Entry e{node.child[i], t[i]};
          int j = n++;
          while (j > 0 && hit[j - 1].t > e.t) {
            hit[j] = hit[j - 1];
            --j;
          }
          hit[j] = e;
        }
        for (int i = n - 1; i > 0; --i) stack[sp++] = hit[i];
        current = hit[0].ref;
        continue;
      }
    } else {
      // Leaf: its blocks of four triangles.
      const uint32_t first = (current & ~Bvh4::kLeafBit) >> 4, count = (current & 0xFu) + 1;
      for (uint32_t k = first; k < first + count; ++k) {
        const TriBlock4& b = blocks[k];
        const int valid = valid_lanes(b);
        stats.triangle_tests += lanes(valid);
        __m128 t, b1, b2;
        int hit = tri4<Test>(b, ray, q, AnyHit ? ray.tmax : best.t, valid, t, b1, b2);
        if (hit == 0) continue;
        if constexpr (AnyHit) {
          return true;
        } else {
          alignas(16) float ft[4], fb1[4], fb2[4];
          _mm_store_ps(ft, t);
          _mm_store_ps(fb1, b1);
          _mm_store_ps(fb2, b2);
          while (hit) {
            const int l = std::countr_zero(unsigned(hit));
            hit &= hit - 1;
            if (closer(ft[l], b.id[l], best)) {
              best.t = ft[l];
              best.b1 = fb1[l];
              best.b2 = fb2[l];
              best.triangle = b.id[l];
              best_block = &b;
              best_lane = l;
            }
          }
        }
      }
    }
    // Pop the next subtree that can still hold a closer hit.
    for (;;) {
      if (sp == 0) return best.valid();
      const Entry& e = stack[--sp];
      if (e.t <= best.t * kPruneMargin) {
        current = e.ref;
        break;
      }
    }
  }
}

}  // namespace

template <IntersectTest Test>
Hit bvh4_closest(const Bvh4& bvh, const RayData& ray, RayStats& stats, TrianglePoints* vertices) {
  Hit best;
  best.t = ray.tmax;
  const TriBlock4* block = nullptr;
  int lane = 0;
  traverse4<Test, false>(bvh, ray, best, stats, block, lane);
  if (!best.valid()) {
    best.t = kInfinity;
  } else if (vertices) {
    Vec3* p[3] = {&vertices->p0, &vertices->p1, &vertices->p2};
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) (*p[v])[a] = block->p[v][a][lane];
  }
  return best;
}

template <IntersectTest Test>
Hit bvh4_closest(const Bvh4& bvh, const RayData& ray, RayStats& stats) {
  return bvh4_closest<Test>(bvh, ray, stats, nullptr);
}

template <IntersectTest Test>
bool bvh4_any(const Bvh4& bvh, const RayData& ray, RayStats& stats) {
  Hit best;
  best.t = ray.tmax;
  const TriBlock4* block = nullptr;
  int lane = 0;
  return traverse4<Test, true>(bvh, ray, best, stats, block, lane);
}

template Hit bvh4_closest<IntersectTest::moller>(const Bvh4&, const RayData&, RayStats&);
template Hit bvh4_closest<IntersectTest::watertight>(const Bvh4&, const RayData&, RayStats&);
template Hit bvh4_closest<IntersectTest::moller>(const Bvh4&, const RayData&, RayStats&, TrianglePoints*);
template Hit bvh4_closest<IntersectTest::watertight>(const Bvh4&, const RayData&, RayStats&, TrianglePoints*);
template bool bvh4_any<IntersectTest::moller>(const Bvh4&, const RayData&, RayStats&);
template bool bvh4_any<IntersectTest::watertight>(const Bvh4&, const RayData&, RayStats&);

}  // namespace rlab::rc
