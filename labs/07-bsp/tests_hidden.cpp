// LAB07 hidden tests (staff only: scripts/make-handout.sh leaves this file out). Graded with
// `renderlab grade --tests all`; Gradescope shows them after the grades are published.
#include "lab07.h"
#include "lab07_tests.h"

#include <rlab/scene/procedural.h>

#include <doctest/doctest.h>

#include <random>

namespace rlab::labs::lab07 {

TEST_SUITE("lab07 hidden") {

TEST_CASE("LAB07.1 eye_in_front: the distance in double as Plane::distance and not in float" *
          doctest::description("points=5")) {
  const Table t = under_test();
  // 0.1f is 0.100000001490116...; both planes lie a few 1e-9 beyond it, less than half a float
  // step (7.5e-9) away, so float(d) == 0.1f and a float distance is exactly 0 ("in front").
  const painter::Plane a = plane({0, 0, 1}, 0.100000002), b = plane({0, 0, 1}, 0.1000000045);
  const Vec3 eye(0.0f, 0.0f, 0.1f);
  const painter::Plane c = plane({0, 0, 1}, 0.0999999985);  // 3e-9 below the eye: it is in front
  const bool got_a = t.eye_in_front(a, eye), got_b = t.eye_in_front(b, eye), got_c = t.eye_in_front(c, eye);
  INFO("eye_in_front(plane z = 0.100000002, eye (0, 0, 0.1f)) returned " << got_a << " (n . eye - d = "
                                                                          << text(a.distance(eye)) << ")");
  INFO("eye_in_front(plane z = 0.1000000045, eye (0, 0, 0.1f)) returned " << got_b << " (n . eye - d = "
                                                                           << text(b.distance(eye)) << ")");
  INFO("eye_in_front(plane z = 0.0999999985, eye (0, 0, 0.1f)) returned " << got_c << " (n . eye - d = "
                                                                           << text(c.distance(eye)) << ")");
  INFO("expected false, false (the eye lies just behind the first two planes) and true (just in front of the third)");
  std::string hint;
  if (got_a && got_b && got_c)
    hint = "classic mistake: the distance computed in float (float(d) rounds to 0.1f and the distance to 0); "
           "compute n . eye - d in double, as Plane::distance does";
  else if (got_a && got_b && !got_c)
    hint = "classic mistake: the side test with the wrong sign: the eye is in front when n . eye - d >= 0";
  INFO(hint);
  CHECK(!got_a);
  CHECK(!got_b);
  CHECK(got_c);
}

TEST_CASE("LAB07.2 the eye exactly on a node's plane: every piece once in core's order" *
          doctest::description("points=10")) {
  const Table t = under_test();
  const painter::BspTree tree = four_node_tree();
  const char* what = "the tree root x = 0 [0]; its front y = 0 [1 2] with back child z = 0 [4]; its back y = 1 [3]";
  // On the root's plane x = 0: in front of it, so its back (3) first.
  check_order(t, tree, {0, -1, 1}, {3, 0, 1, 2, 4}, what);
  // On y = 0 and z = 0 (the leaf): the front side of both.
  check_order(t, tree, {-1, 0, 0}, {4, 1, 2, 0, 3}, what);
  // On x = 0 and y = 1 (a leaf).
  check_order(t, tree, {0, 1, 7}, {3, 0, 4, 1, 2}, what);
}

TEST_CASE("LAB07.2 a chain 2000 nodes deep: core's order from random eyes" * doctest::description("points=5")) {
  const Table t = under_test();
  const painter::BspTree tree = chain_tree(2000);
  std::mt19937 rng(2000);
  std::uniform_real_distribution<float> u(-100.0f, 2100.0f);
  for (int i = 0; i < 10; ++i) {
    const Vec3 eye(0.0f, 0.0f, u(rng) + 0.5f);
    const std::vector<uint32_t> want = painter::back_to_front(tree, eye);
    const std::vector<uint32_t> got = t.back_to_front(tree, eye, reference().eye_in_front);
    INFO("a chain of 2000 nodes (node i: plane z = i, piece i, its child on the front for odd i and on the back "
         "for even i), eye "
         << text(eye) << ": back_to_front returned " << text(got));
    INFO("expected core's back_to_front " << text(want));
    INFO(diagnose(tree, eye, got, want));
    REQUIRE(got == want);
  }
}

TEST_CASE("LAB07.2 random triangle soups split by build_bsp: core's order from random eyes" *
          doctest::description("points=5")) {
  const Table t = under_test();
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    WorldGeometry world;
    for (int k = 0; k < 120; ++k) {
      const Vec3 c(2.0f * u(rng), 2.0f * u(rng), 2.0f * u(rng));
      for (int v = 0; v < 3; ++v) world.positions.push_back(c + 0.6f * Vec3(u(rng), u(rng), u(rng)));
      world.triangles.push_back({uint32_t(3 * k), uint32_t(3 * k + 1), uint32_t(3 * k + 2)});
    }
    painter::BspOptions options;
    if (seed % 2) options.splitter = painter::BspSplitter::random;  // FKN's baseline: deeper trees
    Expected<painter::BspTree> tree = painter::build_bsp(world, options);
    REQUIRE(tree.ok());
    for (int i = 0; i < 50; ++i) {
      const Vec3 eye = 4.0f * Vec3(u(rng), u(rng), u(rng));
      const std::vector<uint32_t> want = painter::back_to_front(*tree, eye);
      const std::vector<uint32_t> got = t.back_to_front(*tree, eye, reference().eye_in_front);
      INFO("120 random triangles (seed " << seed << "), build_bsp's tree of " << tree->nodes.size() << " nodes, "
                                         << tree->pieces.size() << " pieces, depth " << tree->depth << ", eye "
                                         << text(eye) << ": back_to_front returned " << text(got));
      INFO("expected core's back_to_front " << text(want));
      INFO(diagnose(*tree, eye, got, want));
      REQUIRE(got == want);
    }
  }
}

TEST_CASE("LAB07 the showcase and cycle scenes: every pixel and depth as painter-bsp" * doctest::description("points=10")) {
  const Table t = under_test();
  for (const char* name : {"cycle", "showcase"}) {
    Expected<Scene> scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    Expected<Frame> got = lab::render_painter_bsp_readable(*scene, camera_of(*scene), small_settings(160, 90, "painter-bsp"), t);
    Expected<Frame> want = render(*scene, camera_of(*scene), small_settings(160, 90, "painter-bsp"));
    REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
    REQUIRE(want.ok());
    const IdComparison c = compare_ids(*got, *want, true);
    INFO("the built-in scene '" << std::string(name) << "' at 160x90 painted in your order: "
                                << describe(c, "--algo painter-bsp (a triangle or a depth)"));
    INFO(diagnose_scene(t, *scene));
    CHECK(c.covered > 0);
    CHECK(c.different == 0);
  }
}

TEST_CASE("LAB07.2 two overlapping coplanar triangles: the later one on top as in painter-bsp" *
          doctest::description("points=5")) {
  const Table t = under_test();
  // Two copies of one triangle (scene ids 0 and 1): one node holds both; drawn in index
  // order, the second one covers the first at every pixel.
  Scene scene;
  scene.materials.push_back(Material{});
  for (int k = 0; k < 2; ++k)
    scene.meshes.push_back(make_triangle({-1.0f, -1.0f, -3.0f}, {1.0f, -1.0f, -3.0f}, {0.0f, 1.0f, -3.0f}));
  scene.camera = look_at(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f), {0, 1, 0}, 60.0f, 0.5f, 20.0f);
  Expected<Frame> got = lab::render_painter_bsp_readable(scene, camera_of(scene), small_settings(64, 48, "painter-bsp"), t);
  Expected<Frame> want = render(scene, camera_of(scene), small_settings(64, 48, "painter-bsp"));
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  const IdComparison c = compare_ids(*got, *want, false);
  int first = 0, second = 0;
  for (uint32_t id : got->ids.pixels) first += id == 0u, second += id == 1u;
  INFO("two copies of a triangle at z = -3 (ids 0 and 1, one BSP node): " << first << " pixels show triangle 0, "
                                                                          << second << " triangle 1; "
                                                                          << describe(c, "--algo painter-bsp"));
  INFO("expected every covered pixel to show triangle 1: a node's pieces are drawn in index order, the later on top");
  INFO(diagnose_scene(t, scene));
  CHECK(c.covered > 100);
  CHECK(c.different == 0);
}

}  // TEST_SUITE

}  // namespace rlab::labs::lab07
