// The display-path rotation warp (contract and sources in display_warp.h; the readable one
// is rotation_warp.cpp).
#include <rlab/warp/display_warp.h>

#include <rlab/base/parallel.h>
#include <rlab/base/simd_dispatch.h>

#include <algorithm>
#include <cstdint>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#include <immintrin.h>
#endif

namespace rlab::warp {

namespace {

constexpr int kChunk = 64;     // pixels of a row per pass of the vectorised loop
constexpr int kOne = 4096;     // the weights' fixed-point 1 (12 bits)

// What the fetch needs of each pixel of a chunk, computed by the vectorised loop.
struct Chunk {
  alignas(32) int32_t off0[kChunk];  // texel (i, j0): the first of the pair read in row j0 (0 for a hole)
  alignas(32) int32_t off1[kChunk];  // texel (i, j1)
  alignas(32) uint32_t hole[kChunk];  // all ones for a hole, else 0
  alignas(32) uint32_t wx[kChunk];   // (kOne - ax) | ax << 16: the weights of columns i and i + 1
  alignas(32) uint32_t wy[kChunk];   // (kOne - ay) | ay << 16: of rows j0 and j1
};

struct Setup {
  float step[3];
  float max_u, max_v;
  int wa, ha;
};

// Pixels x0 .. x0 + n - 1 of the row whose homogeneous source position is p0 + x step: the
// readable's arithmetic in float (as rotation_warp_fast.cpp's chunk_positions), branch-free.
// No snap to a texel centre: the 12-bit weights round every fraction within 1 / 8192 pixel
// (more than the readable's 1e-4) of a centre to 0 or kOne, which reads that texel exactly.
// Returns the chunk's holes.
RLAB_VECTORISED int display_positions(const Setup& setup, const float p0_in[3], int x0, int n, Chunk& c) {
  const Setup s = setup;
  const float p0[3] = {p0_in[0], p0_in[1], p0_in[2]};
  int holes = 0;
  for (int k = 0; k < n; ++k) {
    const float fx = float(x0 + k);
    const float px = p0[0] + fx * s.step[0], py = p0[1] + fx * s.step[1], pz = p0[2] + fx * s.step[2];
    const float inv = 1.0f / pz;
    const float u = px * inv, v = py * inv;
    const bool inside = (pz > 0.0f) & (u >= 0.0f) & (u <= s.max_u) & (v >= 0.0f) & (v <= s.max_v);  // NaN: a hole
    const float uc = inside ? u : 0.5f, vc = inside ? v : 0.5f;
    const float cu = uc - 0.5f, cv = vc - 0.5f;
    const int i = int(cu + 1.0f) - 1, j = int(cv + 1.0f) - 1;  // floor: cu, cv >= -0.5
    const int ax = int((cu - float(i)) * float(kOne) + 0.5f), ay = int((cv - float(j)) * float(kOne) + 0.5f);
    // The pair (i, i + 1) kept inside the image with the readable's clamp: left of the
    // first centre (i = -1) column 0 alone, right of the last (i = W - 1) column W - 1 alone.
    const int ic = std::max(std::min(i, s.wa - 2), 0);  // 0 for a one-column image
    const int wx = i < 0 ? 0 : (i > s.wa - 2 ? kOne : ax);
    const int j0 = std::max(j, 0), j1 = std::min(j + 1, s.ha - 1);
    c.off0[k] = j0 * s.wa + ic;  // a hole reads texel (0, 0) and discards it
    c.off1[k] = j1 * s.wa + ic;
    c.hole[k] = inside ? 0u : ~0u;
    c.wx[k] = uint32_t(kOne - wx) | (uint32_t(wx) << 16);
    c.wy[k] = uint32_t(kOne - ay) | (uint32_t(ay) << 16);
    holes += inside ? 0 : 1;
  }
  return holes;
}

// display_positions for a row that lies inside the image away from its edges (every i in
// [0, W - 2], j in [0, H - 2], no hole: the caller checks the row's two ends, the position
// being monotone along a row): the same values without the hole test and the clamps.
RLAB_VECTORISED void display_positions_interior(const Setup& setup, const float p0_in[3], int x0, int n, Chunk& c) {
  const Setup s = setup;
  const float p0[3] = {p0_in[0], p0_in[1], p0_in[2]};
  for (int k = 0; k < n; ++k) {
    const float fx = float(x0 + k);
    const float px = p0[0] + fx * s.step[0], py = p0[1] + fx * s.step[1], pz = p0[2] + fx * s.step[2];
    const float inv = 1.0f / pz;
    const float cu = px * inv - 0.5f, cv = py * inv - 0.5f;  // > 0 here: truncation floors
    const int i = int(cu), j = int(cv);
    const int ax = int((cu - float(i)) * float(kOne) + 0.5f), ay = int((cv - float(j)) * float(kOne) + 0.5f);
    c.off0[k] = j * s.wa + i;
    c.off1[k] = j * s.wa + i + s.wa;
    c.hole[k] = 0;  // read by the one-pixel kernel (the baseline, the AVX2 one's last pixels)
    c.wx[k] = uint32_t(kOne - ax) | (uint32_t(ax) << 16);
    c.wy[k] = uint32_t(kOne - ay) | (uint32_t(ay) << 16);
  }
}

// One pixel in plain integers: the SSE2 kernel's arithmetic, for the builds without SSE2.
inline uint32_t blend_scalar(const uint32_t* src, int32_t o0, int32_t o1, uint32_t wx, uint32_t wy) {
  const uint32_t bx = wx & 0xffff, ax = wx >> 16, by = wy & 0xffff, ay = wy >> 16;
  uint32_t out = 0;
  for (int ch = 0; ch < 4; ++ch) {
    const int sh = 8 * ch;
    const uint32_t top = ((src[o0] >> sh) & 0xff) * bx + ((src[o0 + 1] >> sh) & 0xff) * ax;
    const uint32_t bottom = ((src[o1] >> sh) & 0xff) * bx + ((src[o1 + 1] >> sh) & 0xff) * ax;
    const uint32_t v = ((top >> 5) * by + (bottom >> 5) * ay + (1u << 18)) >> 19;
    out |= v << sh;
  }
  return out;
}

// The fetch of one chunk, one pixel at a time (the SSE2 baseline).
void display_fetch(const uint32_t* src, const Chunk& c, int k0, int n, uint32_t hole, uint32_t* out) {
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  const __m128i round = _mm_set1_epi32(1 << 18);
#endif
  for (int k = k0; k < n; ++k) {
    if (c.hole[k]) {
      out[k] = hole;
      continue;
    }
#if defined(__SSE2__)
    // Row j0: texels i and i + 1 as one 8-byte load, their bytes interleaved channel by
    // channel (r_i r_i+1 g_i g_i+1 ...), widened to 16 bits, multiplied by (kOne - ax, ax)
    // and summed in pairs: 4 dwords, the channels times kOne (at most 255 x 4096).
    __m128i r0 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(src + c.off0[k]));
    __m128i r1 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(src + c.off1[k]));
    r0 = _mm_unpacklo_epi8(_mm_unpacklo_epi8(r0, _mm_srli_epi64(r0, 32)), zero);
    r1 = _mm_unpacklo_epi8(_mm_unpacklo_epi8(r1, _mm_srli_epi64(r1, 32)), zero);
    const __m128i wx = _mm_set1_epi32(int(c.wx[k]));
    const __m128i top = _mm_srli_epi32(_mm_madd_epi16(r0, wx), 5);  // < 2^15: 7 fraction bits
    const __m128i bottom = _mm_srli_epi32(_mm_madd_epi16(r1, wx), 5);
    // (top, bottom) as the word pairs of each dword, times (kOne - ay, ay), summed.
    const __m128i v = _mm_madd_epi16(_mm_or_si128(top, _mm_slli_epi32(bottom, 16)), _mm_set1_epi32(int(c.wy[k])));
    const __m128i q = _mm_srli_epi32(_mm_add_epi32(v, round), 19);
    const __m128i w16 = _mm_packs_epi32(q, q);
    out[k] = uint32_t(_mm_cvtsi128_si32(_mm_packus_epi16(w16, w16)));
#else
    out[k] = blend_scalar(src, c.off0[k], c.off1[k], c.wx[k], c.wy[k]);
#endif
  }
}

