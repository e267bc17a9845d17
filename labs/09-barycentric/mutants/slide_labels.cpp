// LAB09 mutant 'slide_labels': the dot-product formula with the slide's labels taken literally (e1 = p3 - p, e2 = p2 - p, e3 = p1 - p), which do not fit it: the weights are wrong and the inside test with them
#include "../lab09.h"

namespace rlab::labs::lab09 {
namespace {

Vec3 barycentric(Vec2 p, Vec2 p1, Vec2 p2, Vec2 p3) {
  const Vec2 e1 = p3 - p, e2 = p2 - p, e3 = p1 - p;  // the mistake: the slide's labels
  const float d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
  const float d31 = glm::dot(e3, e1), d32 = glm::dot(e3, e2);
  const float denom = d11 * d22 - d12 * d12;
  if (denom == 0.0f) return Vec3(-1.0f);
  const float s = 1.0f / denom;
  const float alpha1 = s * (d22 * d31 - d12 * d32), alpha2 = s * (d11 * d32 - d12 * d31);
  return {alpha1, alpha2, 1.0f - alpha1 - alpha2};
}

Table make() { return Table{barycentric, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab09

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab09::Table, "mutant:slide_labels",
                        "the dot-product formula with the slide's labels taken literally (e1 = p3 - p, e2 = p2 - p, e3 = p1 - p), which do not fit it: the weights are wrong and the inside test with them", rlab::labs::lab09::make);
