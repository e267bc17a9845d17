// LAB13 mutant 'inverted_rotation': the relative rotation inverted, R_b^T R_a for R_a^T R_b: the image turns the wrong way, twice as far
#include "../lab13.h"

namespace rlab::labs::lab13 {
namespace {

// The mistake: the two rotations in the wrong order (the inverse of the turn).
DMat3 warp_homography(const View& a, const View& b) {
  return warp::intrinsics(a) * glm::transpose(warp::rotation(b.camera)) * warp::rotation(a.camera) *
         glm::inverse(warp::intrinsics(b));
}

Table make() { return Table{warp_homography, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "mutant:inverted_rotation",
                        "the relative rotation inverted, R_b^T R_a for R_a^T R_b: the image turns the wrong way, twice as far", rlab::labs::lab13::make);
