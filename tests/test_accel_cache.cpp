// The ray casters' acceleration structure built once and reused across frames
// (core/rlab/raycast/accel_cache.h). Ground truth: the frame of a fresh build (render()
// without a cache), compared bit for bit; the cache is reused exactly when the flattened
// triangles are the same, and rebuilt when any of them moves, appears or changes order.
#include <rlab/base/render.h>
#include <rlab/raycast/accel_cache.h>
#include <rlab/raycast/raycast.h>
#include <rlab/scene/builtin_scenes.h>
#include "test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

using namespace rlab;

namespace {

template <class T>
bool same_bits(const Image<T>& a, const Image<T>& b) {
  return a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size() &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(T)) == 0;
}

// Every output of the two frames is the same, bit for bit (the per-pixel counters too).
void check_same_frame(const Frame& a, const Frame& b) {
  CHECK(same_bits(a.color, b.color));
  CHECK(same_bits(a.depth, b.depth));
  CHECK(same_bits(a.ids, b.ids));
  CHECK(same_bits(a.bary, b.bary));
  CHECK(same_bits(a.maps.at("tests"), b.maps.at("tests")));
  CHECK(same_bits(a.maps.at("nodes"), b.maps.at("nodes")));
  CHECK(a.extra.at("triangle_tests") == b.extra.at("triangle_tests"));
  CHECK(a.extra.at("node_tests") == b.extra.at("node_tests"));
}

Scene showcase() {
  auto scene = make_builtin_scene(kDefaultSceneName);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  return *scene;
}

RenderSettings settings_for(const char* algorithm) {
  RenderSettings s;
  s.width = 160;
  s.height = 96;
  s.algorithm = algorithm;
  s.shadows = true;  // the shadow rays use the structure too
  return s;
}

Camera moved(Camera c, float dx) {
  c.position += Vec3(dx, 0.1f * dx, 0.0f);
  return c;
}

}  // namespace

TEST_CASE("accel cache: a reused BVH or kd-tree renders the frame of a fresh build, bit for bit") {
  const Scene scene = showcase();
  const Camera camera = scene.camera.value_or(framing_camera(scene));
  for (const char* algo : {"raycast-bvh", "raycast-kd"}) {
    CAPTURE(algo);
    RenderSettings s = settings_for(algo);
    rc::AccelCache cache;
    auto first = render(scene, camera, s, cache);
    REQUIRE(first.ok());
    CHECK(cache.builds() == 1);
    CHECK(first->extra.at("accel_reused") == 0.0);
    CHECK(first->extra.at("build_ms") > 0.0);

    // The camera moves, the shading and the intersection test change: the structure stays.
    const Camera other = moved(camera, 0.3f);
    s.shading = ShadingModel::lambert;
    s.normals = NormalMode::flat;
    s.intersect = IntersectTest::moller;
    s.threads = 1;  // the tree is the same for any thread count
    auto reused = render(scene, other, s, cache);
    REQUIRE(reused.ok());
    CHECK(cache.builds() == 1);
    CHECK(reused->extra.at("accel_reused") == 1.0);
    CHECK(reused->extra.at("build_ms") == 0.0);
    auto fresh = render(scene, other, s);
    REQUIRE(fresh.ok());
    CHECK(fresh->extra.at("accel_reused") == 0.0);
    check_same_frame(*reused, *fresh);
    CHECK(reused->extra.at("tree_nodes") == fresh->extra.at("tree_nodes"));
  }
}

TEST_CASE("accel cache: a supersampled frame builds the structure once for all its samples") {
  const Scene scene = showcase();
  const Camera camera = scene.camera.value_or(framing_camera(scene));
  RenderSettings s = settings_for("raycast-bvh");
  s.aa = AntiAliasing::rotated;
  s.samples = 4;
  rc::AccelCache cache;
  auto cached = render(scene, camera, s, cache);
  REQUIRE(cached.ok());
  CHECK(cache.builds() == 1);
  CHECK(cached->extra.at("accel_reused") == 3.0);  // summed over the 4 passes
  auto fresh = render(scene, camera, s);
  REQUIRE(fresh.ok());
  CHECK(same_bits(cached->color, fresh->color));
  CHECK(same_bits(cached->ids, fresh->ids));
  CHECK(same_bits(cached->depth, fresh->depth));
}

