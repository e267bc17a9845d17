// LAB03 visible tests: what `renderlab grade --lab 03` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. The LAB03.2 tests walk the
// tree with the reference's slab test, so a mistake in LAB03.1 costs points only there (and
// in the lab-scene test, which uses both of yours).
#include "lab03.h"
#include "lab03_tests.h"

#include "../framework/labs.h"

#include <doctest/doctest.h>

namespace rlab::labs::lab03 {

TEST_SUITE("lab03 visible") {

TEST_CASE("LAB03.1 slab test: a ray entering a box at t = 2 and the boxes it misses" *
          doctest::description("points=8")) {
  const Table t = under_test();
  // d = (1, 0.5, 0.25): inv_dir = (1, 2, 4), exact.
  const rc::RayData ray = ray_data(Vec3(0.0f), Vec3(1.0f, 0.5f, 0.25f));
  const Vec3 lo(2.0f, -1.0f, -2.0f), hi(5.0f, 3.0f, 2.0f);
  // x: [2, 5]; y: [-2, 6]; z: [-8, 8]  ->  [2, 5]: entry 2.
  const float entry = t.ray_box(ray, lo, hi, 100.0f);
  const float short_range = t.ray_box(ray, lo, hi, 1.5f);
  const float behind = t.ray_box(ray, Vec3(-5.0f, -3.0f, -2.0f), Vec3(-2.0f, 1.0f, 2.0f), 100.0f);
  const float beside = t.ray_box(ray, Vec3(2.0f, 4.0f, -2.0f), Vec3(5.0f, 6.0f, 2.0f), 100.0f);
  INFO("ray_box(" << ray_text(ray) << ", box " << text(lo) << " - " << text(hi) << ", tmax 100) returned " << text(entry)
                  << "; with tmax 1.5: " << text(short_range));
  INFO("box (-5 -3 -2) - (-2 1 2) behind the origin: " << text(behind) << "; box (2 4 -2) - (5 6 2) beside the ray: "
                                                       << text(beside));
  INFO("expected 2 (x enters at 2, y at -2, z at -8: the largest entry), then inf (the box starts beyond tmax), "
       "inf (behind: exits at t = -2 < tmin), inf (y in [8, 12] and x in [2, 5] do not overlap)");
  CHECK(entry == 2.0f);
  CHECK(short_range == kInfinity);
  CHECK(behind == kInfinity);
  CHECK(beside == kInfinity);
}

TEST_CASE("LAB03.1 slab test: negative direction components enter at hi" * doctest::description("points=8")) {
  const Table t = under_test();
  // d = (-0.5, 0.25, -1): inv_dir = (-2, 4, -1). Box [-3, 1] x [-1, 2] x [-4, -2]:
  // x: t0 = (-3) (-2) = 6, t1 = (1) (-2) = -2 -> [-2, 6]; y: [-4, 8]; z: t0 = 4, t1 = 2 -> [2, 4].
  const rc::RayData ray = ray_data(Vec3(0.0f), Vec3(-0.5f, 0.25f, -1.0f));
  const Vec3 lo(-3.0f, -1.0f, -4.0f), hi(1.0f, 2.0f, -2.0f);
  const float entry = t.ray_box(ray, lo, hi, 100.0f);
  // Almost along -x: x enters at hi.x, y and z are inside the box all the way.
  const rc::RayData back = ray_data(Vec3(0.5f, 0.0f, -3.0f), Vec3(-1.0f, -0.001f, 0.001f));
  const float entry_x = t.ray_box(back, Vec3(-6.0f, -1.0f, -4.0f), Vec3(-3.5f, 1.0f, -2.0f), 100.0f);
  INFO("ray_box(" << ray_text(ray) << ", box " << text(lo) << " - " << text(hi) << ", tmax 100) returned "
                  << text(entry));
  INFO("ray_box(" << ray_text(back) << ", box (-6 -1 -4) - (-3.5 1 -2), tmax 100) returned " << text(entry_x));
  INFO("expected 2 (z: (hi - o) / d = (-2) / (-1) = 2 is the entry, (lo - o) / d = 4 the exit) and 4 (x enters at "
       "(hi.x - o.x) / d.x = (-3.5 - 0.5) / -1 = 4)");
  const std::string hint = entry == kInfinity || entry_x == kInfinity
                               ? std::string("classic mistake: (lo - o) / d taken as the entry on every axis. With "
                                             "d_a < 0 the ray meets hi_a first: near = min(t0, t1), far = max(t0, t1)")
                               : std::string();
  INFO(hint);
  CHECK(entry == 2.0f);
  CHECK(entry_x == doctest::Approx(4.0f));
}

TEST_CASE("LAB03.1 slab test: a ray parallel to two axes (inv_dir 0) hits the box ahead and misses the one beside" *
          doctest::description("points=8")) {
  const Table t = under_test();
  // Along +z: inv_dir = (0, 0, 1), ray.parallel. Slabs x and y hold the whole ray or none of it.
  const rc::RayData ray = ray_data(Vec3(0.25f, 0.5f, 0.0f), Vec3(0.0f, 0.0f, 1.0f));
  const float ahead = t.ray_box(ray, Vec3(-1.0f, -1.0f, 2.0f), Vec3(1.0f, 1.0f, 4.0f), 100.0f);
  const float edge = t.ray_box(ray, Vec3(0.25f, 0.5f, 2.0f), Vec3(1.0f, 1.0f, 4.0f), 100.0f);
  const float beside = t.ray_box(ray, Vec3(0.5f, -1.0f, 2.0f), Vec3(1.0f, 1.0f, 4.0f), 100.0f);
  INFO(ray_text(ray) << " (inv_dir " << text(ray.inv_dir) << "): ray_box returned " << text(ahead)
                     << " for the box (-1 -1 2) - (1 1 4), " << text(edge) << " for (0.25 0.5 2) - (1 1 4) (the ray "
                     << "on its edge), " << text(beside) << " for (0.5 -1 2) - (1 1 4) (x = 0.25 outside [0.5, 1])");
  INFO("expected 2, 2 (the boundary counts: lo_a <= o_a <= hi_a), inf");
  const std::string hint =
      ahead == kInfinity ? std::string("classic mistake: an axis with inv_dir 0 (the ray parallel to it) treated like the "
                                       "others: t0 = t1 = 0 there clips the ray to [0, 0]. Such a slab holds the whole ray "
                                       "when lo <= o <= hi, none of it otherwise")
                         : std::string();
  INFO(hint);
  CHECK(ahead == 2.0f);
  CHECK(edge == 2.0f);
  CHECK(beside == kInfinity);
}

TEST_CASE("LAB03.2 two leaves along the ray: the near hit wins and prunes the far leaf" *
          doctest::description("points=10")) {
  const Table t = under_test();
  // Node 1 (left) holds triangle 1 at t = 5, node 2 (right) triangle 0 at t = 1.
  const rc::Bvh bvh = two_leaf_tree(facing_triangle(5.0f), 1, facing_triangle(1.0f), 0);
  const rc::RayData ray = ray_data(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f));
  lab::BvhCounters counters;
  const rc::Hit hit = traverse(t, bvh, ray, counters);
  INFO("closest_hit on the tree {root; node 1: triangle 1 at z = -5; node 2: triangle 0 at z = -1}, "
       << ray_text(ray) << ": " << describe(hit) << ", " << describe(counters));
  INFO("expected triangle 0 at t = 1 with 3 boxes tested (root, both children), 2 nodes visited (root, node 2) and 1 "
       "triangle tested: after the hit at t = 1, node 1 (entered at t = 5) cannot hold a closer one");
  std::string hint;
  if (hit.triangle == 0u && counters.triangles_tested > 1)
    hint = "classic mistake: the farther child visited first, or no pruning: a popped subtree whose entry is beyond "
           "best.t cannot hold a closer hit, and visiting the nearer child first makes best.t small early";
  INFO(hint);
  REQUIRE(hit.triangle == 0u);
  CHECK(hit.t == 1.0f);
  CHECK(counters.boxes_tested == 3u);
  CHECK(counters.nodes_visited == 2u);
  CHECK(counters.triangles_tested == 1u);
}

TEST_CASE("LAB03.2 a box entered at exactly the best t is still visited: the equal-t hit of the lower id wins" *
          doctest::description("points=10")) {
  const Table t = under_test();
  // Node 1: triangle 1, tilted (z = -2 - y), its box z in [-3, -1]: entered at t = 1, hit at t = 2.
  // Node 2: triangle 0, flat at z = -2, its box z in [-2, -2]: entered at exactly t = 2, hit at t = 2.
  const rc::TrianglePoints tilted{Vec3(-1.0f, -1.0f, -1.0f), Vec3(1.0f, -1.0f, -1.0f), Vec3(0.0f, 1.0f, -3.0f)};
  const rc::Bvh bvh = two_leaf_tree(tilted, 1, facing_triangle(2.0f), 0);
  const rc::RayData ray = ray_data(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f));
  const rc::Hit brute = brute_closest({facing_triangle(2.0f), tilted}, ray);
  REQUIRE_MESSAGE(brute.triangle == 0u, "the test's premise: both triangles are hit at t = 2 and id 0 wins the tie");
  lab::BvhCounters counters;
  const rc::Hit hit = traverse(t, bvh, ray, counters);
  INFO("closest_hit on {root; node 1: triangle 1 tilted, box entered at t = 1, hit at t = 2; node 2: triangle 0 at "
       "z = -2, box entered at t = 2, hit at t = 2}, "
       << ray_text(ray) << ": " << describe(hit) << ", " << describe(counters));
  INFO("expected " << describe(brute) << " (brute force over both triangles: equal t, the lower id wins)");
  const std::string hint =
      hit.triangle == 1u ? std::string("classic mistake: a subtree pruned when its entry >= best.t (or the search ended at "
                                       "the first leaf hit). Node 2 is entered at exactly best.t = 2 and holds a hit at the "
                                       "same t with a lower id: prune only when entry > best.t * rc::kPruneMargin")
                         : std::string();
  INFO(hint);
  CHECK(hit.triangle == 0u);
  CHECK(hit.t == 2.0f);
}

