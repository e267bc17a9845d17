// LAB12 latency: write the four functions below. README.md explains the task, how to see your
// picture in the app and how to grade it.
//
// Orientations are unit quaternions in double precision, DQuat(w, x, y, z) (glm::dquat), that
// map head coordinates to world coordinates; the head looks down its -Z, +Y up. q * p is "p,
// then q" (q applied on the left is a rotation in world coordinates), glm::conjugate(q) is the
// inverse of a unit q, glm::normalize(q), glm::dot(a, b) = a.w b.w + a.x b.x + ... and
// DVec3(q.x, q.y, q.z) is the vector part. q and -q are the same orientation.
// A rotation vector r (DVec3) is axis * angle in radians. Write log and exp yourself (a few
// lines each, see README.md), not with glm's or core's helpers:
//   exp(r) = (cos(|r|/2), sin(|r|/2) r/|r|)            (r = 0: the identity)
//   log(q) = 2 atan2(|v|, w) v/|v|   with w >= 0 (flip q first), v = (q.x, q.y, q.z)
// Times are seconds (double).
#include "lab12.h"

#include <cmath>

namespace rlab::labs::lab12 {
namespace {

// LAB12.1 predict_constant_velocity: the orientation at b.t + horizon_s if the head keeps
// turning as it did from a to b (a.t < b.t):
//   omega = log(b.q a.q^-1) / (b.t - a.t)       the world-frame angular velocity, rad/s
//   return normalize(exp(omega horizon_s) b.q)
// Mind the order b.q a.q^-1 (the step in world coordinates, applied on the left of b), the
// division by the time step, and: no Euler angles.
DQuat predict_constant_velocity(const TimedOrientation& a, const TimedOrientation& b, double horizon_s) {
  // TODO(LAB12.1)
  (void)a;
  (void)horizon_s;
  return b.q;  // no prediction: the last sample (the pipeline still runs, just late)
}

// LAB12.2 angle_between_deg: the angle in degrees, 0..180, of the rotation from a to b:
//   d = a^-1 b = (w, v);  angle = 2 atan2(|v|, |w|)
// |w| because q and -q are the same orientation; atan2 rather than 2 acos(w), which loses
// tiny angles (acos near 1) and is NaN when rounding makes |w| a hair above 1.
double angle_between_deg(const DQuat& a, const DQuat& b) {
  // TODO(LAB12.2)
  (void)a;
  (void)b;
  return 0.0;
}

// LAB12.3 snapshot_time: the time of the VWG snapshot a render requested at request_s uses.
//   vwg.synchronized: a fresh snapshot at the request: request_s
//   otherwise the VWG ticks at t0 + j / vwg.rate_hz and the render takes the newest tick at or
//   before the request: j = floor((request_s - t0) vwg.rate_hz + 1e-9), time t0 + j / rate_hz
// (the 1e-9 periods count a tick that falls on the request, up to rounding, as at or before).
double snapshot_time(const VwgModel& vwg, double t0, double request_s) {
  // TODO(LAB12.3)
  (void)vwg;
  (void)request_s;
  return t0;  // the trace's first instant: every render shows the first pose
}

// LAB12.4 swap_time: when a frame whose render ends at render_end_s goes on screen.
//   display.vsync: at the first vsync at or after the end; vsyncs at t0 + m / refresh_hz,
//                  m = ceil((render_end_s - t0) / period - 1e-9), period = 1 / refresh_hz
//   no vsync:      at the end itself (the new frame tears into the scan-out)
// A frame that misses a vsync waits a whole refresh for the next one.
double swap_time(const DisplayModel& display, double t0, double render_end_s) {
  // TODO(LAB12.4)
  (void)display;
  (void)t0;
  return render_end_s;  // right only without vsync
}

Table make() { return Table{predict_constant_velocity, angle_between_deg, snapshot_time, swap_time}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "student", "", rlab::labs::lab12::make);
