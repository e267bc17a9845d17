// LAB09's entry in the list of labs (labs/framework/labs.h).
#include "lab09.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab09 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.barycentric) t.barycentric = r.barycentric;
  if (!t.bounding_box) t.bounding_box = r.bounding_box;
  if (!t.covers) t.covers = r.covers;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_barycentric_readable(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("09", implementation, fill_nulls);
}

}  // namespace lab09

const Lab& lab09_barycentric() {
  static const Lab kLab{"09", "barycentric", "Bounding boxes, barycentric coordinates and the top-left rule", "showcase",
                        lab09::render, implementation_infos<lab09::Table>};
  return kLab;
}

}  // namespace rlab::labs