#if defined(RLAB_SIMD_CLONES) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RLAB_DISPLAY_AVX2 1
// The texel pairs (i, i + 1) of pixels k and k + 1 in one row, channels interleaved, 16-bit.
[[gnu::target("avx2")]] inline __m256i texel_pairs(const uint32_t* src, const int32_t* off, __m128i interleave) {
  const __m128i lo = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(src + off[0]));
  const __m128i both =
      _mm_castpd_si128(_mm_loadh_pd(_mm_castsi128_pd(lo), reinterpret_cast<const double*>(src + off[1])));
  return _mm256_cvtepu8_epi16(_mm_shuffle_epi8(both, interleave));
}

// Pixels k .. k + 3 blended: dwords 0..3 of the result are their RGBA8 texels.
[[gnu::target("avx2")]] inline __m128i blend4(const uint32_t* src, const Chunk& c, int k, __m128i interleave) {
  const __m256i spread_lo = _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1);  // pixel k's weights to lane 0, k + 1's to 1
  const __m256i spread_hi = _mm256_setr_epi32(2, 2, 2, 2, 3, 3, 3, 3);
  const __m256i order = _mm256_setr_epi32(0, 4, 1, 5, 0, 4, 1, 5);  // the packed pixels back in order
  const __m256i round = _mm256_set1_epi32(1 << 18);
  const __m256i wx4 = _mm256_castsi128_si256(_mm_load_si128(reinterpret_cast<const __m128i*>(c.wx + k)));
  const __m256i wy4 = _mm256_castsi128_si256(_mm_load_si128(reinterpret_cast<const __m128i*>(c.wy + k)));
  __m256i q[2];
  for (int h = 0; h < 2; ++h) {  // pixels k + 2h and k + 2h + 1, one a 128-bit lane
    const __m256i r0 = texel_pairs(src, c.off0 + k + 2 * h, interleave);
    const __m256i r1 = texel_pairs(src, c.off1 + k + 2 * h, interleave);
    const __m256i wx = _mm256_permutevar8x32_epi32(wx4, h ? spread_hi : spread_lo);
    const __m256i wy = _mm256_permutevar8x32_epi32(wy4, h ? spread_hi : spread_lo);
    const __m256i top = _mm256_srli_epi32(_mm256_madd_epi16(r0, wx), 5);
    const __m256i bottom = _mm256_srli_epi32(_mm256_madd_epi16(r1, wx), 5);
    const __m256i v = _mm256_madd_epi16(_mm256_or_si256(top, _mm256_slli_epi32(bottom, 16)), wy);
    q[h] = _mm256_srli_epi32(_mm256_add_epi32(v, round), 19);
  }
  // Lane 0: pixels k, k + 2; lane 1: k + 1, k + 3 (as words, then bytes).
  const __m256i w16 = _mm256_packs_epi32(q[0], q[1]);
  return _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_packus_epi16(w16, w16), order));
}

