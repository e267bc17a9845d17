// LAB13 mutant 'euler_difference': the relative rotation from differences of Euler angles: right about one axis only
#include "../lab13.h"

#include <glm/gtc/quaternion.hpp>

namespace rlab::labs::lab13 {
namespace {

// The mistake: yaw, pitch and roll of each camera subtracted, and the difference turned
// back into a rotation (glm's pitch-yaw-roll order).
DMat3 warp_homography(const View& a, const View& b) {
  const glm::dquat qa(a.camera.orientation.w, a.camera.orientation.x, a.camera.orientation.y, a.camera.orientation.z);
  const glm::dquat qb(b.camera.orientation.w, b.camera.orientation.x, b.camera.orientation.y, b.camera.orientation.z);
  const DMat3 r = glm::mat3_cast(glm::dquat(glm::eulerAngles(qb) - glm::eulerAngles(qa)));
  return warp::intrinsics(a) * r * glm::inverse(warp::intrinsics(b));
}

Table make() { return Table{warp_homography, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab13

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab13::Table, "mutant:euler_difference",
                        "the relative rotation from differences of Euler angles: right about one axis only", rlab::labs::lab13::make);
