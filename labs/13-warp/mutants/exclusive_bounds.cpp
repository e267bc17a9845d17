// LAB13 mutant 'exclusive_bounds': the radii exclusive (e < fovea, e < ring): a pixel exactly on a radius falls outside it
#include "../lab13.h"

namespace rlab::labs::lab13 {
namespace {

// The mistake: < for <=.
int samples_for_eccentricity(double e_deg, double fovea_deg, double ring_deg) {
  if (e_deg < fovea_deg) return 16;
  if (e_deg < ring_deg) return 4;
  return 1;
}

Table make() { return Table{nullptr, nullptr, nullptr, samples_for_eccentricity}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "mutant:exclusive_bounds",
                        "the radii exclusive (e < fovea, e < ring): a pixel exactly on a radius falls outside it", rlab::labs::lab13::make);
