#include <rlab/panorama/photosphere.h>

#include <rlab/base/parallel.h>
#include <rlab/base/simd_dispatch.h>
#include <rlab/base/timing.h>
#include <rlab/texture/texture.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace rlab::pano {

ViewRays view_rays(const Camera& camera, int width, int height) {
  ViewRays r;
  r.forward = camera_forward(camera);
  r.right = camera_right(camera);
  r.up = camera_up(camera);
  r.tan_half = std::tan(glm::radians(camera.fov_y_degrees) * 0.5f);
  r.aspect = float(width) / float(height);
  r.step = 2.0f * r.tan_half / float(height);
  r.width = width;
  r.height = height;
  return r;
}

PixelRay pixel_ray(const ViewRays& r, int x, int y) {
  const float a = (2.0f * (float(x) + 0.5f) / float(r.width) - 1.0f) * r.tan_half * r.aspect;
  const float b = (1.0f - 2.0f * (float(y) + 0.5f) / float(r.height)) * r.tan_half;
  return {r.forward + a * r.right + b * r.up, r.step / std::sqrt(1.0f + a * a + b * b)};
}

namespace {

Status check(const Panorama& pano, const Camera& camera, const RenderSettings& settings) {
  if (pano.levels.empty()) return make_error("the panorama is empty");
  if (Status s = validate(camera); !s.ok()) return s;
  return validate(settings);
}

Frame empty_frame(const RenderSettings& settings) {
  Frame frame;
  frame.width = settings.width;
  frame.height = settings.height;
  frame.depth_clear = depth_is_reversed(settings.depth) ? 0.0f : 1.0f;
  frame.depth = DepthImage(settings.width, settings.height, frame.depth_clear);
  frame.ids = IdImage(settings.width, settings.height, kBackgroundId);
  frame.bary = Image<Vec2>(settings.width, settings.height, Vec2(0.0f));
  frame.color = ColorImage::uninitialized(settings.width, settings.height);
  return frame;
}

constexpr float kPi = 3.14159265358979f;

// The fast lookup works on a row at a time in chunks: vectorised loops (8 pixels an AVX2
// instruction, 16 with AVX-512) turn each pixel's ray into (u, v) and its level of detail,
// branch-free, and then into each level's texel indices and weights; a last loop reads the
// texels (one 16-byte load each) and blends. Along a row, the ray d = forward + a right + b up
// is affine in x (a steps by a constant), which the first loop exploits.
constexpr int kChunk = 64;

struct ChunkCoords {
  alignas(32) float u[kChunk];
  alignas(32) float v[kChunk];
  alignas(32) float lambda[kChunk];
};

// atan(t) for t in [0, 1]: an odd polynomial of degree 11 (the coefficients common in shader
// code); max error 1.7e-6 rad on a dense sweep of [0, 1].
inline float atan_unit(float t) {
  const float t2 = t * t;
  return t * (0.99997726f + t2 * (-0.33262347f + t2 * (0.19354346f + t2 * (-0.11643287f + t2 * (0.05265332f + t2 * -0.01172120f)))));
}

// atan2(y, x) without branches (selects), so that the loop vectorises; 0 at the origin.
inline float atan2_fast(float y, float x) {
  const float ay = std::abs(y), ax = std::abs(x);
  const float hi = std::max(ax, ay), lo = std::min(ax, ay);
  const float t = hi > 0.0f ? lo / (hi > 0.0f ? hi : 1.0f) : 0.0f;
  float r = atan_unit(t);
  r = ay > ax ? 0.5f * kPi - r : r;
  r = x < 0.0f ? kPi - r : r;
  return y < 0.0f ? -r : r;
}

// log2(x) for a positive normal float: the exponent from the bits, and for the mantissa m in
// [1, 2) log2(m) = (2 / ln 2) atanh(s), s = (m - 1) / (m + 1) in [0, 1/3], by its series to
// s^7 (error below 2e-5: a mip blend weight off by that moves a colour by less than 2e-5).
inline float log2_fast(float x) {
  const uint32_t bits = std::bit_cast<uint32_t>(x);
  const float exponent = float(int((bits >> 23) & 0xFFu) - 127);
  const float m = std::bit_cast<float>((bits & 0x007FFFFFu) | 0x3F800000u);
  const float s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
  return exponent + 2.88539008f * s * (1.0f + s2 * (0.33333333f + s2 * (0.2f + s2 * 0.14285714f)));
}

// (u, v) and lambda of pixels x0 .. x0 + n - 1 of a row whose rays are base + x dx (x the
// pixel index), with footprint step / |(a, b, 1)|, |(a, b, 1)| = |d| (forward, right and up
// are orthonormal). The formulas of direction_to_equirect in float, rearranged to spare
// divisions and square roots: acos(y / |d|) = atan2(sqrt(x^2 + z^2), y) (which also keeps its
// precision at the poles, where acos's argument is near 1), and
// log2(step / |d|) = log2(step) - log2(|d|^2) / 2.
// Compiled for AVX-512 too where the compiler takes the clone (16 floats an instruction).
RLAB_VECTORISED_WIDE void row_coords(Vec3 base, Vec3 dx, int x0, int n, float log2_step_texels, ChunkCoords& out) {
  for (int k = 0; k < n; ++k) {
    const float fx = float(x0 + k);
    const float x = base.x + fx * dx.x, y = base.y + fx * dx.y, z = base.z + fx * dx.z;
    const float horizontal = x * x + z * z;
    float u = 0.5f + atan2_fast(x, -z) * (0.5f / kPi);
    u = u >= 1.0f ? u - 1.0f : u;
    out.u[k] = u;
    out.v[k] = atan2_fast(std::sqrt(horizontal), y) * (1.0f / kPi);
    out.lambda[k] = log2_step_texels - 0.5f * log2_fast(horizontal + y * y);
  }
}

// sample_equirect_bilinear for u in [0, 1) and v in [0, 1] (what row_coords gives): the
// column left of the first centre is -1 (the last), right of the last is W (the first).
inline Vec3 bilinear_unit(const ColorImage& level, float u, float v) {
  const int w = level.width, h = level.height;
  const float x = u * float(w) - 0.5f, y = v * float(h) - 0.5f;
  const float fx = floor_fast(x), fy = floor_fast(y);
  const float ax = x - fx, ay = y - fy;
  int i0 = int(fx), i1 = i0 + 1;
  if (i0 < 0) i0 += w;
  if (i1 >= w) i1 -= w;
  const int j0 = std::clamp(int(fy), 0, h - 1), j1 = std::clamp(int(fy) + 1, 0, h - 1);
  const Vec3* row0 = &level.pixels[size_t(j0) * size_t(w)];
  const Vec3* row1 = &level.pixels[size_t(j1) * size_t(w)];
  const Vec3 top = row0[i0] * (1.0f - ax) + row0[i1] * ax;
  const Vec3 bottom = row1[i0] * (1.0f - ax) + row1[i1] * ax;
  return top * (1.0f - ay) + bottom * ay;
}

// One level's bilinear taps for a chunk, computed 8 pixels an instruction (the index
// arithmetic of bilinear_unit, same bits): the four texels' indices (row * w + column, the
// column wrapped, the row clamped) and the weights of the right column (ax) and the lower row (ay).
struct ChunkTaps {
  alignas(32) int32_t t00[kChunk], t10[kChunk], t01[kChunk], t11[kChunk];
  alignas(32) float ax[kChunk], ay[kChunk];
};

RLAB_VECTORISED void chunk_taps(const ChunkCoords& c, int n, int w, int h, ChunkTaps& out) {
  for (int k = 0; k < n; ++k) {
    const float x = c.u[k] * float(w) - 0.5f, y = c.v[k] * float(h) - 0.5f;
    // floor_fast for |x| < 2^30 (x, y lie in [-0.5, w)): truncate, then one down below zero.
    const float tx = float(int(x)), ty = float(int(y));
    const float fx = tx > x ? tx - 1.0f : tx, fy = ty > y ? ty - 1.0f : ty;
    int i0 = int(fx), i1 = i0 + 1;
    i0 = i0 < 0 ? i0 + w : i0;
    i1 = i1 >= w ? i1 - w : i1;
    const int jf = int(fy);
    const int j0 = std::clamp(jf, 0, h - 1) * w, j1 = std::clamp(jf + 1, 0, h - 1) * w;
    out.t00[k] = j0 + i0;
    out.t10[k] = j0 + i1;
    out.t01[k] = j1 + i0;
    out.t11[k] = j1 + i1;
    out.ax[k] = x - fx;
    out.ay[k] = y - fy;
  }
}

#if defined(__SSE2__)
// bilinear_unit on the RGBA copy of a level for tap k: each texel one 16-byte load, the three
// channels in one SSE multiply or add (in the scalar loop's order, so the same bits). (A
// version with AVX2 gathers, 8 pixels at a time, measured 1.3x slower than this loop on the
// course's machine: its gathers are microcoded.)
inline __m128 bilinear_tap(const float* rgba, const ChunkTaps& t, int k) {
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128 ax = _mm_set1_ps(t.ax[k]), ay = _mm_set1_ps(t.ay[k]);
  const __m128 bx = _mm_sub_ps(one, ax), by = _mm_sub_ps(one, ay);
  const __m128 top = _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(rgba + 4 * size_t(t.t00[k])), bx),
                                _mm_mul_ps(_mm_loadu_ps(rgba + 4 * size_t(t.t10[k])), ax));
  const __m128 bottom = _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(rgba + 4 * size_t(t.t01[k])), bx),
                                   _mm_mul_ps(_mm_loadu_ps(rgba + 4 * size_t(t.t11[k])), ax));
  return _mm_add_ps(_mm_mul_ps(top, by), _mm_mul_ps(bottom, ay));
}

