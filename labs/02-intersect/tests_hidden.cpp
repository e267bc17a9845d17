// LAB02 hidden tests (staff only: scripts/make-handout.sh leaves this file out). Graded with
// `renderlab grade --tests all`; Gradescope shows them after the grades are published.
#include "lab02.h"
#include "lab02_tests.h"

#include <doctest/doctest.h>

namespace rlab::labs::lab02 {

TEST_SUITE("lab02 hidden") {

TEST_CASE("LAB02.1 a degenerate triangle and a ray in the triangle's plane are never hit" *
          doctest::description("points=5")) {
  const Table t = under_test();
  const rc::Ray ray = ray_down_z();
  const rc::TrianglePoints point = {Vec3(0.0f, 0.0f, -3.0f), Vec3(0.0f, 0.0f, -3.0f), Vec3(0.0f, 0.0f, -3.0f)};
  const rc::TrianglePoints needle = {Vec3(-1.0f, 0.0f, -3.0f), Vec3(1.0f, 0.0f, -3.0f), Vec3(0.0f, 0.0f, -3.0f)};
  const rc::TrianglePoints twice = {Vec3(-1.0f, 0.0f, -3.0f), Vec3(1.0f, 0.0f, -3.0f), Vec3(1.0f, 0.0f, -3.0f)};
  rc::Ray in_plane = ray_down_z();
  in_plane.origin = Vec3(0.0f, -2.0f, -3.0f);
  in_plane.direction = Vec3(0.0f, 1.0f, 0.0f);  // in the plane z = -3 of facing_triangle(3)
  const Result a = call(t.intersect, ray, point, ray.tmax), b = call(t.intersect, ray, needle, ray.tmax),
               c = call(t.intersect, ray, twice, ray.tmax),
               d = call(t.intersect, in_plane, facing_triangle(3.0f), in_plane.tmax),
               ok = call(t.intersect, ray, facing_triangle(3.0f), ray.tmax);
  INFO("the ray along -z through (0 0 -3): three equal vertices " << result_text(a) << "; three on a line "
       << result_text(b) << "; two equal vertices " << result_text(c));
  INFO("a ray from (0 -2 -3) along (0 1 0), in the plane of facing_triangle(3): " << result_text(d));
  INFO("the non-degenerate facing_triangle(3): " << result_text(ok) << " (expected a hit)");
  INFO("expected a miss for all four: det == 0");
  const bool nan = (a.hit && std::isnan(a.t)) || (b.hit && std::isnan(b.t)) || (c.hit && std::isnan(c.t)) ||
                   (d.hit && std::isnan(d.t));
  const std::string hint = (a.hit || b.hit || c.hit || d.hit) ? std::string(
      "classic mistake: no det == 0 check. 1 / det is infinite, b1, b2 and t become NaN, and tests written as "
      "`if (b1 < 0 || b1 > 1) return false` let NaN through (every comparison with NaN is false)") +
      (nan ? ": here t is NaN." : ".") : std::string();
  INFO(hint);
  REQUIRE(ok.hit);
  CHECK(!(a.hit || b.hit || c.hit || d.hit));
}

TEST_CASE("LAB02.1 rays exactly through the shared diagonal of a quad hit one of its two triangles" *
          doctest::description("points=5")) {
  const Table t = under_test();
  // The quad (-1 -1) (1 -1) (1 1) (-1 1) at z = -2, split along the diagonal from (-1 -1) to
  // (1 1). Every number below is exact in float, so b1 = 0 (or b2 = 0) exactly on the diagonal.
  const Vec3 c0(-1.0f, -1.0f, -2.0f), c1(1.0f, -1.0f, -2.0f), c2(1.0f, 1.0f, -2.0f), c3(-1.0f, 1.0f, -2.0f);
  const rc::TrianglePoints a = {c0, c1, c2}, b = {c0, c2, c3};
  const rc::Ray interior = ray_to(0.5f, -0.5f, 2.0f);  // through the inside of a, off the diagonal
  const bool hits_inside = call(t.intersect, interior, a, interior.tmax).hit;
  int leaks = 0;
  for (float s : {-1.0f, -0.75f, -0.5f, -0.25f, 0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
    const rc::Ray ray = ray_to(s, s, 2.0f);
    const Result ra = call(t.intersect, ray, a, ray.tmax), rb = call(t.intersect, ray, b, ray.tmax);
    if (ra.hit || rb.hit) continue;
    ++leaks;
    INFO("the ray from the origin through (" << s << " " << s << " -2), on the diagonal: triangle "
         << tri_text(a) << " gave " << result_text(ra) << ", " << tri_text(b) << " gave " << result_text(rb));
    CHECK((ra.hit || rb.hit));
  }
  INFO(leaks << " of 9 rays through the diagonal (two of them through its end points) missed both triangles");
  INFO("the ray through (0.5 -0.5 -2), inside " << tri_text(a) << ": " << std::string(hits_inside ? "a hit" : "a miss (expected a hit)"));
  const std::string hint = leaks && hits_inside ? std::string(
      "classic mistake: strict inequalities (b1 > 0, b1 + b2 < 1) throw away the rays exactly on an edge: a crack "
      "between two triangles that share it.") : std::string();
  INFO(hint);
  CHECK(hits_inside);
  CHECK(leaks == 0);
}

TEST_CASE("LAB02.2 no shadow acne 10000 units from the origin nor right at it" * doctest::description("points=5")) {
  const Table t = under_test();
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  // Far: triangles of size ~100 around (7000 -9000 12000), where a float step is ~0.001.
  // Near: points within ~1e-4 of the origin on triangles of size ~1.
  std::vector<rc::TrianglePoints> far, near;
  for (int i = 0; i < 10; ++i) {
    const Vec3 c(7000.0f, -9000.0f, 12000.0f);
    far.push_back({c + 100.0f * Vec3(u(rng), u(rng), u(rng)), c + 100.0f * Vec3(u(rng), u(rng), u(rng)),
                   c + 100.0f * Vec3(u(rng), u(rng), u(rng))});
    // A triangle of size 1 whose centroid is within 1e-5 of the origin, sampled within 1e-4
    // of its centroid: p is computed from coordinates of size 1, so it is ~1e-7 off the
    // plane, while |p| < 1e-4.
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const Vec3 e = 1e-5f * Vec3(u(rng), u(rng), u(rng));
    near.push_back({a, b, -(a + b) + e});
  }
  const Acne af = count_acne(t.shadow_origin, far, 200, 3u), an = count_acne(t.shadow_origin, near, 200, 4u, 1e-4f);
  INFO("around (7000 -9000 12000): " << acne_text(af));
  INFO("around the origin: " << acne_text(an));
  INFO("expected no self-hit, every origin on n's side, none moved more than 1e-4 * max(1, max |p_i|)");
  const std::string hint = af.self_hits && !an.self_hits
      ? std::string("classic mistake: a fixed epsilon (p + 1e-4 n, say). At 10^4 a float step is 0.001: the offset "
                    "rounds away. Move by a number of float steps instead.")
      : an.self_hits && !af.self_hits
      ? std::string("classic mistake: only float steps. Near 0 a float step is tiny, but p was computed from "
                    "coordinates of size 1 and is off the plane by ~1e-7: move by a fixed distance where |p_i| < 1/32.")
      : acne_hint(af.self_hits ? af : an);
  INFO(hint);
  REQUIRE(af.rays > 5000);
  REQUIRE(an.rays > 5000);
  CHECK(af.self_hits + an.self_hits + af.wrong_side + an.wrong_side + af.too_far + an.too_far == 0);
}

TEST_CASE("LAB02.2 a blocker 0.001 above the surface still casts its shadow" * doctest::description("points=5")) {
  const Table t = under_test();
  // The floor y = 0 (normal +y) and, 0.001 above it, a small triangle over the point p.
  const Vec3 p(0.3f, 0.0f, -0.7f), n(0.0f, 1.0f, 0.0f);
  const rc::TrianglePoints blocker = {Vec3(0.2f, 0.001f, -0.6f), Vec3(0.4f, 0.001f, -0.6f), Vec3(0.3f, 0.001f, -0.9f)};
  const Vec3 o = t.shadow_origin(p, n);
  rc::Ray up;
  up.origin = o;
  up.direction = Vec3(0.0f, 1.0f, 0.0f);  // a directional light straight above
  up.tmin = 0.0f;
  up.tmax = kInfinity;
  float th, b1, b2;
  const bool shadowed = lab::reference_intersect(up, blocker, up.tmax, th, b1, b2);
  INFO("shadow_origin(p = " << text(p) << ", n = (0 1 0)) returned " << text(o)
                            << "; the ray from there straight up " << std::string(shadowed ? "hits" : "misses")
                            << " the blocker at y = 0.001 (tested with the reference's intersect)");
  INFO("expected an origin above the floor (y > 0), below the blocker, so the ray hits it");
  const std::string hint = !(o.y > 0.0f) ? std::string("classic mistake: no offset (or one along -n): the origin is not "
                                                       "above the surface, so the surface can shadow itself.")
                           : !shadowed   ? std::string("classic mistake: the offset is too large: the shadow ray starts "
                                                       "beyond the blocker, and the contact shadow is lost.")
                                         : std::string();
  INFO(hint);
  CHECK(o.y > 0.0f);
  CHECK(shadowed);
}

TEST_CASE("LAB02.1 4000 random rays and triangles: hits and t and barycentrics as the exact solution" *
          doctest::description("points=10")) {
  const Table t = under_test();
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int wrong = 0, hits = 0, tested = 0, front_hits = 0;
  std::string first, hint;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 c(u(rng), u(rng), -3.0f + u(rng));
    const rc::TrianglePoints tri = {c + Vec3(u(rng), u(rng), u(rng)), c + Vec3(u(rng), u(rng), u(rng)),
                                    c + Vec3(u(rng), u(rng), u(rng))};
    rc::Ray ray;
    ray.origin = Vec3(0.2f * u(rng), 0.2f * u(rng), 0.2f * u(rng));
    // Aimed at a point of the triangle's plane with barycentrics (a1, a2) in [-0.2, 1]^2
    // (a third of them inside), reached at t in [1.25, 3.3].
    const float a1 = 0.4f + 0.6f * u(rng), a2 = 0.4f + 0.6f * u(rng);
    const Vec3 target = (1.0f - a1 - a2) * tri.p0 + a1 * tri.p1 + a2 * tri.p2;
    ray.direction = (target - ray.origin) * (0.55f + 0.25f * u(rng));
    ray.tmin = i % 4 == 0 ? 2.5f : 0.0f;
    ray.tmax = i % 4 == 1 ? 3.0f : 100.0f;
    // The ground truth in double; pairs within 1e-4 of an edge or of tmin / tmax are left
    // out (float rounding may go either way there).
    const Exact x = solve_exact(ray, tri);
    if (x.degenerate || std::fabs(x.det) < 1e-3) continue;
    constexpr double kMargin = 1e-4;
    const double b0 = 1.0 - x.b1 - x.b2;
    const bool inside = x.b1 > kMargin && x.b2 > kMargin && b0 > kMargin && x.t > ray.tmin + kMargin && x.t < ray.tmax - kMargin;
    const bool outside = x.b1 < -kMargin || x.b2 < -kMargin || b0 < -kMargin || x.t < ray.tmin - kMargin || x.t > ray.tmax + kMargin;
    if (!inside && !outside) continue;
    ++tested;
    hits += inside;
    const Result r = call(t.intersect, ray, tri, ray.tmax);
    const bool ok = inside ? r.hit && std::fabs(r.t - x.t) <= 1e-4 * std::max(1.0, std::fabs(x.t)) &&
                                 std::fabs(r.b1 - x.b1) <= 1e-4 && std::fabs(r.b2 - x.b2) <= 1e-4
                           : !r.hit;
    front_hits += inside && r.hit && x.det > 0;
    if (ok || wrong++) continue;
    char text[200];
    std::snprintf(text, sizeof text, "; expected %s (exact: t = %.6g, b1 = %.6g, b2 = %.6g, det %s 0)",
                  inside ? "a hit" : "a miss", x.t, x.b1, x.b2, x.det < 0 ? "<" : ">");
    first = "intersect(" + ray_text(ray) + ", " + tri_text(tri) + ") returned " + result_text(r) + text;
    if (inside && !r.hit && x.det < 0)
      hint = "classic mistake: det < 0 is rejected (back-face culling): this triangle is seen from its back.";
    else if (!inside && r.hit && x.t < ray.tmin)
      hint = "classic mistake: t is not checked against ray.tmin.";
    else if (!inside && r.hit && b0 < 0)
      hint = "classic mistake: b1 + b2 <= 1 is not checked.";
  }
  INFO(wrong << " of " << tested << " (ray, triangle) pairs (" << hits << " of them hits) differ from the exact solution"
             << (wrong ? "; first: " + first : std::string()));
  if (front_hits == 0 && hint.find("culling") != std::string::npos) hint.clear();  // it never hits at all
  INFO(hint);
  CHECK(tested > 2000);
  CHECK(hits > 800);
  CHECK(wrong == 0);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab02
