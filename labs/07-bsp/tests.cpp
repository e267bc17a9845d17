// LAB07 visible tests: what `renderlab grade --lab 07` runs on your student.cpp, and their
// points (the description). Each test says what it called, what came back, what was expected
// and, where a classic mistake explains the difference, which. The orders of the hand-built
// trees were worked out by hand (README.md shows one); the others are core's back_to_front.
#include "lab07.h"
#include "lab07_tests.h"

#include <doctest/doctest.h>

#include <random>

namespace rlab::labs::lab07 {

TEST_SUITE("lab07 visible") {

TEST_CASE("LAB07.1 eye_in_front: an eye on the side the normal points to is in front and one on the other side is not" *
          doctest::description("points=10")) {
  const Table t = under_test();
  struct Case {
    painter::Plane plane;
    Vec3 eye;
    bool front;
  };
  const Case cases[] = {
      {plane({0, 0, 1}, 2.0), {0, 0, 5}, true},    {plane({0, 0, 1}, 2.0), {0, 0, -1}, false},
      {plane({1, 0, 0}, -3.0), {-2, 0, 0}, true},  {plane({1, 0, 0}, -3.0), {-4, 7, 9}, false},
      {plane({0, -1, 0}, 1.0), {0, -3, 0}, true},  {plane({0, -1, 0}, 1.0), {0, 0, 0}, false},
  };
  int wrong = 0, inverted = 0;
  for (const Case& c : cases) {
    const bool got = t.eye_in_front(c.plane, c.eye);
    wrong += got != c.front;
    inverted += got == !c.front;
    INFO("eye_in_front(plane n = " << text(Vec3(c.plane.n)) << ", d = " << text(c.plane.d) << ", eye " << text(c.eye)
                                   << ") returned " << got << ", expected " << c.front << " (n . eye - d = "
                                   << text(c.plane.distance(c.eye)) << ")");
    CHECK(got == c.front);
  }
  const std::string hint =
      inverted == 6 ? "classic mistake: the side test with the wrong sign: the eye is in front when n . eye - d >= 0" : "";
  INFO(hint);
  CHECK(wrong == 0);
}

TEST_CASE("LAB07.1 eye_in_front: an eye exactly on the plane counts as in front as in core" *
          doctest::description("points=5")) {
  const Table t = under_test();
  const bool on_z = t.eye_in_front(plane({0, 0, 1}, 2.0), {1, 1, 2});
  const bool on_y = t.eye_in_front(plane({0, -1, 0}, 1.0), {5, -1, 3});
  const bool off = t.eye_in_front(plane({0, 0, 1}, 2.0), {1, 1, 1.5f});
  INFO("eye_in_front(plane z = 2, eye (1, 1, 2)) returned " << on_z << "; eye_in_front(plane -y = 1, eye (5, -1, 3)) "
                                                            << on_y << "; eye_in_front(plane z = 2, eye (1, 1, 1.5)) " << off);
  INFO("expected true, true (n . eye - d is exactly 0: on the plane counts as in front, distance >= 0), false");
  const bool above = t.eye_in_front(plane({0, 0, 1}, 2.0), {1, 1, 3});
  std::string hint;
  if (!above)
    hint = "eye_in_front(plane z = 2, eye (1, 1, 3)) returned false too: it says false for every eye (the skeleton?)";
  else if (!on_z && !on_y && !off)
    hint = "classic mistake: an eye on the plane counted as behind it (distance > 0); the contract, core's "
           "back_to_front, is distance >= 0";
  else if (off)
    hint = "classic mistake: the side test with the wrong sign: an eye behind z = 2 is not in front of it";
  INFO(hint);
  CHECK(on_z);
  CHECK(on_y);
  CHECK(!off);
}

TEST_CASE("LAB07.2 two planes by hand: the far side then the node then the near side" * doctest::description("points=10")) {
  const Table t = under_test();
  const painter::BspTree tree = two_plane_tree();
  const char* what = "the tree root z = 0 [pieces 0 1] with back child x = 2 [piece 2]";
  // Eye above z = 0: the back child is far (2), then the root (0, 1). Below: the root first.
  check_order(t, tree, {0, 0, 5}, {2, 0, 1}, what);
  check_order(t, tree, {3, 0, 5}, {2, 0, 1}, what);
  check_order(t, tree, {0, 0, -5}, {0, 1, 2}, what);
  check_order(t, tree, {3, 0, -1}, {0, 1, 2}, what);
}

TEST_CASE("LAB07.2 four nodes by hand: the order from four eyes" * doctest::description("points=10")) {
  const Table t = under_test();
  const painter::BspTree tree = four_node_tree();
  const char* what = "the tree root x = 0 [0]; its front y = 0 [1 2] with back child z = 0 [4]; its back y = 1 [3]";
  check_order(t, tree, {1, -1, 1}, {3, 0, 1, 2, 4}, what);
  check_order(t, tree, {-1, -1, -1}, {1, 2, 4, 0, 3}, what);
  check_order(t, tree, {-1, 2, 0.5f}, {4, 1, 2, 0, 3}, what);
  check_order(t, tree, {2, 0.5f, -3}, {3, 0, 4, 1, 2}, what);
}

TEST_CASE("LAB07.2 the empty tree gives an empty order and a single node its pieces in index order" *
          doctest::description("points=5")) {
  const Table t = under_test();
  const painter::BspTree empty;
  const std::vector<uint32_t> none = t.back_to_front(empty, {0, 0, 5}, reference().eye_in_front);
  INFO("back_to_front(a tree with no nodes, eye (0, 0, 5)) returned " << text(none) << ", expected []");
  CHECK(none.empty());
  const painter::BspTree single = hand_tree({node({0, 0, 1}, 0.0, 0, 3, -1, -1)}, 1);
  check_order(t, single, {0, 0, 5}, {0, 1, 2}, "one node z = 0 holding pieces 0 1 2");
  check_order(t, single, {0, 0, -5}, {0, 1, 2}, "one node z = 0 holding pieces 0 1 2");
}

TEST_CASE("LAB07.2 built-in scenes: 200 random eyes give the order of core's back_to_front" *
          doctest::description("points=10")) {
  const Table t = under_test();
  std::mt19937 rng(1980);
  for (const char* name : {"cycle", "intersect", "shadow"}) {
    Expected<Scene> scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    const WorldGeometry world = flatten(*scene);
    Expected<painter::BspTree> tree = painter::build_bsp(world);
    REQUIRE(tree.ok());
    Aabb box;
    for (const Vec3& p : world.positions) box.extend(p);
    const Vec3 c = 0.5f * (box.lo + box.hi), r = 2.0f * (box.hi - box.lo) + Vec3(1.0f);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int wrong = 0;
    for (int i = 0; i < 200; ++i) {
      const Vec3 eye = c + Vec3(u(rng), u(rng), u(rng)) * r;
      const std::vector<uint32_t> want = painter::back_to_front(*tree, eye);
      const std::vector<uint32_t> got = t.back_to_front(*tree, eye, reference().eye_in_front);
      if (got == want || wrong++) continue;
      INFO("scene '" << std::string(name) << "' (" << tree->nodes.size() << " nodes, " << tree->pieces.size()
                     << " pieces, depth " << tree->depth << "): back_to_front(its tree, eye " << text(eye)
                     << ") returned " << text(got));
      INFO("expected core's back_to_front " << text(want));
      INFO(diagnose(*tree, eye, got, want));
      CHECK(got == want);
    }
    INFO("scene '" << std::string(name) << "': " << wrong << " of 200 eyes gave another order than core's");
    CHECK(wrong == 0);
  }
}

TEST_CASE("LAB07 three parallel squares: every pixel shows the triangle the z-buffer shows" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const Scene scene = parallel_squares();
  Expected<Frame> got = lab::render_painter_bsp_readable(scene, camera_of(scene), small_settings(96, 72, "painter-bsp"), t);
  Expected<Frame> want = render(scene, camera_of(scene), small_settings(96, 72, "zbuffer"));
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  const IdComparison c = compare_ids(*got, *want, false);
  INFO("three squares at z = -2, -4, -6 seen from the origin, painted at 96x72 in your order: "
       << describe(c, "the z-buffer's (--algo zbuffer)"));
  INFO("see it: renderlab --lab 07 (view A yours, view B the reference)");
  INFO(diagnose_scene(t, scene));
  CHECK(c.covered > 1000);
  CHECK(c.different == 0);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab07
