// What LAB12's tests share: the implementation under test, the reference, a table that is
// the reference except for one function under test, printing, rotations built from an axis
// and an angle (the ground truth: a known rotation, so a known angle and a known future),
// and the pipeline run through the lab's readable path next to core's simulate().
#pragma once

#include "lab12.h"

#include "../framework/lab_test_support.h"

#include <rlab/latency/head_trace.h>
#include <rlab/latency/pipeline.h>
#include <rlab/latency/rotation.h>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace rlab::labs::lab12 {

inline Table under_test() { return require_table(table(implementation_under_test())); }
inline Table reference() { return require_table(table("reference")); }

// The reference with one entry taken from the implementation under test, so that a test of
// LAB12.k fails only for LAB12.k's mistakes.
inline Table only_predict() {
  Table t = reference();
  t.predict_constant_velocity = under_test().predict_constant_velocity;
  return t;
}
inline Table only_angle() {
  Table t = reference();
  t.angle_between_deg = under_test().angle_between_deg;
  return t;
}
inline Table only_snapshot() {
  Table t = reference();
  t.snapshot_time = under_test().snapshot_time;
  return t;
}
inline Table only_swap() {
  Table t = reference();
  t.swap_time = under_test().swap_time;
  return t;
}

inline constexpr double kPi = 3.14159265358979323846;

inline std::string text(double x) {
  char s[40];
  std::snprintf(s, sizeof s, "%.12g", x);
  return s;
}
inline std::string text(const DQuat& q) {
  char s[128];
  std::snprintf(s, sizeof s, "(w %.9f x %.9f y %.9f z %.9f)", q.w, q.x, q.y, q.z);
  return s;
}

// The rotation of angle_deg about axis (any length > 0): the ground truth of every test.
inline DQuat rotation(DVec3 axis, double angle_deg) {
  return latency::from_rotation_vector(glm::normalize(axis) * (angle_deg * kPi / 180.0));
}
// The angle between two orientations measured by core (latency/rotation.h), to judge a result.
inline double off_deg(const DQuat& a, const DQuat& b) { return latency::angle_between_deg(a, b); }
inline bool unit(const DQuat& q) { return std::abs(glm::length(q) - 1.0) < 1e-9; }

// The Euler-angle extrapolation a student might write (glm's pitch-yaw-roll), to recognise it.
inline DQuat euler_prediction(const TimedOrientation& a, const TimedOrientation& b, double h) {
  const DVec3 ea = glm::eulerAngles(a.q), eb = glm::eulerAngles(b.q);
  return glm::normalize(DQuat(eb + (eb - ea) * (h / (b.t - a.t))));
}
// The world-frame velocity from the head-frame step a^-1 b (the wrong order).
inline DQuat body_step_prediction(const TimedOrientation& a, const TimedOrientation& b, double h) {
  const DVec3 w = latency::rotation_vector(glm::conjugate(a.q) * b.q) / (b.t - a.t);
  return glm::normalize(latency::from_rotation_vector(w * h) * b.q);
}
// omega not divided by the time step.
inline DQuat undivided_prediction(const TimedOrientation& a, const TimedOrientation& b, double h) {
  const DVec3 w = latency::rotation_vector(b.q * glm::conjugate(a.q));
  return glm::normalize(latency::from_rotation_vector(w * h) * b.q);
}

// What a wrong prediction looks like, for the failure message ("" when none fits).
inline std::string prediction_hint(const DQuat& got, const TimedOrientation& a, const TimedOrientation& b, double h) {
  if (!unit(got)) return "the result is not a unit quaternion (normalise it)";
  if (h != 0 && off_deg(got, b.q) < 1e-9) return "the prediction is the last sample b: omega h was not applied";
  if (off_deg(got, undivided_prediction(a, b, h)) < 1e-6)
    return "classic mistake: omega = log(b a^-1) not divided by (b.t - a.t): the prediction barely moves";
  if (off_deg(got, body_step_prediction(a, b, h)) < 1e-6)
    return "classic mistake: the step a^-1 b (the head frame) used on the left of b as if it were the world frame: "
           "use b a^-1 (orientations map head to world)";
  if (off_deg(got, euler_prediction(a, b, h)) < 1e-6)
    return "classic mistake: Euler angles (yaw, pitch, roll) extrapolated one by one: exact only about one axis; "
           "use the rotation vector log(b a^-1)";
  const DVec3 w = latency::rotation_vector(b.q * glm::conjugate(a.q)) / (b.t - a.t);
  if (off_deg(got, glm::normalize(latency::from_rotation_vector(-w * h) * b.q)) < 1e-6)
    return "classic mistake: the step reversed (a b^-1): the prediction turns backwards";
  return "";
}

// A trace turning at a constant rate about a fixed world axis from `start`: q(t) =
// exp(axis rate t) start, exact at any t (the analytic case of constant angular velocity).
inline latency::HeadTrace steady_turn(DVec3 axis, double rate_deg_s, DQuat start, double t0 = 0) {
  latency::HeadTrace t;
  t.name = "steady turn";
  const DVec3 n = glm::normalize(axis);
  t.analytic = [=](double time) {
    return latency::HeadSample{time, glm::normalize(rotation(n, rate_deg_s * (time - t0)) * start)};
  };
  t.start_s = t0;
  t.end_s = INFINITY;
  return t;
}

// The pipeline with `t` and with core, REQUIREd to run.
struct BothRuns {
  latency::LatencyResult lab, core;
};
inline BothRuns run_both(const latency::HeadTrace& trace, const latency::LatencySettings& s, const Table& t,
                         const std::string& hint) {
  Expected<latency::LatencyResult> core = latency::simulate(trace, s);
  REQUIRE_MESSAGE(core.ok(), (core.ok() ? "" : core.error()));
  Expected<latency::LatencyResult> lab = lab::simulate_readable(trace, s, t);
  INFO(hint);
  REQUIRE_MESSAGE(lab.ok(), (lab.ok() ? "" : lab.error()));
  REQUIRE_MESSAGE(lab->frames.size() == core->frames.size(),
                  "the pipeline showed " << lab->frames.size() << " refreshes, core's " << core->frames.size());
  return {std::move(*lab), std::move(*core)};
}

}  // namespace rlab::labs::lab12
