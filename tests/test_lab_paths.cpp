// The labs' readable paths (core/rlab/lab/) against the fast algorithms: with the reference
// implementation, the picture a student compares against is the fast algorithm's, bit for bit.
#include "test_support.h"

#include <01-raycast/lab01.h>
#include <02-intersect/lab02.h>
#include <03-bvh/lab03.h>
#include <04-shading/lab04.h>
#include <08-zbuffer/lab08.h>
#include <09-barycentric/lab09.h>

#include <rlab/base/render.h>
#include <rlab/lab/barycentric_lab.h>
#include <rlab/scene/builtin_scenes.h>

using namespace rlab;

TEST_CASE("LAB01 readable ray caster with the reference equals the brute-force ray caster bit for bit") {
  Expected<labs::lab01::Table> table = labs::lab01::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  for (const char* name : {"cycle", "intersect", "showcase", "checker"}) {
    Expected<Scene> scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    const Camera camera = scene->camera.value_or(framing_camera(*scene));
    RenderSettings s;
    s.width = 96;
    s.height = 54;
    s.algorithm = "raycast";
    s.intersect = IntersectTest::watertight;
    Expected<Frame> fast = render(*scene, camera, s);
    Expected<Frame> readable = lab::render_raycast_readable(*scene, camera, s, *table);
    REQUIRE(fast.ok());
    REQUIRE(readable.ok());
    INFO(name);
    size_t covered = 0;
    for (uint32_t id : fast->ids.pixels) covered += id != kBackgroundId;
    CHECK(covered > 0);
    CHECK(readable->ids.pixels == fast->ids.pixels);
    CHECK(readable->bary.pixels == fast->bary.pixels);
    CHECK(readable->depth.pixels == fast->depth.pixels);
    CHECK(readable->color.pixels == fast->color.pixels);
  }
}

TEST_CASE("LAB01 readable ray caster: an implementation that misses everywhere gives the background") {
  Expected<labs::lab01::Table> table = labs::lab01::table("student");  // the skeleton in the repo
  REQUIRE(table.ok());
  Expected<Scene> scene = make_builtin_scene("cycle");
  REQUIRE(scene.ok());
  RenderSettings s;
  s.width = 32;
  s.height = 18;
  Expected<Frame> f = lab::render_raycast_readable(*scene, scene->camera.value_or(framing_camera(*scene)), s, *table);
  REQUIRE(f.ok());
  for (uint32_t id : f->ids.pixels) CHECK(id == kBackgroundId);
  CHECK(!labs::lab01::table("mutant:nonexistent").ok());
}

TEST_CASE("LAB02 readable ray caster with shadow rays and lab 02's reference equals the brute-force ray caster bit for bit") {
  Expected<labs::lab02::Table> lab02 = labs::lab02::table("reference");
  REQUIRE_MESSAGE(lab02.ok(), (lab02.ok() ? "" : lab02.error()));
  Expected<lab::RaycastLab> table = labs::lab02::raycast_table(*lab02);
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  for (const char* name : {"shadow", "cycle", "intersect", "showcase"}) {
    Expected<Scene> scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    const Camera camera = scene->camera.value_or(framing_camera(*scene));
    RenderSettings s;
    s.width = 96;
    s.height = 54;
    s.algorithm = "raycast";
    s.intersect = IntersectTest::watertight;
    s = labs::lab02::lab_settings(s);
    REQUIRE(s.shadows);
    RenderSettings no_shadows = s;
    no_shadows.shadows = false;
    Expected<Frame> fast = render(*scene, camera, s);
    Expected<Frame> unshadowed = render(*scene, camera, no_shadows);
    Expected<Frame> readable = lab::render_raycast_readable(*scene, camera, s, *table);
    REQUIRE(fast.ok());
    REQUIRE(unshadowed.ok());
    REQUIRE(readable.ok());
    INFO(std::string(name));
    CHECK(readable->ids.pixels == fast->ids.pixels);
    CHECK(readable->bary.pixels == fast->bary.pixels);
    CHECK(readable->depth.pixels == fast->depth.pixels);
    CHECK(readable->color.pixels == fast->color.pixels);
    CHECK(readable->extra.at("shadow_rays") == fast->extra.at("shadow_rays"));
    // The lab's scene shows shadows: some pixels are darker with the shadow rays than without.
    if (std::string(name) == "shadow") {
      size_t darker = 0;
      for (size_t i = 0; i < fast->color.pixels.size(); ++i)
        darker += fast->color.pixels[i].x + 0.05f < unshadowed->color.pixels[i].x;
      CHECK(darker > 50);  // 98 of 96x54: the two cards' shadows
    }
  }
}

