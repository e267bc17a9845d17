// LAB10 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The same float expressions as core's sample_positions
// (core/rlab/sampling/sampling.cpp), resolve (render_supersampled) and sRGB curve
// (core/rlab/image/image.cpp), so the readable path's frame equals core's bit for bit.
#include "lab10.h"

#include <rlab/sampling/sampling.h>

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab10 {
namespace {

// LAB10.1 (contracts in student.cpp): cell (i, j) of n x n at its centre, i fastest.
std::vector<Vec2> grid_offsets(int n) {
  std::vector<Vec2> out;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) out.push_back({(float(i) + 0.5f) / float(n) - 0.5f, (float(j) + 0.5f) / float(n) - 0.5f});
  return out;
}

// LAB10.1: the 2 x 2 grid rotated by atan(1/2): one sample in each row and each column of a
// 4 x 4 stratification (centres -3/8, -1/8, 1/8, 3/8).
std::vector<Vec2> rotated_offsets() {
  return {{-0.125f, -0.375f}, {0.375f, -0.125f}, {-0.375f, 0.125f}, {0.125f, 0.375f}};
}

// LAB10.1: one uniform point in each cell, u and v from the seed's stream.
std::vector<Vec2> jittered_offsets(int n, uint32_t seed) {
  std::vector<Vec2> out;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t k = uint32_t(j * n + i);
      const float u = jitter_unit(seed, 2 * k), v = jitter_unit(seed, 2 * k + 1);
      out.push_back({(float(i) + u) / float(n) - 0.5f, (float(j) + v) / float(n) - 0.5f});
    }
  return out;
}

// LAB10.2: the mean of linear light, summed in order, times 1 / count.
Vec3 resolve_box(const std::vector<Vec3>& samples) {
  if (samples.empty()) return Vec3(0.0f);
  Vec3 sum(0.0f);
  for (const Vec3& s : samples) sum += s;
  return sum * (1.0f / float(samples.size()));
}

// LAB10.3: IEC 61966-2-1, the piecewise curve (a linear toe, then a 2.4 power).
float linear_to_srgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float srgb_to_linear(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// LAB10.2: decode every code to linear light, average there, encode once.
uint8_t resolve_srgb8(const std::vector<uint8_t>& codes) {
  if (codes.empty()) return 0;
  std::vector<Vec3> linear;
  for (uint8_t code : codes) linear.push_back(Vec3(srgb_to_linear(float(code) / 255.0f)));
  return uint8_t(std::lround(linear_to_srgb(resolve_box(linear).x) * 255.0f));
}

Table make() {
  return Table{grid_offsets, rotated_offsets, jittered_offsets, resolve_box, resolve_srgb8, linear_to_srgb, srgb_to_linear};
}

}  // namespace
}  // namespace rlab::labs::lab10

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab10::Table, "reference", "", rlab::labs::lab10::make);