inline void store_rgb(Vec3* to, __m128 v) {
  alignas(16) float out[4];
  _mm_store_ps(out, v);
  *to = Vec3(out[0], out[1], out[2]);
}

// Trilinear from the taps of levels a and b = a + 1 and the fractions f: a (1 - f) + b f.
void trilinear_chunk_sse(const float* a, const ChunkTaps& ta, const float* b, const ChunkTaps& tb, const float* f, int n,
                         Vec3* color) {
  const __m128 one = _mm_set1_ps(1.0f);
  for (int k = 0; k < n; ++k) {
    const __m128 fk = _mm_set1_ps(f[k]);
    store_rgb(color + k, _mm_add_ps(_mm_mul_ps(bilinear_tap(a, ta, k), _mm_sub_ps(one, fk)), _mm_mul_ps(bilinear_tap(b, tb, k), fk)));
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
[[gnu::target("avx"), gnu::always_inline]] inline __m256 pair(__m128 lo, __m128 hi) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(lo), hi, 1);
}

// The same with both levels in one 256-bit register (level a in the low half, b in the high),
// so each multiply and add serves both: the same operations lane by lane, the same bits.
[[gnu::target("avx")]] void trilinear_chunk_avx(const float* a, const ChunkTaps& ta, const float* b, const ChunkTaps& tb,
                                                const float* f, int n, Vec3* color) {
  const __m256 one = _mm256_set1_ps(1.0f);
  for (int k = 0; k < n; ++k) {
    const __m256 ax = pair(_mm_set1_ps(ta.ax[k]), _mm_set1_ps(tb.ax[k]));
    const __m256 ay = pair(_mm_set1_ps(ta.ay[k]), _mm_set1_ps(tb.ay[k]));
    const __m256 bx = _mm256_sub_ps(one, ax), by = _mm256_sub_ps(one, ay);
    const __m256 t00 = pair(_mm_loadu_ps(a + 4 * size_t(ta.t00[k])), _mm_loadu_ps(b + 4 * size_t(tb.t00[k])));
    const __m256 t10 = pair(_mm_loadu_ps(a + 4 * size_t(ta.t10[k])), _mm_loadu_ps(b + 4 * size_t(tb.t10[k])));
    const __m256 t01 = pair(_mm_loadu_ps(a + 4 * size_t(ta.t01[k])), _mm_loadu_ps(b + 4 * size_t(tb.t01[k])));
    const __m256 t11 = pair(_mm_loadu_ps(a + 4 * size_t(ta.t11[k])), _mm_loadu_ps(b + 4 * size_t(tb.t11[k])));
    const __m256 top = _mm256_add_ps(_mm256_mul_ps(t00, bx), _mm256_mul_ps(t10, ax));
    const __m256 bottom = _mm256_add_ps(_mm256_mul_ps(t01, bx), _mm256_mul_ps(t11, ax));
    const __m256 r = _mm256_add_ps(_mm256_mul_ps(top, by), _mm256_mul_ps(bottom, ay));
    const __m128 fk = _mm_set1_ps(f[k]);
    const __m128 blend = _mm_add_ps(_mm_mul_ps(_mm256_castps256_ps128(r), _mm_sub_ps(_mm_set1_ps(1.0f), fk)),
                                    _mm_mul_ps(_mm256_extractf128_ps(r, 1), fk));
    alignas(16) float out[4];
    _mm_store_ps(out, blend);
    color[k] = Vec3(out[0], out[1], out[2]);
  }
}
const bool kHasAvx = __builtin_cpu_supports("avx");
#else
const bool kHasAvx = false;
#endif
#endif

