// Rotations as unit quaternions in double precision, the vocabulary of the latency model:
// the rotation vector (log) of a quaternion and back (exp), the angle between two
// orientations, slerp. No Euler angles anywhere in prediction or error measurement.
//
// Sources: LaValle, "Virtual Reality" (Cambridge, 2016-2023), ch. 3.3 (quaternions, the
// axis-angle form) and ch. 9.1 (integrating angular velocity on quaternions); Shoemake,
// "Animating rotation with quaternion curves", SIGGRAPH 1985 (slerp).
//
// Numeric contract: double precision throughout (glm::dquat), because the tests compare
// predictions to ground truth at 1e-5 degrees, below what a float quaternion can resolve
// (a float's epsilon is 7e-6 degrees of rotation already). The angle between a and b is
// 2 atan2(|v|, |w|) of the relative rotation a^-1 b, which equals 2 acos(|a . b|) but stays
// accurate for tiny angles, where acos of a number near 1 loses half the digits.
// Orientations map head (body) coordinates to world coordinates; an angular velocity
// omega (rad/s) is a world-frame vector: q(t + h) = exp(omega h) q(t).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace rlab::latency {

using DQuat = glm::dquat;  // (w, x, y, z) stored as glm does; construct as DQuat(w, x, y, z)
using DVec3 = glm::dvec3;

inline constexpr double kPiD = 3.14159265358979323846;
inline double degrees(double radians) { return radians * (180.0 / kPiD); }
inline double radians(double degrees) { return degrees * (kPiD / 180.0); }

// The rotation vector r (axis * angle, |r| <= pi) of unit quaternion q: exp(r) == +-q.
inline DVec3 rotation_vector(DQuat q) {
  if (q.w < 0) q = -q;  // the shorter way round
  const DVec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-300) return DVec3(0.0);
  const double angle = 2.0 * std::atan2(s, q.w);
  return v * (angle / s);
}

// The unit quaternion of rotation vector r (any length: angles past pi wrap correctly).
inline DQuat from_rotation_vector(const DVec3& r) {
  const double angle = glm::length(r);
  if (angle < 1e-12) {  // series: sin(a/2)/a = 1/2 - a^2/48
    const double k = 0.5 - angle * angle / 48.0;
    return glm::normalize(DQuat(1.0 - angle * angle / 8.0, r.x * k, r.y * k, r.z * k));
  }
  const double k = std::sin(0.5 * angle) / angle;
  return DQuat(std::cos(0.5 * angle), r.x * k, r.y * k, r.z * k);
}

// The angle in degrees of the rotation taking orientation a to b (0..180).
inline double angle_between_deg(const DQuat& a, const DQuat& b) {
  const DQuat d = glm::conjugate(a) * b;
  return degrees(2.0 * std::atan2(glm::length(DVec3(d.x, d.y, d.z)), std::abs(d.w)));
}

// Spherical linear interpolation along the shorter arc, s in [0, 1].
inline DQuat slerp_shortest(const DQuat& a, DQuat b, double s) {
  if (glm::dot(a, b) < 0) b = -b;
  const DVec3 r = rotation_vector(b * glm::conjugate(a));  // world-frame step a -> b
  return glm::normalize(from_rotation_vector(r * s) * a);
}

// The heading of the view direction (the head's -Z) in degrees, for plots and tables
// only: positive turns from -Z toward -X (a positive rotation about +Y).
inline double yaw_deg(const DQuat& q) {
  const DVec3 f = q * DVec3(0, 0, -1);
  return degrees(std::atan2(-f.x, -f.z));
}

}  // namespace rlab::latency
