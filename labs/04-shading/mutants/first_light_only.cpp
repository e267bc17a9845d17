// LAB04 mutant 'first_light_only': shades with the first light only instead of summing over every light
#include "../lab04.h"

namespace rlab::labs::lab04 {
namespace {

Vec3 shade(const lab::ShadePoint& q, Vec3 ambient, const std::vector<Light>& lights,
           const lab::ShadingTerms& f) {
  Vec3 color = ambient;
  if (lights.empty()) return color;
  const Light& light = lights[0];  // the mistake: the sum over i is missing
  const Vec3 l = f.to_light(light, q.p);
  color += q.d * light.intensity * f.lambert(q.n, l);
  color += q.s * light.intensity * f.blinn_phong(q.n, f.halfway(l, q.v), q.x);
  return color;
}

Table make() { return Table{nullptr, nullptr, nullptr, nullptr, shade}; }

}  // namespace
}  // namespace rlab::labs::lab04

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab04::Table, "mutant:first_light_only",
                        "shades with the first light only instead of summing over every light", rlab::labs::lab04::make);
