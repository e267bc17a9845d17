// LAB03 hidden tests (staff only: scripts/make-handout.sh leaves this file out). Graded with
// `renderlab grade --tests all`; Gradescope shows them after the grades are published.
#include "lab03.h"
#include "lab03_tests.h"

#include <doctest/doctest.h>

#include <random>

namespace rlab::labs::lab03 {

TEST_SUITE("lab03 hidden") {

TEST_CASE("LAB03.1 2000 random rays and boxes: the entry equals core's ray_box bit for bit" *
          doctest::description("points=10")) {
  const Table t = under_test();
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f), size(0.0f, 2.0f), chance(0.0f, 1.0f);
  int wrong = 0, wrong_parallel = 0, wrong_negative = 0;
  std::string first;
  for (int i = 0; i < 2000; ++i) {
    Vec3 d(u(rng), u(rng), u(rng));
    for (int a = 0; a < 3; ++a)
      if (chance(rng) < 0.2f) d[a] = 0.0f;  // axis-parallel rays
    if (d == Vec3(0.0f)) d.z = -1.0f;
    const Vec3 lo(u(rng), u(rng), u(rng));
    const Vec3 hi = lo + Vec3(size(rng), size(rng), size(rng));
    // Half of the origins inside the box's range on some axes (the ray may start inside).
    Vec3 o(u(rng), u(rng), u(rng));
    if (chance(rng) < 0.5f) o = lo + (hi - lo) * Vec3(chance(rng), chance(rng), chance(rng));
    const float tmin = chance(rng) < 0.5f ? 0.0f : 0.25f;
    const float tmax = chance(rng) < 0.5f ? kInfinity : 4.0f;
    const rc::RayData ray = ray_data(o, d, tmin, tmax);
    const float got = t.ray_box(ray, lo, hi, tmax);
    const float want = rc::ray_box(ray, lo, hi, tmax);
    if (got == want) continue;
    ++wrong;
    wrong_parallel += ray.parallel;
    wrong_negative += !ray.parallel;
    if (first.empty())
      first = "ray_box(" + ray_text(ray) + ", box " + text(lo) + " - " + text(hi) + ", tmax " + text(tmax) +
              ") returned " + text(got) + ", expected " + text(want);
  }
  INFO(wrong << " of 2000 random cases differ from core's rc::ray_box (bvh.h); the first: " << first);
  std::string hint;
  if (wrong_parallel > 0 && wrong_negative == 0)
    hint = "classic mistake: axis-parallel rays (inv_dir 0 on an axis): the slab holds the whole ray when lo <= o <= hi "
           "and none of it otherwise";
  else if (wrong_negative > 0)
    hint = "classic mistake: a negative direction component enters at hi (near = min(t0, t1)); or tn not started at "
           "ray.tmin, or tf not multiplied by lab::kSlabRobust";
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB03.1 a ray starting inside the box enters it at tmin" * doctest::description("points=5")) {
  const Table t = under_test();
  // Box [-1, 1]^3; from (0.2 0.1 -0.3) along (0.3 -0.7 0.2) the ray leaves through y = -1 at t = 1.1 / 0.7.
  const Vec3 lo(-1.0f), hi(1.0f), o(0.2f, 0.1f, -0.3f), d(0.3f, -0.7f, 0.2f);
  const float at0 = t.ray_box(ray_data(o, d, 0.0f, 100.0f), lo, hi, 100.0f);
  const float at_half = t.ray_box(ray_data(o, d, 0.5f, 100.0f), lo, hi, 100.0f);
  const float beyond = t.ray_box(ray_data(o, d, 2.0f, 100.0f), lo, hi, 100.0f);
  INFO("ray_box(ray from " << text(o) << " along " << text(d) << ", box (-1 -1 -1) - (1 1 1)) returned " << text(at0)
                           << " with tmin 0, " << text(at_half) << " with tmin 0.5, " << text(beyond)
                           << " with tmin 2");
  INFO("expected 0, 0.5 (the entry is clipped to [tmin, tmax]: the slabs' entries are negative) and inf (the ray leaves "
       "the box at t = 1.57, before tmin)");
  const std::string hint = (at0 < 0.0f || at_half < 0.5f)
                               ? std::string("classic mistake: tn not started at ray.tmin, so a ray starting inside "
                                             "returns the negative entry behind its origin")
                               : std::string();
  INFO(hint);
  CHECK(at0 == 0.0f);
  CHECK(at_half == 0.5f);
  CHECK(beyond == kInfinity);
}

TEST_CASE("LAB03.2 1000 random rays through 400 random triangles: the brute-force hit and the fast path's work" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const std::vector<rc::TrianglePoints> triangles = random_triangles(400, 4.0f, 1.2f, 7);
  const rc::Bvh bvh = rc::build_bvh(triangles);
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f);
  int wrong = 0, more_work = 0, less_work = 0;
  std::string first, first_work;
  for (int i = 0; i < 1000; ++i) {
    // Origins inside the cloud and around it, so many rays start inside boxes.
    const rc::RayData ray = ray_data(Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)), 0.0f, kInfinity);
    lab::BvhCounters counters;
    const rc::Hit got = traverse(t, bvh, ray, counters);
    const rc::Hit want = brute_closest(triangles, ray);
    rc::RayStats stats;
    fast_closest(bvh, ray, stats);
    if (got.triangle != want.triangle || got.t != want.t) {
      if (!wrong++) first = ray_text(ray) + ": " + describe(got) + ", brute force " + describe(want);
    } else if (counters.triangles_tested != stats.triangle_tests || counters.boxes_tested != stats.node_tests) {
      counters.triangles_tested > stats.triangle_tests ? ++more_work : ++less_work;
      if (first_work.empty())
        first_work = ray_text(ray) + ": " + describe(counters) + "; the fast bvh_closest " +
                     std::to_string(stats.node_tests) + " boxes, " + std::to_string(stats.triangle_tests) + " triangles";
    }
  }
  INFO(wrong << " of 1000 rays hit another triangle than brute force over all 400; the first: " << first);
  INFO((more_work + less_work) << " of the others tested other numbers of boxes or triangles than the fast path; the first: "
                             << first_work);
  std::string hint;
  if (wrong == 0 && more_work > 0)
    hint = "classic mistake: the right hits with more work: the farther child visited first, or no pruning against "
           "best.t (both children's boxes tested with tmax = best.t * rc::kPruneMargin, a popped node skipped when its "
           "entry is beyond that)";
  INFO(hint);
  CHECK(wrong == 0);
  CHECK(more_work + less_work == 0);
}

