// LAB08's entry in the list of labs (labs/framework/labs.h).
#include "lab08.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab08 {

Expected<Table> table(const std::string& implementation) {
  const Implementation<Table>* impl = find_implementation<Table>(implementation);
  const Implementation<Table>* reference = find_implementation<Table>("reference");
  if (!impl) return make_error("lab 08: no implementation '" + implementation + "' (see --impl in renderlab render --help)");
  if (!reference) return make_error("lab 08: the reference implementation is not linked in");
  Table t = impl->make();
  const Table r = reference->make();
  if (!t.clear_depth) t.clear_depth = r.clear_depth;
  if (!t.depth_passes) t.depth_passes = r.depth_passes;
  if (!t.store_depth) t.store_depth = r.store_depth;
  return t;
}

namespace {

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_zbuffer_readable(scene, camera, settings, *t);
}

std::vector<ImplementationInfo> list() {
  std::vector<ImplementationInfo> out;
  for (const Implementation<Table>& impl : implementations<Table>()) out.push_back({impl.name, impl.mistake});
  return out;
}

}  // namespace
}  // namespace lab08

const Lab& lab08_zbuffer() {
  static const Lab kLab{"08", "zbuffer", "The z-buffer: the depth test and depth formats", "zfight",
                        lab08::render, lab08::list};
  return kLab;
}

}  // namespace rlab::labs
