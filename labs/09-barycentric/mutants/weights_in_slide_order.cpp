// LAB09 mutant 'weights_in_slide_order': the right formula (e1 = p2 - p1, e2 = p3 - p1, e3 = p - p1), but (alpha1, alpha2, alpha3) returned as the weights of (p1, p2, p3): alpha1 is p2's, alpha2 p3's, alpha3 p1's, so the inside test holds and depth and shading are interpolated from the wrong vertices
#include "../lab09.h"

namespace rlab::labs::lab09 {
namespace {

Vec3 barycentric(Vec2 p, Vec2 p1, Vec2 p2, Vec2 p3) {
  const Vec2 e1 = p2 - p1, e2 = p3 - p1, e3 = p - p1;
  const float d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
  const float d31 = glm::dot(e3, e1), d32 = glm::dot(e3, e2);
  const float denom = d11 * d22 - d12 * d12;
  if (denom == 0.0f) return Vec3(-1.0f);
  const float s = 1.0f / denom;
  const float alpha1 = s * (d22 * d31 - d12 * d32), alpha2 = s * (d11 * d32 - d12 * d31);
  return {alpha1, alpha2, 1.0f - alpha1 - alpha2};  // the mistake: should be (alpha3, alpha1, alpha2)
}

Table make() { return Table{barycentric, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab09

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab09::Table, "mutant:weights_in_slide_order",
                        "the right formula, but (alpha1, alpha2, alpha3) returned as the weights of (p1, p2, p3): alpha1 is p2's, alpha2 p3's, alpha3 p1's, so depth and shading are interpolated from the wrong vertices", rlab::labs::lab09::make);
