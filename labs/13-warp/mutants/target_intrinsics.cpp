// LAB13 mutant 'target_intrinsics': the destination K used for the overscanned source too: the picture shifts by the margin
#include "../lab13.h"

namespace rlab::labs::lab13 {
namespace {

// The mistake: one K for both images, as if the source were not larger and wider.
DMat3 warp_homography(const View& a, const View& b) {
  return warp::intrinsics(b) * glm::transpose(warp::rotation(a.camera)) * warp::rotation(b.camera) *
         glm::inverse(warp::intrinsics(b));
}

Table make() { return Table{warp_homography, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "mutant:target_intrinsics",
                        "the destination K used for the overscanned source too: the picture shifts by the margin", rlab::labs::lab13::make);