// The same arithmetic four pixels at a time in AVX2 (two pixels a register, one a 128-bit
// lane), without a branch: with holes (masked) a hole's pixel is blended from texel (0, 0)
// and replaced by the hole colour.
template <bool masked>
[[gnu::target("avx2")]] void display_fetch_avx2(const uint32_t* src, const Chunk& c, int n, uint32_t hole,
                                                uint32_t* out) {
  const __m128i interleave = _mm_setr_epi8(0, 4, 1, 5, 2, 6, 3, 7, 8, 12, 9, 13, 10, 14, 11, 15);
  const __m128i hole4 = _mm_set1_epi32(int(hole));
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    __m128i px = blend4(src, c, k, interleave);
    if constexpr (masked) {
      const __m128i mask = _mm_load_si128(reinterpret_cast<const __m128i*>(c.hole + k));
      px = _mm_or_si128(_mm_andnot_si128(mask, px), _mm_and_si128(mask, hole4));
    }
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k), px);
  }
  display_fetch(src, c, k, n, hole, out);  // the last 1 to 3 pixels
}

#endif

// The width-1 image: no pair of columns; column 0 is the pair's both texels.
uint64_t warp_one_column(const Rgba8Image& source, const Setup& s, const DMat3& back, int w, int h, uint32_t hole,
                         Rgba8Image& out) {
  uint64_t holes = 0;
  for (int y = 0; y < h; ++y) {
    const DVec3 p = back * DVec3(0.5, double(y) + 0.5, 1.0);
    const float p0[3] = {float(p.x), float(p.y), float(p.z)};
    Chunk c;
    for (int x0 = 0; x0 < w; x0 += kChunk) {
      const int m = std::min(kChunk, w - x0);
      holes += uint64_t(display_positions(s, p0, x0, m, c));
      for (int k = 0; k < m; ++k) {
        uint32_t& o = out.pixels[size_t(y) * size_t(w) + size_t(x0 + k)];
        if (c.hole[k]) {
          o = hole;
          continue;
        }
        // off0 = j0 (ic = 0 when W = 1): blend rows j0 and j1 of column 0.
        const uint32_t by = c.wy[k] & 0xffff, ay = c.wy[k] >> 16;
        const uint32_t t0 = source.pixels[size_t(c.off0[k])], t1 = source.pixels[size_t(c.off1[k])];
        uint32_t v = 0;
        for (int ch = 0; ch < 4; ++ch) {
          const uint32_t a = ((t0 >> (8 * ch)) & 0xff) * 128u, b = ((t1 >> (8 * ch)) & 0xff) * 128u;
          v |= ((a * by + b * ay + (1u << 18)) >> 19) << (8 * ch);
        }
        o = v;
      }
    }
  }
  return holes;
}

}  // namespace

