// Back-to-front drawing, overdraw and the z-buffer comparison shared by the painters
// (painter_frame.h). Source: lecture 8, "Painter's Algorithm", "Depth-Buffer Algorithm".
#include <rlab/painter/painter_frame.h>

#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>
#include <rlab/painter/depth_cycles.h>
#include <rlab/painter/depth_order.h>
#include <rlab/raster/barycentric.h>
#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>
#include <type_traits>

namespace rlab::painter {

namespace {

raster::RasterOptions base_options(const RenderSettings& settings) {
  raster::RasterOptions o;
  o.inside = settings.inside;
  o.depth = settings.depth;
  o.interpolation = settings.interpolation;
  o.threads = settings.threads;
  return o;
}

// The rasterizer's own inside test and depth for screen triangle t at pixel (x, y)
// (rasterize.cpp, edge-function path, same float operations), decoded as Frame::depth is.
bool depth_at(const raster::ScreenTriangle& t, int x, int y, DepthFormat format, float& depth) {
  if (x < t.min_x || x > t.max_x || y < t.min_y || y > t.max_y) return false;
  const int64_t px = int64_t(x) * raster::kSubpixelScale + raster::kSubpixelScale / 2;
  const int64_t py = int64_t(y) * raster::kSubpixelScale + raster::kSubpixelScale / 2;
  int64_t e[3];
  for (int i = 0; i < 3; ++i) {
    int a = (i + 1) % 3, b = (i + 2) % 3;
    int64_t dx = int64_t(t.x[b]) - t.x[a], dy = int64_t(t.y[b]) - t.y[a];
    int64_t bias = is_top_left_edge(t.x[a], t.y[a], t.x[b], t.y[b]) ? 0 : -1;
    e[i] = dx * (py - t.y[a]) - dy * (px - t.x[a]);
    if (e[i] + bias < 0) return false;
  }
  const float inv_area = 1.0f / float(t.area2);
  Vec3 lambda = Vec3(float(e[0]), float(e[1]), float(e[2])) * inv_area;
  float z = lambda.x * t.z[0] + lambda.y * t.z[1] + lambda.z * t.z[2];
  float scale = depth_scale(format);
  if (scale != 1.0f) z = std::nearbyint(z * scale) / scale;
  depth = z;
  return true;
}

}  // namespace

Frame draw_in_order(const raster::ScreenGeometry& geometry, const std::vector<uint32_t>& order,
                    const RenderSettings& settings) {
  Frame frame;
  draw_in_order(geometry, order, settings, {}, frame);
  return frame;
}

void draw_in_order(const raster::ScreenGeometry& geometry, const std::vector<uint32_t>& order,
                   const RenderSettings& settings, std::function<void(int, int)> band_done,
                   Frame& frame) {
  auto t0 = Clock::now();
  raster::RasterOptions o = base_options(settings);
  o.depth_test = raster::DepthTest::always;
  o.order = &order;
  o.band_done = std::move(band_done);
  DepthImage writes;
  if (settings.diagnostic_maps) o.writes = &writes;
  raster::rasterize(geometry, o, frame);
  frame.extra["draw_ms"] = ms_since(t0);
  frame.extra["triangles_drawn"] = double(order.size());
  // Fragments written over pixels covered (counted at each pixel's first paint): every fragment
  // passes, there is no depth test.
  const double visible = double(frame.counters.pixels_covered);
  frame.extra["overdraw_ratio"] = visible > 0 ? double(frame.counters.depth_passed) / visible : 0.0;
  if (o.writes) frame.maps["overdraw"] = std::move(writes);
}

ZbufferComparison compare_with_zbuffer(const Frame& painter, const raster::ScreenGeometry& painted,
                                       const raster::ScreenGeometry& original,
                                       const RenderSettings& settings) {
  auto t0 = Clock::now();
  Frame z;
  raster::rasterize(original, base_options(settings), z);
  // Screen triangles of each scene id (they come in id order).
  uint32_t max_id = 0;
  for (const raster::ScreenTriangle& t : original.triangles) max_id = std::max(max_id, t.id + 1);
  std::vector<uint32_t> first(size_t(max_id) + 1, 0);
  for (const raster::ScreenTriangle& t : original.triangles) first[t.id + 1]++;
  for (size_t i = 0; i < max_id; ++i) first[i + 1] += first[i];

  // The painted screen triangles (pieces) of each scene id, grouped by id.
  std::vector<uint32_t> painted_first(size_t(max_id) + 1, 0), painted_index(painted.triangles.size());
  for (const raster::ScreenTriangle& t : painted.triangles)
    if (t.id < max_id) painted_first[t.id + 1]++;
  for (size_t i = 0; i < max_id; ++i) painted_first[i + 1] += painted_first[i];
  {
    std::vector<uint32_t> fill(painted_first.begin(), painted_first.end() - 1);
    for (uint32_t i = 0; i < uint32_t(painted.triangles.size()); ++i)
      if (painted.triangles[i].id < max_id) painted_index[fill[painted.triangles[i].id]++] = i;
  }

  ZbufferComparison c;
  const int w = z.width, h = z.height;
  const int threads = thread_count(settings.threads);
  uint64_t covered = 0, wrong = 0, equal = 0, edge = 0, crossing = 0;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 8) reduction(+ : covered, wrong, equal, edge, crossing)
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      uint32_t pid = painter.ids.pixels[i], zid = z.ids.pixels[i];
      if (pid == kBackgroundId || zid == kBackgroundId) continue;
      covered++;
      if (pid == zid) continue;
      // The painter's triangle as the z-buffer rasterized it: does it cover the pixel, at
      // what stored depth?
      int64_t pk = -1, zk = -1;
      float d = 0, dz = 0;
      if (pid < max_id)
        for (uint32_t k = first[pid]; k < first[pid + 1] && pk < 0; ++k)
          if (depth_at(original.triangles[k], x, y, settings.depth, d)) pk = k;
      for (uint32_t k = first[zid]; k < first[zid + 1] && zk < 0; ++k)
        if (depth_at(original.triangles[k], x, y, settings.depth, dz)) zk = k;
      // Does the z-buffer's triangle reach this pixel in the painter's own pieces?
      bool z_painted = false;
      float unused = 0;
      for (uint32_t k = painted_first[zid]; k < painted_first[zid + 1] && !z_painted; ++k)
        z_painted = depth_at(painted.triangles[painted_index[k]], x, y, settings.depth, unused);
      if (pk < 0 || !z_painted) {
        edge++;  // a piece's edge spilled over the pixel centre, or a crack between pieces
      } else if (d == z.depth.pixels[i]) {
        equal++;
      } else if (zk < 0) {
        wrong++;
      } else {
        ProjectedTriangle a = projected(original.triangles[size_t(pk)]);
        ProjectedTriangle b = projected(original.triangles[size_t(zk)]);
        double gap = nearness_gap(a, b, x + 0.5, y + 0.5);
        double scale = std::max({std::abs(a.inv_w[0]), std::abs(a.inv_w[1]), std::abs(a.inv_w[2]),
                                 std::abs(b.inv_w[0]), std::abs(b.inv_w[1]), std::abs(b.inv_w[2])});
        if (std::abs(gap) <= kNearnessTolerance * scale) equal++;  // same plane within rounding
        else if (crossing_distance(a, b, x + 0.5, y + 0.5) <= kSnapTolerancePixels) crossing++;
        else wrong++;
      }
    }
  }
  c.covered = covered;
  c.wrong = wrong;
  c.equal_depth = equal;
  c.edge = edge;
  c.crossing = crossing;
  c.ms = ms_since(t0);
  return c;
}