TEST_CASE("LAB02 readable ray caster: the skeleton draws the background, a mutant with no offset darkens the lit floor") {
  Expected<Scene> scene = make_builtin_scene("shadow");
  REQUIRE(scene.ok());
  const Camera camera = scene->camera.value_or(framing_camera(*scene));
  RenderSettings s;
  s.width = 48;
  s.height = 27;
  s = labs::lab02::lab_settings(s);
  auto frame_of = [&](const char* impl) {
    Expected<labs::lab02::Table> t = labs::lab02::table(impl);
    REQUIRE(t.ok());
    Expected<lab::RaycastLab> table = labs::lab02::raycast_table(*t);
    REQUIRE(table.ok());
    Expected<Frame> f = lab::render_raycast_readable(*scene, camera, s, *table);
    REQUIRE(f.ok());
    return *f;
  };
  const Frame skeleton = frame_of("student"), acne = frame_of("mutant:no_offset"), reference = frame_of("reference");
  for (uint32_t id : skeleton.ids.pixels) CHECK(id == kBackgroundId);
  CHECK(acne.ids.pixels == reference.ids.pixels);  // the reference's intersect: the same hits
  size_t darker = 0;
  for (size_t i = 0; i < acne.color.pixels.size(); ++i) darker += acne.color.pixels[i].x + 0.05f < reference.color.pixels[i].x;
  CHECK(darker > 100);
  CHECK(!labs::lab02::table("mutant:nonexistent").ok());
}

TEST_CASE("LAB04 readable shading with the reference equals the z-buffer's shading pass bit for bit") {
  Expected<labs::lab04::Table> table = labs::lab04::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  struct Variant {
    const char* what;
    NormalMode normals;
    ShadingModel model;
    bool ambient;
  };
  const Variant variants[] = {{"per-pixel normals, Blinn-Phong", NormalMode::pixel, ShadingModel::blinn_phong, true},
                              {"flat normals, Lambert, no ambient", NormalMode::flat, ShadingModel::lambert, false},
                              {"Gouraud, Blinn-Phong", NormalMode::vertex, ShadingModel::blinn_phong, true},
                              {"flat colour", NormalMode::pixel, ShadingModel::flat_color, true}};
  for (const char* name : {"shading", "showcase", "checker", "cycle"}) {
    Expected<Scene> scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    const Camera camera = scene->camera.value_or(framing_camera(*scene));
    for (const Variant& v : variants) {
      RenderSettings s;
      s.width = 96;
      s.height = 54;
      s.algorithm = "zbuffer";
      s.normals = v.normals;
      s.shading = v.model;
      s.ambient = v.ambient;
      Expected<Frame> fast = render(*scene, camera, s);
      Expected<Frame> readable = lab::render_shading_readable(*scene, camera, s, *table);
      REQUIRE(fast.ok());
      REQUIRE(readable.ok());
      INFO(name << ", " << v.what);
      size_t covered = 0;
      for (uint32_t id : fast->ids.pixels) covered += id != kBackgroundId;
      CHECK(covered > 0);
      CHECK(readable->ids.pixels == fast->ids.pixels);
      CHECK(readable->bary.pixels == fast->bary.pixels);
      CHECK(readable->depth.pixels == fast->depth.pixels);
      CHECK(readable->color.pixels == fast->color.pixels);
    }
  }
}

TEST_CASE("LAB04 readable shading: the skeleton paints every visible pixel black and keeps the background") {
  Expected<labs::lab04::Table> table = labs::lab04::table("student");  // the skeleton in the repo
  REQUIRE(table.ok());
  Expected<Scene> scene = make_builtin_scene("shading");
  REQUIRE(scene.ok());
  RenderSettings s;
  s.width = 32;
  s.height = 18;
  Expected<Frame> f = lab::render_shading_readable(*scene, scene->camera.value_or(framing_camera(*scene)), s, *table);
  REQUIRE(f.ok());
  size_t covered = 0;
  for (size_t i = 0; i < f->ids.pixels.size(); ++i) {
    const bool background = f->ids.pixels[i] == kBackgroundId;
    covered += !background;
    CHECK(f->color.pixels[i] == (background ? scene->background : Vec3(0.0f)));
  }
  CHECK(covered > 0);
  CHECK(!labs::lab04::table("mutant:nonexistent").ok());
}

