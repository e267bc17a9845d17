// LAB12 mutant 'body_frame_step': the step a^-1 b (head frame) used as a world-frame velocity on the left of b: wrong whenever the head is not upright
#include "../lab12.h"

#include <cmath>

namespace rlab::labs::lab12 {
namespace {

DVec3 log_rotation(DQuat q) {
  if (q.w < 0) q = -q;
  const DVec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-300) return DVec3(0.0);
  return v * (2.0 * std::atan2(s, q.w) / s);
}

DQuat exp_rotation(const DVec3& r) {
  const double angle = glm::length(r);
  if (angle < 1e-12) return glm::normalize(DQuat(1.0, 0.5 * r.x, 0.5 * r.y, 0.5 * r.z));
  const double k = std::sin(0.5 * angle) / angle;
  return DQuat(std::cos(0.5 * angle), r.x * k, r.y * k, r.z * k);
}

DQuat predict_constant_velocity(const TimedOrientation& a, const TimedOrientation& b, double horizon_s) {
  const DVec3 omega = log_rotation(glm::conjugate(a.q) * b.q) / (b.t - a.t);  // the mistake: a^-1 b
  return glm::normalize(exp_rotation(omega * horizon_s) * b.q);
}

Table make() { return Table{predict_constant_velocity, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "mutant:body_frame_step",
                        "the step a^-1 b (head frame) used as a world-frame velocity on the left of b: wrong whenever the head is not upright", rlab::labs::lab12::make);
