// LAB11 visible tests: what `renderlab grade --lab 11` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which.
#include "lab11.h"
#include "lab11_tests.h"

#include <doctest/doctest.h>

namespace rlab::labs::lab11 {

TEST_SUITE("lab11 visible") {

TEST_CASE("LAB11.1 the quadric of a triangle in the plane z = 2" * doctest::description("points=15")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test();
  // (0 0 2), (3 0 2), (0 2 2): normal (0 0 1), d = -2, area 3: K = 3 (0 0 1 -2)(0 0 1 -2)^T.
  const Quadric q = t.triangle_quadric(Vec3(0, 0, 2), Vec3(3, 0, 2), Vec3(0, 2, 2));
  Quadric want;
  want.a22 = 3, want.b2 = -6, want.c = 12, want.weight = 3;
  INFO("triangle_quadric((0 0 2), (3 0 2), (0 2 2)) returned " << q_text(q));
  INFO("expected (hand-computed: n = (0 0 1), d = -2, area 3) " << q_text(want));
  if (q.a22 > 3.5 && std::fabs(q.a22 / 3 - 36) < 1)
    hint += std::string("classic mistake: the plane not normalised: the raw cross product has length 2 area = 6, so every entry is 36 times too large") + "\n";
  if (q.a22 == 3 && q.b2 == 0 && q.c == 0)
    hint += std::string("classic mistake: p p^T without the d terms: b = d n and c = d^2 are part of the quadric (the plane does not pass through the origin)") + "\n";
  CHECK_MESSAGE(q_difference(q, want) < 1e-12, hint);
}

TEST_CASE("LAB11.1 v^T K v is the area times the squared distance to a tilted plane" * doctest::description("points=10")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test();
  // The plane x + y + z = 1 through (1 0 0), (0 1 0), (0 0 1): area sqrt(3) / 2, unit normal (1 1 1) / sqrt 3.
  const Quadric q = t.triangle_quadric(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  const double area = std::sqrt(3.0) / 2;
  INFO("triangle_quadric((1 0 0), (0 1 0), (0 0 1)) returned " << q_text(q));
  CHECK_MESSAGE(std::fabs(q.weight - area) < 1e-12, hint);
  for (const glm::dvec3 x : {glm::dvec3(0.0), glm::dvec3(1, 1, 1), glm::dvec3(2, -1, 0.5)}) {
    const double dist = (x.x + x.y + x.z - 1) / std::sqrt(3.0);
    const double got = simp::quadric_error(q, x), want = area * dist * dist;
    INFO("v^T K v at x = " << d3(x) << ": " << got << ", expected area * distance^2 = " << want);
    if (std::fabs(got - 4 * area * area * want) < 1e-9 && want > 0)
      hint += std::string("classic mistake: the plane not normalised (a^2 + b^2 + c^2 must be 1)") + "\n";
    CHECK_MESSAGE(std::fabs(got - want) < 1e-9, hint);
  }
}

TEST_CASE("LAB11.2 the cost sums both ends' quadrics and divides by their weight" * doctest::description("points=10")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test();
  // q1: the plane z = 0 with weight 1; q2: the plane x = 1 with weight 3.
  const Quadric q1 = simp::plane_quadric({0, 0, 1}, {0, 0, 0}, 1.0);
  const Quadric q2 = simp::plane_quadric({1, 0, 0}, {1, 0, 0}, 3.0);
  const glm::dvec3 x(3, 5, 3);
  // (1 * 3^2 + 3 * 2^2) / (1 + 3) = 21 / 4 = 5.25.
  const double got = t.collapse_cost(q1, q2, x);
  INFO("collapse_cost(z = 0 weight 1, x = 1 weight 3, x = (3 5 3)) returned " << got
                                                                               << "; expected (1 * 9 + 3 * 4) / 4 = 5.25");
  if (std::fabs(got - simp::quadric_mean_error(q1, x)) < 1e-12 || std::fabs(got - simp::quadric_mean_error(q2, x)) < 1e-12)
    hint += std::string("classic mistake: the cost from one endpoint's quadric only: the collapsed vertex must answer to the planes of both ends (Q1 + Q2)") + "\n";
  if (std::fabs(got - 21) < 1e-9) hint += std::string("classic mistake: not divided by the weight (the mean squared distance, as core orders by)") + "\n";
  CHECK_MESSAGE(std::fabs(got - 5.25) < 1e-12, hint);
  const double other = t.collapse_cost(q1, q2, glm::dvec3(1, 0, 0));
  INFO("collapse_cost(..., x = (1 0 0)) returned " << other << "; expected 0 (on both planes)");
  CHECK_MESSAGE(std::fabs(other) < 1e-12, hint);
  const double zero = t.collapse_cost(Quadric{}, Quadric{}, x);
  INFO("collapse_cost of two empty quadrics returned " << zero << "; expected 0");
  CHECK_MESSAGE(zero == 0.0, hint);
}

TEST_CASE("LAB11.3 three planes meet in one point" * doctest::description("points=8")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test();
  Quadric q = simp::plane_quadric({1, 0, 0}, {1, 0, 0}, 1.0);
  q += simp::plane_quadric({0, 1, 0}, {0, 2, 0}, 2.0);
  q += simp::plane_quadric({0, 0, 1}, {0, 0, 3}, 0.5);
  const glm::dvec3 a(0.5, 1.5, 2.5), b(2.5, 2.5, 3.5);
  const glm::dvec3 got = t.optimal_position(q, a, b);
  INFO("optimal_position(planes x = 1, y = 2, z = 3, edge " << d3(a) << " - " << d3(b) << ") returned " << d3(got)
                                                               << "; expected (1 2 3), where the planes meet");
  if (glm::length(got - 0.5 * (a + b)) < 1e-12)
    hint += std::string("classic mistake: the midpoint always: solve A x = -b, the midpoint is only a fallback") + "\n";
  CHECK_MESSAGE(glm::length(got - glm::dvec3(1, 2, 3)) < 1e-9, hint);
}

TEST_CASE("LAB11.3 one plane: A is singular and the best of the ends and the midpoint is taken" *
          doctest::description("points=7")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test();
  const Quadric q = simp::plane_quadric({0, 0, 1}, {0, 0, 0}, 1.0);  // z = 0: every point of it is optimal
  struct Case {
    glm::dvec3 a, b, want;
  };
  const Case cases[] = {{{0, 0, 1}, {1, 0, -1}, {0.5, 0, 0}},   // the midpoint lies on the plane
                        {{0, 0, 2}, {1, 0, 0.5}, {1, 0, 0.5}},  // b is closest
                        {{0, 0, 0}, {1, 1, 0}, {0, 0, 0}}};     // all three on it: a, the first
  for (const Case& c : cases) {
    const glm::dvec3 got = t.optimal_position(q, c.a, c.b);
    INFO("optimal_position(plane z = 0, edge " << d3(c.a) << " - " << d3(c.b) << ") returned " << d3(got) << "; expected "
                                               << d3(c.want) << " (the least error of a, b, (a + b) / 2, the first on a tie)");
    if (glm::length(got - 0.5 * (c.a + c.b)) < 1e-12 && glm::length(c.want - 0.5 * (c.a + c.b)) > 1e-12)
      hint += "classic mistake: the midpoint always: when A is singular, the fallback takes the best of a, b and the midpoint\n";
    if (!std::isfinite(got.x + got.y + got.z) || glm::length(got) > 10)
      hint += std::string("classic mistake: the singular solve not falling back: det A = 0, so Cramer's rule divides by zero") + "\n";
    CHECK_MESSAGE(glm::length(got - c.want) < 1e-12, hint);
  }
}

TEST_CASE("LAB11.4 the constraint plane of a boundary edge stands perpendicular to its triangle" *
          doctest::description("points=10")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test();
  // Edge (0 0 0) - (2 0 0) of a triangle with normal (0 0 1): the plane y = 0, normal
  // (2 0 0) x (0 0 1) / 2 = (0 -1 0), weight 10 * |e|^2 = 40.
  const Quadric q = t.boundary_quadric(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 0, 1), 10.0);
  Quadric want;
  want.a11 = 40;
  INFO("boundary_quadric((0 0 0), (2 0 0), face normal (0 0 1), weight 10) returned " << q_text(q));
  INFO("expected (hand-computed: the plane y = 0, weight 10 * 2^2) " << q_text(want));
  if (q.a11 == 0 && q.a00 == 0 && q.a22 == 0 && q.c == 0)
    hint += std::string("classic mistake: no boundary term: without the perpendicular plane an open mesh's border shrinks inward") + "\n";
  if (q.a11 < 0) hint += std::string("classic mistake: a negative boundary weight: the constraint must penalise leaving the border") + "\n";
  if (std::fabs(q.a11 - 10) < 1e-9) hint += std::string("classic mistake: the weight not scaled by |p1 - p0|^2") + "\n";
  if (q.weight != 0) hint += std::string("the constraint's Quadric::weight must be 0: it is no surface, the mean error stays a mean over the surface's planes") + "\n";
  CHECK_MESSAGE(q_difference(q, want) < 1e-12, hint);
  const double at = simp::quadric_error(q, glm::dvec3(1, 0.5, 3));
  INFO("v^T K v at (1 0.5 3): " << at << ", expected 40 * 0.5^2 = 10");
  CHECK_MESSAGE(std::fabs(at - 10) < 1e-9, hint);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab11
