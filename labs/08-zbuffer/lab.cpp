// LAB08's entry in the list of labs (labs/framework/labs.h).
#include "lab08.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab08 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.clear_depth) t.clear_depth = r.clear_depth;
  if (!t.depth_passes) t.depth_passes = r.depth_passes;
  if (!t.store_depth) t.store_depth = r.store_depth;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_zbuffer_readable(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("08", implementation, fill_nulls);
}

}  // namespace lab08

const Lab& lab08_zbuffer() {
  static const Lab kLab{"08", "zbuffer", "The z-buffer: the depth test and depth formats", "zfight",
                        lab08::render, implementation_infos<lab08::Table>};
  return kLab;
}

}  // namespace rlab::labs
