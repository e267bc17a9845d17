// The labs' readable paths (core/rlab/lab/) against the fast algorithms: with the reference
// implementation, the picture a student compares against is the fast algorithm's, bit for bit.
#include "test_support.h"

#include <01-raycast/lab01.h>
#include <02-intersect/lab02.h>
#include <03-bvh/lab03.h>
#include <04-shading/lab04.h>
#include <05-texture/lab05.h>
#include <06-painter/lab06.h>
#include <07-bsp/lab07.h>
#include <08-zbuffer/lab08.h>
#include <09-barycentric/lab09.h>
#include <10-supersampling/lab10.h>
#include <11-simplify/lab11.h>
#include <12-latency/lab12.h>
#include <13-warp/lab13.h>
#include <14-photosphere/lab14.h>
#include <framework/labs.h>

#include <rlab/base/render.h>
#include <rlab/lab/barycentric_lab.h>
#include <rlab/panorama/capture.h>
#include <rlab/panorama/photosphere.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>
#include <rlab/simplify/mesh_distance.h>
#include <rlab/simplify/simplify.h>
#include <rlab/warp/rotation_warp.h>
#include <rlab/warp/warp_error.h>

using namespace rlab;

namespace {

// A built-in scene (the test stops if it cannot be made) and the camera it comes with.
Expected<Scene> builtin_scene(const std::string& name) {
  Expected<Scene> scene = make_builtin_scene(name);
  REQUIRE_MESSAGE(scene.ok(), name << ": " << (scene.ok() ? "" : scene.error()));
  return scene;
}
Camera own_camera(const Scene& scene) { return scene.camera.value_or(framing_camera(scene)); }

// The readable path's frame equals the fast algorithm's in every buffer, bit for bit.
void check_same_frame(const Frame& readable, const Frame& fast) {
  CHECK(readable.ids.pixels == fast.ids.pixels);
  CHECK(readable.bary.pixels == fast.bary.pixels);
  CHECK(readable.depth.pixels == fast.depth.pixels);
  CHECK(readable.color.pixels == fast.color.pixels);
}

// Settings of a small frame (the tests compare every pixel), with the default algorithm unless named.
RenderSettings sized_settings(int width, int height, const std::string& algorithm = RenderSettings{}.algorithm) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.algorithm = algorithm;
  return s;
}

size_t covered_pixels(const Frame& frame) {
  size_t covered = 0;
  for (uint32_t id : frame.ids.pixels) covered += id != kBackgroundId;
  return covered;
}

}  // namespace

TEST_CASE("LAB01 readable ray caster with the reference equals the brute-force ray caster bit for bit") {
  Expected<labs::lab01::Table> table = labs::lab01::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  for (const char* name : {"cycle", "intersect", "showcase", "checker"}) {
    Expected<Scene> scene = builtin_scene(name);
    const Camera camera = own_camera(*scene);
    RenderSettings s = sized_settings(96, 54, "raycast");
    s.intersect = IntersectTest::watertight;
    Expected<Frame> fast = render(*scene, camera, s);
    Expected<Frame> readable = lab::render_raycast_readable(*scene, camera, s, *table);
    REQUIRE(fast.ok());
    REQUIRE(readable.ok());
    INFO(name);
    CHECK(covered_pixels(*fast) > 0);
    check_same_frame(*readable, *fast);
  }
}

TEST_CASE("LAB01 readable ray caster: an implementation that misses everywhere gives the background") {
  Expected<labs::lab01::Table> table = labs::lab01::table("student");  // the skeleton in the repo
  REQUIRE(table.ok());
  Expected<Scene> scene = builtin_scene("cycle");
  RenderSettings s = sized_settings(32, 18);
  Expected<Frame> f = lab::render_raycast_readable(*scene, own_camera(*scene), s, *table);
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
    Expected<Scene> scene = builtin_scene(name);
    const Camera camera = own_camera(*scene);
    RenderSettings s = sized_settings(96, 54, "raycast");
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
    check_same_frame(*readable, *fast);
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
  Expected<Scene> scene = builtin_scene("shadow");
  const Camera camera = own_camera(*scene);
  RenderSettings s = sized_settings(48, 27);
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
    Expected<Scene> scene = builtin_scene(name);
    const Camera camera = own_camera(*scene);
    for (const Variant& v : variants) {
      RenderSettings s = sized_settings(96, 54, "zbuffer");
      s.normals = v.normals;
      s.shading = v.model;
      s.ambient = v.ambient;
      Expected<Frame> fast = render(*scene, camera, s);
      Expected<Frame> readable = lab::render_shading_readable(*scene, camera, s, *table);
      REQUIRE(fast.ok());
      REQUIRE(readable.ok());
      INFO(name << ", " << v.what);
      CHECK(covered_pixels(*fast) > 0);
      check_same_frame(*readable, *fast);
    }
  }
}

TEST_CASE("LAB04 readable shading: the skeleton paints every visible pixel black and keeps the background") {
  Expected<labs::lab04::Table> table = labs::lab04::table("student");  // the skeleton in the repo
  REQUIRE(table.ok());
  Expected<Scene> scene = builtin_scene("shading");
  RenderSettings s = sized_settings(32, 18);
  Expected<Frame> f = lab::render_shading_readable(*scene, own_camera(*scene), s, *table);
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
    Expected<Scene> scene = builtin_scene(name);
    const Camera camera = own_camera(*scene);
    for (DepthFormat format : {DepthFormat::float32, DepthFormat::unorm24, DepthFormat::unorm16,
                               DepthFormat::float32_reversed}) {
      for (InsideTest inside : {InsideTest::edge_function, InsideTest::barycentric}) {
        RenderSettings s = sized_settings(96, 54, "zbuffer");
        s.depth = format;
        s.inside = inside;
        s.interpolation = format == DepthFormat::unorm16 ? Interpolation::affine : Interpolation::perspective;
        Expected<Frame> fast = render(*scene, camera, s);
        Expected<Frame> readable = lab::render_zbuffer_readable(*scene, camera, s, *table);
        REQUIRE(fast.ok());
        REQUIRE(readable.ok());
        INFO(name << ", " << to_string(format) << ", " << to_string(inside));
        CHECK(covered_pixels(*fast) > 0);
        check_same_frame(*readable, *fast);
        CHECK(readable->counters.depth_passed == fast->counters.depth_passed);
      }
    }
  }
}

