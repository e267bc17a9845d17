// LAB11 hidden tests: graded with the visible ones (`renderlab grade --lab 11 --tests all`):
// random cases against the reference's numbers, the degenerate inputs, and the whole loop
// (core/rlab/lab/simplify_lab.h) with your functions on an open patch and a sphere.
#include "lab11.h"
#include "lab11_tests.h"

#include <doctest/doctest.h>

#include <random>

namespace rlab::labs::lab11 {

TEST_SUITE("lab11 hidden") {

TEST_CASE("LAB11.1 random triangles and a degenerate one" * doctest::description("points=8")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test();
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  for (int i = 0; i < 50; ++i) {
    const Vec3 p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng)), p2(u(rng), u(rng), u(rng));
    const Quadric got = t.triangle_quadric(p0, p1, p2), want = lab::reference_triangle_quadric(p0, p1, p2);
    if (q_difference(got, want) < 1e-9) continue;
    INFO("triangle_quadric(" << d3(p0) << ", " << d3(p1) << ", " << d3(p2) << ") returned " << q_text(got)
                             << "; expected area * p p^T = " << q_text(want));
    if (got.b0 == 0 && got.b1 == 0 && got.b2 == 0 && got.c == 0) hint += std::string("classic mistake: p p^T missing the d terms") + "\n";
    CHECK_MESSAGE(q_difference(got, want) < 1e-9, hint);
    break;
  }
  const Quadric flat = t.triangle_quadric(Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2));
  INFO("triangle_quadric of the collinear (0 0 0), (1 1 1), (2 2 2) returned " << q_text(flat) << "; expected the zero quadric");
  CHECK_MESSAGE(q_difference(flat, Quadric{}) == 0.0, hint);
}

TEST_CASE("LAB11.3 an almost singular A and random invertible ones" * doctest::description("points=7")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test();
  // Two planes 1e-7 radians apart: A is nearly rank 1 and the exact solution lies far away.
  Quadric q = simp::plane_quadric({0, 0, 1}, {0, 0, 0}, 1.0);
  q += simp::plane_quadric(glm::normalize(glm::dvec3(0, 1e-7, 1)), {0, 0, 0.001}, 1.0);
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0);
  const glm::dvec3 got = t.optimal_position(q, a, b), want = lab::reference_optimal_position(q, a, b);
  INFO("optimal_position(two almost parallel planes, edge (0 0 0) - (1 0 0)) returned " << d3(got) << "; expected " << d3(want));
  if (!std::isfinite(got.x + got.y + got.z) || glm::length(got - 0.5 * (a + b)) > 1)
    hint += std::string("classic mistake: the singular solve not falling back: |det A| below 1e-9 max(diag)^3 or a solution farther than |b - a| from the midpoint means the best of a, b and the midpoint") + "\n";
  if (glm::length(got - 0.5 * (a + b)) < 1e-12) hint += "classic mistake: the midpoint always\n";
  CHECK_MESSAGE(glm::length(got - want) < 1e-9, hint);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 30; ++i) {
    Quadric r;
    for (int k = 0; k < 4; ++k)
      r += simp::plane_quadric(glm::normalize(glm::dvec3(u(rng), u(rng), u(rng))), {u(rng), u(rng), u(rng)}, 1.0 + u(rng) * 0.5);
    const glm::dvec3 ea(u(rng), u(rng), u(rng)), eb(u(rng), u(rng), u(rng));
    const glm::dvec3 g = t.optimal_position(r, ea, eb), w = lab::reference_optimal_position(r, ea, eb);
    if (glm::length(g - w) < 1e-9 * (1 + glm::length(w))) continue;
    INFO("optimal_position(4 random planes, edge " << d3(ea) << " - " << d3(eb) << ") returned " << d3(g) << "; expected " << d3(w));
    if (glm::length(g - 0.5 * (ea + eb)) < 1e-12) hint += std::string("classic mistake: the midpoint always") + "\n";
    CHECK_MESSAGE(glm::length(g - w) < 1e-9 * (1 + glm::length(w)), hint);
    break;
  }
}