// sample_equirect, with the levels' bilinear above.
inline Vec3 trilinear_unit(const Panorama& pano, float u, float v, float lambda) {
  const int last = int(pano.levels.size()) - 1;
  if (!(lambda > 0.0f)) return bilinear_unit(pano.levels[0], u, v);
  if (lambda >= float(last)) return bilinear_unit(pano.levels[size_t(last)], u, v);
  const int k = int(lambda);
  const float f = lambda - float(k);
  return bilinear_unit(pano.levels[size_t(k)], u, v) * (1.0f - f) + bilinear_unit(pano.levels[size_t(k) + 1], u, v) * f;
}

uint32_t nearest_id(const Panorama& pano, Vec2 uv) {
  const TexelIndex t = texel_containing(uv, pano.ids.width, pano.ids.height);
  return pano.ids.at(t.i, t.j);
}

// A chunk's plan, made one chunk ahead of its sampling so that the texel rows it will read
// are prefetched while the previous chunk is sampled (the reads follow a curve through a
// panorama far larger than the caches, 64 KB a row at 4096 x 2048: without the prefetch they
// wait on memory). Which levels: when every pixel of the chunk reads the same pair (k, k + 1),
// k below the last, that is lambda in [k, k + 1), or lambda <= 0 with k = 0 (magnified:
// level 0 alone, which is the blend with f = 0, a (1 - 0) + b 0 = a, the same bits), the pair
// is blended a chunk at a time; a chunk that magnifies throughout reads level 0 alone; any
// other chunk (rare: a view's footprint varies slowly) goes pixel by pixel.
struct ChunkPlan {
  ChunkCoords c;
  int n = 0;
  enum Mode { kLevel0, kPair, kPerPixel } mode = kLevel0;
  int level = 0;
  alignas(32) float f[kChunk];
  ChunkTaps ta, tb;  // of levels `level` and `level + 1` (packed panoramas)
};