TEST_CASE("LAB08 readable z-buffer: the skeleton draws only the background") {
  Expected<labs::lab08::Table> table = labs::lab08::table("student");  // the skeleton in the repo
  REQUIRE(table.ok());
  Expected<Scene> scene = builtin_scene("zfight");
  RenderSettings s = sized_settings(32, 18);
  Expected<Frame> f = lab::render_zbuffer_readable(*scene, own_camera(*scene), s, *table);
  REQUIRE(f.ok());
  for (uint32_t id : f->ids.pixels) CHECK(id == kBackgroundId);
  CHECK(!labs::lab08::table("mutant:nonexistent").ok());
}

TEST_CASE("LAB09 readable z-buffer with the reference functions equals the fast z-buffer bit for bit") {
  const lab::BarycentricLab table{lab::reference_barycentric, lab::reference_bounding_box, lab::reference_covers};
  for (const char* name : {"cycle", "intersect", "showcase", "checker", "zfight"}) {
    Expected<Scene> scene = builtin_scene(name);
    const Camera camera = own_camera(*scene);
    for (int variant = 0; variant < 4; ++variant) {
      RenderSettings s = sized_settings(96, 54, "zbuffer");
      if (variant == 1) s.inside = InsideTest::barycentric;
      if (variant == 2) s.depth = DepthFormat::unorm16, s.interpolation = Interpolation::affine;
      if (variant == 3) s.depth = DepthFormat::float32_reversed, s.inside = InsideTest::barycentric;
      Expected<Frame> fast = render(*scene, camera, s);
      Expected<Frame> readable = lab::render_barycentric_readable(*scene, camera, s, table);
      REQUIRE(fast.ok());
      REQUIRE(readable.ok());
      INFO(std::string(name) << " variant " << variant);
      CHECK(covered_pixels(*fast) > 0);
      check_same_frame(*readable, *fast);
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
  Expected<Scene> scene = builtin_scene("showcase");
  for (InsideTest inside : {InsideTest::edge_function, InsideTest::barycentric}) {
    RenderSettings s = sized_settings(48, 27);
    s.inside = inside;
    Expected<Frame> f = lab::render_barycentric_readable(*scene, own_camera(*scene), s, *skeleton);
    REQUIRE(f.ok());
    for (uint32_t id : f->ids.pixels) CHECK(id == kBackgroundId);
  }
  CHECK(!labs::lab09::table("mutant:nonexistent").ok());
}

// LAB07: the tree is core's build_bsp, the pieces are projected and painted by the painters'
// shared pipeline; only the order comes from the table. With the reference table the order
// is core's back_to_front, so the frame is painter-bsp's bit for bit (one thread or many:
// the rasterizer's bands are disjoint).

TEST_CASE("LAB07 readable BSP painter with the reference equals painter-bsp bit for bit") {
  Expected<labs::lab07::Table> table = labs::lab07::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  for (const char* name : {"cycle", "intersect", "showcase", "shadow", "zfight"}) {
    Expected<Scene> scene = builtin_scene(name);
    const Camera camera = own_camera(*scene);
    for (int variant = 0; variant < 3; ++variant) {
      RenderSettings s = sized_settings(96, 54, "painter-bsp");
      if (variant == 1) s.depth = DepthFormat::unorm16, s.interpolation = Interpolation::affine;
      if (variant == 2) s.depth = DepthFormat::float32_reversed, s.inside = InsideTest::barycentric;
      Expected<Frame> fast = render(*scene, camera, s);
      Expected<Frame> readable = lab::render_painter_bsp_readable(*scene, camera, s, *table);
      REQUIRE(fast.ok());
      REQUIRE(readable.ok());
      INFO(std::string(name) << " variant " << variant);
      CHECK(covered_pixels(*fast) > 0);
      check_same_frame(*readable, *fast);
      CHECK(readable->extra.at("wrong_pixels") == fast->extra.at("wrong_pixels"));
    }
  }
}

TEST_CASE("LAB07 the reference's order is core's back_to_front from random eyes") {
  Expected<labs::lab07::Table> table = labs::lab07::table("reference");
  REQUIRE(table.ok());
  Expected<Scene> scene = builtin_scene("showcase");
  Expected<painter::BspTree> tree = painter::build_bsp(flatten(*scene));
  REQUIRE(tree.ok());
  for (int i = 0; i < 20; ++i) {
    const Vec3 eye(float(i % 5) * 3.0f - 6.0f, float(i % 3) * 2.5f, 12.0f - float(i));
    CHECK(lab::bsp_order_readable(*tree, eye, *table) == painter::back_to_front(*tree, eye));
  }
}

TEST_CASE("LAB07 readable BSP painter: the skeleton draws only the background") {
  Expected<labs::lab07::Table> table = labs::lab07::table("student");  // the skeleton in the repo
  REQUIRE(table.ok());
  Expected<Scene> scene = builtin_scene("cycle");
  RenderSettings s = sized_settings(32, 18);
  Expected<Frame> f = lab::render_painter_bsp_readable(*scene, own_camera(*scene), s, *table);
  REQUIRE(f.ok());
  for (uint32_t id : f->ids.pixels) CHECK(id == kBackgroundId);
  CHECK(!labs::lab07::table("mutant:nonexistent").ok());
}

TEST_CASE("LAB06 readable painter with the reference equals render_painter (--sort far) bit for bit, counters and maps") {
  Expected<labs::lab06::Table> table = labs::lab06::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  for (const char* name : {"cycle", "intersect", "showcase", "zfight", "checker"}) {
    Expected<Scene> scene = builtin_scene(name);
    const Camera camera = own_camera(*scene);
    for (DepthFormat format : {DepthFormat::float32, DepthFormat::unorm16}) {
      for (bool maps : {false, true}) {
        RenderSettings s = sized_settings(96, 54, "painter");
        s.painter_sort = PainterSort::farthest;
        s.depth = format;
        s.diagnostic_maps = maps;
        Expected<Frame> fast = render(*scene, camera, s);
        Expected<Frame> readable = lab::render_painter_readable(*scene, camera, s, *table);
        REQUIRE(fast.ok());
        REQUIRE(readable.ok());
        INFO(name << ", " << to_string(format) << ", diagnostic maps " << maps);
        CHECK(covered_pixels(*fast) > 0);
        check_same_frame(*readable, *fast);
        CHECK(readable->counters.depth_passed == fast->counters.depth_passed);
        CHECK(readable->counters.pixels_covered == fast->counters.pixels_covered);
        // Every counter but the timings.
        std::vector<std::string> keys_fast, keys_readable;
        for (const auto& [key, value] : fast->extra) keys_fast.push_back(key);
        for (const auto& [key, value] : readable->extra) keys_readable.push_back(key);
        CHECK(keys_readable == keys_fast);
        for (const auto& [key, value] : fast->extra) {
          if (key.size() > 3 && key.compare(key.size() - 3, 3, "_ms") == 0) continue;
          INFO(key);
          CHECK(readable->extra.count(key) == 1);
          if (readable->extra.count(key)) CHECK(readable->extra.at(key) == value);
        }
        REQUIRE(readable->maps.size() == fast->maps.size());
        for (const auto& [key, map] : fast->maps) {
          INFO("map " << key);
          REQUIRE(readable->maps.count(key) == 1);
          CHECK(readable->maps.at(key).pixels == map.pixels);
        }
      }
    }
  }
}

TEST_CASE("LAB06 readable painter: the skeleton draws only the background and reports no cycle") {
  Expected<labs::lab06::Table> table = labs::lab06::table("student");  // the skeleton in the repo
  REQUIRE(table.ok());
  Expected<Scene> scene = builtin_scene("cycle");
  RenderSettings s = sized_settings(32, 18);
  Expected<Frame> f = lab::render_painter_readable(*scene, own_camera(*scene), s, *table);
  REQUIRE(f.ok());
  for (uint32_t id : f->ids.pixels) CHECK(id == kBackgroundId);
  CHECK(f->extra.at("cycles") == 0);
  for (float v : f->maps.at("cycles").pixels) CHECK(v == 0.0f);
  CHECK(!labs::lab06::table("mutant:nonexistent").ok());
}

// The reference performs texture.h's sampling operation for operation and the readable path
// lights its surface point with the shade pass's own ShadeContext::light, so the frame is the
// fast pass's (whose SIMD span sampler equals texture.h's scalar one) bit for bit.

TEST_CASE("LAB05 readable texture path with the reference equals the z-buffer's shading pass bit for bit") {
  Expected<labs::lab05::Table> table = labs::lab05::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  struct Variant {
    const char* what;
    TextureFilter filter;
    NormalMode normals;
    Interpolation interpolation;
    int maps;  // 0 colour only, 1 the colour texture also as a normal map, 2 as a bump map
    Wrap wrap;
  };
  const Variant variants[] = {
      {"trilinear, per-pixel normals", TextureFilter::trilinear, NormalMode::pixel, Interpolation::perspective, 0, Wrap::repeat},
      {"bilinear, flat normals", TextureFilter::bilinear, NormalMode::flat, Interpolation::perspective, 0, Wrap::repeat},
      {"nearest, Gouraud", TextureFilter::nearest, NormalMode::vertex, Interpolation::perspective, 0, Wrap::repeat},
      {"trilinear, Gouraud, clamp", TextureFilter::trilinear, NormalMode::vertex, Interpolation::perspective, 0, Wrap::clamp},
      {"bilinear, affine, clamp", TextureFilter::bilinear, NormalMode::pixel, Interpolation::affine, 0, Wrap::clamp},
      {"trilinear, normal map", TextureFilter::trilinear, NormalMode::pixel, Interpolation::perspective, 1, Wrap::repeat},
      {"nearest, normal map", TextureFilter::nearest, NormalMode::pixel, Interpolation::perspective, 1, Wrap::repeat},
      {"trilinear, bump map", TextureFilter::trilinear, NormalMode::pixel, Interpolation::perspective, 2, Wrap::repeat},
      {"bilinear, bump map, clamp", TextureFilter::bilinear, NormalMode::flat, Interpolation::perspective, 2, Wrap::clamp}};
  for (const char* name : {"checker", "showcase"}) {
    for (const Variant& v : variants) {
      Expected<Scene> scene = builtin_scene(name);
      for (Texture& t : scene->textures) t.wrap = v.wrap;
      for (Material& m : scene->materials) {
        if (m.diffuse_texture < 0) continue;
        if (v.maps == 1) m.normal_texture = m.diffuse_texture;
        if (v.maps == 2) m.bump_texture = m.diffuse_texture, m.bump_scale = 0.02f;
      }
      const Camera camera = own_camera(*scene);
      RenderSettings s = sized_settings(120, 68, "zbuffer");
      s.texture_filter = v.filter;
      s.normals = v.normals;
      s.interpolation = v.interpolation;
      Expected<Frame> fast = render(*scene, camera, s);
      Expected<Frame> readable = lab::render_texture_readable(*scene, camera, s, *table);
      REQUIRE(fast.ok());
      REQUIRE(readable.ok());
      INFO(name << ", " << v.what);
      size_t covered = 0, differ = 0;
      for (uint32_t id : fast->ids.pixels) covered += id != kBackgroundId;
      for (size_t i = 0; i < fast->color.pixels.size(); ++i) differ += !(readable->color.pixels[i] == fast->color.pixels[i]);
      INFO(differ << " of " << fast->color.pixels.size() << " pixels differ in colour");
      CHECK(covered > 0);
      CHECK(readable->ids.pixels == fast->ids.pixels);
      CHECK(readable->bary.pixels == fast->bary.pixels);
      CHECK(readable->depth.pixels == fast->depth.pixels);
      CHECK(differ == 0);
    }
  }
}

TEST_CASE("LAB05 readable texture path: the skeleton's black texels leave the textured floor at the ambient and keep the background") {
  Expected<labs::lab05::Table> table = labs::lab05::table("student");  // the skeleton in the repo
  REQUIRE(table.ok());
  Expected<Scene> scene = builtin_scene("checker");
  RenderSettings s = sized_settings(48, 27);
  Expected<Frame> f = lab::render_texture_readable(*scene, own_camera(*scene), s, *table);
  REQUIRE(f.ok());
  size_t covered = 0;
  for (size_t i = 0; i < f->ids.pixels.size(); ++i) {
    const bool background = f->ids.pixels[i] == kBackgroundId;
    covered += !background;
    CHECK(f->color.pixels[i] == (background ? scene->background : scene->ambient));
  }
  CHECK(covered > 0);
  CHECK(!labs::lab05::table("mutant:nonexistent").ok());
}

// Lab 10's passes are core's own algorithm with core's per-pass settings, its offsets are
// sample_positions' float expressions and its resolve sums in sample order and multiplies by
// 1 / count as render_supersampled does, so the supersampled frame is compared bit for bit.

TEST_CASE("LAB10 readable supersampling with the reference equals render --aa bit for bit") {
  Expected<labs::lab10::Table> table = labs::lab10::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  struct Pattern {
    AntiAliasing aa;
    int samples;
    uint32_t seed;
  };
  const Pattern patterns[] = {{AntiAliasing::none, 1, 1},     {AntiAliasing::grid, 4, 1},
                              {AntiAliasing::grid, 9, 1},     {AntiAliasing::rotated, 4, 1},
                              {AntiAliasing::jittered, 16, 3}};
  for (const char* name : {"cycle", "showcase", "checker"}) {
    Expected<Scene> scene = builtin_scene(name);
    const Camera camera = own_camera(*scene);
    for (const Pattern& p : patterns) {
      for (const char* algorithm : {"zbuffer", "raycast-bvh"}) {
        RenderSettings s = sized_settings(96, 54);
        s.algorithm = algorithm;
        s.aa = p.aa;
        s.samples = p.samples;
        s.aa_seed = p.seed;
        Expected<Frame> fast = render(*scene, camera, s);
        Expected<Frame> readable = lab::render_supersampled_readable(*scene, camera, s, *table);
        REQUIRE(fast.ok());
        REQUIRE_MESSAGE(readable.ok(), (readable.ok() ? "" : readable.error()));
        INFO(name << ", " << algorithm << ", --aa " << to_string(p.aa) << " --samples " << p.samples);
        CHECK(covered_pixels(*fast) > 0);
        CHECK(readable->color.pixels == fast->color.pixels);
        CHECK(readable->ids.pixels == fast->ids.pixels);
        CHECK(readable->depth.pixels == fast->depth.pixels);
        CHECK(readable->bary.pixels == fast->bary.pixels);
        if (p.aa != AntiAliasing::none) {
          REQUIRE(fast->maps.count("coverage"));
          CHECK(readable->maps.at("coverage").pixels == fast->maps.at("coverage").pixels);
          CHECK(readable->counters.pixels_covered == fast->counters.pixels_covered);
        }
      }
    }
  }
}

TEST_CASE("LAB10 readable supersampling: the skeleton renders black without failing, msaa is refused") {
  Expected<labs::lab10::Table> skeleton = labs::lab10::table("student"), reference = labs::lab10::table("reference");
  REQUIRE(skeleton.ok());
  REQUIRE(reference.ok());
  Expected<Scene> scene = builtin_scene("cycle");
  const Camera camera = own_camera(*scene);
  for (AntiAliasing aa : {AntiAliasing::grid, AntiAliasing::rotated, AntiAliasing::jittered}) {
    RenderSettings s = sized_settings(48, 27);
    s.aa = aa;
    s.samples = 4;
    Expected<Frame> f = lab::render_supersampled_readable(*scene, camera, s, *skeleton);
    REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
    for (const Vec3& c : f->color.pixels) CHECK(c == Vec3(0.0f));
  }
  RenderSettings msaa;
  msaa.width = 48;
  msaa.height = 27;
  msaa.aa = AntiAliasing::msaa;
  msaa.samples = 4;
  CHECK(!lab::render_supersampled_readable(*scene, camera, msaa, *reference).ok());
  CHECK(!labs::lab10::table("mutant:nonexistent").ok());
}

TEST_CASE("LAB10 the reference's error against the 16 x 16 grid falls as samples grow and divide_by_four's does not") {
  Expected<labs::lab10::Table> reference = labs::lab10::table("reference"), by_four = labs::lab10::table("mutant:divide_by_four");
  REQUIRE(reference.ok());
  REQUIRE(by_four.ok());
  Expected<Scene> scene = builtin_scene("cycle");
  const Camera camera = own_camera(*scene);
  RenderSettings s = sized_settings(96, 54);
  s.aa = AntiAliasing::grid;
  s.samples = 256;
  Expected<Frame> truth = render(*scene, camera, s);
  REQUIRE(truth.ok());
  auto error = [&](const labs::lab10::Table& t, int samples) {
    RenderSettings p = s;
    p.samples = samples;
    Expected<Frame> f = lab::render_supersampled_readable(*scene, camera, p, t);
    REQUIRE(f.ok());
    double sum = 0.0;  // RMSE over linear colour
    for (size_t i = 0; i < f->color.pixels.size(); ++i) {
      const Vec3 d = glm::clamp(f->color.pixels[i], 0.0f, 1.0f) - glm::clamp(truth->color.pixels[i], 0.0f, 1.0f);
      sum += double(glm::dot(d, d));
    }
    return std::sqrt(sum / (3.0 * double(f->color.pixels.size())));
  };
  const double r1 = error(*reference, 1), r4 = error(*reference, 4), r16 = error(*reference, 16), r64 = error(*reference, 64);
  INFO("reference RMSE by samples 1, 4, 16, 64: " << r1 << ", " << r4 << ", " << r16 << ", " << r64);
  CHECK(r4 < r1);
  CHECK(r16 < r4);
  CHECK(r64 < r16);
  const double m4 = error(*by_four, 4), m16 = error(*by_four, 16);
  INFO("divide_by_four RMSE at 4 and 16 samples: " << m4 << ", " << m16);
  CHECK(m4 == r4);  // right for 4 samples only
  CHECK(m16 > m4);
}

TEST_CASE("LAB03 readable BVH ray caster with the reference equals the fast BVH ray caster bit for bit, with its work") {
  Expected<labs::lab03::Table> table = labs::lab03::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  for (const char* name : {"dense", "showcase", "cycle", "shadow"}) {
    Expected<Scene> scene = builtin_scene(name);
    const Camera camera = own_camera(*scene);
    RenderSettings s = sized_settings(96, 54, "raycast-bvh");
    s.intersect = IntersectTest::watertight;
    Expected<Frame> fast = render(*scene, camera, s);
    Expected<Frame> readable = lab::render_raycast_bvh_readable(*scene, camera, s, *table);
    REQUIRE(fast.ok());
    REQUIRE(readable.ok());
    INFO(name);
    CHECK(covered_pixels(*fast) > 0);
    check_same_frame(*readable, *fast);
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
  Expected<Scene> scene = builtin_scene("dense");
  const Camera camera = own_camera(*scene);
  RenderSettings s = sized_settings(48, 27);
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

namespace {

// A 2:1 panorama whose every texel differs: red the column, green the row, a blue checker.
pano::Panorama lab14_pattern(int height) {
  ColorImage level0(2 * height, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < 2 * height; ++i)
      level0.at(i, j) = Vec3((float(i) + 0.5f) / float(2 * height), (float(j) + 0.5f) / float(height),
                             ((i / 8 + j / 8) % 2) ? 0.9f : 0.1f);
  Expected<pano::Panorama> p = pano::make_panorama(std::move(level0));
  REQUIRE(p.ok());
  return std::move(*p);
}

}  // namespace

TEST_CASE("LAB14 readable photosphere with the reference equals pano::render_photosphere_readable bit for bit") {
  Expected<labs::lab14::Table> table = labs::lab14::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  Expected<Scene> scene = builtin_scene("showcase");
  const Camera scene_camera = own_camera(*scene);
  Expected<pano::ScenePanorama> captured = pano::raycast_equirect(*scene, scene_camera.position, 128, RenderSettings{});
  REQUIRE(captured.ok());
  Expected<pano::Panorama> showcase = pano::make_panorama(std::move(captured->color));
  REQUIRE(showcase.ok());
  showcase->ids = std::move(captured->ids);
  const pano::Panorama pattern = lab14_pattern(64);
  // The scene's own view, the seam (+Z), both poles, and an oblique one; magnified and minified.
  const Camera cameras[] = {scene_camera, look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 60.0f),
                            look_at({0, 0, 0}, {0, 1, 0}, {0, 0, -1}, 90.0f), look_at({0, 0, 0}, {0, -1, 0}, {0, 0, -1}, 90.0f),
                            look_at({1, 2, 3}, {1.7f, 2.4f, 3.9f}, {0, 1, 0}, 100.0f)};
  for (const pano::Panorama* p : {static_cast<const pano::Panorama*>(&*showcase), &pattern})
    for (const Camera& camera : cameras)
      for (auto [w, h] : {std::pair{160, 90}, std::pair{40, 30}}) {
        RenderSettings s;
        s.width = w;
        s.height = h;
        Expected<Frame> core = pano::render_photosphere_readable(*p, camera, s);
        Expected<Frame> readable = lab::render_photosphere_readable(*p, camera, s, *table);
        REQUIRE(core.ok());
        REQUIRE(readable.ok());
        INFO((p == &pattern ? "pattern" : "showcase") << " " << w << "x" << h);
        CHECK(readable->color.pixels == core->color.pixels);
        CHECK(readable->ids.pixels == core->ids.pixels);
        CHECK(readable->depth.pixels == core->depth.pixels);
        CHECK(readable->depth_clear == core->depth_clear);
      }
  size_t seen = 0;
  for (uint32_t id : showcase->ids.pixels) seen += id != kBackgroundId;
  CHECK(seen > 0);
}

TEST_CASE("LAB14 the lab's view captures the scene once at its camera's position and looks it up as core does; the skeleton draws black") {
  const labs::Lab* lab = labs::find_lab("14");
  REQUIRE(lab);
  Expected<Scene> scene = builtin_scene(lab->scene);
  REQUIRE(scene->camera.has_value());
  CHECK(lab::photosphere_eye(*scene) == scene->camera->position);
  // A view camera moved away and turned: the capture stays at the scene camera's position.
  const Camera camera = look_at(scene->camera->position + Vec3(0.5f, 0.2f, 0.0f), {2.0f, 0.5f, 0.0f}, {0, 1, 0}, 50.0f);
  RenderSettings s = sized_settings(96, 54);
  Expected<pano::ScenePanorama> captured =
      pano::raycast_equirect(*scene, scene->camera->position, lab::kLabPanoramaHeight, s);
  REQUIRE(captured.ok());
  Expected<pano::Panorama> p = pano::make_panorama(std::move(captured->color));
  REQUIRE(p.ok());
  p->ids = std::move(captured->ids);
  Expected<Frame> core = pano::render_photosphere_readable(*p, camera, s);
  Expected<Frame> view = lab->render("reference", *scene, camera, s);
  REQUIRE(core.ok());
  REQUIRE_MESSAGE(view.ok(), (view.ok() ? "" : view.error()));
  CHECK(view->color.pixels == core->color.pixels);
  CHECK(view->ids.pixels == core->ids.pixels);
  CHECK(view->extra["parallax"] > 0.5);
  // The capture is kept while the scene, the eye and the shading stay: the same panorama.
  Expected<std::shared_ptr<const pano::Panorama>> a = lab::capture_photosphere(*scene, camera.position, 64, s);
  Expected<std::shared_ptr<const pano::Panorama>> b = lab::capture_photosphere(*scene, camera.position, 64, s);
  Expected<std::shared_ptr<const pano::Panorama>> c = lab::capture_photosphere(*scene, camera.position + Vec3(0.1f), 64, s);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(c.ok());
  CHECK(a->get() == b->get());
  CHECK(a->get() != c->get());
  CHECK((*a)->height() == 64);
  Expected<Frame> skeleton = lab->render("student", *scene, camera, s);
  REQUIRE(skeleton.ok());
  size_t black = 0;
  for (const Vec3& colour : skeleton->color.pixels) black += colour == Vec3(0.0f);
  CHECK(black == skeleton->color.pixels.size());
  CHECK(!lab->render("mutant:nonexistent", *scene, camera, s).ok());
}

// LAB12: the readable pipeline with the reference table is core's simulate(), every record
// field and the summary, bit for bit (the same operations in the same order), over the
// built-in traces, synchronised and free-running VWGs, vsync on and off, tracker noise and
// every predictor (acceleration and filter through core's Predictor).
namespace {
void check_same_latency(const rlab::latency::LatencyResult& a, const rlab::latency::LatencyResult& b) {
  REQUIRE(a.frames.size() == b.frames.size());
  for (size_t i = 0; i < a.frames.size(); ++i) {
    const rlab::latency::FrameRecord &x = a.frames[i], &y = b.frames[i];
    INFO("refresh " << y.refresh);
    CHECK(x.refresh == y.refresh);
    CHECK(x.frame == y.frame);
    CHECK(x.repeated == y.repeated);
    CHECK(x.photon_s == y.photon_s);
    CHECK(x.sample_s == y.sample_s);
    CHECK(x.snapshot_s == y.snapshot_s);
    CHECK(x.render_start_s == y.render_start_s);
    CHECK(x.render_end_s == y.render_end_s);
    CHECK(x.horizon_ms == y.horizon_ms);
    CHECK(x.vwg_wait_ms == y.vwg_wait_ms);
    CHECK(x.vsync_wait_ms == y.vsync_wait_ms);
    CHECK(x.scanout_ms == y.scanout_ms);
    CHECK(x.latency_ms == y.latency_ms);
    CHECK(x.error_deg == y.error_deg);
    CHECK(x.shown == y.shown);
  }
  const rlab::latency::LatencySummary &s = a.summary, &t = b.summary;
  CHECK(s.latency_ms.mean == t.latency_ms.mean);
  CHECK(s.error_deg.mean == t.error_deg.mean);
  CHECK(s.error_deg.p99 == t.error_deg.p99);
  CHECK(s.renders == t.renders);
  CHECK(s.repeated_frames == t.repeated_frames);
  CHECK(s.dropped_frames == t.dropped_frames);
  CHECK(s.stale_snapshots == t.stale_snapshots);
  CHECK(s.repeated_snapshots == t.repeated_snapshots);
  CHECK(s.skipped_snapshots == t.skipped_snapshots);
  CHECK(s.judder_deg == t.judder_deg);
}
}  // namespace

TEST_CASE("lab paths: LAB12's pipeline with the reference is core's simulate() bit for bit") {
  using namespace rlab::latency;
  Expected<rlab::labs::lab12::Table> ref = rlab::labs::lab12::table("reference");
  REQUIRE(ref.ok());
  int runs = 0;
  for (const std::string& name : builtin_trace_names()) {
    Expected<HeadTrace> trace = builtin_trace(name);
    REQUIRE(trace.ok());
    for (PredictorKind p : all_predictors())
      for (int variant = 0; variant < 3; ++variant) {
        LatencySettings s;
        s.duration_s = 1.5;
        s.prediction.predictor = p;
        if (variant == 1) {  // a free-running VWG, a 60 Hz display, slow renders, noise
          s.vwg.synchronized = false;
          s.vwg.rate_hz = 45;
          s.display.refresh_hz = 60;
          s.render_ms = 21;
          s.tracker.noise_deg = 0.05;
        } else if (variant == 2) {  // no vsync, a slow tracker, a fixed horizon
          s.display.vsync = false;
          s.tracker.rate_hz = 250;
          s.tracker.delay_ms = 7;
          s.prediction.auto_horizon = false;
          s.prediction.horizon_ms = 18;
        }
        Expected<LatencyResult> core = simulate(*trace, s);
        Expected<LatencyResult> lab = rlab::lab::simulate_readable(*trace, s, *ref);
        REQUIRE(core.ok());
        REQUIRE_MESSAGE(lab.ok(), (lab.ok() ? "" : lab.error()));
        INFO(name << ", predictor " << predictor_name(p) << ", variant " << variant);
        check_same_latency(*lab, *core);
        ++runs;
      }
  }
  CHECK(runs == 48);
}

TEST_CASE("lab paths: LAB12's view is the scene at the pose shown; the skeleton's is safe and stale") {
  const rlab::labs::Lab* lab = rlab::labs::find_lab("12");
  REQUIRE(lab);
  Expected<Scene> scene = builtin_scene(lab->scene);
  const Camera camera = *scene->camera;
  RenderSettings s = sized_settings(160, 90);
  // The reference's view: the z-buffer at the camera turned by core's pose for that refresh.
  const rlab::lab::LatencyView view;
  Expected<rlab::latency::HeadTrace> trace = rlab::latency::builtin_trace(view.trace_name);
  REQUIRE(trace.ok());
  Expected<rlab::latency::LatencyResult> sim = rlab::latency::simulate(*trace, view.settings);
  REQUIRE(sim.ok());
  const rlab::latency::FrameRecord* rec = &sim->frames.front();
  for (const auto& r : sim->frames)
    if (r.photon_s <= view.show_s) rec = &r;
  Camera turned = camera;
  turned.orientation = glm::normalize(camera.orientation * Quat(float(rec->shown.w), float(rec->shown.x),
                                                                 float(rec->shown.y), float(rec->shown.z)));
  RenderSettings zs = s;
  zs.algorithm = "zbuffer";
  Expected<Frame> want = render(*scene, turned, zs);
  Expected<Frame> got = lab->render("reference", *scene, camera, s);
  REQUIRE(want.ok());
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  CHECK(got->color.pixels == want->color.pixels);
  CHECK(got->extra["error_deg"] == rec->error_deg);
  CHECK(got->extra["error_deg"] < 0.5);  // velocity prediction on fast-yaw: a fraction of a degree
  // The skeleton: no prediction and the first pose for every render: it renders, and differs.
  Expected<Frame> skeleton = lab->render("student", *scene, camera, s);
  REQUIRE_MESSAGE(skeleton.ok(), (skeleton.ok() ? "" : skeleton.error()));
  CHECK(skeleton->color.pixels != want->color.pixels);
}

TEST_CASE("LAB11 readable simplification with the reference matches core's simplify on the lab's meshes") {
  // Not bit for bit: the readable loop takes the globally cheapest legal collapse (exact
  // double costs, a linear scan), core pops float costs from a lazily updated heap, so ties
  // and near-ties go in another order. Asserted: the same triangle count within one
  // collapse's worth (1 or 2), both within 30 % of each other's distance to the input
  // (sampled Hausdorff), and no farther from each other than 1.6 x that distance.
  Expected<labs::lab11::Table> table = labs::lab11::table("reference");
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  Expected<Scene> scene = builtin_scene("simplify");
  std::vector<Mesh> meshes = scene->meshes;
  meshes.push_back(make_uv_sphere(1.0f, 20, 10));
  meshes.push_back(make_noise_terrain(12, 2.0f, 0.35f, 11u, 3));
  for (const Mesh& m : meshes) {
    const Mesh welded = lab::weld_for_simplify(m);
    Expected<lab::LabSimplified> readable = lab::simplify_readable(m, 0.1, lab::kLabBoundaryWeight, *table);
    simp::SimplifyOptions o;
    o.ratio = 0.1;
    o.boundary_weight = lab::kLabBoundaryWeight;
    o.normals = simp::NormalMode::recompute;
    Expected<simp::SimplifiedMesh> core = simp::simplify(welded, o);
    REQUIRE(readable.ok());
    REQUIRE(core.ok());
    const size_t nr = readable->mesh.indices.size() / 3, nc = core->mesh.indices.size() / 3;
    Expected<simp::MeshDistance> dr = simp::mesh_distance(welded, readable->mesh, 20000, 1);
    Expected<simp::MeshDistance> dc = simp::mesh_distance(welded, core->mesh, 20000, 1);
    Expected<simp::MeshDistance> between = simp::mesh_distance(core->mesh, readable->mesh, 20000, 1);
    REQUIRE(dr.ok());
    REQUIRE(dc.ok());
    REQUIRE(between.ok());
    const double diag = dr->diagonal;
    INFO(m.name << ": readable " << nr << " triangles, Hausdorff " << dr->hausdorff / diag << "; core " << nc << ", "
                << dc->hausdorff / diag << "; between them " << between->hausdorff / diag << " of the diagonal");
    CHECK(nr + 2 >= nc);
    CHECK(nc + 2 >= nr);
    CHECK(dr->hausdorff <= 1.3 * dc->hausdorff + 1e-4 * diag);
    CHECK(dc->hausdorff <= 1.3 * dr->hausdorff + 1e-4 * diag);
    // Between them: the sphere's symmetric ties (every ring alike) are broken another way, so
    // the two meshes differ by about their own distance to the input (sphere: 0.055 of the
    // diagonal against 0.035 and 0.040); the meshes without such ties agree closely.
    CHECK(between->hausdorff <= 1.6 * std::max(dr->hausdorff, dc->hausdorff) + 1e-4 * diag);
  }
}

TEST_CASE("LAB11 the lab's view: the reference simplifies to 10 %, the skeleton renders without crashing") {
  const labs::Lab* lab = labs::find_lab("11");
  REQUIRE(lab != nullptr);
  Expected<Scene> scene = builtin_scene(lab->scene);
  const Camera camera = own_camera(*scene);
  RenderSettings s = sized_settings(96, 54);
  Expected<Frame> view = lab->render("reference", *scene, camera, s);
  REQUIRE_MESSAGE(view.ok(), (view.ok() ? "" : view.error()));
  const double in = view->extra["triangles_in"], out = view->extra["triangles_out"];
  CHECK(in == double(triangle_count(*scene)));
  CHECK(out <= 0.1 * in + 4);
  CHECK(out >= 0.1 * in - 4);
  size_t drawn = 0;
  for (uint32_t id : view->ids.pixels) drawn += id != kBackgroundId;
  CHECK(drawn > view->ids.pixels.size() / 10);
  Expected<Frame> skeleton = lab->render("student", *scene, camera, s);
  REQUIRE(skeleton.ok());
  for (const Vec3& c : skeleton->color.pixels) REQUIRE(std::isfinite(c.x + c.y + c.z));
  CHECK(!lab->render("mutant:nonexistent", *scene, camera, s).ok());
}

namespace {
// LAB13: the views of the lab at a small size, and a render at a view.
rlab::lab::WarpViews lab13_views(const Scene& scene, int w, int h, const rlab::lab::WarpView& wv = {}) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  Expected<rlab::lab::WarpViews> v = rlab::lab::warp_views(*scene.camera, s, wv);
  REQUIRE_MESSAGE(v.ok(), (v.ok() ? "" : v.error()));
  return *v;
}
Frame lab13_render_at(const Scene& scene, const rlab::warp::View& v, RenderSettings s = {}) {
  s.width = v.width;
  s.height = v.height;
  Expected<Frame> f = render(scene, v.camera, s);
  REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
  return std::move(*f);
}
}  // namespace

TEST_CASE("LAB13 readable foveated source with the reference equals core's render_foveated bit for bit") {
  Expected<rlab::labs::lab13::Table> ref = rlab::labs::lab13::table("reference");
  REQUIRE(ref.ok());
  for (const char* name : {"showcase", "checker"}) {
    Expected<Scene> scene = builtin_scene(name);
    if (!scene->camera) scene->camera = framing_camera(*scene);
    for (int variant = 0; variant < 3; ++variant) {
      RenderSettings s = sized_settings(160, 90);
      if (variant == 1) s.gaze = Vec2(30.0f, 70.0f);  // off-centre: the fovea's rays oblique
      if (variant == 2) s.fovea_degrees = 2.0f, s.fovea_ring_degrees = 20.0f;
      Expected<rlab::lab::WarpViews> vs = rlab::lab::warp_views(*scene->camera, s);
      REQUIRE(vs.ok());
      RenderSettings fs = s;
      fs.width = vs->a.width;
      fs.height = vs->a.height;
      fs.aa = AntiAliasing::foveated;
      fs.samples = 16;
      fs.gaze = Vec2(float(vs->gaze_a.x), float(vs->gaze_a.y));
      Expected<Frame> core = render(*scene, vs->a.camera, fs);
      REQUIRE_MESSAGE(core.ok(), (core.ok() ? "" : core.error()));
      Expected<Frame> lab = rlab::lab::render_foveated_readable(*scene, vs->a, vs->gaze_a, s, *ref);
      REQUIRE_MESSAGE(lab.ok(), (lab.ok() ? "" : lab.error()));
      INFO(name << ", variant " << variant);
      CHECK(lab->maps["rate"].pixels == core->maps["rate"].pixels);
      CHECK(lab->color.pixels == core->color.pixels);
      CHECK(lab->ids.pixels == core->ids.pixels);
      CHECK(lab->extra["samples_shaded"] == core->extra["samples_shaded"]);
      CHECK(core->extra["pixels_fovea"] > 0);
      CHECK(core->extra["pixels_ring"] > 0);
    }
  }
}

TEST_CASE("LAB13 readable rotation warp with the reference equals core's warp_rotation within 1e-6, the same holes") {
  // Not bit for bit by construction: core steps the homography along a row (p += H e_x), the
  // lab evaluates H (x + 0.5, y + 0.5, 1) per pixel; the positions differ by ~1e-13 pixel.
  Expected<rlab::labs::lab13::Table> ref = rlab::labs::lab13::table("reference");
  REQUIRE(ref.ok());
  Expected<Scene> scene = builtin_scene("showcase");
  for (float turn : {0.0f, 4.0f, 25.0f}) {
    rlab::lab::WarpView wv;
    wv.yaw_deg = turn;
    wv.pitch_deg = turn / 2;
    const rlab::lab::WarpViews v = lab13_views(*scene, 200, 120, wv);
    const Frame source = lab13_render_at(*scene, v.a);
    Expected<Frame> core = rlab::warp::warp_rotation(source, v.a, DepthConvention::standard, v.b);
    Expected<Frame> lab = rlab::lab::warp_readable(source, v.a, v.b, *ref);
    REQUIRE(core.ok());
    REQUIRE_MESSAGE(lab.ok(), (lab.ok() ? "" : lab.error()));
    float worst = 0;
    size_t differ = 0;
    for (size_t i = 0; i < lab->color.pixels.size(); ++i) {
      const Vec3 d = glm::abs(lab->color.pixels[i] - core->color.pixels[i]);
      worst = std::max(worst, std::max(d.x, std::max(d.y, d.z)));
      differ += lab->color.pixels[i] != core->color.pixels[i];
    }
    MESSAGE("LAB13 warp, turn " << turn << " deg: " << differ << " of " << lab->color.pixels.size()
                                << " pixels not bit-identical to core's, the worst by " << worst << "; holes "
                                << lab->extra["holes"]);
    CHECK(lab->maps["holes"].pixels == core->maps["holes"].pixels);
    CHECK(lab->extra["holes"] == core->extra["holes"]);
    CHECK(worst <= 1e-6f);
    if (turn == 0.0f) CHECK(differ == 0);  // the identity crop: every pixel read exactly
    if (turn == 25.0f) CHECK(lab->extra["holes"] > 0);
  }
}

TEST_CASE("LAB13 the lab's view is core's foveated source warped by core; the skeleton's is all holes") {
  const rlab::labs::Lab* lab = rlab::labs::find_lab("13");
  REQUIRE(lab);
  Expected<Scene> scene = builtin_scene(lab->scene);
  RenderSettings s = sized_settings(160, 90);
  const rlab::lab::WarpViews v = lab13_views(*scene, s.width, s.height);
  RenderSettings fs;
  fs.aa = AntiAliasing::foveated;
  fs.samples = 16;
  fs.gaze = Vec2(float(v.gaze_a.x), float(v.gaze_a.y));
  const Frame source = lab13_render_at(*scene, v.a, fs);
  Expected<Frame> want = rlab::warp::warp_rotation(source, v.a, DepthConvention::standard, v.b);
  REQUIRE(want.ok());
  Expected<Frame> got = lab->render("reference", *scene, *scene->camera, s);
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  float worst = 0;
  for (size_t i = 0; i < got->color.pixels.size(); ++i) {
    const Vec3 d = glm::abs(got->color.pixels[i] - want->color.pixels[i]);
    worst = std::max(worst, std::max(d.x, std::max(d.y, d.z)));
  }
  CHECK(worst <= 1e-6f);
  CHECK(got->extra["holes"] == 0.0);
  CHECK(got->extra["samples_shaded"] == source.extra.at("samples_shaded"));
  // The skeleton: a zero homography and a lookup that always misses: every pixel a hole.
  Expected<Frame> skeleton = lab->render("student", *scene, *scene->camera, s);
  REQUIRE_MESSAGE(skeleton.ok(), (skeleton.ok() ? "" : skeleton.error()));
  CHECK(skeleton->extra["holes"] == double(s.width * s.height));
  CHECK(skeleton->color.pixels == std::vector<Vec3, DefaultInitAllocator<Vec3>>(skeleton->color.pixels.size(),
                                                                                 Vec3(1.0f, 0.0f, 1.0f)));
}

TEST_CASE("LAB13 the slide's point: a rotation warp fixes a turned head but cannot fix parallax") {
  // A turned head: the warped frame is within a fifth of the unwarped frame's error. The same
  // turn with a step sideways: the warp still removes the turn, but the parallax of the step
  // (near things shift more than far ones) stays: the error does not drop below a fifth of
  // the unwarped one, and is several times the pure turn's.
  Expected<rlab::labs::lab13::Table> ref = rlab::labs::lab13::table("reference");
  REQUIRE(ref.ok());
  Expected<Scene> scene = builtin_scene("showcase");
  const rlab::lab::WarpViews v = lab13_views(*scene, 240, 135);
  const Frame source = lab13_render_at(*scene, v.a);
  rlab::warp::View a_plain = v.b;  // what the display shows without a warp: A's pose, B's image
  a_plain.camera.orientation = v.a.camera.orientation;
  const Frame unwarped = lab13_render_at(*scene, a_plain);
  rlab::warp::View moved = v.b;
  moved.camera.position += 0.4f * camera_right(v.b.camera);
  struct Errors {
    double warped, unwarped;
  };
  auto errors = [&](const rlab::warp::View& b) {
    const Frame fresh = lab13_render_at(*scene, b);
    Expected<Frame> w = rlab::lab::warp_readable(source, v.a, b, *ref);
    REQUIRE(w.ok());
    Expected<rlab::warp::WarpError> ew = rlab::warp::warp_error(*w, fresh), eu = rlab::warp::warp_error(unwarped, fresh);
    REQUIRE(ew.ok());
    REQUIRE(eu.ok());
    return Errors{ew->rmse, eu->rmse};
  };
  const Errors turned = errors(v.b), parallax = errors(moved);
  MESSAGE("LAB13 turned 4 deg: warp RMSE " << turned.warped << ", unwarped " << turned.unwarped
                                           << "; turned and moved 0.4 sideways: warp " << parallax.warped
                                           << ", unwarped " << parallax.unwarped);
  CHECK(turned.warped <= turned.unwarped / 5.0);
  CHECK(parallax.warped > parallax.unwarped / 5.0);
  CHECK(parallax.warped > 3.0 * turned.warped);
}
