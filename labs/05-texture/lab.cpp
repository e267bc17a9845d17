// LAB05's entry in the list of labs (labs/framework/labs.h).
#include "lab05.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab05 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.sample_nearest) t.sample_nearest = r.sample_nearest;
  if (!t.sample_bilinear) t.sample_bilinear = r.sample_bilinear;
  if (!t.mip_lambda) t.mip_lambda = r.mip_lambda;
  if (!t.sample_trilinear) t.sample_trilinear = r.sample_trilinear;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_texture_readable(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("05", implementation, fill_nulls);
}

}  // namespace lab05

const Lab& lab05_texture() {
  static const Lab kLab{"05", "texture", "Texture mapping: nearest, bilinear, the mip level, trilinear", "checker",
                        lab05::render, implementation_infos<lab05::Table>};
  return kLab;
}

}  // namespace rlab::labs
