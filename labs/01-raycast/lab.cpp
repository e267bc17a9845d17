// LAB01's entry in the list of labs (labs/framework/labs.h).
#include "lab01.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab01 {

Expected<Table> table(const std::string& implementation) {
  const Implementation<Table>* impl = find_implementation<Table>(implementation);
  const Implementation<Table>* reference = find_implementation<Table>("reference");
  if (!impl) return make_error("lab 01: no implementation '" + implementation + "' (see --impl in renderlab render --help)");
  if (!reference) return make_error("lab 01: the reference implementation is not linked in");
  Table t = impl->make();
  const Table r = reference->make();
  if (!t.closest_hit) t.closest_hit = r.closest_hit;
  if (!t.intersect) t.intersect = r.intersect;
  return t;
}

namespace {

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_raycast_readable(scene, camera, settings, *t);
}

std::vector<ImplementationInfo> list() {
  std::vector<ImplementationInfo> out;
  for (const Implementation<Table>& impl : implementations<Table>()) out.push_back({impl.name, impl.mistake});
  return out;
}

}  // namespace
}  // namespace lab01

const Lab& lab01_raycast() {
  static const Lab kLab{"01", "raycast", "Image-order ray casting: the closest hit", "cycle",
                        lab01::render, lab01::list};
  return kLab;
}

}  // namespace rlab::labs
