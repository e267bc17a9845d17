// LAB03's entry in the list of labs (labs/framework/labs.h).
#include "lab03.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab03 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.ray_box) t.ray_box = r.ray_box;
  if (!t.closest_hit) t.closest_hit = r.closest_hit;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_raycast_bvh_readable(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("03", implementation, fill_nulls);
}

}  // namespace lab03

const Lab& lab03_bvh() {
  static const Lab kLab{"03", "bvh", "The BVH: closest-hit traversal", "showcase", lab03::render,
                        implementation_infos<lab03::Table>};
  return kLab;
}

}  // namespace rlab::labs