void plan_levels(const Panorama& pano, bool magnified, ChunkPlan& p) {
  const ChunkCoords& c = p.c;
  const int n = p.n, last = int(pano.levels.size()) - 1;
  bool any_minified = false;
  for (int k = 0; k < n && !magnified; ++k) any_minified |= c.lambda[k] > 0.0f;
  p.mode = ChunkPlan::kPerPixel;
  p.level = 0;
  if (!any_minified) {
    p.mode = ChunkPlan::kLevel0;
    return;
  }
  if (last < 1) return;
  const float top = std::max({c.lambda[0], c.lambda[n - 1], c.lambda[n / 2]});
  const int level = top > 0.0f ? int(top) : 0;
  if (level >= last) return;
  for (int k = 0; k < n; ++k) {
    const float lambda = c.lambda[k];
    const bool in_pair = lambda > 0.0f ? int(lambda) == level : level == 0;  // NaN: level 0, f = 0
    if (!in_pair) return;
    p.f[k] = lambda > 0.0f ? lambda - float(level) : 0.0f;
  }
  p.mode = ChunkPlan::kPair;
  p.level = level;
}

#if defined(__SSE2__)
// The lines of rows j0 and j1 of every other pixel's taps (a 64-byte line holds 4 texels, and
// neighbouring pixels are at most about 1.5 texels apart at the level they read).
void prefetch_taps(const float* rgba, const ChunkTaps& t, int n) {
  for (int k = 0; k < n; k += 2) {
    _mm_prefetch(reinterpret_cast<const char*>(rgba + 4 * size_t(t.t00[k])), _MM_HINT_T0);
    _mm_prefetch(reinterpret_cast<const char*>(rgba + 4 * size_t(t.t01[k])), _MM_HINT_T0);
  }
}
#endif

