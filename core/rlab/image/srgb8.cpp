// Linear float colour to 8-bit sRGB RGBA by table (contract in srgb8.h).
#include <rlab/image/srgb8.h>

#include <rlab/base/parallel.h>

#include <algorithm>
#include <bit>
#include <cstring>

namespace rlab {

namespace {

constexpr int kBuckets = 4096;  // of [0, 1]; bucket b starts at b / 4096 (exact in float)

struct Tables {
  uint8_t start[kBuckets + 1];  // encode_srgb8 at the bucket's start (1.0 is bucket 4096)
  float split[kBuckets + 1];    // the threshold of the code after start (2: none); at or past
                                // the bucket's end when the bucket holds one code only
  Tables() {
    float next[256];  // smallest linear value whose code is > c (2: none, c = 255)
    for (int c = 0; c < 255; ++c) {
      // Bisection over the bits of non-negative floats (ordered as integers) in [0, 1].
      uint32_t lo = 0, hi = std::bit_cast<uint32_t>(1.0f);  // code(lo) <= c < code(hi)
      while (hi - lo > 1) {
        const uint32_t mid = lo + (hi - lo) / 2;
        if (encode_srgb8(std::bit_cast<float>(mid)) > c) hi = mid;
        else lo = mid;
      }
      next[c] = std::bit_cast<float>(hi);
    }
    next[255] = 2.0f;
    for (int b = 0; b <= kBuckets; ++b) {
      start[b] = encode_srgb8(float(b) / float(kBuckets));
      split[b] = next[start[b]];
    }
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

inline uint32_t encode_one(const Tables& t, float l) {
  l = l > 0.0f ? l : 0.0f;  // NaN: 0
  l = l < 1.0f ? l : 1.0f;
  const int b = int(l * float(kBuckets));
  return uint32_t(t.start[b]) + (l >= t.split[b] ? 1u : 0u);  // two loads, both by the bucket
}

// Scalar: an AVX2 version with two gathers a vector of 8 channels measured 1.6x slower than
// this on the course's machine (Zen 5, virtualised: about 20 cycles a gather).
void encode_row(const Tables& t, const Vec3* in, uint32_t* out, int n) {
  for (int x = 0; x < n; ++x) {
    const Vec3 p = in[x];
    out[x] = encode_one(t, p.x) | (encode_one(t, p.y) << 8) | (encode_one(t, p.z) << 16) | 0xff000000u;
  }
}

}  // namespace

uint8_t encode_srgb8_table(float linear) { return uint8_t(encode_one(tables(), linear)); }

void encode_srgb8_image(const ColorImage& linear, Rgba8Image& out, int threads) {
  const Tables& t = tables();
  const int w = linear.width, h = linear.height;
  if (out.width != w || out.height != h || out.pixels.size() != size_t(w) * size_t(h))
    out = Rgba8Image::uninitialized(w, h);
#pragma omp parallel for num_threads(thread_count(threads)) schedule(static)
  for (int y = 0; y < h; ++y) {
    const size_t row = size_t(y) * size_t(w);
    encode_row(t, linear.pixels.data() + row, out.pixels.data() + row, w);
  }
}

Rgba8Image encode_srgb8_image(const ColorImage& linear, int threads) {
  Rgba8Image out;
  encode_srgb8_image(linear, out, threads);
  return out;
}

ColorImage decode_srgb8_image(const Rgba8Image& image) {
  float table[256];
  for (int i = 0; i < 256; ++i) table[i] = srgb_to_linear(float(i) / 255.0f);
  ColorImage out = ColorImage::uninitialized(image.width, image.height);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const uint32_t p = image.pixels[i];
    out.pixels[i] = {table[p & 0xff], table[(p >> 8) & 0xff], table[(p >> 16) & 0xff]};
  }
  return out;
}

}  // namespace rlab
