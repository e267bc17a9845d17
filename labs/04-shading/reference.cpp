// LAB04 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The pieces are shading.h's formulas, the ones the fast shading
// pass uses; shade() performs shading.h's shade() operation for operation, so the readable
// path's picture equals the fast pass's bit for bit.
#include "lab04.h"


#include <algorithm>
#include <cmath>

namespace rlab::labs::lab04 {
namespace {

// LAB04.1 (contract in student.cpp): the cosine of the angle between n and l, clamped: a
// light behind the surface adds nothing (not a negative amount).
float lambert(Vec3 n, Vec3 l) { return std::max(0.0f, glm::dot(n, l)); }

// LAB04.2: l + v normalised; l = -v has no halfway direction, so the zero vector.
Vec3 halfway(Vec3 l, Vec3 v) {
  const Vec3 h = l + v;
  const float len2 = glm::dot(h, h);
  return len2 > 0.0f ? h / std::sqrt(len2) : Vec3(0.0f);
}

// LAB04.3: clamp first, then the power (an odd x of a negative n . b would be negative).
float blinn_phong(Vec3 n, Vec3 b, float x) { return std::pow(std::max(0.0f, glm::dot(n, b)), x); }

// LAB04.4: from p toward the light. A directional light's `direction` is the way its light
// travels, so the light is at -direction.
Vec3 to_light(const Light& light, Vec3 p) {
  if (light.type == LightType::directional) return -glm::normalize(light.direction);
  const Vec3 to = light.position - p;
  const float len2 = glm::dot(to, to);
  return len2 > 0.0f ? to / std::sqrt(len2) : Vec3(0.0f);
}

// LAB04.5: L = L_a + sum_i d I_i max(0, n . l_i) + s I_i max(0, n . b_i)^x.
Vec3 shade(const lab::ShadePoint& q, Vec3 ambient, const std::vector<Light>& lights,
           const lab::ShadingTerms& f) {
  Vec3 color = ambient;  // L_a, as is: not multiplied by d
  for (const Light& light : lights) {  // every light adds up
    const Vec3 l = f.to_light(light, q.p);
    color += q.d * light.intensity * f.lambert(q.n, l);
    // Not gated by n . l > 0 (the slide's formula); adds exactly 0 where n . b <= 0.
    color += q.s * light.intensity * f.blinn_phong(q.n, f.halfway(l, q.v), q.x);
  }
  return color;
}

Table make() { return Table{lambert, halfway, blinn_phong, to_light, shade}; }

}  // namespace
}  // namespace rlab::labs::lab04

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab04::Table, "reference", "", rlab::labs::lab04::make);
