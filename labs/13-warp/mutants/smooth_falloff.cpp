// LAB13 mutant 'smooth_falloff': the sample count falling off smoothly with eccentricity (16 down to 1): counts with no sample pattern
#include "../lab13.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab13 {
namespace {

// The mistake: a linear ramp from 16 at the gaze to 1 at the ring, rounded.
int samples_for_eccentricity(double e_deg, double fovea_deg, double ring_deg) {
  (void)fovea_deg;
  if (e_deg > ring_deg) return 1;
  return std::max(1, int(std::lround(16.0 - 15.0 * e_deg / std::max(ring_deg, 1e-9))));
}

Table make() { return Table{nullptr, nullptr, nullptr, samples_for_eccentricity}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "mutant:smooth_falloff",
                        "the sample count falling off smoothly with eccentricity (16 down to 1): counts with no sample pattern", rlab::labs::lab13::make);
