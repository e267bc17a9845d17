// LAB04's entry in the list of labs (labs/framework/labs.h).
#include "lab04.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab04 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.lambert) t.lambert = r.lambert;
  if (!t.halfway) t.halfway = r.halfway;
  if (!t.blinn_phong) t.blinn_phong = r.blinn_phong;
  if (!t.to_light) t.to_light = r.to_light;
  if (!t.shade) t.shade = r.shade;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_shading_readable(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("04", implementation, fill_nulls);
}

}  // namespace lab04

const Lab& lab04_shading() {
  static const Lab kLab{"04", "shading", "Shading: Lambert, Blinn-Phong and ambient over N lights", "shading",
                        lab04::render, implementation_infos<lab04::Table>};
  return kLab;
}

}  // namespace rlab::labs