TEST_CASE("LAB03.2 axis-parallel rays through the shared edges and vertices of two grids: the brute-force hit" *
          doctest::description("points=8")) {
  const Table t = under_test();
  // Grid A: 4 x 4 unit cells at z = -3 over [-2, 2]^2 facing +z; grid B: the same at x = 4 facing -x.
  // Each cell is two triangles sharing a diagonal; neighbouring cells share edges and vertices.
  std::vector<rc::TrianglePoints> triangles;
  // The ids run against the coordinates (the highest x and y first), so the lower id of a tie
  // often lies in the subtree visited second.
  for (int j = 1; j >= -2; --j)
    for (int i = 1; i >= -2; --i) {
      const float x = float(i), y = float(j);
      triangles.push_back({Vec3(x, y, -3.0f), Vec3(x + 1, y, -3.0f), Vec3(x + 1, y + 1, -3.0f)});
      triangles.push_back({Vec3(x, y, -3.0f), Vec3(x + 1, y + 1, -3.0f), Vec3(x, y + 1, -3.0f)});
    }
  for (int j = 1; j >= -2; --j)
    for (int i = 1; i >= -2; --i) {
      const float y = float(i), z = float(j);
      triangles.push_back({Vec3(4.0f, y, z), Vec3(4.0f, y + 1, z), Vec3(4.0f, y + 1, z + 1)});
      triangles.push_back({Vec3(4.0f, y, z), Vec3(4.0f, y + 1, z + 1), Vec3(4.0f, y, z + 1)});
    }
  rc::BvhBuildOptions options;
  options.max_leaf = 2;  // many small boxes, touching along the grid lines
  options.traversal_cost = 0.1f;
  const rc::Bvh bvh = rc::build_bvh(triangles, options);
  int rays = 0, wrong = 0, ties_lost = 0;
  std::string first;
  for (int a = -5; a <= 5; ++a)
    for (int b = -5; b <= 5; ++b) {
      const float p = 0.5f * float(a), q = 0.5f * float(b);
      const rc::RayData along_z = ray_data(Vec3(p, q, 1.0f), Vec3(0.0f, 0.0f, -1.0f), 0.0f, kInfinity);
      const rc::RayData along_x = ray_data(Vec3(-1.0f, p, q), Vec3(1.0f, 0.0f, 0.0f), 0.0f, kInfinity);
      for (const rc::RayData& ray : {along_z, along_x}) {
        ++rays;
        lab::BvhCounters counters;
        const rc::Hit got = traverse(t, bvh, ray, counters);
        const rc::Hit want = brute_closest(triangles, ray);
        if (got.triangle == want.triangle && got.t == want.t) continue;
        ties_lost += got.valid() && got.t == want.t && got.triangle > want.triangle;
        if (!wrong++) first = ray_text(ray) + ": " + describe(got) + ", brute force " + describe(want);
      }
    }
  INFO(wrong << " of " << rays << " axis-parallel rays (along -z onto grid A, along +x onto grid B, through the grid "
             << "lines every 0.5) hit another triangle than brute force; the first: " << first);
  const std::string hint =
      ties_lost > 0 ? std::string("classic mistake: a higher id at the same t: a box entered at exactly best.t was pruned "
                                  "(entry >= best.t); the flat cells' boxes touch along the edge the ray runs through")
                    : std::string();
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB03.2 the empty tree and a ray that ends too soon miss; a row of 16 triangles: the fast path's hits and work" *
          doctest::description("points=7")) {
  const Table t = under_test();
  const rc::Bvh empty = rc::build_bvh({});
  lab::BvhCounters none;
  const rc::Hit in_empty = traverse(t, empty, ray_data(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f)), none);
  // 16 facing triangles at z = -1, -2, ..., -16 (ids in that order), and rays along -z.
  std::vector<rc::TrianglePoints> row;
  for (int i = 1; i <= 16; ++i) row.push_back(facing_triangle(float(i), 0.01f * float(i), 0.0f));
  const rc::Bvh bvh = rc::build_bvh(row);
  const rc::RayData ray = ray_data(Vec3(0.1f, 0.05f, 0.0f), Vec3(0.0f, 0.0f, -1.0f), 0.0f, kInfinity);
  const rc::RayData short_ray = ray_data(Vec3(0.1f, 0.05f, 0.0f), Vec3(0.0f, 0.0f, -1.0f), 0.0f, 0.5f);
  const rc::RayData late_ray = ray_data(Vec3(0.1f, 0.05f, 0.0f), Vec3(0.0f, 0.0f, -1.0f), 6.5f, kInfinity);
  lab::BvhCounters counters, short_counters, late_counters;
  const rc::Hit hit = traverse(t, bvh, ray, counters);
  const rc::Hit short_hit = traverse(t, bvh, short_ray, short_counters);
  const rc::Hit late_hit = traverse(t, bvh, late_ray, late_counters);
  rc::RayStats stats, late_stats;
  const rc::Hit want = fast_closest(bvh, ray, stats);
  const rc::Hit late_want = fast_closest(bvh, late_ray, late_stats);
  INFO("empty tree: " << describe(in_empty) << " (" << describe(none) << "); expected a miss");
  INFO("row of 16 triangles at t = 1 .. 16, " << ray_text(ray) << ": " << describe(hit) << " (" << describe(counters)
                                              << "); the fast bvh_closest: " << describe(want) << " ("
                                              << stats.node_tests << " boxes, " << stats.triangle_tests << " triangles)");
  INFO("the same ray with tmax 0.5: " << describe(short_hit) << ", expected a miss; with tmin 6.5: " << describe(late_hit)
                                      << " (" << describe(late_counters) << "), the fast path: " << describe(late_want)
                                      << " (" << late_stats.node_tests << " boxes, " << late_stats.triangle_tests
                                      << " triangles)");
  std::string hint;
  if (hit.triangle == want.triangle && counters.triangles_tested > stats.triangle_tests)
    hint = "classic mistake: the farther child visited first, or no pruning: the hit at t = 1 makes every other box "
           "of the row prunable";
  INFO(hint);
  CHECK(!in_empty.valid());
  CHECK(in_empty.t == kInfinity);
  CHECK(!short_hit.valid());
  CHECK(short_hit.t == kInfinity);
  REQUIRE(want.triangle == 0u);
  CHECK(hit.triangle == 0u);
  CHECK(hit.t == want.t);
  CHECK(late_hit.triangle == late_want.triangle);
  CHECK(counters.boxes_tested == stats.node_tests);
  CHECK(counters.triangles_tested == stats.triangle_tests);
  CHECK(late_counters.triangles_tested == late_stats.triangle_tests);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab03
