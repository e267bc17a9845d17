// The 4-wide BVH (core/rlab/raycast/bvh4.h) against its ground truths: brute force on
// axis-parallel and degenerate rays (the slab test's parallel branch, rays on box faces),
// the empty scene, the structure's own invariants (every triangle once, boxes nested,
// the reported bytes those of the layout), and the render path: --algo raycast-bvh4 gives
// the raycast-bvh frame (ids, barycentrics, depth, colour) bit for bit. The 10^6 random
// rays against brute force are in test_raycast_exact.cpp, beside the binary BVH's.
#include <rlab/base/render.h>
#include <rlab/raycast/accel_cache.h>
#include <rlab/raycast/bvh4.h>
#include <rlab/raycast/raycast.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>
#include "test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <random>

using namespace rlab;
using namespace rlab::rc;

namespace {

void append(std::vector<TrianglePoints>& out, const Mesh& m, const Mat4& model) {
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = Vec3(model * Vec4(m.positions[m.indices[i + size_t(k)]], 1.0f));
    out.push_back({p[0], p[1], p[2]});
  }
}

bool same(const Hit& a, const Hit& b) {
  if (a.triangle != b.triangle) return false;
  if (!a.valid()) return true;
  return std::memcmp(&a.t, &b.t, sizeof(float)) == 0 && a.b1 == b.b1 && a.b2 == b.b2;
}

// Axis-aligned geometry only: unit boxes on an integer grid, a subdivided floor, so that
// box faces, triangle edges and the rays below share exact coordinates.
std::vector<TrianglePoints> grid_triangles() {
  std::vector<TrianglePoints> t;
  for (int x = -2; x <= 2; ++x)
    for (int z = -2; z <= 2; ++z)
      if ((x + z) % 2 == 0) append(t, make_box({1, 1, 1}), glm::translate(Mat4(1.0f), Vec3(float(x), 0.5f, float(z))));
  append(t, make_plane({6, 6}, {1, 1}, 12), Mat4(1.0f));  // y = 0, 0.5 wide cells
  return t;
}

}  // namespace

TEST_CASE("bvh4: axis-parallel rays, rays on box faces and edges, and tiny directions hit what brute force hits") {
  const auto tris = grid_triangles();
  const Bvh bvh = build_bvh(tris);
  const Bvh4 bvh4 = collapse_bvh4(bvh);
  const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cell(-12, 12);  // origins on a 0.25 grid: faces, edges, vertices
  size_t rays = 0, hits = 0, parallel = 0, bad = 0, moller_outside = 0;
  for (int i = 0; i < 40000; ++i) {
    Ray r;
    r.origin = Vec3(float(cell(rng)), float(cell(rng) + 12), float(cell(rng))) * 0.25f;
    switch (i % 4) {
      case 0: r.direction = axes[(i / 4) % 6]; break;  // exactly along an axis: parallel to two
      case 1: r.direction = axes[(i / 4) % 6] + axes[(i / 24) % 6] * 1e-31f; break;  // denormal-ish: still parallel
      case 2: r.direction = glm::normalize(axes[(i / 4) % 6] + axes[(i / 4 + 2) % 6]); break;  // parallel to one axis
      default: r.direction = Vec3(0.25f * float(cell(rng)), -1.0f, 0.25f * float(cell(rng))); break;
    }
    if (i % 5 == 0) {  // a finite range starting inside the scene
      r.tmin = 0.3f;
      r.tmax = 2.5f;
    }
    const RayData rd = make_ray_data(r);
    parallel += rd.parallel;
    for (IntersectTest test : {IntersectTest::watertight, IntersectTest::moller}) {
      RayStats s;
      Hit ref, got;
      bool any_got;
      if (test == IntersectTest::watertight) {
        ref = brute_closest<IntersectTest::watertight>(tris, rd, s);
        got = bvh4_closest<IntersectTest::watertight>(bvh4, rd, s);
        any_got = bvh4_any<IntersectTest::watertight>(bvh4, rd, s);
      } else {
        ref = brute_closest<IntersectTest::moller>(tris, rd, s);
        got = bvh4_closest<IntersectTest::moller>(bvh4, rd, s);
        any_got = bvh4_any<IntersectTest::moller>(bvh4, rd, s);
      }
      ++rays;
      hits += ref.valid();
      bool wrong = !same(ref, got) || any_got != ref.valid();
      if (wrong && test == IntersectTest::moller && ref.valid()) {
        // Moller-Trumbore's own failure (test_raycast_exact.cpp): on a ray through an edge
        // or vertex it can report a point outside the triangle's box, where no BVH looks
        // (the binary BVH misses it too). Exempt exactly those.
        const TrianglePoints& t = tris[ref.triangle];
        const Vec3 p = r.origin + ref.t * r.direction;
        const Vec3 lo = glm::min(t.p0, glm::min(t.p1, t.p2)), hi = glm::max(t.p0, glm::max(t.p1, t.p2));
        if (!glm::all(glm::greaterThanEqual(p, lo)) || !glm::all(glm::lessThanEqual(p, hi))) {
          ++moller_outside;
          wrong = false;
        }
      }
      if (wrong && bad < 3)
        MESSAGE("ray " << i << " (" << std::string(test == IntersectTest::moller ? "moller" : "watertight")
                       << "): brute " << ref.triangle << ", BVH4 " << got.triangle << " any " << any_got
                       << ", binary BVH " << bvh_closest<IntersectTest::watertight>(bvh, rd, s).triangle << "; o = "
                       << r.origin.x << " " << r.origin.y << " " << r.origin.z << ", d = " << r.direction.x << " "
                       << r.direction.y << " " << r.direction.z);
      bad += wrong;
    }
  }
  MESSAGE(rays << " ray tests, " << hits << " hits, " << parallel << " rays parallel to an axis; Moller hits outside "
                << "the triangle's box (exempt) " << moller_outside);
  CHECK(parallel > 25000);   // the parallel branch of the slab test is what this exercises
  CHECK(hits > rays / 5);    // bad == 0 would hold if every ray missed
  CHECK(moller_outside < rays / 1000);
  CHECK(bad == 0);
}

