// The fast rotation warp (contract and sources in rotation_warp_fast.h; the readable one is
// rotation_warp.cpp).
#include <rlab/warp/rotation_warp_fast.h>

#include <rlab/base/parallel.h>
#include <rlab/base/simd_dispatch.h>
#include <rlab/base/timing.h>
#include <rlab/warp/rotation_warp.h>

#include <algorithm>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rlab::warp {

namespace {

constexpr int kChunk = 64;  // pixels of a row per pass of the vectorised loop

// What the fetch needs of each pixel of a chunk, computed by the vectorised loop.
struct Chunk {
  alignas(32) int32_t off[kChunk];      // index of texel (i0, j0) in the source; -1: a hole
  alignas(32) int32_t dx[kChunk];       // i1 - i0 (0 at the left and right edges, else 1)
  alignas(32) int32_t dy[kChunk];       // (j1 - j0) * source width
  alignas(32) float ax[kChunk];         // bilinear weight of column i1
  alignas(32) float ay[kChunk];         // bilinear weight of row j1
  alignas(32) int32_t nearest[kChunk];  // index of the nearest source pixel (ids, depth)
  alignas(32) float inv_s[kChunk];      // 1 / s of that pixel (w_B = w_A s); -1 where s <= 0
  alignas(32) uint32_t id[kChunk];      // the nearest pixel's id (kBackgroundId for a hole)
  alignas(32) float d_a[kChunk];        // and its depth in A
};

// The per-frame constants of the loops.
struct Setup {
  float step[3];      // H^-1's first column: the homogeneous position's change per pixel
  float g[3];         // w_B = w_A (g . (q, 1)), q the nearest pixel centre of A
  float max_u, max_v;  // A's width and height
  int wa, ha;
};

// Pixels x0 .. x0 + n - 1 of the row whose homogeneous source position is p0 + x step.
// The readable loop's arithmetic in float, branch-free so that GCC vectorises it.
RLAB_VECTORISED void chunk_positions(const Setup& setup, const float p0_in[3], int x0, int n, Chunk& c) {
  const Setup s = setup;  // locals: no aliasing with the chunk for the vectoriser to fear
  const float p0[3] = {p0_in[0], p0_in[1], p0_in[2]};
  for (int k = 0; k < n; ++k) {
    const float fx = float(x0 + k);
    const float px = p0[0] + fx * s.step[0], py = p0[1] + fx * s.step[1], pz = p0[2] + fx * s.step[2];
    const float inv = 1.0f / pz;
    const float u = px * inv, v = py * inv;
    // p.z > 0: in front of A; written so that a NaN is a hole, as in the readable loop.
    const bool inside = pz > 0.0f && u >= 0.0f && u <= s.max_u && v >= 0.0f && v <= s.max_v;
    const float uc = inside ? u : 0.5f, vc = inside ? v : 0.5f;  // keeps the conversions in range
    // cu, cv >= -0.5, so truncating cu + 1 floors cu. Within 1e-4 pixel of a texel centre
    // the position snaps to it (the readable's kSnap): the identity and the overscan's
    // centre crop read each texel exactly, whatever the float rounding of the homography.
    float cu = uc - 0.5f, cv = vc - 0.5f;
    const float ru = float(int(cu + 1.5f) - 1), rv = float(int(cv + 1.5f) - 1);  // nearest integers
    cu = std::abs(cu - ru) < 1e-4f ? ru : cu;
    cv = std::abs(cv - rv) < 1e-4f ? rv : cv;
    const int i = int(cu + 1.0f) - 1, j = int(cv + 1.0f) - 1;
    const int i0 = std::max(i, 0), j0 = std::max(j, 0);
    const int i1 = std::min(i + 1, s.wa - 1), j1 = std::min(j + 1, s.ha - 1);
    c.off[k] = inside ? j0 * s.wa + i0 : -1;
    c.dx[k] = i1 - i0;
    c.dy[k] = (j1 - j0) * s.wa;
    c.ax[k] = cu - float(i);
    c.ay[k] = cv - float(j);
    // Nearest: floor(u) (the readable's i + (fraction >= 0.5)), clamped into the image.
    const int ni = std::min(int(uc), s.wa - 1), nj = std::min(int(vc), s.ha - 1);
    c.nearest[k] = nj * s.wa + ni;
    const float sd = s.g[0] * (float(ni) + 0.5f) + s.g[1] * (float(nj) + 0.5f) + s.g[2];
    c.inv_s[k] = sd > 0.0f ? 1.0f / (sd > 0.0f ? sd : 1.0f) : -1.0f;
  }
}

// Depth of the nearest pixel as B's window depth (the header's affine map in 1/w).
struct DepthMap {
  bool same = false;  // same orientation, near and far: the source's depth as it is
  float e0 = 0, k0 = 0, k1 = 0, clear = 1;
};

// The ids and depths of a chunk from its gathered nearest pixels, branch-free (vectorised).
RLAB_VECTORISED void chunk_depths(const DepthMap& map, const Chunk& c, int n, uint32_t* ids, float* depth) {
  const DepthMap m = map;
  for (int k = 0; k < n; ++k) {
    const uint32_t id = c.id[k];
    const float d_a = c.d_a[k], inv_s = c.inv_s[k];
    const float mapped = inv_s > 0.0f ? m.e0 + (m.k0 + m.k1 * d_a) * inv_s : m.clear;
    ids[k] = id;
    depth[k] = id == kBackgroundId ? m.clear : m.same ? d_a : mapped;
  }
}

// Bilinear colour of pixel k of the chunk, in the readable loop's order of operations.
inline Vec3 bilinear_scalar(const Vec3* src, const Chunk& c, int k) {
  const Vec3* t00 = src + c.off[k];
  const Vec3* t10 = t00 + c.dy[k];
  const float ax = c.ax[k], ay = c.ay[k];
  const Vec3 top = t00[0] * (1.0f - ax) + t00[c.dx[k]] * ax;
  const Vec3 bottom = t10[0] * (1.0f - ax) + t10[c.dx[k]] * ax;
  return top * (1.0f - ay) + bottom * ay;
}

// The fetch of one chunk: its colours written, the nearest pixels' ids and depths gathered
// into the chunk (chunk_depths writes them). Returns its holes.
uint64_t chunk_fetch(const Frame& source, Chunk& c, int n, Vec3 hole_color, Vec3* color) {
  const Vec3* src = source.color.pixels.data();
  const uint32_t* src_ids = source.ids.pixels.data();
  const float* src_depth = source.depth.pixels.data();
  const int32_t last = int32_t(source.color.pixels.size()) - 1;  // a 16-byte load there overruns the buffer
  uint64_t holes = 0;
#if defined(__SSE2__)
  const __m128 one = _mm_set1_ps(1.0f);
#endif
  for (int k = 0; k < n; ++k) {
    const int32_t o = c.off[k];
    if (o < 0) {
      color[k] = hole_color;
      c.id[k] = kBackgroundId;
      c.d_a[k] = 0.0f;
      ++holes;
      continue;
    }
    const int32_t q = c.nearest[k];
    c.id[k] = src_ids[q];
    c.d_a[k] = src_depth[q];
#if defined(__SSE2__)
    if (o + c.dx[k] + c.dy[k] != last) {
      const float* t00 = &src[o].x;
      const float* t10 = t00 + 3 * c.dy[k];
      const int dx3 = 3 * c.dx[k];
      const __m128 ax = _mm_set1_ps(c.ax[k]), ay = _mm_set1_ps(c.ay[k]);
      const __m128 bx = _mm_sub_ps(one, ax), by = _mm_sub_ps(one, ay);
      const __m128 top = _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(t00), bx), _mm_mul_ps(_mm_loadu_ps(t00 + dx3), ax));
      const __m128 bottom = _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(t10), bx), _mm_mul_ps(_mm_loadu_ps(t10 + dx3), ax));
      const __m128 col = _mm_add_ps(_mm_mul_ps(top, by), _mm_mul_ps(bottom, ay));
      float* dst = &color[k].x;
      if (k + 1 < n) {
        _mm_storeu_ps(dst, col);  // 16 bytes: the next pixel's red, written next, in order
      } else {
        _mm_storel_pi(reinterpret_cast<__m64*>(dst), col);  // r, g
        _mm_store_ss(dst + 2, _mm_movehl_ps(col, col));      // b: the next chunk untouched
      }
      continue;
    }