TEST_CASE("LAB03.2 the nearer box holds a farther triangle: the first leaf hit is not the closest" *
          doctest::description("points=8")) {
  const Table t = under_test();
  // Node 1: a deep box (z from -1 to -9) around triangle 0 at t = 9 (plus a sliver at z = -1).
  // Node 2: triangle 1 at t = 3, box entered at t = 3 > 1.
  const rc::TrianglePoints deep{Vec3(-1.0f, -1.0f, -9.0f), Vec3(1.0f, -1.0f, -9.0f), Vec3(0.0f, 1.0f, -9.0f)};
  rc::Bvh bvh = two_leaf_tree(deep, 0, facing_triangle(3.0f), 1);
  bvh.nodes[1].hi.z = -1.0f;
  bvh.nodes[0].hi.z = -1.0f;
  const rc::RayData ray = ray_data(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f));
  lab::BvhCounters counters;
  const rc::Hit hit = traverse(t, bvh, ray, counters);
  INFO("closest_hit on {root; node 1: box entered at t = 1 around triangle 0 at t = 9; node 2: triangle 1 at t = 3}, "
       << ray_text(ray) << ": " << describe(hit) << ", " << describe(counters));
  INFO("expected triangle 1 at t = 3: node 1 is visited first (entry 1 < 3), its hit at t = 9 does not end the search");
  const std::string hint =
      hit.triangle == 0u ? std::string("classic mistake: returning at the first leaf that gives a hit. The farther child "
                                       "on the stack (entry 3 <= best.t = 9) may still hold a closer triangle")
                         : std::string();
  INFO(hint);
  CHECK(hit.triangle == 1u);
  CHECK(hit.t == 3.0f);
}