TEST_CASE("bvh4: an empty scene has no nodes and no hits; one triangle is one node") {
  const Bvh4 empty = build_bvh4({});
  CHECK(empty.nodes.empty());
  CHECK(empty.blocks.empty());
  CHECK(empty.bytes_per_triangle() == 0.0);
  Ray r;
  RayStats s;
  CHECK_FALSE(bvh4_closest<IntersectTest::watertight>(empty, make_ray_data(r), s).valid());
  CHECK_FALSE(bvh4_any<IntersectTest::moller>(empty, make_ray_data(r), s));
  CHECK(s.node_tests == 0);

  const Bvh4 one = build_bvh4({TrianglePoints{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}});
  REQUIRE(one.nodes.size() == 1);
  REQUIRE(one.blocks.size() == 1);
  r.origin = {0.0f, 0.0f, 2.0f};
  const Hit h = bvh4_closest<IntersectTest::watertight>(one, make_ray_data(r), s);
  CHECK(h.triangle == 0u);
  CHECK(h.t == 2.0f);  // hand-computed: z = 2 to z = 0 along -z
  // The layout: one 112-byte node and one 160-byte block for one triangle.
  CHECK(one.bytes_per_triangle() == 272.0);

  // An empty scene through the render path: the same frame as raycast-bvh (all background).
  Scene scene;
  scene.materials.push_back(Material{});
  RenderSettings st;
  st.width = 32;
  st.height = 24;
  st.algorithm = "raycast-bvh";
  const Camera cam = look_at({0, 0, 3}, {0, 0, 0});
  Expected<Frame> a = render(scene, cam, st);
  st.algorithm = "raycast-bvh4";
  Expected<Frame> b = render(scene, cam, st);
  REQUIRE(a.ok() == b.ok());
  if (a.ok()) {
    CHECK(a->ids.pixels == b->ids.pixels);
    CHECK(a->color.pixels == b->color.pixels);
  } else {
    CHECK(a.error() == b.error());
  }
}

TEST_CASE("bvh4: the collapse keeps every triangle once, nests the boxes, and reports the layout's bytes") {
  auto scene = load_scene_file(test::asset_model("stanford-bunny.glb"));
  REQUIRE(scene.ok());
  const auto tris = triangle_points(flatten(*scene));
  const Bvh bvh = build_bvh(tris);
  const Bvh4 b4 = collapse_bvh4(bvh);
  // Every triangle in exactly one lane, with its own points.
  CHECK(built_from(b4, tris));
  std::vector<int> seen(tris.size(), 0);
  for (const TriBlock4& blk : b4.blocks)
    for (int l = 0; l < 4; ++l)
      if (blk.id[l] != 0xFFFFFFFFu) seen[blk.id[l]]++;
  CHECK(std::count(seen.begin(), seen.end(), 1) == std::ptrdiff_t(tris.size()));
  // Each child's box (in its parent) holds the child's own children's boxes or triangles.
  size_t outside = 0, inner = 0;
  for (const Bvh4Node& n : b4.nodes)
    for (int c = 0; c < 4; ++c) {
      if (n.child[c] == Bvh4::kEmpty) continue;
      const Vec3 lo(n.bounds[0][0][c], n.bounds[1][0][c], n.bounds[2][0][c]);
      const Vec3 hi(n.bounds[0][1][c], n.bounds[1][1][c], n.bounds[2][1][c]);
      auto in = [&](Vec3 p) { return glm::all(glm::greaterThanEqual(p, lo)) && glm::all(glm::lessThanEqual(p, hi)); };
      if (!(n.child[c] & Bvh4::kLeafBit)) {
        ++inner;
        const Bvh4Node& k = b4.nodes[n.child[c]];
        for (int g = 0; g < 4; ++g)
          if (k.child[g] != Bvh4::kEmpty)
            outside += !in({k.bounds[0][0][g], k.bounds[1][0][g], k.bounds[2][0][g]}) ||
                       !in({k.bounds[0][1][g], k.bounds[1][1][g], k.bounds[2][1][g]});
      } else {
        const uint32_t first = (n.child[c] & ~Bvh4::kLeafBit) >> 4, count = (n.child[c] & 0xFu) + 1;
        for (uint32_t k = first; k < first + count; ++k)
          for (int l = 0; l < 4; ++l)
            if (b4.blocks[k].id[l] != 0xFFFFFFFFu)
              for (int v = 0; v < 3; ++v)
                outside += !in({b4.blocks[k].p[v][0][l], b4.blocks[k].p[v][1][l], b4.blocks[k].p[v][2][l]});
      }
    }
  CHECK(outside == 0);
  CHECK(inner + 1 == b4.nodes.size());  // a tree: every node but the root has one parent
  CHECK(b4.depth <= bvh.depth);
  CHECK(b4.bytes() == b4.nodes.size() * 112 + b4.blocks.size() * 160);
  MESSAGE("bunny: " << tris.size() << " triangles; binary BVH " << bvh.bytes_per_triangle()
                    << " bytes/triangle, depth " << bvh.depth << "; 4-wide " << b4.bytes_per_triangle()
                    << " bytes/triangle, depth " << b4.depth << ", " << b4.nodes.size() << " nodes, blocks "
                    << 100.0 * b4.block_fill() << "% full");
  CHECK(b4.block_fill() > 0.5);
}