void add_comparison(const ZbufferComparison& c, Frame& frame) {
  frame.extra["covered_pixels"] = double(c.covered);
  frame.extra["wrong_pixels"] = double(c.wrong);
  frame.extra["equal_depth_pixels"] = double(c.equal_depth);
  frame.extra["edge_pixels"] = double(c.edge);
  frame.extra["crossing_pixels"] = double(c.crossing);
  frame.extra["compare_ms"] = c.ms;
}

Frame finish_painter(PainterPlan plan, const raster::ScreenGeometry& original, const Scene& scene,
                     const WorldGeometry& world, const Camera& camera, const RenderSettings& settings,
                     bool analyze) {
  Frame frame;
  std::optional<BandShader> shader;  // false: msaa shades itself
  if (settings.shade)
    shader.emplace(scene, world, camera, settings, frame, plan.geometry.width, plan.geometry.height);
  draw_in_order(plan.geometry, plan.order, settings, shader ? shader->band_done() : nullptr, frame);
  if (shader) {
    shader->finish(frame);
    frame.extra["draw_ms"] -= frame.times.shade_ms;  // the draw alone
  }
  frame.times.total_ms = plan.plan_ms + frame.times.raster_ms + frame.times.shade_ms;
  for (auto& [key, value] : plan.extra) frame.extra[key] = value;
  if (analyze) {
    add_comparison(compare_with_zbuffer(frame, plan.geometry, original, settings), frame);
    add_cycle_report(original, find_depth_cycles(original, settings.threads), settings, frame);
  }
  return frame;
}