// The setup is the fast path's own (raster::project_triangles); the loop evaluates each edge
// function directly where the fast path steps it (exact integers either way) and the same
// float operations for lambda, z and the barycentrics, so everything is compared bit for bit.

TEST_CASE("LAB08 readable z-buffer with the reference equals render_zbuffer bit for bit in every depth format") {
  Expected<labs::lab08::Table> table = labs::lab08::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  for (const char* name : {"zfight", "intersect", "showcase", "cycle"}) {
    Expected<Scene> scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    const Camera camera = scene->camera.value_or(framing_camera(*scene));
    for (DepthFormat format : {DepthFormat::float32, DepthFormat::unorm24, DepthFormat::unorm16,
                               DepthFormat::float32_reversed}) {
      for (InsideTest inside : {InsideTest::edge_function, InsideTest::barycentric}) {
        RenderSettings s;
        s.width = 96;
        s.height = 54;
        s.algorithm = "zbuffer";
        s.depth = format;
        s.inside = inside;
        s.interpolation = format == DepthFormat::unorm16 ? Interpolation::affine : Interpolation::perspective;
        Expected<Frame> fast = render(*scene, camera, s);
        Expected<Frame> readable = lab::render_zbuffer_readable(*scene, camera, s, *table);
        REQUIRE(fast.ok());
        REQUIRE(readable.ok());
        INFO(name << ", " << to_string(format) << ", " << to_string(inside));
        size_t covered = 0;
        for (uint32_t id : fast->ids.pixels) covered += id != kBackgroundId;
        CHECK(covered > 0);
        CHECK(readable->ids.pixels == fast->ids.pixels);
        CHECK(readable->bary.pixels == fast->bary.pixels);
        CHECK(readable->depth.pixels == fast->depth.pixels);
        CHECK(readable->color.pixels == fast->color.pixels);
        CHECK(readable->counters.depth_passed == fast->counters.depth_passed);
      }
    }
  }
}

TEST_CASE("LAB08 readable z-buffer: the skeleton draws only the background") {
  Expected<labs::lab08::Table> table = labs::lab08::table("student");  // the skeleton in the repo
  REQUIRE(table.ok());
  Expected<Scene> scene = make_builtin_scene("zfight");
  REQUIRE(scene.ok());
  RenderSettings s;
  s.width = 32;
  s.height = 18;
  Expected<Frame> f = lab::render_zbuffer_readable(*scene, scene->camera.value_or(framing_camera(*scene)), s, *table);
  REQUIRE(f.ok());
  for (uint32_t id : f->ids.pixels) CHECK(id == kBackgroundId);
  CHECK(!labs::lab08::table("mutant:nonexistent").ok());
}

TEST_CASE("LAB09 readable z-buffer with the reference functions equals the fast z-buffer bit for bit") {
  const lab::BarycentricLab table{lab::reference_barycentric, lab::reference_bounding_box, lab::reference_covers};
  for (const char* name : {"cycle", "intersect", "showcase", "checker", "zfight"}) {
    Expected<Scene> scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    const Camera camera = scene->camera.value_or(framing_camera(*scene));
    for (int variant = 0; variant < 4; ++variant) {
      RenderSettings s;
      s.width = 96;
      s.height = 54;
      s.algorithm = "zbuffer";
      if (variant == 1) s.inside = InsideTest::barycentric;
      if (variant == 2) s.depth = DepthFormat::unorm16, s.interpolation = Interpolation::affine;
      if (variant == 3) s.depth = DepthFormat::float32_reversed, s.inside = InsideTest::barycentric;
      Expected<Frame> fast = render(*scene, camera, s);
      Expected<Frame> readable = lab::render_barycentric_readable(*scene, camera, s, table);
      REQUIRE(fast.ok());
      REQUIRE(readable.ok());
      INFO(std::string(name) << " variant " << variant);
      size_t covered = 0;
      for (uint32_t id : fast->ids.pixels) covered += id != kBackgroundId;
      CHECK(covered > 0);
      CHECK(readable->ids.pixels == fast->ids.pixels);
      CHECK(readable->bary.pixels == fast->bary.pixels);
      CHECK(readable->depth.pixels == fast->depth.pixels);
      CHECK(readable->color.pixels == fast->color.pixels);
      CHECK(readable->counters.depth_passed == fast->counters.depth_passed);
    }
  }
}

