// LAB01's entry in the list of labs (labs/framework/labs.h).
#include "lab01.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab01 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.closest_hit) t.closest_hit = r.closest_hit;
  if (!t.intersect) t.intersect = r.intersect;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_raycast_readable(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("01", implementation, fill_nulls);
}

}  // namespace lab01

const Lab& lab01_raycast() {
  static const Lab kLab{"01", "raycast", "Image-order ray casting: the closest hit", "cycle",
                        lab01::render, implementation_infos<lab01::Table>};
  return kLab;
}

}  // namespace rlab::labs
