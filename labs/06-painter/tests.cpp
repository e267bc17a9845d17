// LAB06 visible tests: what `renderlab grade --lab 06` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. The pictures are judged
// against the z-buffer's (which triangle is nearest at each pixel), the cycles against
// hand-made graphs.
#include "lab06.h"
#include "lab06_tests.h"

#include <doctest/doctest.h>

namespace rlab::labs::lab06 {

TEST_SUITE("lab06 visible") {

TEST_CASE("LAB06.1 draw_order: three triangles are drawn by their farthest vertex and the farthest first" *
          doctest::description("points=10")) {
  const Table t = under_test();
  // Keys: farthest 3, 7, 4 -> {1, 2, 0}; nearest 1, 0.5, 4 -> {2, 0, 1}; centroid 2, 2.67, 4
  // -> {2, 1, 0}; farthest but ascending (front to back) -> {0, 2, 1}.
  const std::vector<lab::TriangleDepths> depths = {{{1.0f, 2.0f, 3.0f}}, {{7.0f, 0.5f, 0.5f}}, {{4.0f, 4.0f, 4.0f}}};
  const std::vector<uint32_t> got = t.draw_order(depths);
  const std::vector<uint32_t> want = {1, 2, 0};
  INFO("draw_order(w = {1, 2, 3}, {7, 0.5, 0.5}, {4, 4, 4}) returned " << list_text(got));
  INFO("expected {1, 2, 0}: keys max(w) = 3, 7, 4, drawn from the largest (farthest) to the smallest");
  std::string hint;
  if (got == std::vector<uint32_t>{2, 0, 1})
    hint = "classic mistake: the key is the nearest vertex (min w); the slide's back-to-front order starts from the "
           "farthest, max(w0, w1, w2)";
  else if (got == std::vector<uint32_t>{2, 1, 0})
    hint = "classic mistake: the key is the centroid's depth; this lab sorts by the farthest vertex, max(w0, w1, w2)";
  else if (got == std::vector<uint32_t>{0, 2, 1})
    hint = "classic mistake: front to back (ascending keys): the painter draws the farthest first so that nearer "
           "triangles paint over it";
  else if (got.empty())
    hint = "an empty order draws nothing (the skeleton's)";
  INFO(hint);
  CHECK(got == want);
}

TEST_CASE("LAB06.1 draw_order: triangles with equal keys keep their index order" * doctest::description("points=10")) {
  const Table t = under_test();
  // 1000 triangles whose farthest vertices are 1, 2 or 3 (the other two vertices vary).
  std::vector<lab::TriangleDepths> depths(1000);
  std::vector<uint32_t> want;
  for (uint32_t i = 0; i < depths.size(); ++i) {
    const float key = float(1 + (i * 7) % 3);
    depths[i] = {{key - 0.25f * float(i % 4), key, key - 0.5f}};
  }
  for (float key : {3.0f, 2.0f, 1.0f})
    for (uint32_t i = 0; i < depths.size(); ++i)
      if (depths[i].w[1] == key) want.push_back(i);
  const std::vector<uint32_t> got = t.draw_order(depths);
  size_t first_bad = 0;
  while (first_bad < std::min(got.size(), want.size()) && got[first_bad] == want[first_bad]) ++first_bad;
  INFO("draw_order of 1000 triangles whose farthest vertex is at 1, 2 or 3 (triangle i at 1 + (7 i mod 3)) returned "
       << got.size() << " indices, " << list_text(got, 8));
  INFO("expected the key-3 triangles first, then key 2, then key 1, each group in index order: " << list_text(want, 8));
  if (first_bad < want.size())
    INFO("first difference at position " << first_bad << ": yours "
                                         << (first_bad < got.size() ? std::to_string(got[first_bad]) : "nothing")
                                         << ", expected " << want[first_bad]);
  std::string hint;
  if (got.size() == want.size() && got != want) {
    std::vector<uint32_t> sorted_got = got, sorted_want = want;
    std::sort(sorted_got.begin(), sorted_got.end());
    std::sort(sorted_want.begin(), sorted_want.end());
    bool keys_ok = sorted_got == sorted_want;
    for (size_t i = 0; keys_ok && i + 1 < got.size(); ++i) keys_ok = depths[got[i]].w[1] >= depths[got[i + 1]].w[1];
    if (keys_ok)
      hint = "classic mistake: an unstable sort (std::sort): equal keys come out in an order of its own, not index "
             "order, so the picture differs from the reference's wherever equal keys overlap; use std::stable_sort "
             "(or break ties by index)";
  }
  INFO(hint);
  CHECK(got == want);
}

TEST_CASE("LAB06.1 two triangles where the farthest key is right: your picture is the z-buffer's" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Scene scene = farthest_right_scene();
  const RenderSettings settings = small_settings();
  const Frame got = readable_frame(t, scene, settings);
  const Frame want = zbuffer_frame(scene, settings);
  const IdComparison c = compare_ids(got, want);
  const std::vector<uint32_t> order =
      t.draw_order(lab::triangle_depths(flatten(scene), camera_of(scene)));
  INFO("two triangles at 160x120: 0 small, facing the eye at depth 5; 1 long, from depth 3 (left) to a tip at depth "
       "7 behind triangle 0. Keys: farthest 5 and 7, nearest 5 and 3, centroid 5 and 4.33");
  INFO("your draw_order gave " << list_text(order) << " (expected {1, 0}: 1 is behind 0 where they overlap); "
                               << describe(c));
  std::string hint;
  if (order == std::vector<uint32_t>{0, 1})
    hint = "classic mistake: a single key other than the farthest vertex (nearest, centroid) or a front-to-back "
           "order draws triangle 0 first, and triangle 1's far tip paints over it";
  INFO(hint);
  CHECK(c.covered > 300);
  CHECK(c.different == 0);
}

TEST_CASE("LAB06.2 drawn_before: the triangle behind is drawn first and an interpenetrating pair gets both edges" *
          doctest::description("points=10")) {
  const Table t = under_test();
  using painter::Overlap;
  const lab::DrawnBefore ab = t.drawn_before(Overlap::a_behind_b), ba = t.drawn_before(Overlap::b_behind_a),
                         cross = t.drawn_before(Overlap::crossing), touch = t.drawn_before(Overlap::touching),
                         none = t.drawn_before(Overlap::none);
  auto text = [](lab::DrawnBefore d) {
    return std::string("{a_first ") + (d.a_first ? "true" : "false") + ", b_first " + (d.b_first ? "true" : "false") + "}";
  };
  INFO("drawn_before returned " << text(ab) << " for a_behind_b, " << text(ba) << " for b_behind_a, " << text(cross)
                                << " for crossing, " << text(touch) << " for touching, " << text(none) << " for none");
  INFO("expected {true, false}, {false, true}, {true, true}, {false, false}, {false, false}: the one behind must be "
       "drawn first; a crossing pair has no order (a cycle of two); touching or disjoint, any order will do");
  std::string hint;
  if (!ab.a_first && ab.b_first)
    hint = "classic mistake: the nearer triangle drawn first: A behind B means A -> B (A is painted, then B over it)";
  else if (ab.a_first && !cross.a_first && !cross.b_first)
    hint = "classic mistake: an interpenetrating (crossing) pair without edges: no order is right for it, so it "
           "needs both, A -> B and B -> A, a 2-cycle";
  else if (touch.a_first || touch.b_first || none.a_first || none.b_first)
    hint = "classic mistake: an edge for a pair that does not constrain the order (touching or no overlap) makes "
           "false cycles";
  INFO(hint);
  CHECK((ab.a_first && !ab.b_first));
  CHECK((!ba.a_first && ba.b_first));
  CHECK((cross.a_first && cross.b_first));
  CHECK((!touch.a_first && !touch.b_first));
  CHECK((!none.a_first && !none.b_first));
}

TEST_CASE("LAB06.3 depth_cycles: a 2-cycle and a 3-cycle are found and the acyclic nodes are not" *
          doctest::description("points=10")) {
  const Table t = under_test();
  // 0 <-> 1; 2 -> 3 -> 4 -> 2 (the lecture's three triangles each over the next); 5 -> 6 -> 7,
  // 5 -> 7 acyclic.
  const Edges edges = {{0, 1}, {1, 0}, {2, 3}, {3, 4}, {4, 2}, {5, 6}, {6, 7}, {5, 7}};
  const Components got = normalised(t.depth_cycles(8, edges));
  const Components want = {{0, 1}, {2, 3, 4}};
  INFO("depth_cycles(8 nodes, edges 0->1 1->0 2->3 3->4 4->2 5->6 6->7 5->7) returned " << components_text(got));
  INFO("expected [{0, 1}, {2, 3, 4}] (any order): the strongly connected components of two or more nodes");
  std::string hint;
  if (got == Components{{0, 1}})
    hint = "classic mistake: only 2-cycles (pairs with edges both ways) are found; the lecture's depth cycle of "
           "three triangles, each over the next, has no such pair";
  INFO(hint);
  CHECK(got == want);
}

TEST_CASE("LAB06.3 depth_cycles: the chains into and out of a cycle are not on it" * doctest::description("points=5")) {
  const Table t = under_test();
  // 0 -> 1 -> 2 -> 3 -> {3, 4, 5 a cycle} -> 6 -> 7; and 8 -> 9 -> 8 reached from 7.
  const Edges edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 3}, {5, 6}, {6, 7}, {7, 8}, {8, 9}, {9, 8}};
  const Components got = normalised(t.depth_cycles(10, edges));
  const Components want = {{3, 4, 5}, {8, 9}};
  INFO("depth_cycles(10 nodes, 0->1 1->2 2->3 3->4 4->5 5->3 5->6 6->7 7->8 8->9 9->8) returned " << components_text(got));
  INFO("expected [{3, 4, 5}, {8, 9}]: 0, 1, 2 lead into the first cycle and 6, 7 out of it, on no cycle");
  std::string hint;
  for (const auto& m : got)
    if (std::find(m.begin(), m.end(), 0u) != m.end())
      hint = "classic mistake: on finding an edge back into the search's path, the whole path from the root is "
             "reported; only the part from the edge's target on is a cycle (Tarjan: a component's root has low == index)";
  INFO(hint);
  CHECK(got == want);
}

TEST_CASE("LAB06.3 depth_cycles: a chain of 100000 nodes closed into one cycle does not overflow the stack" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const uint32_t n = 100000;
  Edges edges;
  for (uint32_t i = 0; i + 1 < n; ++i) edges.push_back({i, i + 1});
  edges.push_back({n - 1, 0});
  const Components got = depth_cycles_on_small_stack(t, n, edges, "the chain 0 -> 1 -> ... -> 99999 -> 0");
  INFO("depth_cycles(100000 nodes, 0 -> 1 -> ... -> 99999 -> 0) returned " << got.size() << " components"
                                                                             << (got.empty() ? "" : ", the first with " + std::to_string(got[0].size()) + " nodes"));
  INFO("expected one component of all 100000 nodes (a search 100000 deep)");
  REQUIRE(got.size() == 1);
  CHECK(got[0].size() == n);
  CHECK(got[0].front() == 0u);
  CHECK(got[0].back() == n - 1);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab06
