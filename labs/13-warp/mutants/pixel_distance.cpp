// LAB13 mutant 'pixel_distance': the eccentricity from the distance in pixels to the gaze point, atan(distance / f): right only with the gaze at the centre
#include "../lab13.h"

#include <cmath>

namespace rlab::labs::lab13 {
namespace {

// The mistake: the distance on the image turned into an angle as if the gaze were on the axis.
double eccentricity_deg(const View& view, DVec2 gaze_px, int x, int y) {
  const double f = 0.5 * double(view.height) / std::tan(0.5 * double(view.camera.fov_y_degrees) * 3.14159265358979323846 / 180.0);
  const double distance = std::hypot(double(x) + 0.5 - gaze_px.x, double(y) + 0.5 - gaze_px.y);
  return std::atan(distance / f) * 180.0 / 3.14159265358979323846;
}

Table make() { return Table{nullptr, nullptr, eccentricity_deg, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "mutant:pixel_distance",
                        "the eccentricity from the distance in pixels to the gaze point, atan(distance / f): right only with the gaze at the centre", rlab::labs::lab13::make);
