// Rasterization of screen triangles: bounding box, inside test at pixel centres (Pineda's
// edge functions with the top-left rule, or the lecture's barycentric formula), depth
// interpolated in screen space, depth test (lecture 8, "Depth-Buffer Algorithm"), and
// perspective-correct barycentrics (Heckbert and Moreton 1991, "Interpolation for polygon
// texture mapping and shading").
//
// Deferred attributes without a depth test (the painters): a fragment stores only its
// screen triangle's index (flagged kDeferred); the triangle's id, depth and
// perspective-correct barycentrics are computed once per pixel, for the fragment that
// stayed, in a resolve pass over the columns of the band that deferred triangles cover
// (Deering et al. 1988, "The triangle processor and normal vector shader": visibility
// first, attributes of the visible sample only). The resolve evaluates the same edge
// functions with the same float operations, so the result equals computing them per
// fragment. It pays where a triangle's fragments are mostly painted over and its pixels
// share it; the resolve's second visit to each pixel's triangle costs more than the
// attributes it saves where they stay. Which triangles defer (kDeferAreaBack/Front):
// - a back face whose box has 16 pixels or more: drawn before the front faces in front of
//   it (a closed mesh's back faces are its far side), its fragments rarely survive;
// - a front face from 1024 pixels: on a single mesh most of its fragments stay, but a large
//   one in a cluster (eight interpenetrating spheres of 1,152 triangles: painter frame
//   3.8 ms deferred, 6.8 ms without) is painted over by others.
// Draw time painter / z-buffer at 1280x720, one thread, same run, this rule against every
// triangle deferring from 64 pixels (the rule before): fandisk 1.19 -> 0.99,
// spot 1.09 -> 0.92, teapot 1.10 -> 0.95, cow 1.09 -> 0.97, suzanne 1.11 -> 1.05, 64k
// spheres 1.12 -> 1.06, the bunny (triangles of 3 fragments) 1.01-1.03 either way.
// With the depth test, the fragments that pass are barely more than the pixels covered
// (1.03 on showcase), so the z-buffer writes them directly.
//
// Parallel scheme: the screen is cut into bands of kBandRows rows; each triangle is binned
// into the bands its bounding box touches, in draw order; bands are rasterized in
// parallel, each drawing its triangles in order. Every pixel therefore sees the same
// sequence of fragments for any thread count.
#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>
#include <rlab/raster/barycentric.h>
#include <rlab/raster/pipeline.h>

#include <algorithm>
#include <cassert>
#include <cstdint>

