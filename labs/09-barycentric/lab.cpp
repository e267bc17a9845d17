// LAB09's entry in the list of labs (labs/framework/labs.h).
#include "lab09.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab09 {

Expected<Table> table(const std::string& implementation) {
  const Implementation<Table>* impl = find_implementation<Table>(implementation);
  const Implementation<Table>* reference = find_implementation<Table>("reference");
  if (!impl) return make_error("lab 09: no implementation '" + implementation + "' (see --impl in renderlab render --help)");
  if (!reference) return make_error("lab 09: the reference implementation is not linked in");
  Table t = impl->make();
  const Table r = reference->make();
  if (!t.barycentric) t.barycentric = r.barycentric;
  if (!t.bounding_box) t.bounding_box = r.bounding_box;
  if (!t.covers) t.covers = r.covers;
  return t;
}

namespace {

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_barycentric_readable(scene, camera, settings, *t);
}

std::vector<ImplementationInfo> list() {
  std::vector<ImplementationInfo> out;
  for (const Implementation<Table>& impl : implementations<Table>()) out.push_back({impl.name, impl.mistake});
  return out;
}

}  // namespace
}  // namespace lab09

const Lab& lab09_barycentric() {
  static const Lab kLab{"09", "barycentric", "Bounding boxes, barycentric coordinates and the top-left rule", "showcase",
                        lab09::render, lab09::list};
  return kLab;
}

}  // namespace rlab::labs
