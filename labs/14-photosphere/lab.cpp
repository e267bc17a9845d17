// LAB14's entry in the list of labs (labs/framework/labs.h).
#include "lab14.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab14 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.direction_to_equirect) t.direction_to_equirect = r.direction_to_equirect;
  if (!t.equirect_to_direction) t.equirect_to_direction = r.equirect_to_direction;
  if (!t.sample_bilinear) t.sample_bilinear = r.sample_bilinear;
  if (!t.mip_lambda) t.mip_lambda = r.mip_lambda;
}

// The scene is captured once from the camera's position (core's ray caster, one ray per texel
// centre), then seen as a photosphere through the camera with the table's lookup.
Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_scene_photosphere(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("14", implementation, fill_nulls);
}

}  // namespace lab14

const Lab& lab14_photosphere() {
  static const Lab kLab{"14", "photosphere",
                        "Photospheres: direction to equirectangular and back, and the photosphere lookup", "showcase",
                        lab14::render, implementation_infos<lab14::Table>};
  return kLab;
}

}  // namespace rlab::labs
