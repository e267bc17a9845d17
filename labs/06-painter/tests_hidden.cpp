// LAB06 hidden tests (staff only: scripts/make-handout.sh leaves this file out). Graded with
// `renderlab grade --tests all`; Gradescope shows them after the grades are published.
#include "lab06.h"
#include "lab06_tests.h"

#include <rlab/painter/depth_order.h>

#include <doctest/doctest.h>

#include <random>

namespace rlab::labs::lab06 {

TEST_SUITE("lab06 hidden") {

TEST_CASE("LAB06.2 one sort key never suffices: where the farthest key is wrong drawn_before gives the z-buffer's picture" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Scene scene = farthest_wrong_scene();
  const RenderSettings settings = small_settings();
  const WorldGeometry world = flatten(scene);
  const Camera camera = camera_of(scene);
  const raster::ScreenGeometry geometry = raster::project_triangles(world, camera, settings);
  REQUIRE(geometry.triangles.size() == 2);
  const painter::Overlap relation =
      painter::compare_overlap(painter::projected(geometry.triangles[0]), painter::projected(geometry.triangles[1]));
  REQUIRE(relation == painter::Overlap::a_behind_b);  // the scene's design: 0 behind 1 where they overlap
  const lab::DrawnBefore before = t.drawn_before(relation);
  INFO("two triangles at 160x120: 0 small at depth 5; 1 long, from depth 12 (right) to a tip at depth 4 in front of "
       "0. compare_overlap(0, 1) = a_behind_b; your drawn_before gave {a_first "
       << before.a_first << ", b_first " << before.b_first << "}");
  // The farthest-key painter (the reference's LAB06.1) gets this picture wrong: the lesson.
  const IdComparison by_key = compare_ids(readable_frame(reference(), scene, settings), zbuffer_frame(scene, settings));
  INFO("sorting by the farthest vertex draws 1 (key 12) before 0 (key 5): " << describe(by_key));
  REQUIRE(by_key.different > 0);
  std::vector<uint32_t> order;
  if (before.a_first && !before.b_first) order = {0, 1};
  else if (before.b_first && !before.a_first) order = {1, 0};
  INFO("drawn in drawn_before's order " << list_text(order) << " (expected {0, 1}: 0 is behind)");
  const std::string hint = order == std::vector<uint32_t>{1, 0}
                               ? std::string("classic mistake: the nearer triangle drawn first; A behind B means A -> B")
                               : std::string();
  INFO(hint);
  REQUIRE(order.size() == 2);
  const Frame drawn = painter::draw_in_order(geometry, order, settings);
  const IdComparison c = compare_ids(drawn, zbuffer_frame(scene, settings));
  INFO("in that order: " << describe(c));
  CHECK(c.covered > 300);
  CHECK(c.different == 0);
}

TEST_CASE("LAB06.3 depth_cycles: 300 random graphs against a brute-force reachability check" *
          doctest::description("points=10")) {
  const Table t = under_test();
  std::mt19937 rng(20261221);
  int wrong = 0;
  std::string first;
  for (int g = 0; g < 300; ++g) {
    const uint32_t n = 2 + rng() % 40;
    const uint32_t m = rng() % (2 * n);
    Edges edges;
    for (uint32_t e = 0; e < m; ++e) {
      const uint32_t a = rng() % n, b = rng() % n;
      if (a != b) edges.push_back({a, b});
    }
    const Components got = normalised(t.depth_cycles(n, edges));
    const Components want = brute_force_cycles(n, edges);
    if (got == want) continue;
    if (!wrong++) {
      std::string es;
      for (size_t e = 0; e < edges.size() && e < 40; ++e)
        es += std::to_string(edges[e].first) + "->" + std::to_string(edges[e].second) + " ";
      first = "graph " + std::to_string(g) + ": " + std::to_string(n) + " nodes, edges " + es + "; yours " +
              components_text(got) + ", expected " + components_text(want);
    }
  }
  INFO(wrong << " of 300 random graphs (2 to 41 nodes) got other cycles than brute force (u, v on one cycle when each "
                "reaches the other)");
  INFO(first);
  CHECK(wrong == 0);
}

TEST_CASE("LAB06.3 depth_cycles: a chain of 100000 nodes leading into a 3-cycle" * doctest::description("points=5")) {
  const Table t = under_test();
  const uint32_t n = 100000;
  Edges edges;
  for (uint32_t i = 0; i + 1 < n; ++i) edges.push_back({i, i + 1});
  edges.push_back({n - 1, n - 3});
  const Components got = depth_cycles_on_small_stack(t, n, edges, "the chain 0 -> 1 -> ... -> 99999 -> 99997");
  INFO("depth_cycles(100000 nodes, 0 -> 1 -> ... -> 99999 and 99999 -> 99997) returned " << got.size()
                                                                                          << " components: " << components_text(got, 2));
  INFO("expected [{99997, 99998, 99999}]");
  std::string hint;
  if (got.size() == 1 && got[0].size() > 3)
    hint = "classic mistake: the chain leading into the cycle reported as on it";
  INFO(hint);
  CHECK(got == Components{{n - 3, n - 2, n - 1}});
}

TEST_CASE("LAB06 the built-in scene cycle: one depth cycle of three triangles reported and masked as render_painter does" *
          doctest::description("points=5")) {
  const Table t = under_test();
  Expected<Scene> scene = make_builtin_scene("cycle");
  REQUIRE(scene.ok());
  const RenderSettings settings = small_settings();
  const Frame got = readable_frame(t, *scene, settings);
  const Frame want = fast_painter_frame(*scene, settings);
  INFO("the built-in scene 'cycle' (three sticks, 0 over 1, 1 over 2, 2 over 0) at 160x120 through the readable "
       "painter: cycles "
       << extra(got, "cycles") << ", cycle_triangles " << extra(got, "cycle_triangles") << ", overlapping_pairs "
       << extra(got, "overlapping_pairs"));
  INFO("expected (render_painter's) cycles " << extra(want, "cycles") << ", cycle_triangles "
                                             << extra(want, "cycle_triangles") << ", overlapping_pairs "
                                             << extra(want, "overlapping_pairs"));
  std::string hint;
  if (extra(got, "cycles") == 0)
    hint = "classic mistake: no cycle found in the lecture's three mutually overlapping triangles: a search for "
           "2-cycles only (or no edges from drawn_before) misses it";
  INFO(hint);
  CHECK(extra(want, "cycles") == 1);
  CHECK(extra(want, "cycle_triangles") == 3);
  CHECK(extra(got, "cycles") == extra(want, "cycles"));
  CHECK(extra(got, "cycle_triangles") == extra(want, "cycle_triangles"));
  CHECK(got.maps.at("cycles").pixels == want.maps.at("cycles").pixels);
  CHECK(got.ids.pixels == want.ids.pixels);
}

TEST_CASE("LAB06 the built-in scene intersect: the readable painter's picture and report are render_painter's" *
          doctest::description("points=5")) {
  const Table t = under_test();
  Expected<Scene> scene = make_builtin_scene("intersect");
  REQUIRE(scene.ok());
  const RenderSettings settings = small_settings();
  const Frame got = readable_frame(t, *scene, settings);
  const Frame want = fast_painter_frame(*scene, settings);
  const IdComparison c = compare_ids(got, want);
  INFO("the built-in scene 'intersect' (triangles that pierce each other) at 160x120 through the readable painter: "
       << c.different << " pixels differ from render_painter's; cycles " << extra(got, "cycles")
       << ", interpenetrating_pairs " << extra(got, "interpenetrating_pairs") << ", wrong_pixels "
       << extra(got, "wrong_pixels"));
  INFO("expected cycles " << extra(want, "cycles") << ", interpenetrating_pairs "
                          << extra(want, "interpenetrating_pairs") << ", wrong_pixels " << extra(want, "wrong_pixels"));
  std::string hint;
  if (extra(got, "interpenetrating_pairs") < extra(want, "interpenetrating_pairs"))
    hint = "classic mistake: an interpenetrating (crossing) pair without both edges: its 2-cycle is missed";
  INFO(hint);
  CHECK(extra(want, "interpenetrating_pairs") > 0);
  CHECK(c.different == 0);
  CHECK(extra(got, "cycles") == extra(want, "cycles"));
  CHECK(extra(got, "interpenetrating_pairs") == extra(want, "interpenetrating_pairs"));
  CHECK(extra(got, "wrong_pixels") == extra(want, "wrong_pixels"));
  CHECK(got.maps.at("cycles").pixels == want.maps.at("cycles").pixels);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab06