namespace {

// Scratch arrays left uninitialised: every element is written before it is read.
using Scratch = std::vector<uint32_t, raster::UninitializedAllocator<uint32_t>>;

// Two interleaved chains over 0..n-1 (the first half and the second), so that consecutive
// triangles' close depths do not wait on one bucket count's previous increment. Counts
// bucket_of(i) for each half, then makes the counts each half's first positions in every
// bucket, the second half's after the first's: a scatter in index order within each half is
// then stable.
template <class BucketOf>
inline void two_chain_offsets(size_t n, size_t buckets, const BucketOf& bucket_of, uint32_t* count_a,
                              uint32_t* count_b) {
  const size_t h = n / 2;
  std::fill(count_a, count_a + buckets, 0u);
  std::fill(count_b, count_b + buckets, 0u);
  for (size_t i = 0; i < h; ++i) {
    count_a[bucket_of(i)]++;
    count_b[bucket_of(h + i)]++;
  }
  if (n & 1) count_b[bucket_of(n - 1)]++;
  uint32_t sum = 0;
  for (size_t b = 0; b < buckets; ++b) {
    const uint32_t a = count_a[b], c = count_b[b];
    count_a[b] = sum;
    count_b[b] = sum + a;
    sum += a + c;
  }
}

// put(count, i) for every i, the two halves interleaved, with their own offsets.
template <class Put>
inline void two_chain_scatter(size_t n, uint32_t* count_a, uint32_t* count_b, const Put& put) {
  const size_t h = n / 2;
  for (size_t i = 0; i < h; ++i) {
    put(count_a, i);
    put(count_b, h + i);
  }
  if (n & 1) put(count_b, n - 1);
}

// One stable counting pass on the digit (key >> shift) & mask. The input is split into
// two halves counted and scattered as two interleaved chains: consecutive triangles of a
// mesh have close depths, so consecutive keys often fall in the same bucket, and one chain
// would wait on each count's previous increment (a store-to-load round trip per key). The
// second half's offsets start after the first half's in every bucket, so the pass stays
// stable. KeyIn void: the first pass, the keys are source(i) - lo and the index is i
// itself (no arrays read). KeyOut void: no keys stored; else each key is stored shifted
// right by store_shift, as a KeyOut (the digits the later passes still need).
template <class KeyIn, class KeyOut, class Source>
void radix_pass(const Source& source, const KeyIn* key_in, const uint32_t* index_in, uint32_t lo,
                size_t n, int shift, uint32_t mask, uint32_t* count_a, uint32_t* count_b,
                KeyOut* key_out, int store_shift, uint32_t* index_out) {
  constexpr bool first = std::is_same_v<KeyIn, void>;
  auto key = [&](size_t i) {
    if constexpr (first)
      return uint32_t(source(i) - lo);
    else
      return uint32_t(key_in[i]);
  };
  auto index = [&](size_t i) {
    if constexpr (first)
      return uint32_t(i);
    else
      return index_in[i];
  };
  two_chain_offsets(n, size_t(mask) + 1, [&](size_t i) { return (key(i) >> shift) & mask; }, count_a, count_b);
  two_chain_scatter(n, count_a, count_b, [&](uint32_t* count, size_t i) {
    const uint32_t k = key(i);
    const uint32_t pos = count[(k >> shift) & mask]++;
    if constexpr (!std::is_same_v<KeyOut, void>) key_out[pos] = KeyOut(k >> store_shift);
    index_out[pos] = index(i);
  });
}

// The two passes of a 2-digit sort with the high digit and the index packed in one word
// between them: as radix_pass, two interleaved chains, the second half's offsets after the
// first half's in every bucket (stable). The first sorts on the low digit of source(i) - lo
// and stores (high digit << index_bits) | i; the second sorts those words on their high
// digit and stores the index.
template <class Source>
void packed_pass_low(const Source& source, uint32_t lo, size_t n, uint32_t mask, int index_bits,
                     uint32_t* count_a, uint32_t* count_b, uint32_t* packed_out) {
  const int width = 32 - index_bits;
  two_chain_offsets(n, size_t(mask) + 1, [&](size_t i) { return uint32_t(source(i) - lo) & mask; }, count_a, count_b);
  two_chain_scatter(n, count_a, count_b, [&](uint32_t* count, size_t i) {
    const uint32_t k = uint32_t(source(i) - lo);
    packed_out[count[k & mask]++] = ((k >> width) << index_bits) | uint32_t(i);
  });
}

inline void packed_pass_high(const uint32_t* packed, size_t n, int index_bits, uint32_t* count_a,
                             uint32_t* count_b, uint32_t* index_out) {
  const uint32_t index_mask = (uint32_t(1) << index_bits) - 1u;
  two_chain_offsets(n, size_t(1) << (32 - index_bits), [&](size_t i) { return packed[i] >> index_bits; }, count_a, count_b);
  two_chain_scatter(n, count_a, count_b, [&](uint32_t* count, size_t i) {
    const uint32_t p = packed[i];
    index_out[count[p >> index_bits]++] = p & index_mask;
  });
}

// The sort of n keys source(i) (descending_bits values) within [lo, hi].
template <class Source>
std::vector<uint32_t> sort_bits(const Source& source, size_t n, uint32_t lo, uint32_t hi) {
  // Only the bits in which the keys differ are sorted: k - lo has bit_width(hi - lo) bits
  // (at most 24 for positive depths within a factor of 2), split into as few digits of
  // at most 12 bits (two 16 KB histograms) as cover them. Each pass is stable, so equal
  // keys stay in index order.
  const int bits = n ? std::bit_width(hi - lo) : 0;
  const int passes = (bits + 11) / 12;
  const int width = passes ? (bits + passes - 1) / passes : 0;
  std::vector<uint32_t> sorted(n);
  if (passes == 0) {  // all keys equal (or none): index order
    for (size_t i = 0; i < n; ++i) sorted[i] = uint32_t(i);
    return sorted;
  }
  // As few arrays as the passes need, each written once per frame (on a VM a fresh page
  // costs a fault, which cost more than the sort itself, and the arrays are cold in cache
  // after a frame's buffers): the first pass reads the keys and the identity permutation
  // without storing them, the last stores no keys and writes its permutation straight into
  // the result.
  std::vector<uint32_t> count(size_t(2) << width);
  uint32_t* count_a = count.data();
  uint32_t* count_b = count_a + (size_t(1) << width);
  const uint32_t mask = (1u << width) - 1u;
  const void* no_keys = nullptr;
  if (passes == 1) {
    radix_pass<void, void>(source, no_keys, nullptr, lo, n, 0, mask, count_a, count_b, nullptr, 0,
                           sorted.data());
    return sorted;
  }
  Scratch index_b(n);
  const int index_bits = 32 - width;
  if (passes == 2 && uint64_t(n) <= (uint64_t(1) << index_bits)) {
    // The usual case (n up to 2^20 with 12-bit digits): the first pass stores each key's
    // high digit and its index packed in one word, (digit << index_bits) | i, so it writes
    // one array instead of two and the second pass reads one.
    packed_pass_low(source, lo, n, mask, index_bits, count_a, count_b, index_b.data());
    packed_pass_high(index_b.data(), n, index_bits, count_a, count_b, sorted.data());
    return sorted;
  }
  if (passes == 2) {  // more keys than a packed word indexes: the high digit apart, 16 bits
    std::vector<uint16_t, raster::UninitializedAllocator<uint16_t>> digit(n);
    radix_pass<void, uint16_t>(source, no_keys, nullptr, lo, n, 0, mask, count_a, count_b,
                               digit.data(), width, index_b.data());
    radix_pass<uint16_t, void>(source, digit.data(), index_b.data(), lo, n, 0, mask, count_a,
                               count_b, nullptr, 0, sorted.data());
    return sorted;
  }
  // Three passes: whole keys between them, index_b and `sorted` alternating so that the
  // last pass writes `sorted`.
  Scratch key_a(n), key_b(n);
  radix_pass<void, uint32_t>(source, no_keys, nullptr, lo, n, 0, mask, count_a, count_b,
                             key_b.data(), 0, sorted.data());
  radix_pass<uint32_t, uint32_t>(source, key_b.data(), sorted.data(), lo, n, width, mask, count_a,
                                 count_b, key_a.data(), 0, index_b.data());
  radix_pass<uint32_t, void>(source, key_a.data(), index_b.data(), lo, n, 2 * width, mask, count_a,
                             count_b, nullptr, 0, sorted.data());
  return sorted;
}

}  // namespace

std::vector<uint32_t> sort_descending(const std::vector<float>& keys) {
  uint32_t lo = ~0u, hi = 0;
  for (const float key : keys) {
    const uint32_t k = descending_bits(key);
    lo = std::min(lo, k);
    hi = std::max(hi, k);
  }
  return sort_bits([&](size_t i) { return descending_bits(keys[i]); }, keys.size(), lo, hi);
}

std::vector<uint32_t> sort_descending_bits(const DescendingKeys& keys) {
  return sort_bits([&](size_t i) { return keys.bits[i]; }, keys.bits.size(), keys.lo, keys.hi);
}

}  // namespace rlab::painter
