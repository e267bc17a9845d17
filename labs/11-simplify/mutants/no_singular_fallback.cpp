// LAB11 mutant 'no_singular_fallback': A x = -b solved without checking det A or the distance from the edge: a flat or straight neighbourhood (singular A) gives NaN or a point far away
#include "../lab11.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab11 {
namespace {

glm::dvec3 optimal_position(const Quadric& q, const glm::dvec3&, const glm::dvec3&) {
  double c00 = q.a11 * q.a22 - q.a12 * q.a12, c01 = q.a02 * q.a12 - q.a01 * q.a22, c02 = q.a01 * q.a12 - q.a02 * q.a11;
  double c11 = q.a00 * q.a22 - q.a02 * q.a02, c12 = q.a01 * q.a02 - q.a00 * q.a12, c22 = q.a00 * q.a11 - q.a01 * q.a01;
  double det = q.a00 * c00 + q.a01 * c01 + q.a02 * c02;  // the mistake: no test of det, no fallback
  glm::dvec3 r(-q.b0, -q.b1, -q.b2);
  return glm::dvec3(c00 * r.x + c01 * r.y + c02 * r.z, c01 * r.x + c11 * r.y + c12 * r.z, c02 * r.x + c12 * r.y + c22 * r.z) / det;
}

Table make() { return Table{nullptr, nullptr, optimal_position, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab11

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab11::Table, "mutant:no_singular_fallback",
                        "A x = -b solved without checking det A or the distance from the edge: a flat or straight neighbourhood (singular A) gives NaN or a point far away", rlab::labs::lab11::make);