void make_plan(const Panorama& pano, bool magnified, Vec3 base, Vec3 dx, int x0, int n, float log2_step_texels, ChunkPlan& p) {
  p.n = n;
  row_coords(base, dx, x0, n, log2_step_texels, p.c);
  plan_levels(pano, magnified, p);
#if defined(__SSE2__)
  if (pano.packed.size() != pano.levels.size() || p.mode == ChunkPlan::kPerPixel) return;
  const ColorImage& la = pano.levels[size_t(p.level)];
  chunk_taps(p.c, n, la.width, la.height, p.ta);
  prefetch_taps(pano.packed[size_t(p.level)].data(), p.ta, n);
  if (p.mode != ChunkPlan::kPair) return;
  const ColorImage& lb = pano.levels[size_t(p.level) + 1];
  chunk_taps(p.c, n, lb.width, lb.height, p.tb);
  prefetch_taps(pano.packed[size_t(p.level) + 1].data(), p.tb, n);
#endif
}

void sample_plan(const Panorama& pano, const ChunkPlan& p, Vec3* color) {
  const ChunkCoords& c = p.c;
  const int n = p.n;
  if (p.mode == ChunkPlan::kPerPixel) {
    for (int k = 0; k < n; ++k) color[k] = trilinear_unit(pano, c.u[k], c.v[k], c.lambda[k]);
    return;
  }
#if defined(__SSE2__)
  if (pano.packed.size() == pano.levels.size()) {
    const float* a = pano.packed[size_t(p.level)].data();
    if (p.mode == ChunkPlan::kLevel0) {
      for (int k = 0; k < n; ++k) store_rgb(color + k, bilinear_tap(a, p.ta, k));
      return;
    }
    const float* b = pano.packed[size_t(p.level) + 1].data();
#if defined(__x86_64__) && defined(__GNUC__)
    if (kHasAvx) {
      trilinear_chunk_avx(a, p.ta, b, p.tb, p.f, n, color);
      return;
    }
#endif
    trilinear_chunk_sse(a, p.ta, b, p.tb, p.f, n, color);
    return;
  }
#endif
  const ColorImage& la = pano.levels[size_t(p.level)];
  if (p.mode == ChunkPlan::kLevel0) {
    for (int k = 0; k < n; ++k) color[k] = bilinear_unit(la, c.u[k], c.v[k]);
    return;
  }
  const ColorImage& lb = pano.levels[size_t(p.level) + 1];
  for (int k = 0; k < n; ++k)
    color[k] = bilinear_unit(la, c.u[k], c.v[k]) * (1.0f - p.f[k]) + bilinear_unit(lb, c.u[k], c.v[k]) * p.f[k];
}

}  // namespace

