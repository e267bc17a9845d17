// LAB04's entry in the list of labs (labs/framework/labs.h).
#include "lab04.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab04 {

Expected<Table> table(const std::string& implementation) {
  const Implementation<Table>* impl = find_implementation<Table>(implementation);
  const Implementation<Table>* reference = find_implementation<Table>("reference");
  if (!impl) return make_error("lab 04: no implementation '" + implementation + "' (see --impl in renderlab render --help)");
  if (!reference) return make_error("lab 04: the reference implementation is not linked in");
  Table t = impl->make();
  const Table r = reference->make();
  if (!t.lambert) t.lambert = r.lambert;
  if (!t.halfway) t.halfway = r.halfway;
  if (!t.blinn_phong) t.blinn_phong = r.blinn_phong;
  if (!t.to_light) t.to_light = r.to_light;
  if (!t.shade) t.shade = r.shade;
  return t;
}

namespace {

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_shading_readable(scene, camera, settings, *t);
}

std::vector<ImplementationInfo> list() {
  std::vector<ImplementationInfo> out;
  for (const Implementation<Table>& impl : implementations<Table>()) out.push_back({impl.name, impl.mistake});
  return out;
}

}  // namespace
}  // namespace lab04

const Lab& lab04_shading() {
  static const Lab kLab{"04", "shading", "Shading: Lambert, Blinn-Phong and ambient over N lights", "shading",
                        lab04::render, lab04::list};
  return kLab;
}

}  // namespace rlab::labs