TEST_CASE("LAB11.4 random boundary edges and a zero-length one" * doctest::description("points=5")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test();
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  for (int i = 0; i < 30; ++i) {
    const Vec3 p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng));
    const Vec3 n = glm::normalize(glm::cross(p1 - p0, Vec3(u(rng), u(rng), u(rng))));
    const Quadric got = t.boundary_quadric(p0, p1, n, 100.0), want = lab::reference_boundary_quadric(p0, p1, n, 100.0);
    if (q_difference(got, want) < 1e-9) continue;
    INFO("boundary_quadric(" << d3(p0) << ", " << d3(p1) << ", normal " << d3(n) << ", 100) returned " << q_text(got)
                             << "; expected " << q_text(want));
    if (got.a00 + got.a11 + got.a22 <= 0) hint += std::string("classic mistake: no boundary term, or a weight of 0 or below") + "\n";
    CHECK_MESSAGE(q_difference(got, want) < 1e-9, hint);
    break;
  }
  const Quadric zero = t.boundary_quadric(Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(0, 0, 1), 100.0);
  INFO("boundary_quadric of a zero-length edge returned " << q_text(zero) << "; expected the zero quadric");
  CHECK_MESSAGE(q_difference(zero, Quadric{}) == 0.0, hint);
}

TEST_CASE("LAB11.4 an open patch simplified to 10 % keeps its border on the outline" * doctest::description("points=10")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test(), r = reference();
  const Mesh patch = bumpy_patch(12);
  Expected<lab::LabSimplified> s = lab::simplify_readable(patch, 0.1, lab::kLabBoundaryWeight, t);
  Expected<lab::LabSimplified> want = lab::simplify_readable(patch, 0.1, lab::kLabBoundaryWeight, r);
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error()));
  REQUIRE(want.ok());
  // The constraint plane stands perpendicular to the (tilted) border triangle, not vertical,
  // so even the reference's border leaves the square's outline a little (0.0175 here).
  const double stray = border_stray(s->mesh), stray_want = border_stray(want->mesh);
  const Mesh welded = lab::weld_for_simplify(patch);
  const double hg = relative_hausdorff(welded, s->mesh), hw = relative_hausdorff(welded, want->mesh);
  INFO("the bumpy patch over [-1, 1]^2 (288 triangles) simplified to 10 % with your functions: " << s->mesh.indices.size() / 3
       << " triangles, its border up to " << stray << " from the square's outline (in x, z), Hausdorff distance " << hg
       << " of the diagonal; expected a border within " << stray_want << " + 0.005 (the reference's) and a Hausdorff distance at most 2 x the reference's "
       << hw);
  if (stray > stray_want + 0.005)
    hint += std::string("classic mistake: no boundary term (or a boundary weight of 0 or below): a border vertex's optimal point answers only to the surface's planes and drifts inward, the border shrinks") + "\n";
  CHECK_MESSAGE(stray <= stray_want + 0.005, hint);
  CHECK_MESSAGE(hg <= 2 * hw + 1e-4, hint);
}

TEST_CASE("LAB11 the patch and a sphere simplified to 10 % are as close to the input as the reference's" *
          doctest::description("points=10")) {
  std::string hint;  // the classic mistake that explains a failure, if one does
  const Table t = under_test(), r = reference();
  for (const Mesh& input : {bumpy_patch(12), lab_sphere()}) {
    Expected<lab::LabSimplified> got = lab::simplify_readable(input, 0.1, lab::kLabBoundaryWeight, t);
    Expected<lab::LabSimplified> want = lab::simplify_readable(input, 0.1, lab::kLabBoundaryWeight, r);
    REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
    REQUIRE(want.ok());
    const Mesh welded = lab::weld_for_simplify(input);
    const double hg = relative_hausdorff(welded, got->mesh), hw = relative_hausdorff(welded, want->mesh);
    const size_t ng = got->mesh.indices.size() / 3, nw = want->mesh.indices.size() / 3;
    INFO("mesh '" << input.name << "' (" << welded.indices.size() / 3 << " triangles) to 10 %: yours " << ng
                  << " triangles, Hausdorff distance " << hg << " of the diagonal; the reference's " << nw << " triangles, " << hw);
    INFO("expected: at most one triangle more and a Hausdorff distance at most 1.25 x the reference's + 1e-4");
    if (hg > 1.25 * hw + 1e-4)
      hint += std::string("classic mistakes that do this: the midpoint always (curved surfaces flattened), the cost from one end only, an unnormalised plane (large triangles dominate), the d terms missing, no boundary term") + "\n";
    CHECK_MESSAGE(ng <= nw + 1, hint);
    CHECK_MESSAGE(hg <= 1.25 * hw + 1e-4, hint);
  }
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab11
