// LAB12 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The same operations in the same order as core's
// latency/rotation.h, predict.cpp and pipeline.cpp, so the lab's pipeline equals core's
// simulate() bit for bit.
#include "lab12.h"

#include <cmath>

namespace rlab::labs::lab12 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// log: the rotation vector (axis * angle) of a unit quaternion, the shorter way round.
DVec3 log_rotation(DQuat q) {
  if (q.w < 0) q = -q;
  const DVec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-300) return DVec3(0.0);
  const double angle = 2.0 * std::atan2(s, q.w);  // accurate for tiny angles, unlike 2 acos(w)
  return v * (angle / s);
}

// exp: the unit quaternion of a rotation vector (the series below 1e-12 radians).
DQuat exp_rotation(const DVec3& r) {
  const double angle = glm::length(r);
  if (angle < 1e-12) {
    const double k = 0.5 - angle * angle / 48.0;
    return glm::normalize(DQuat(1.0 - angle * angle / 8.0, r.x * k, r.y * k, r.z * k));
  }
  const double k = std::sin(0.5 * angle) / angle;
  return DQuat(std::cos(0.5 * angle), r.x * k, r.y * k, r.z * k);
}

// LAB12.1 (contracts in student.cpp): the orientations map head to world, so the step from a
// to b in world coordinates is b a^-1 (applied on the left); its log over the time between
// them is omega, and exp(omega h) applied on the left of b carries the turn on for h.
DQuat predict_constant_velocity(const TimedOrientation& a, const TimedOrientation& b, double horizon_s) {
  const DVec3 omega = log_rotation(b.q * glm::conjugate(a.q)) / (b.t - a.t);
  return glm::normalize(exp_rotation(omega * horizon_s) * b.q);
}

// LAB12.2: the relative rotation a^-1 b = (w, v) has half-angle atan2(|v|, w); |w| makes q
// and -q the same orientation, atan2 keeps tiny angles exact and never sees a value past 1.
double angle_between_deg(const DQuat& a, const DQuat& b) {
  const DQuat d = glm::conjugate(a) * b;
  return (2.0 * std::atan2(glm::length(DVec3(d.x, d.y, d.z)), std::abs(d.w))) * (180.0 / kPi);
}

// LAB12.3: synchronised, a fresh snapshot at the request; free-running, the newest tick at
// or before it (floor, with 1e-9 periods of slack for ticks that coincide on paper).
double snapshot_time(const VwgModel& vwg, double t0, double request_s) {
  if (vwg.synchronized) return request_s;
  const long j = long(std::floor((request_s - t0) * vwg.rate_hz + 1e-9));
  return t0 + double(j) / vwg.rate_hz;
}

// LAB12.4: double buffering swaps at a vsync, so a frame that missed one waits for the next
// (ceil, with the same slack: a render ending on a vsync makes it).
double swap_time(const DisplayModel& display, double t0, double render_end_s) {
  if (!display.vsync) return render_end_s;
  const double period = 1.0 / display.refresh_hz;
  const double m = std::ceil((render_end_s - t0) / period - 1e-9);
  return t0 + m * period;
}

Table make() { return Table{predict_constant_velocity, angle_between_deg, snapshot_time, swap_time}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "reference", "", rlab::labs::lab12::make);