#else
    (void)last;
#endif
    color[k] = bilinear_scalar(src, c, k);
  }
  return holes;
}

// c0 + c1 d = 1 / w and d = e0 + e1 / w for camera c (camera.h's window depth).
void depth_coefficients(const Camera& cam, DepthConvention depth, double& c0, double& c1, double& e0, double& e1) {
  const double n = cam.near_plane, f = cam.far_plane;
  if (depth == DepthConvention::standard) {
    c0 = 1.0 / n, c1 = -(f - n) / (f * n), e0 = f / (f - n), e1 = -f * n / (f - n);
  } else {
    c0 = 1.0 / f, c1 = (f - n) / (n * f), e0 = -n / (f - n), e1 = n * f / (f - n);
  }
}

}  // namespace

const char* warp_fast_kernel() {
#if defined(__SSE2__)
  return simd_avx2_active() ? "positions avx2, fetch sse2" : "positions sse2, fetch sse2";
#else
  return "scalar";
#endif
}

Expected<uint64_t> warp_rotation_fast(const Frame& source, const View& a, DepthConvention depth, const View& b,
                                      Frame& out, const WarpOptions& options) {
  if (Status st = validate_warp_input(source, a, b); !st) return make_error(st.error());
  const auto t0 = Clock::now();
  const int w = b.width, h = b.height;
  const DMat3 back = intrinsics(a) * glm::transpose(rotation(a.camera)) * rotation(b.camera) *
                     glm::inverse(intrinsics(b));
  // g as in rotation_warp.cpp: w_B = w_A (g . (q, 1)).
  const DMat3 a_to_b = glm::transpose(rotation(b.camera)) * rotation(a.camera);
  const DMat3 g_m = a_to_b * glm::inverse(intrinsics(a));
  Setup s{};
  for (int r = 0; r < 3; ++r) {
    s.step[r] = float(back[0][r]);
    s.g[r] = float(-g_m[r][2]);
  }
  s.wa = a.width, s.ha = a.height;
  s.max_u = float(a.width), s.max_v = float(a.height);

  DepthMap dm;
  dm.clear = depth == DepthConvention::standard ? 1.0f : 0.0f;
  dm.same = a.camera.orientation == b.camera.orientation && a.camera.near_plane == b.camera.near_plane &&
            a.camera.far_plane == b.camera.far_plane;
  {
    double c0, c1, e0a, e1a, c0b, c1b, e0, e1;
    depth_coefficients(a.camera, depth, c0, c1, e0a, e1a);
    depth_coefficients(b.camera, depth, c0b, c1b, e0, e1);
    dm.e0 = float(e0), dm.k0 = float(e1 * c0), dm.k1 = float(e1 * c1);
  }

  const size_t n = size_t(w) * size_t(h);
  out.width = w;
  out.height = h;
  if (out.color.pixels.size() != n || out.color.width != w) out.color = ColorImage::uninitialized(w, h);
  if (out.depth.pixels.size() != n || out.depth.width != w) out.depth = DepthImage::uninitialized(w, h);
  if (out.ids.pixels.size() != n || out.ids.width != w) out.ids = IdImage::uninitialized(w, h);
  out.bary = {};
  out.depth_clear = dm.clear;
  out.counters = {};
  out.times = {};
  out.extra.clear();
  out.maps.clear();

  uint64_t hole_count = 0;
#pragma omp parallel for num_threads(thread_count(options.threads)) schedule(static) reduction(+ : hole_count)
  for (int y = 0; y < h; ++y) {
    const DVec3 p = back * DVec3(0.5, double(y) + 0.5, 1.0);
    const float p0[3] = {float(p.x), float(p.y), float(p.z)};
    Chunk c;
    const size_t row = size_t(y) * size_t(w);
    for (int x0 = 0; x0 < w; x0 += kChunk) {
      const int m = std::min(kChunk, w - x0);
      chunk_positions(s, p0, x0, m, c);
      hole_count += chunk_fetch(source, c, m, options.hole_color, &out.color.pixels[row + x0]);
      chunk_depths(dm, c, m, &out.ids.pixels[row + x0], &out.depth.pixels[row + x0]);
    }
  }
  out.extra["holes"] = double(hole_count);
  out.extra["warp_ms"] = ms_since(t0);
  out.times.total_ms = out.extra["warp_ms"];
  return hole_count;
}

Expected<Frame> warp_rotation_fast(const Frame& source, const View& a, DepthConvention depth, const View& b,
                                   const WarpOptions& options) {
  Frame out;
  auto holes = warp_rotation_fast(source, a, depth, b, out, options);
  if (!holes) return make_error(holes.error());
  return out;
}

}  // namespace rlab::warp