TEST_CASE("accel cache: moved, added or reordered geometry rebuilds it; lights and materials do not") {
  const Scene scene = showcase();
  REQUIRE(scene.meshes.size() >= 2);
  const Camera camera = scene.camera.value_or(framing_camera(scene));
  for (const char* algo : {"raycast-bvh", "raycast-kd"}) {
    CAPTURE(algo);
    const RenderSettings s = settings_for(algo);
    rc::AccelCache cache;
    REQUIRE(render(scene, camera, s, cache).ok());
    REQUIRE(cache.builds() == 1);

    // A light and a material change move no triangle: reused.
    Scene lit = scene;
    if (!lit.lights.empty()) lit.lights[0].intensity *= 0.5f;
    lit.materials[0].diffuse = Vec3(0.2f, 0.7f, 0.1f);
    auto same = render(lit, camera, s, cache);
    REQUIRE(same.ok());
    CHECK(cache.builds() == 1);
    CHECK(same->extra.at("accel_reused") == 1.0);

    // Each change of geometry: rebuilt, and the frame is the fresh build's.
    Scene one_vertex = scene;  // one vertex moved by a thousandth
    one_vertex.meshes[0].positions[0] += Vec3(1e-3f, 0.0f, 0.0f);
    Scene model = scene;  // a mesh's model matrix
    model.meshes[1].model = glm::translate(model.meshes[1].model, Vec3(0.0f, 0.05f, 0.0f));
    Scene added = scene;  // one more mesh
    added.meshes.push_back(scene.meshes[0]);
    added.meshes.back().model = glm::translate(added.meshes.back().model, Vec3(0.5f, 0.0f, 0.0f));
    Scene reordered = scene;  // the same triangles in another id order
    std::swap(reordered.meshes[0], reordered.meshes[1]);
    uint64_t builds = cache.builds();
    for (const Scene* changed : {&one_vertex, &model, &added, &reordered}) {
      auto cached = render(*changed, camera, s, cache);
      REQUIRE(cached.ok());
      CHECK(cache.builds() == ++builds);
      CHECK(cached->extra.at("accel_reused") == 0.0);
      auto fresh = render(*changed, camera, s);
      REQUIRE(fresh.ok());
      check_same_frame(*cached, *fresh);
    }
  }
}

TEST_CASE("accel cache: the key compares the triangles bit for bit, and the BVH's build options") {
  std::vector<rc::TrianglePoints> tris = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                                          {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}},
                                          {{2, 0, 0}, {3, 0, 0}, {2, 1, 0}}};
  rc::AccelCache cache;
  double ms = -1.0;
  const rc::Bvh* first = &cache.bvh(tris, {}, ms);
  CHECK(cache.builds() == 1);
  CHECK(rc::built_from(*first, tris));
  rc::BvhBuildOptions threads;
  threads.threads = 1;
  cache.bvh(tris, threads, ms);  // the thread count does not change the tree
  CHECK(cache.builds() == 1);
  CHECK(ms == 0.0);
  rc::BvhBuildOptions bins;
  bins.bins = 8;
  cache.bvh(tris, bins, ms);
  CHECK(cache.builds() == 2);

  // -0 and +0 compare equal as floats but not as bits: rebuilt (harmless, never stale).
  std::vector<rc::TrianglePoints> signed_zero = tris;
  signed_zero[0].p0.x = -0.0f;
  CHECK_FALSE(rc::built_from(cache.bvh(tris, bins, ms), signed_zero));
  cache.bvh(signed_zero, bins, ms);
  CHECK(cache.builds() == 3);
  std::vector<rc::TrianglePoints> fewer(tris.begin(), tris.end() - 1);
  CHECK_FALSE(rc::built_from(cache.bvh(signed_zero, bins, ms), fewer));

  // The kd-tree: the same rule.
  cache.kd(tris, ms);
  CHECK(cache.builds() == 4);
  cache.kd(tris, ms);
  CHECK(cache.builds() == 4);
  CHECK(rc::built_from(cache.kd(tris, ms), tris));
  CHECK_FALSE(rc::built_from(cache.kd(tris, ms), fewer));
  // An empty scene is cached too.
  cache.bvh({}, {}, ms);
  cache.bvh({}, {}, ms);
  CHECK(cache.builds() == 5);
}
