// LAB10 mutant 'srgb_average': averages the sRGB-encoded values (the codes on screen) instead of linear light
#include "../lab10.h"

#include <rlab/image/image.h>

#include <cmath>

namespace rlab::labs::lab10 {
namespace {

// Encodes every sample, averages the codes, decodes the average: a half-covered white pixel
// becomes sRGB 0.5 (code 128), linear 0.21, where the light is 0.5 (code 188).
Vec3 resolve_box(const std::vector<Vec3>& samples) {
  if (samples.empty()) return Vec3(0.0f);
  Vec3 sum(0.0f);
  for (const Vec3& s : samples) sum += Vec3(linear_to_srgb(s.x), linear_to_srgb(s.y), linear_to_srgb(s.z));
  const Vec3 mean = sum * (1.0f / float(samples.size()));
  return {srgb_to_linear(mean.x), srgb_to_linear(mean.y), srgb_to_linear(mean.z)};
}

uint8_t resolve_srgb8(const std::vector<uint8_t>& codes) {
  if (codes.empty()) return 0;
  float sum = 0.0f;
  for (uint8_t c : codes) sum += float(c);
  return uint8_t(std::lround(sum / float(codes.size())));
}

Table make() { return Table{nullptr, nullptr, nullptr, resolve_box, resolve_srgb8, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab10

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab10::Table, "mutant:srgb_average",
                        "averages the sRGB-encoded values (the codes on screen) instead of linear light",
                        rlab::labs::lab10::make);
