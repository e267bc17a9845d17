// LAB10 aliasing and supersampling: write the functions below. README.md explains the task,
// how to see your picture in the app and how to grade it.
//
// The lecture's "Super Sampling": colour a pixel from the fraction of its area a triangle
// covers, blended from several samples. renderlab renders the whole frame once per sample
// position, shifted by that sample's offset inside the pixel, and then resolves every pixel
// from its samples (core/rlab/lab/sampling_lab.cpp). You write where the samples are
// (LAB10.1), how a pixel's samples become one colour (LAB10.2) and the sRGB curve (LAB10.3).
//
// Offsets are from the pixel centre, in pixels, each in [-0.5, 0.5): sample s of pixel
// (x, y) sits at (x + 0.5 + o.x, y + 0.5 + o.y), y down. Colours are LINEAR light (what the
// renderer computes); the screen and PNG files show sRGB codes, encoded once at the end.
#include "lab10.h"

#include <rlab/sampling/sampling.h>  // jitter_unit(seed, index)


namespace rlab::labs::lab10 {
namespace {

// LAB10.1 grid_offsets: the n x n ordered grid, n * n offsets. Cell (i, j) (column i, row j,
// both 0..n-1) at its CENTRE: ((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5), in the order
// j = 0..n-1 outside, i = 0..n-1 inside (index j n + i). Write it as that float expression,
// (float(i) + 0.5f) / float(n) - 0.5f, and the frame equals core's bit for bit.
std::vector<Vec2> grid_offsets(int n) {
  // TODO(LAB10.1)
  return std::vector<Vec2>(size_t(n) * size_t(n), Vec2(0.0f));  // every sample at the centre: still aliased
}

// LAB10.1 rotated_offsets: the 4-sample rotated grid (Direct3D's standard 4x pattern), in
// this order: (-1/8, -3/8), (3/8, -1/8), (-3/8, 1/8), (1/8, 3/8). README.md shows why these.
std::vector<Vec2> rotated_offsets() {
  // TODO(LAB10.1)
  return std::vector<Vec2>(4, Vec2(0.0f));
}

// LAB10.1 jittered_offsets: the n x n grid with one uniform random point in each cell, in
// the grid's order. Cell k = j n + i takes u = jitter_unit(seed, 2k) and v = jitter_unit(seed,
// 2k + 1) (both in [0, 1), from core/rlab/sampling/sampling.h) and sits at
// ((i + u) / n - 0.5, (j + v) / n - 0.5): (float(i) + u) / float(n) - 0.5f.
std::vector<Vec2> jittered_offsets(int n, uint32_t seed) {
  // TODO(LAB10.1)
  (void)seed;
  return std::vector<Vec2>(size_t(n) * size_t(n), Vec2(0.0f));
}

// LAB10.2 resolve_box: the box filter of one pixel's samples, in linear light: their mean.
// Sum them in order starting from Vec3(0), then multiply by 1.0f / float(samples.size())
// (core's order of operations). Black (0) for no samples.
Vec3 resolve_box(const std::vector<Vec3>& samples) {
  // TODO(LAB10.2)
  (void)samples;
  return Vec3(0.0f);  // black
}

// LAB10.2 resolve_srgb8: one channel of a pixel whose samples are stored as 8-bit sRGB codes.
// Decode each to linear (srgb_to_linear(code / 255.0f)), average them (resolve_box), encode
// once: std::lround(linear_to_srgb(mean) * 255.0f). A black and a white sample: 188. 0 for none.
uint8_t resolve_srgb8(const std::vector<uint8_t>& codes) {
  // TODO(LAB10.2)
  (void)codes;
  return 0;
}

// LAB10.3 linear_to_srgb: IEC 61966-2-1's encoding of linear c, clamped to [0, 1] first:
// 12.92 c for c <= 0.0031308, else 1.055 c^(1/2.4) - 0.055 (std::pow in float).
float linear_to_srgb(float c) {
  // TODO(LAB10.3)
  (void)c;
  return 0.0f;
}

// LAB10.3 srgb_to_linear: its inverse, on c clamped to [0, 1]:
// c / 12.92 for c <= 0.04045, else ((c + 0.055) / 1.055)^2.4.
float srgb_to_linear(float c) {
  // TODO(LAB10.3)
  (void)c;
  return 0.0f;
}

Table make() {
  return Table{grid_offsets, rotated_offsets, jittered_offsets, resolve_box, resolve_srgb8, linear_to_srgb, srgb_to_linear};
}

}  // namespace
}  // namespace rlab::labs::lab10

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab10::Table, "student", "", rlab::labs::lab10::make);
