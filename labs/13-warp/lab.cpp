// LAB13's entry in the list of labs (labs/framework/labs.h).
#include "lab13.h"

#include "../framework/labs.h"

namespace rlab::labs {
namespace lab13 {

namespace {

// The reference's function wherever the implementation has none.
void fill_nulls(Table& t, const Table& r) {
  if (!t.warp_homography) t.warp_homography = r.warp_homography;
  if (!t.warp_pixel) t.warp_pixel = r.warp_pixel;
  if (!t.eccentricity_deg) t.eccentricity_deg = r.eccentricity_deg;
  if (!t.samples_for_eccentricity) t.samples_for_eccentricity = r.samples_for_eccentricity;
}

// The scene rendered with foveated supersampling (the table's rates) at the pose A the head
// had 4 degrees of yaw and 2 of pitch ago, overscanned by 15 %, then warped by the table's
// homography to the app's camera B. The reference's view is what a correct warp shows: a
// difference from it is the table's mistake, in pixels.
Expected<Frame> render(const std::string& implementation, const Scene& scene, const Camera& camera,
                       const RenderSettings& settings) {
  Expected<Table> t = table(implementation);
  if (!t) return make_error(t.error());
  return lab::render_warp_view(scene, camera, settings, *t);
}

}  // namespace

Expected<Table> table(const std::string& implementation) {
  return resolve_table<Table>("13", implementation, fill_nulls);
}

}  // namespace lab13

const Lab& lab13_warp() {
  static const Lab kLab{"13", "warp", "Post-rendering image warp and foveated supersampling: rotation homography, VRSS rates",
                        "showcase", lab13::render, implementation_infos<lab13::Table>};
  return kLab;
}

}  // namespace rlab::labs
