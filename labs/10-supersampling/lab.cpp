// LAB10's entry in the list of labs (labs/framework/labs.h).
#include "lab10.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab10 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.grid_offsets) t.grid_offsets = r.grid_offsets;
  if (!t.rotated_offsets) t.rotated_offsets = r.rotated_offsets;
  if (!t.jittered_offsets) t.jittered_offsets = r.jittered_offsets;
  if (!t.resolve_box) t.resolve_box = r.resolve_box;
  if (!t.resolve_srgb8) t.resolve_srgb8 = r.resolve_srgb8;
  if (!t.linear_to_srgb) t.linear_to_srgb = r.linear_to_srgb;
  if (!t.srgb_to_linear) t.srgb_to_linear = r.srgb_to_linear;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_supersampled_readable(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("10", implementation, fill_nulls);
}

}  // namespace lab10

const Lab& lab10_supersampling() {
  static const Lab kLab{"10", "supersampling", "Aliasing and supersampling: sample positions and the box resolve",
                        "cycle", lab10::render, implementation_infos<lab10::Table>};
  return kLab;
}

}  // namespace rlab::labs
