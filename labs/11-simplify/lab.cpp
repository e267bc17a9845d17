// LAB11's entry in the list of labs (labs/framework/labs.h).
#include "lab11.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab11 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.triangle_quadric) t.triangle_quadric = r.triangle_quadric;
  if (!t.collapse_cost) t.collapse_cost = r.collapse_cost;
  if (!t.optimal_position) t.optimal_position = r.optimal_position;
  if (!t.boundary_quadric) t.boundary_quadric = r.boundary_quadric;
}

// Every mesh of the scene simplified to 10 % with the implementation's functions, drawn by
// the z-buffer.
Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_simplify_lab(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("11", implementation, fill_nulls);
}

}  // namespace lab11

const Lab& lab11_simplify() {
  static const Lab kLab{"11", "simplify", "Quadric-error edge collapse: plane quadrics, costs, optimal points, borders",
                        "simplify", lab11::render, implementation_infos<lab11::Table>};
  return kLab;
}

}  // namespace rlab::labs