const char* display_warp_kernel() {
#if defined(__SSE2__)
  return simd_avx2_active() ? "positions avx2, fetch avx2" : "positions sse2, fetch sse2";
#else
  return "scalar";
#endif
}

Expected<uint64_t> warp_rotation_display(const Rgba8Image& source, const View& a, const View& b, Rgba8Image& out,
                                         const WarpOptions& options) {
  if (Status st = validate_view(a, "warp source camera"); !st) return make_error(st.error());
  if (Status st = validate_view(b, "warp target camera"); !st) return make_error(st.error());
  if (source.width != a.width || source.height != a.height ||
      source.pixels.size() != size_t(a.width) * size_t(a.height))
    return make_error("display warp source image: it is not " + std::to_string(a.width) + "x" +
                      std::to_string(a.height) + " as its camera's view says");
  const int w = b.width, h = b.height;
  const DMat3 back = intrinsics(a) * glm::transpose(rotation(a.camera)) * rotation(b.camera) *
                     glm::inverse(intrinsics(b));
  Setup s{};
  for (int r = 0; r < 3; ++r) s.step[r] = float(back[0][r]);
  s.wa = a.width, s.ha = a.height;
  s.max_u = float(a.width), s.max_v = float(a.height);
  const Vec3 hc = options.hole_color;
  const uint32_t hole = pack_rgba8(encode_srgb8(hc.x), encode_srgb8(hc.y), encode_srgb8(hc.z));
  if (out.width != w || out.height != h || out.pixels.size() != size_t(w) * size_t(h))
    out = Rgba8Image::uninitialized(w, h);
  if (a.width < 2) return warp_one_column(source, s, back, w, h, hole, out);

  uint64_t hole_count = 0;
  const uint32_t* src = source.pixels.data();
#if defined(RLAB_DISPLAY_AVX2)
  const bool avx2 = simd_avx2_active();
#endif
#pragma omp parallel for num_threads(thread_count(options.threads)) schedule(static) reduction(+ : hole_count)
  for (int y = 0; y < h; ++y) {
    const DVec3 p = back * DVec3(0.5, double(y) + 0.5, 1.0);
    const float p0[3] = {float(p.x), float(p.y), float(p.z)};
    Chunk c;
    uint32_t* row = out.pixels.data() + size_t(y) * size_t(w);
    // The row's two ends (in double) a pixel inside the edges: the whole row is (u and v are
    // monotone along it), with a margin far above float rounding.
    const DVec3 q = back * DVec3(double(w) - 0.5, double(y) + 0.5, 1.0);
    auto interior = [&](const DVec3& e) {
      return e.z > 0.0 && e.x >= 1.5 * e.z && e.x <= (double(s.wa) - 1.5) * e.z && e.y >= 1.5 * e.z &&
             e.y <= (double(s.ha) - 1.5) * e.z;
    };
    const bool inner = interior(p) && interior(q);
    for (int x0 = 0; x0 < w; x0 += kChunk) {
      const int m = std::min(kChunk, w - x0);
      int holes = 0;
      if (inner) display_positions_interior(s, p0, x0, m, c);
      else holes = display_positions(s, p0, x0, m, c);
      hole_count += uint64_t(holes);
#if defined(RLAB_DISPLAY_AVX2)
      if (avx2) {
        if (holes) display_fetch_avx2<true>(src, c, m, hole, row + x0);
        else display_fetch_avx2<false>(src, c, m, hole, row + x0);
        continue;
      }
#endif
      display_fetch(src, c, 0, m, hole, row + x0);
    }
  }
  return hole_count;
}

}  // namespace rlab::warp