Expected<Frame> render_photosphere_readable(const Panorama& pano, const Camera& camera, const RenderSettings& settings) {
  if (Status s = check(pano, camera, settings); !s.ok()) return make_error(s.error());
  const auto t0 = Clock::now();
  Frame frame = empty_frame(settings);
  const ViewRays rays = view_rays(camera, settings.width, settings.height);
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      const PixelRay ray = pixel_ray(rays, x, y);
      frame.color.at(x, y) = sample_direction(pano, ray.direction, ray.angle);
      if (!pano.ids.empty()) frame.ids.at(x, y) = nearest_id(pano, direction_to_equirect(ray.direction));
    }
  frame.times.total_ms = frame.times.shade_ms = ms_since(t0);
  frame.extra["resample_ms"] = frame.times.total_ms;
  return frame;
}

Expected<Frame> render_photosphere(const Panorama& pano, const Camera& camera, const RenderSettings& settings) {
  if (Status s = check(pano, camera, settings); !s.ok()) return make_error(s.error());
  const auto t0 = Clock::now();
  // Every buffer is written once, by the loop below (no clear pass first). The barycentrics
  // are left empty: a photosphere has no triangles to interpolate (the app's inspector shows
  // none), and zeros would be 8 more bytes a pixel to store. Depth (the clear value) and ids
  // stay: the app's views tell covered pixels by the ids, or by the depth where ids are empty.
  Frame frame;
  frame.width = settings.width;
  frame.height = settings.height;
  frame.depth_clear = depth_is_reversed(settings.depth) ? 0.0f : 1.0f;
  frame.color = ColorImage::uninitialized(settings.width, settings.height);
  frame.depth = DepthImage::uninitialized(settings.width, settings.height);
  frame.ids = IdImage::uninitialized(settings.width, settings.height);
  const ViewRays rays = view_rays(camera, settings.width, settings.height);
  const float step_texels = rays.step / pano.texel_angle(), log2_step_texels = std::log2(step_texels);
  const int threads = thread_count(settings.threads);
  const bool has_ids = !pano.ids.empty();
  // The footprint is largest at the centre (s / sqrt(1 + a^2 + b^2)): when even that pixel
  // magnifies (lambda <= 0), every pixel reads level 0 bilinearly, as sample_equirect would.
  const bool magnified = !(std::log2(step_texels) > 0.0f);
  const int width = settings.width;
  // pixel_ray's a and b: a = (x + 0.5) da - tan_half aspect, b constant along a row.
  const float da = 2.0f * rays.tan_half * rays.aspect / float(width);
  const float a0 = 0.5f * da - rays.tan_half * rays.aspect;
  const Vec3 dx = da * rays.right;
  // Static: schedule(dynamic, 8) measured 1 ms slower a frame on one thread (3.4 ms against
  // 2.4, process CPU time, the bench's showcase view).
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int y = 0; y < settings.height; ++y) {
    const float b = (1.0f - 2.0f * (float(y) + 0.5f) / float(settings.height)) * rays.tan_half;
    const Vec3 base = rays.forward + a0 * rays.right + b * rays.up;
    const size_t row = size_t(y) * size_t(width);
    ChunkPlan plans[2];
    make_plan(pano, magnified, base, dx, 0, std::min(kChunk, width), log2_step_texels, plans[0]);
    for (int x0 = 0, i = 0; x0 < width; x0 += kChunk, ++i) {
      const ChunkPlan& p = plans[i & 1];
      if (x0 + kChunk < width)
        make_plan(pano, magnified, base, dx, x0 + kChunk, std::min(kChunk, width - x0 - kChunk), log2_step_texels, plans[(i + 1) & 1]);
      sample_plan(pano, p, &frame.color.pixels[row + size_t(x0)]);
      uint32_t* ids = &frame.ids.pixels[row + size_t(x0)];
      if (has_ids)
        for (int k = 0; k < p.n; ++k) ids[k] = nearest_id(pano, Vec2(p.c.u[k], p.c.v[k]));
      else
        std::fill_n(ids, p.n, kBackgroundId);
    }
    std::fill_n(&frame.depth.pixels[row], width, frame.depth_clear);
  }
  frame.times.total_ms = frame.times.shade_ms = ms_since(t0);
  frame.extra["resample_ms"] = frame.times.total_ms;
  return frame;
}

}  // namespace rlab::pano