namespace rlab::raster {

namespace {

constexpr int kBandRows = 16;
// Bounding-box pixels from which a painter triangle defers its fragments (see above): a
// back face from 16, a front face from 1024.
constexpr int64_t kDeferAreaBack = 16, kDeferAreaFront = 1024;
// ids bit: a screen triangle index awaiting the resolve (scene ids and screen indices stay
// below 2^31: such a scene would need hundreds of GB).
constexpr uint32_t kDeferred = 0x80000000u;
// The prefetches fetch a triangle's first, second and last cache lines.
static_assert(sizeof(ScreenTriangle) > 64 && sizeof(ScreenTriangle) <= 192);
constexpr int kSpanSolveWidth = 16;  // pixels; below it rows are scanned whole

// Depth values as stored. Unorm formats store round(d * (2^bits - 1)) (OpenGL's
// conversion), kept as an integer-valued float: exact up to 2^24.
template <DepthFormat F>
struct DepthStore {
  static constexpr bool kReversed = F == DepthFormat::float32_reversed;
  static constexpr float kScale = depth_scale(F);
  static constexpr float kClear = kReversed ? 0.0f : kScale;
  static float quantize(float d) {
    if constexpr (F == DepthFormat::unorm24 || F == DepthFormat::unorm16)
      return std::nearbyint(d * kScale);
    else
      return d;
  }
  static bool closer(float a, float b) { return kReversed ? a > b : a < b; }
};

struct BandCounters {
  uint64_t tested = 0, inside = 0, passed = 0, failed = 0, covered = 0;
  bool deferred = false;  // some fragment awaits the resolve
};

// The columns of each of a band's rows that may hold a deferred fragment: the union of the
// deferred triangles' bounding boxes, row by row. The resolve scans these alone, not the
// whole band (a mesh covering a third of the screen left it reading every pixel to find
// the few it resolves: a quarter of the painter's draw on fandisk).
struct DeferredColumns {
  int lo[kBandRows], hi[kBandRows];  // hi < lo: none
  void clear() {
    for (int r = 0; r < kBandRows; ++r) lo[r] = INT32_MAX, hi[r] = -1;
  }
  void add(int y0, int y1, int x0, int x1) {  // rows y0..y1 of the band (absolute), x0..x1
    for (int y = y0; y <= y1; ++y) {
      const int r = y % kBandRows;
      lo[r] = std::min(lo[r], x0);
      hi[r] = std::max(hi[r], x1);
    }
  }
};

struct Target {
  int width;
  float* depth;
  uint32_t* ids;  // deferred: kDeferred | the screen triangle index, until the resolve
  Vec2* bary;     // written by the fragments, or by the resolve for deferred ones
  float* writes;  // optional: fragments written per pixel
};

// Edge i runs from vertex i+1 to vertex i+2, so E_i is proportional to the barycentric
// weight of vertex i: lambda_i = E_i / area2. E_i at the centre of pixel column x0, row y
// (24.8 units, exact in int64).
struct Edges {
  int64_t ax[3], ay[3], dx[3], dy[3];
  void set(const ScreenTriangle& t) {
    for (int i = 0; i < 3; ++i) {
      const int a = (i + 1) % 3, b = (i + 2) % 3;
      ax[i] = t.x[a];
      ay[i] = t.y[a];
      dx[i] = int64_t(t.x[b]) - t.x[a];
      dy[i] = int64_t(t.y[b]) - t.y[a];
    }
  }
  int64_t at(int i, int x, int y) const {
    const int64_t px = int64_t(x) * kSubpixelScale + kSubpixelScale / 2;
    const int64_t py = int64_t(y) * kSubpixelScale + kSubpixelScale / 2;
    return dx[i] * (py - ay[i]) - dy[i] * (px - ax[i]);
  }
};

Vec2 corner(const ScreenTriangle& t, int k) {
  return {float(t.x[k]) / kSubpixelScale, float(t.y[k]) / kSubpixelScale};
}

// The screen-space barycentric weights at pixel (x, y)'s centre, as the inside test took
// them; e holds E_i there (edge-function test).
template <InsideTest Inside>
Vec3 screen_lambda(const ScreenTriangle& t, const int64_t e[3], int x, int y) {
  if constexpr (Inside == InsideTest::edge_function)
    return Vec3(float(e[0]), float(e[1]), float(e[2])) * (1.0f / float(t.area2));
  else
    return barycentric_lecture({float(x) + 0.5f, float(y) + 0.5f}, corner(t, 0), corner(t, 1), corner(t, 2));
}

// How a screen triangle's corners map to its scene triangle's. Not clipped, they are the
// scene triangle's own vertices: bary[] holds the unit vectors, in scene order or with
// corners 1 and 2 swapped (setup makes every area positive), and b = w_0 bary[0] + w_1
// bary[1] + w_2 bary[2] is w permuted, exactly (each sum adds exact zeros to one finite
// weight >= 0). Clipped triangles and BSP pieces take the general sum.
enum class Corners { scene, swapped, general };

Corners corner_map(const ScreenTriangle& t) {
  const Vec3 e0(1, 0, 0), e1(0, 1, 0), e2(0, 0, 1);
  if (t.bary[0] != e0) return Corners::general;
  if (t.bary[1] == e1 && t.bary[2] == e2) return Corners::scene;
  if (t.bary[1] == e2 && t.bary[2] == e1) return Corners::swapped;
  return Corners::general;
}

// (a / d, b / d) in one SIMD division: IEEE division lane by lane, so the same floats as
// two scalar divisions, in the time of one (the fragment loop's costliest instruction).
[[gnu::always_inline]] inline Vec2 divide_both(float a, float b, float d) {
  using Float4 = float __attribute__((vector_size(16)));
  const Float4 q = Float4{a, b, 0.0f, 0.0f} / Float4{d, d, 1.0f, 1.0f};
  return {q[0], q[1]};
}

// Barycentrics (b1, b2) in the scene triangle from the screen weights: perspective-correct
// (weights over w, renormalised) or affine.
[[gnu::always_inline]] inline Vec2 scene_bary(const ScreenTriangle& t, Corners corners, Vec3 lambda,
                                             bool perspective) {
  Vec3 w = lambda;
  if (perspective) {
    w *= Vec3(t.inv_w[0], t.inv_w[1], t.inv_w[2]);
    const float sum = w.x + w.y + w.z;
    if (corners == Corners::scene) return divide_both(w.y, w.z, sum);
    if (corners == Corners::swapped) return divide_both(w.z, w.y, sum);
    w /= sum;
  } else {
    if (corners == Corners::scene) return {w.y, w.z};
    if (corners == Corners::swapped) return {w.z, w.y};
  }
  const Vec3 b = w.x * t.bary[0] + w.y * t.bary[1] + w.z * t.bary[2];
  return {b.y, b.z};
}

constexpr int kResolveAhead = 12;  // pixels
constexpr int kResolveSkip = 8;    // pixels

// Rows y0..y1: each pixel holding kDeferred | screen triangle index gets that triangle's id,
// barycentrics and stored depth at the pixel centre (the same float operations as
// draw_rows, so the same values). Pixels written directly, and the background, are left.
template <InsideTest Inside, DepthFormat Format>
void resolve_rows(const ScreenTriangles& triangles, bool perspective, int y0, int y1,
                  const DeferredColumns& columns, int width, uint32_t* ids, Vec2* bary, float* depth) {
  // kDeferred set and not the background (all ones): one unsigned compare.
  auto deferred = [](uint32_t stored) { return stored - kDeferred < kBackgroundId - kDeferred; };
  uint32_t current = kBackgroundId;
  const ScreenTriangle* t = nullptr;
  Corners corners = Corners::general;
  Edges edges{};
  for (int y = y0; y <= y1; ++y) {
    const size_t row = size_t(y) * size_t(width);
    int64_t e[3] = {0, 0, 0};
    int e_x = -2;  // the column e holds E_i for
    // Outside these columns no pixel of the row is deferred.
    const int x_lo = columns.lo[y % kBandRows], x_hi = std::min(width - 1, columns.hi[y % kBandRows]);
    for (int x = x_lo; x <= x_hi; ++x) {
      const size_t i = row + size_t(x);
      if (x + kResolveAhead <= x_hi && deferred(ids[i + kResolveAhead])) {  // fetch it now
        const char* p = reinterpret_cast<const char*>(&triangles[ids[i + kResolveAhead] & ~kDeferred]);
        __builtin_prefetch(p);
        __builtin_prefetch(p + 64);
        __builtin_prefetch(p + sizeof(ScreenTriangle) - 1);
      }
      if (!deferred(ids[i])) {
        // Past runs of pixels written directly or left to the background, kResolveSkip at a
        // time (eight compares OR-ed, one branch): the columns of a band's back faces hold
        // mostly front faces written over them.
        while (x + kResolveSkip <= x_hi) {
          bool any = false;
          for (int k = 1; k <= kResolveSkip; ++k) any |= deferred(ids[row + size_t(x + k)]);
          if (any) break;
          x += kResolveSkip;
        }
        continue;
      }
      const uint32_t index = ids[i] & ~kDeferred;
      if (index != current) {  // neighbours mostly kept the same triangle
        current = index;
        t = &triangles[index];
        corners = corner_map(*t);
        edges.set(*t);
        e_x = -2;
      }
      if (e_x == x - 1) {  // one pixel right: E_i - dy_i * 256, exact as in draw_rows
        for (int k = 0; k < 3; ++k) e[k] -= edges.dy[k] * kSubpixelScale;
      } else {
        for (int k = 0; k < 3; ++k) e[k] = edges.at(k, x, y);
      }
      e_x = x;
      const Vec3 lambda = screen_lambda<Inside>(*t, e, x, y);
      depth[i] = DepthStore<Format>::quantize(lambda.x * t->z[0] + lambda.y * t->z[1] + lambda.z * t->z[2]);
      bary[i] = scene_bary(*t, corners, lambda, perspective);
      ids[i] = t->id;
    }
  }
}

// floor(a / b) for b > 0.
int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// The steps k in [0, last] along a row (E_i(k) = e_i - dy_i 256 k) where all three
// E_i + bias_i >= 0; false when there are none. Sets x_first, x_last (offsets from x_first
// on entry, the row's first column).
bool inside_span(const int64_t e[3], const int64_t dy[3], const int64_t bias[3], int last,
                 int& x_first, int& x_last) {
  int64_t lo = 0, hi = last;
  for (int i = 0; i < 3; ++i) {
    const int64_t c = e[i] + bias[i], step = dy[i] * kSubpixelScale;
    if (step > 0) hi = std::min(hi, floor_div(c, step));         // decreasing: c - step k >= 0
    else if (step < 0) lo = std::max(lo, -floor_div(c, -step));  // increasing: k >= -c / -step
    else if (c < 0) return false;
  }
  if (lo > hi) return false;
  const int x0 = x_first;
  x_first = x0 + int(lo);
  x_last = x0 + int(hi);
  return true;
}

template <InsideTest Inside, DepthFormat Format, DepthTest Test>
void draw_rows(const ScreenTriangle& t, uint32_t index, int y0, int y1, bool perspective,
               Target& target, BandCounters& k, DeferredColumns& columns) {
  using Store = DepthStore<Format>;
  // Set up the triangle once: edge functions, top-left fill-rule biases, 1 / area, corners.
  Edges edges;
  edges.set(t);
  int64_t bias[3];
  for (int i = 0; i < 3; ++i)
    bias[i] = is_top_left_edge(t.x[(i + 1) % 3], t.y[(i + 1) % 3], t.x[(i + 2) % 3], t.y[(i + 2) % 3]) ? 0 : -1;
  const float inv_area = 1.0f / float(t.area2);
  const Vec2 p1 = corner(t, 0), p2 = corner(t, 1), p3 = corner(t, 2);
  const Corners corners = corner_map(t);
  // The buffers and counters in locals: stores to the buffers cannot then be taken as
  // changing them, and they stay in registers across the fragments.
  float* const depth = target.depth;
  uint32_t* const ids = target.ids;
  Vec2* const bary = target.bary;
  float* const writes = target.writes;
  uint64_t tested = 0, inside = 0, passed = 0, failed = 0, covered = 0;

  // Every covered pixel centre of rows y0..y1, in order: fragment(i, lambda) with i the
  // pixel's index and lambda its screen-space weights.
  auto scan = [&](auto fragment) {
    for (int y = y0; y <= y1; ++y) {
      int64_t e[3];
      for (int i = 0; i < 3; ++i) e[i] = edges.at(i, t.min_x, y);
      const size_t row = size_t(y) * size_t(target.width);
      // E_i(x + 1, y) = E_i(x, y) - dy_i * 256: one pixel step in 24.8 units.
      const int64_t sx0 = edges.dy[0] * kSubpixelScale, sx1 = edges.dy[1] * kSubpixelScale,
                    sx2 = edges.dy[2] * kSubpixelScale;
      int x_first = t.min_x, x_last = t.max_x;
      tested += uint64_t(x_last - x_first + 1);  // the bounding box's pixels of this row
      if constexpr (Inside == InsideTest::edge_function) {
        // The columns where every E_i + bias_i >= 0, solved exactly in integers, so the
        // loop visits the covered span only (the test below still decides each pixel).
        // Narrow rows are cheaper to scan than three 64-bit divisions.
        if (x_last - x_first >= kSpanSolveWidth &&
            !inside_span(e, edges.dy, bias, x_last - x_first, x_first, x_last))
          continue;
        for (int i = 0; i < 3; ++i) e[i] -= edges.dy[i] * kSubpixelScale * (x_first - t.min_x);
      }
      for (int x = x_first; x <= x_last; ++x, e[0] -= sx0, e[1] -= sx1, e[2] -= sx2) {
        Vec3 lambda;
        if constexpr (Inside == InsideTest::edge_function) {
          if (((e[0] + bias[0]) | (e[1] + bias[1]) | (e[2] + bias[2])) < 0) continue;
          lambda = Vec3(float(e[0]), float(e[1]), float(e[2])) * inv_area;
        } else {
          lambda = barycentric_lecture({float(x) + 0.5f, float(y) + 0.5f}, p1, p2, p3);
          if (!(lambda.x >= 0.0f && lambda.y >= 0.0f && lambda.z >= 0.0f)) continue;
        }
        inside++;
        fragment(row + size_t(x), lambda);
      }
    }
  };
  auto depth_at = [&](Vec3 lambda) { return lambda.x * t.z[0] + lambda.y * t.z[1] + lambda.z * t.z[2]; };
  // Every fragment with its depth and barycentrics: the depth test's, and the painters' for
  // small triangles. Depth outside [near, far] is the far-plane clip, per pixel.
  auto direct = [&](size_t i, Vec3 lambda) {
    const float z = depth_at(lambda);
    if (!(z >= 0.0f && z <= 1.0f)) return;
    const float q = Store::quantize(z);
    if constexpr (Test == DepthTest::less) {
      if (!Store::closer(q, depth[i])) {
        failed++;
        return;
      }
    }
    passed++;
    if constexpr (Test == DepthTest::always) covered += ids[i] == kBackgroundId;  // first paint
    depth[i] = q;
    ids[i] = t.id;
    bary[i] = scene_bary(t, corners, lambda, perspective);
    if (writes) writes[i] += 1.0f;
  };
  // Draw the fragments: directly, or (a large triangle without a depth test) deferred to the
  // band's resolve.
  const bool defer = Test == DepthTest::always &&
                     int64_t(t.max_x - t.min_x + 1) * int64_t(t.max_y - t.min_y + 1) >=
                         (t.front_facing ? kDeferAreaFront : kDeferAreaBack);
  if (!defer) {
    scan(direct);
  } else {
    // A large triangle without a depth test: its fragments store only its index (the
    // resolve computes the last one's attributes). Their depth is still needed for the
    // [near, far] clip unless every vertex is inside with a margin: the edge-function weights
    // are >= 0 and sum to 1 within 4 float ulps, so z then stays in [0, 1].
    k.deferred = true;
    columns.add(y0, y1, t.min_x, t.max_x);
    const uint32_t deferred_index = kDeferred | index;
    const bool clip_each = Inside != InsideTest::edge_function ||
                           !(std::min({t.z[0], t.z[1], t.z[2]}) >= 0.0f &&
                             std::max({t.z[0], t.z[1], t.z[2]}) <= 1.0f - 1e-6f);
    scan([&](size_t i, Vec3 lambda) {
      if (clip_each) {
        const float z = depth_at(lambda);
        if (!(z >= 0.0f && z <= 1.0f)) return;
      }
      passed++;
      covered += ids[i] == kBackgroundId;  // first paint
      ids[i] = deferred_index;
      if (writes) writes[i] += 1.0f;
    });
  }
  // Store the counters, once per triangle.
  k.tested += tested;
  k.inside += inside;
  k.passed += passed;
  k.failed += failed;
  k.covered += covered;
}

using DrawFunction = void (*)(const ScreenTriangle&, uint32_t, int, int, bool, Target&, BandCounters&,
                             DeferredColumns&);

template <InsideTest Inside, DepthTest Test>
DrawFunction pick_format(DepthFormat f) {
  switch (f) {
    case DepthFormat::unorm24: return draw_rows<Inside, DepthFormat::unorm24, Test>;
    case DepthFormat::unorm16: return draw_rows<Inside, DepthFormat::unorm16, Test>;
    case DepthFormat::float32_reversed: return draw_rows<Inside, DepthFormat::float32_reversed, Test>;
    default: return draw_rows<Inside, DepthFormat::float32, Test>;
  }
}

// One function pointer per frame (not per pixel) picks the instantiation.
DrawFunction pick(const RasterOptions& o) {
  bool edge = o.inside == InsideTest::edge_function;
  if (o.depth_test == DepthTest::less)
    return edge ? pick_format<InsideTest::edge_function, DepthTest::less>(o.depth)
                : pick_format<InsideTest::barycentric, DepthTest::less>(o.depth);
  return edge ? pick_format<InsideTest::edge_function, DepthTest::always>(o.depth)
              : pick_format<InsideTest::barycentric, DepthTest::always>(o.depth);
}

using ResolveFunction = void (*)(const ScreenTriangles&, bool, int, int, const DeferredColumns&, int,
                                 uint32_t*, Vec2*, float*);

template <InsideTest Inside>
ResolveFunction pick_resolve_format(DepthFormat f) {
  switch (f) {
    case DepthFormat::unorm24: return resolve_rows<Inside, DepthFormat::unorm24>;
    case DepthFormat::unorm16: return resolve_rows<Inside, DepthFormat::unorm16>;
    case DepthFormat::float32_reversed: return resolve_rows<Inside, DepthFormat::float32_reversed>;
    default: return resolve_rows<Inside, DepthFormat::float32>;
  }
}

ResolveFunction pick_resolve(const RasterOptions& o) {
  return o.inside == InsideTest::edge_function ? pick_resolve_format<InsideTest::edge_function>(o.depth)
                                               : pick_resolve_format<InsideTest::barycentric>(o.depth);
}

float clear_value(DepthFormat f) {
  switch (f) {
    case DepthFormat::unorm24: return DepthStore<DepthFormat::unorm24>::kClear;
    case DepthFormat::unorm16: return DepthStore<DepthFormat::unorm16>::kClear;
    case DepthFormat::float32_reversed: return 0.0f;
    default: return 1.0f;
  }
}

// order is 0, 1, ..., order.size() - 1 (and no longer than the triangles).
bool is_prefix_order(const std::vector<uint32_t>& order, size_t triangles) {
  if (order.size() > triangles) return false;
  // OR-ed differences, 1024 at a time (a loop the compiler vectorises, where an exit at
  // the first mismatch kept it to one element a step): the naive painter's order is the
  // identity, so the scan usually runs to the end.
  constexpr size_t kBlock = 1024;
  for (size_t k0 = 0; k0 < order.size(); k0 += kBlock) {
    const size_t k1 = std::min(order.size(), k0 + kBlock);
    uint32_t differ = 0;
    for (size_t k = k0; k < k1; ++k) differ |= order[k] ^ uint32_t(k);
    if (differ) return false;
  }
  return true;
}

// Drawing in a given order (the painters): the triangles gathered into it once (into
// `ordered`), so that binning and drawing read them in sequence (a depth-sorted order jumps
// around memory). No order, or one that is 0, 1, 2, ... (the naive painter's, which
// projects its triangles sorted): the geometry's triangles as they are.
const ScreenTriangles& in_draw_order(const ScreenGeometry& geometry, const std::vector<uint32_t>* order,
                                     int threads, ScreenTriangles& ordered) {
  if (!order || is_prefix_order(*order, geometry.triangles.size())) return geometry.triangles;
  ordered.resize(order->size());
  const int64_t n = int64_t(order->size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t k = 0; k < n; ++k) ordered[size_t(k)] = geometry.triangles[(*order)[size_t(k)]];
  return ordered;
}

// The first `count` triangles binned into bands of kBandRows rows, each band's list in draw order.
std::vector<std::vector<uint32_t>> bin_into_bands(const ScreenTriangles& triangles, size_t count,
                                                  int band_count) {
  std::vector<std::vector<uint32_t>> bands(static_cast<size_t>(band_count));
  for (uint32_t index = 0; index < uint32_t(count); ++index) {
    const ScreenTriangle& t = triangles[index];
    for (int b = t.min_y / kBandRows; b <= t.max_y / kBandRows; ++b) bands[size_t(b)].push_back(index);
  }
  return bands;
}

// The set-up's counters plus every band's (pixels_covered: the painters only).
Counters sum_counters(const Counters& setup, const std::vector<BandCounters>& bands, bool painter) {
  Counters k = setup;
  for (const BandCounters& c : bands) {
    if (painter) k.pixels_covered += c.covered;
    k.pixels_tested += c.tested;
    k.pixels_inside += c.inside;
    k.depth_passed += c.passed;
    k.depth_failed += c.failed;
  }
  return k;
}

}  // namespace

void rasterize(const ScreenGeometry& geometry, const RasterOptions& options, Frame& frame) {
  auto t0 = Clock::now();
  const int w = geometry.width, h = geometry.height;
  const int threads = thread_count(options.threads);
  assert(geometry.triangles.size() < kDeferred);  // the deferred flag's bit is free
  frame.width = w;
  frame.height = h;
  // Allocated here, cleared by each band below (in parallel, while the band is in cache).
  frame.depth = DepthImage::uninitialized(w, h);
  frame.depth_clear = depth_is_reversed(options.depth) ? 0.0f : 1.0f;
  frame.ids = IdImage::uninitialized(w, h);
  frame.bary = Image<Vec2>::uninitialized(w, h);
  if (options.writes) *options.writes = DepthImage::uninitialized(w, h);
  const float depth_clear = clear_value(options.depth);

  // Gather the triangles in draw order, then bin them into bands in that order.
  ScreenTriangles ordered;
  const size_t draw_count = options.order ? options.order->size() : geometry.triangles.size();
  const ScreenTriangles& triangles = in_draw_order(geometry, options.order, threads, ordered);
  const int band_count = (h + kBandRows - 1) / kBandRows;
  const std::vector<std::vector<uint32_t>> bands = bin_into_bands(triangles, draw_count, band_count);

  const DrawFunction draw = pick(options);
  const bool perspective = options.interpolation == Interpolation::perspective;
  std::vector<BandCounters> counters(static_cast<size_t>(band_count));
  Target target{w, frame.depth.pixels.data(), frame.ids.pixels.data(), frame.bary.pixels.data(),
                options.writes ? options.writes->pixels.data() : nullptr};
  const bool painter = options.depth_test == DepthTest::always;
  const ResolveFunction resolve = pick_resolve(options);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int b = 0; b < band_count; ++b) {
    Target local = target;
    const int band_y0 = b * kBandRows, band_y1 = std::min(h - 1, band_y0 + kBandRows - 1);
    const size_t first = size_t(band_y0) * size_t(w), last = size_t(band_y1 + 1) * size_t(w);
    std::fill(local.depth + first, local.depth + last, depth_clear);
    std::fill(local.ids + first, local.ids + last, kBackgroundId);
    std::fill(local.bary + first, local.bary + last, Vec2(0.0f));
    if (local.writes) std::fill(local.writes + first, local.writes + last, 0.0f);
    // A band's triangles lie scattered through the array (every band takes its share of
    // each part of the mesh), a pattern the hardware prefetcher does not follow: fetch a few
    // triangles ahead.
    const std::vector<uint32_t>& list = bands[size_t(b)];
    // The band's counters on this thread's stack, stored once at the end: neighbouring
    // entries of `counters` share a cache line, and the two threads draw neighbouring
    // bands, so adding to them per triangle bounced the line between the cores.
    BandCounters band_counters;
    DeferredColumns columns;
    columns.clear();
    constexpr size_t kAhead = 8;
    for (size_t k = 0; k < list.size(); ++k) {
      if (k + kAhead < list.size()) {
        const char* next = reinterpret_cast<const char*>(&triangles[list[k + kAhead]]);
        __builtin_prefetch(next);
        __builtin_prefetch(next + sizeof(ScreenTriangle) - 1);  // the last of its 2 or 3 lines
        __builtin_prefetch(next + 64);
      }
      const ScreenTriangle& t = triangles[list[k]];
      draw(t, list[k], std::max(band_y0, t.min_y), std::min(band_y1, t.max_y), perspective, local,
           band_counters, columns);
    }
    counters[size_t(b)] = band_counters;
    if (band_counters.deferred)
      resolve(triangles, perspective, band_y0, band_y1, columns, w, local.ids, local.bary, local.depth);
    if (options.band_done) options.band_done(band_y0, band_y1);
  }

  // Decode the stored depth to [0, 1].
  const float scale = depth_scale(options.depth);
  if (scale != 1.0f)
    for (float& d : frame.depth.pixels) d /= scale;

  frame.counters = sum_counters(geometry.counters, counters, painter);
  frame.times.vertex_ms = geometry.vertex_ms;
  frame.times.setup_ms = geometry.setup_ms;
  frame.times.raster_ms = ms_since(t0);
}

}  // namespace rlab::raster
