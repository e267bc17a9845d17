// LAB04 mutant 'light_from_surface': l points from the light to the surface (p - light.position, and the direction of a directional light as is) instead of toward the light
#include "../lab04.h"

#include <cmath>

namespace rlab::labs::lab04 {
namespace {

Vec3 to_light(const Light& light, Vec3 p) {
  if (light.type == LightType::directional) return glm::normalize(light.direction);
  const Vec3 from = p - light.position;  // the mistake: the direction the light travels
  const float len2 = glm::dot(from, from);
  return len2 > 0.0f ? from / std::sqrt(len2) : Vec3(0.0f);
}

Table make() { return Table{nullptr, nullptr, nullptr, to_light, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab04

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab04::Table, "mutant:light_from_surface",
                        "l points from the light to the surface (p - light.position, and the direction of a directional light as is) instead of toward the light", rlab::labs::lab04::make);
