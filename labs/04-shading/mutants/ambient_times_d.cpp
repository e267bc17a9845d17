// LAB04 mutant 'ambient_times_d': multiplies the ambient term by d (L_a d) instead of adding L_a as is
#include "../lab04.h"

namespace rlab::labs::lab04 {
namespace {

Vec3 shade(const lab::ShadePoint& q, Vec3 ambient, const std::vector<Light>& lights,
           const lab::ShadingTerms& f) {
  Vec3 color = q.d * ambient;  // the mistake: the slide adds L_a as is
  for (const Light& light : lights) {
    const Vec3 l = f.to_light(light, q.p);
    color += q.d * light.intensity * f.lambert(q.n, l);
    color += q.s * light.intensity * f.blinn_phong(q.n, f.halfway(l, q.v), q.x);
  }
  return color;
}

Table make() { return Table{nullptr, nullptr, nullptr, nullptr, shade}; }

}  // namespace
}  // namespace rlab::labs::lab04

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab04::Table, "mutant:ambient_times_d",
                        "multiplies the ambient term by d (L_a d) instead of adding L_a as is", rlab::labs::lab04::make);
