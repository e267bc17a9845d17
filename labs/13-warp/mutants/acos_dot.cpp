// LAB13 mutant 'acos_dot': the angle as acos of the normalised rays' dot product: NaN a hair above 1, tiny angles lost
#include "../lab13.h"

#include <cmath>

namespace rlab::labs::lab13 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The camera-space ray through pixel position (px, py) (correct here).
DVec3 ray(const View& view, double px, double py) {
  const double f = 0.5 * double(view.height) / std::tan(0.5 * (double(view.camera.fov_y_degrees) * kPi / 180.0));
  return DVec3((px - 0.5 * double(view.width)) / f, -(py - 0.5 * double(view.height)) / f, -1.0);
}

// The mistake: acos near 1.
double eccentricity_deg(const View& view, DVec2 gaze_px, int x, int y) {
  const DVec3 d = glm::normalize(ray(view, double(x) + 0.5, double(y) + 0.5));
  const DVec3 g = glm::normalize(ray(view, gaze_px.x, gaze_px.y));
  return std::acos(glm::dot(d, g)) * (180.0 / kPi);
}

Table make() { return Table{nullptr, nullptr, eccentricity_deg, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "mutant:acos_dot",
                        "the angle as acos of the normalised rays' dot product: NaN a hair above 1, tiny angles lost", rlab::labs::lab13::make);
