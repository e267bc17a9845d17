// LAB12's entry in the list of labs (labs/framework/labs.h).
#include "lab12.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab12 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.predict_constant_velocity) t.predict_constant_velocity = r.predict_constant_velocity;
  if (!t.angle_between_deg) t.angle_between_deg = r.angle_between_deg;
  if (!t.snapshot_time) t.snapshot_time = r.snapshot_time;
  if (!t.swap_time) t.swap_time = r.swap_time;
}

// The fast-yaw head trace through the pipeline with the table (velocity prediction, 90 Hz,
// 5 ms renders); the scene seen at the orientation the refresh on screen at 0.562 s shows.
// The reference's view is the pose a correct pipeline puts on screen: a difference from it is
// the table's mistake, in pixels.
Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_latency_view(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("12", implementation, fill_nulls);
}

}  // namespace lab12

const Lab& lab12_latency() {
  static const Lab kLab{"12", "latency",
                        "Latency: orientation prediction, the angle between poses, VWG snapshots and vsync", "showcase",
                        lab12::render, implementation_infos<lab12::Table>};
  return kLab;
}

}  // namespace rlab::labs
