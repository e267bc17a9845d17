// LAB02's entry in the list of labs (labs/framework/labs.h).
#include "lab02.h"

#include "../01-raycast/lab01.h"
#include "../framework/labs.h"

namespace rlab::labs {
namespace lab02 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.intersect) t.intersect = r.intersect;
  if (!t.shadow_origin) t.shadow_origin = r.shadow_origin;
}

Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  Expected<lab::RaycastLab> raycast = raycast_table(*t);
  if (!raycast) return make_error(raycast.error());
  return lab::render_raycast_readable(scene, camera, lab_settings(settings), *raycast);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("02", implementation, fill_nulls);
}

Expected<lab::RaycastLab> raycast_table(const Table& table) {
  Expected<lab01::Table> raycast = lab01::table("reference");
  if (!raycast) return make_error(raycast.error());
  lab::RaycastLab t = *raycast;
  t.intersect = table.intersect;
  t.shadow_origin = table.shadow_origin;
  return t;
}

RenderSettings lab_settings(const RenderSettings& settings) {
  RenderSettings s = settings;
  s.shadows = true;
  return s;
}

}  // namespace lab02

const Lab& lab02_intersect() {
  static const Lab kLab{"02", "intersect", "Ray-triangle intersection and line of sight", "shadow",
                        lab02::render, implementation_infos<lab02::Table>};
  return kLab;
}

}  // namespace rlab::labs
