// LAB07's entry in the list of labs (labs/framework/labs.h).
#include "lab07.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab07 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.eye_in_front) t.eye_in_front = r.eye_in_front;
  if (!t.back_to_front) t.back_to_front = r.back_to_front;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_painter_bsp_readable(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("07", implementation, fill_nulls);
}

}  // namespace lab07

const Lab& lab07_bsp() {
  static const Lab kLab{"07", "bsp", "The BSP tree painter: back-to-front traversal", "cycle",
                        lab07::render, implementation_infos<lab07::Table>};
  return kLab;
}

}  // namespace rlab::labs