TEST_CASE("LAB09 the lab's reference table is the readable z-buffer's reference, and the skeleton draws the background") {
  Expected<labs::lab09::Table> reference = labs::lab09::table("reference"), skeleton = labs::lab09::table("student");
  REQUIRE(reference.ok());
  REQUIRE(skeleton.ok());
  CHECK((reference->barycentric == &lab::reference_barycentric));
  CHECK((reference->bounding_box == &lab::reference_bounding_box));
  CHECK((reference->covers == &lab::reference_covers));
  Expected<Scene> scene = make_builtin_scene("showcase");
  REQUIRE(scene.ok());
  for (InsideTest inside : {InsideTest::edge_function, InsideTest::barycentric}) {
    RenderSettings s;
    s.width = 48;
    s.height = 27;
    s.inside = inside;
    Expected<Frame> f = lab::render_barycentric_readable(*scene, scene->camera.value_or(framing_camera(*scene)), s, *skeleton);
    REQUIRE(f.ok());
    for (uint32_t id : f->ids.pixels) CHECK(id == kBackgroundId);
  }
  CHECK(!labs::lab09::table("mutant:nonexistent").ok());
}

TEST_CASE("LAB03 readable BVH ray caster with the reference equals the fast BVH ray caster bit for bit, with its work") {
  Expected<labs::lab03::Table> table = labs::lab03::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  for (const char* name : {"dense", "showcase", "cycle", "shadow"}) {
    Expected<Scene> scene = make_builtin_scene(name);
    REQUIRE(scene.ok());
    const Camera camera = scene->camera.value_or(framing_camera(*scene));
    RenderSettings s;
    s.width = 96;
    s.height = 54;
    s.algorithm = "raycast-bvh";
    s.intersect = IntersectTest::watertight;
    Expected<Frame> fast = render(*scene, camera, s);
    Expected<Frame> readable = lab::render_raycast_bvh_readable(*scene, camera, s, *table);
    REQUIRE(fast.ok());
    REQUIRE(readable.ok());
    INFO(name);
    size_t covered = 0;
    for (uint32_t id : fast->ids.pixels) covered += id != kBackgroundId;
    CHECK(covered > 0);
    CHECK(readable->ids.pixels == fast->ids.pixels);
    CHECK(readable->bary.pixels == fast->bary.pixels);
    CHECK(readable->depth.pixels == fast->depth.pixels);
    CHECK(readable->color.pixels == fast->color.pixels);
    CHECK(readable->counters.depth_passed == fast->counters.depth_passed);
    // The same traversal: the same boxes and triangles tested, in every pixel.
    CHECK(readable->extra["node_tests"] == fast->extra["node_tests"]);
    CHECK(readable->extra["triangle_tests"] == fast->extra["triangle_tests"]);
    CHECK(readable->maps["nodes"].pixels == fast->maps["nodes"].pixels);
    CHECK(readable->maps["tests"].pixels == fast->maps["tests"].pixels);
    CHECK(readable->extra["nodes_visited"] > 0);
  }
}

TEST_CASE("LAB03 readable BVH ray caster: the skeleton gives the background, the far-child-first mutant the same picture with more work") {
  Expected<labs::lab03::Table> skeleton = labs::lab03::table("student"), reference = labs::lab03::table("reference"),
                               far_first = labs::lab03::table("mutant:far_first");
  REQUIRE(skeleton.ok());
  REQUIRE(reference.ok());
  Expected<Scene> scene = make_builtin_scene("dense");
  REQUIRE(scene.ok());
  const Camera camera = scene->camera.value_or(framing_camera(*scene));
  RenderSettings s;
  s.width = 48;
  s.height = 27;
  Expected<Frame> f = lab::render_raycast_bvh_readable(*scene, camera, s, *skeleton);
  REQUIRE(f.ok());
  for (uint32_t id : f->ids.pixels) CHECK(id == kBackgroundId);
  CHECK(!labs::lab03::table("mutant:nonexistent").ok());
  if (far_first.ok()) {  // (the mutants are staff-only: not in the students' hand-out)
    Expected<Frame> good = lab::render_raycast_bvh_readable(*scene, camera, s, *reference);
    Expected<Frame> slow = lab::render_raycast_bvh_readable(*scene, camera, s, *far_first);
    REQUIRE(good.ok());
    REQUIRE(slow.ok());
    CHECK(slow->ids.pixels == good->ids.pixels);
    CHECK(slow->extra["nodes_visited"] > good->extra["nodes_visited"]);
    CHECK(slow->extra["triangle_tests"] > good->extra["triangle_tests"]);
  }
}
