// LAB06's entry in the list of labs (labs/framework/labs.h).
#include "lab06.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab06 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.draw_order) t.draw_order = r.draw_order;
  if (!t.drawn_before) t.drawn_before = r.drawn_before;
  if (!t.depth_cycles) t.depth_cycles = r.depth_cycles;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_painter_readable(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("06", implementation, fill_nulls);
}

}  // namespace lab06

const Lab& lab06_painter() {
  static const Lab kLab{"06", "painter", "Painter's algorithm and depth cycles: the sort and the cycle detection", "cycle",
                        lab06::render, implementation_infos<lab06::Table>};
  return kLab;
}

}  // namespace rlab::labs
