// LAB12 mutant 'euler_angles': yaw, pitch and roll extrapolated linearly instead of the rotation vector: wrong on a tilted axis
#include "../lab12.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace rlab::labs::lab12 {
namespace {

// The mistake: the orientations as Euler angles (glm's pitch-yaw-roll order), each angle
// extrapolated on its own, and the result composed back.
DQuat predict_constant_velocity(const TimedOrientation& a, const TimedOrientation& b, double horizon_s) {
  const DVec3 ea = glm::eulerAngles(a.q), eb = glm::eulerAngles(b.q);
  const DVec3 e = eb + (eb - ea) * (horizon_s / (b.t - a.t));
  return glm::normalize(DQuat(e));
}

Table make() { return Table{predict_constant_velocity, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "mutant:euler_angles",
                        "yaw, pitch and roll extrapolated linearly instead of the rotation vector: wrong on a tilted axis", rlab::labs::lab12::make);
