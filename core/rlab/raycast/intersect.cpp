// Woop, Benthin, Wald 2013, "Watertight ray/triangle intersection", JCGT 2(1), listing 1;
// Wachter, Binder 2019, Ray Tracing Gems ch. 6, listing 6-1.
#include <rlab/raycast/intersect.h>

#include <bit>
#include <cstdint>

namespace rlab::rc {

void watertight_edges_double(float ax, float ay, float bx, float by, float cx, float cy,
                             float& u, float& v, float& w) {
  // The products of two floats are exact in double, so the sign is exact.
  u = float(double(cx) * double(by) - double(cy) * double(bx));
  v = float(double(ax) * double(cy) - double(ay) * double(cx));
  w = float(double(bx) * double(ay) - double(by) * double(ax));
}

Vec3 offset_ray_origin(Vec3 p, Vec3 n) {
  constexpr float kOrigin = 1.0f / 32.0f;
  constexpr float kFloatScale = 1.0f / 65536.0f;
  constexpr float kIntScale = 256.0f;
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    int32_t of = int32_t(kIntScale * n[i]);
    int32_t bits = std::bit_cast<int32_t>(p[i]);
    float pi = std::bit_cast<float>(bits + (p[i] < 0.0f ? -of : of));
    out[i] = std::fabs(p[i]) < kOrigin ? p[i] + kFloatScale * n[i] : pi;
  }
  return out;
}

}  // namespace rlab::rc