TEST_CASE("LAB03 the lab scene: every pixel sees the fast BVH's triangle with the same work" *
          doctest::description("points=8")) {
  const SceneComparison c = compare_with_fast(under_test(), "showcase", 96, 54);
  INFO("rendered the built-in scene 'showcase' (11066 triangles) at 96x54 with your ray_box and closest_hit: "
       << c.different << " of " << c.pixels << " pixels see another triangle than the fast BVH ray caster's"
       << (c.different ? " (first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) + ": " +
                             std::to_string(c.first_got) + " instead of " + std::to_string(c.first_expected) + ")"
                       : std::string()));
  INFO("boxes tested " << c.got_boxes << " (fast path " << c.want_boxes << "), triangles tested " << c.got_triangles
                       << " (fast path " << c.want_triangles << "), nodes visited " << c.got_nodes);
  std::string hint;
  if (c.different == 0 && c.got_triangles > c.want_triangles)
    hint = "classic mistake: the right picture with more work: the farther child visited first, or a subtree not "
           "pruned when its entry is beyond best.t";
  else if (c.different == 0 && c.got_triangles < c.want_triangles)
    hint = "classic mistake: less work than the fast path: a subtree pruned when its entry equals best.t (>= instead "
           "of > best.t * rc::kPruneMargin), or the search ended at the first leaf hit";
  INFO(hint);
  CHECK(c.different == 0);
  CHECK(c.got_boxes == c.want_boxes);
  CHECK(c.got_triangles == c.want_triangles);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab03