TEST_CASE("bvh4: --algo raycast-bvh4 renders the raycast-bvh frame, bit for bit") {
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const char* name : {"showcase", "shadow", "cycle", "zfight"}) {
    auto s = make_builtin_scene(name);
    REQUIRE_MESSAGE(s.ok(), name);
    scenes.emplace_back(name, *s);
  }
  auto bunny = load_scene_file(test::asset_model("stanford-bunny.glb"));
  REQUIRE(bunny.ok());
  scenes.emplace_back("stanford-bunny", *bunny);
  for (auto& [name, scene] : scenes) {
    const Camera cam = scene.camera.value_or(framing_camera(scene));
    for (IntersectTest test : {IntersectTest::watertight, IntersectTest::moller}) {
      RenderSettings st;
      st.width = 240;
      st.height = 136;
      st.shadows = true;
      st.intersect = test;
      st.algorithm = "raycast-bvh";
      Expected<Frame> want = render(scene, cam, st);
      st.algorithm = "raycast-bvh4";
      Expected<Frame> got = render(scene, cam, st);
      REQUIRE(want.ok());
      REQUIRE(got.ok());
      INFO(name << std::string(test == IntersectTest::moller ? " (moller)" : " (watertight)"));
      size_t covered = 0;
      for (uint32_t id : got->ids.pixels) covered += id != kBackgroundId;
      CHECK(covered > 0);
      CHECK(got->ids.pixels == want->ids.pixels);
      CHECK(got->bary.pixels == want->bary.pixels);
      CHECK(got->depth.pixels == want->depth.pixels);
      CHECK(got->color.pixels == want->color.pixels);
      CHECK(got->extra.at("shadow_rays") == want->extra.at("shadow_rays"));
      CHECK(got->extra.at("bvh_bytes_per_triangle") > 0.0);
    }
  }
}

TEST_CASE("bvh4: the render path's cache reuses the 4-wide tree and rebuilds it when the geometry moves") {
  auto scene = make_builtin_scene(kDefaultSceneName);
  REQUIRE(scene.ok());
  const Camera cam = scene->camera.value_or(framing_camera(*scene));
  RenderSettings st;
  st.width = 120;
  st.height = 80;
  st.shadows = true;
  st.algorithm = "raycast-bvh4";
  AccelCache cache;
  Expected<Frame> fresh = render(*scene, cam, st);
  Expected<Frame> first = render(*scene, cam, st, cache);
  Expected<Frame> reused = render(*scene, cam, st, cache);
  REQUIRE((fresh.ok() && first.ok() && reused.ok()));
  CHECK(cache.builds() == 1);
  CHECK(reused->extra.at("accel_reused") == 1.0);
  CHECK(reused->ids.pixels == fresh->ids.pixels);
  CHECK(reused->color.pixels == fresh->color.pixels);
  CHECK(reused->maps.at("nodes").pixels == fresh->maps.at("nodes").pixels);
  Scene moved = *scene;
  moved.meshes[0].positions[0] += Vec3(0.01f, 0.0f, 0.0f);
  Expected<Frame> after = render(moved, cam, st, cache);
  REQUIRE(after.ok());
  CHECK(cache.builds() == 2);
  CHECK(after->extra.at("accel_reused") == 0.0);
}
