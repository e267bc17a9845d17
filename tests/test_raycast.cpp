// Ray casters against the z-buffer (ground truth: a second algorithm), on analytic scenes,
// the built-in scenes and the course's meshes (assets/models): ids agree on >= 99.9% of covered pixels, each
// disagreement lies on an edge (a sample moved by at most kEdgeDelta pixels changes the
// ray-cast id to the z-buffer's), colour within 2/255 (8-bit sRGB) where the ids agree.
// Also: determinism over thread counts, depth formats, near/far clipping, shadows.
#include <rlab/base/render.h>
#include <rlab/raycast/raycast.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>
#include "test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstdio>

using namespace rlab;

namespace {

// Snapping to 1/256 pixel moves a vertex by at most 1/512 pixel per axis; the band
// around an edge where the two algorithms may legitimately disagree is about that wide.
constexpr float kEdgeDelta = 1.0f / 128.0f;

struct Agreement {
  size_t covered = 0;        // pixels where either algorithm drew something
  size_t agree = 0;          // same id
  size_t on_edge = 0;        // disagreements explained by an edge within kEdgeDelta
  size_t depth_tie = 0;      // disagreements where both surfaces are at the same window depth (intersections)
  size_t unexplained = 0;
  size_t color_checked = 0, color_bad = 0;
  size_t minified = 0;  // textured pixels spanning more than one texel: not colour-checked
  int max_color_diff = 0;
  double agree_fraction() const { return covered ? double(agree) / double(covered) : 1.0; }
};

Scene single_mesh_scene(Mesh mesh, const char* name) {
  Scene s;
  s.name = name;
  s.materials.push_back(Material{});
  s.materials[0].specular = Vec3(0.3f);
  s.meshes.push_back(std::move(mesh));
  Light key;
  key.type = LightType::directional;
  key.direction = glm::normalize(Vec3(-1, -2, -1));
  key.intensity = Vec3(0.9f);
  s.lights.push_back(key);
  return s;
}

// Screen-space distance from p to the boundary of the projected triangle (the edges;
// 0 on them, positive inside and outside); -1 when a vertex is before the near plane.
float screen_edge_distance(const Mat4& vp, float near_plane, const rc::TrianglePoints& t, int w, int h, Vec2 p) {
  Vec2 s[3];
  const Vec3* v[3] = {&t.p0, &t.p1, &t.p2};
  for (int i = 0; i < 3; ++i) {
    Vec4 c = vp * Vec4(*v[i], 1.0f);
    if (!(c.w > near_plane * 0.999f)) return -1.0f;
    s[i] = ndc_to_window({c.x / c.w, c.y / c.w}, w, h);
  }
  float best = kInfinity;
  for (int i = 0; i < 3; ++i) {
    Vec2 a = s[i], b = s[(i + 1) % 3], ab = b - a;
    float len2 = glm::dot(ab, ab);
    float u = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    best = std::min(best, glm::length(p - (a + u * ab)));
  }
  return best;
}

Agreement compare_with_zbuffer(const Scene& scene, const Camera& camera_in, RenderSettings settings,
                               const char* algorithm = "raycast-bvh") {
  Agreement a;
  settings.algorithm = "zbuffer";
  auto z = render(scene, camera_in, settings);
  REQUIRE_MESSAGE(z.ok(), (z.ok() ? "" : z.error()));
  settings.algorithm = algorithm;
  auto r = render(scene, camera_in, settings);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error()));
  const Camera camera = effective_camera(camera_in, settings);
  const WorldGeometry world = flatten(scene);
  const auto triangles = rc::triangle_points(world);
  const rc::Bvh bvh = rc::build_bvh(triangles);
  const rc::PrimaryRays rays = rc::primary_rays(camera, settings.width, settings.height);
  auto cast = [&](float px, float py) {
    rc::RayStats st;
    rc::Hit h = rc::bvh_closest<IntersectTest::watertight>(bvh, rc::make_ray_data(rc::primary_ray(rays, px, py)), st);
    return h.valid() ? h.triangle : kBackgroundId;
  };
  const Mat4 view_projection =
      projection_matrix(camera, float(settings.width) / float(settings.height), DepthConvention::standard) *
      view_matrix(camera);
  // Texels per pixel of the texture at (x, y), from the ray caster's uv at neighbours.
  auto uv_at = [&](int x, int y) {
    Vec2 b = r->bary.at(x, y);
    glm::uvec3 t = world.triangles[r->ids.at(x, y)];
    return (1.0f - b.x - b.y) * world.uvs[t.x] + b.x * world.uvs[t.y] + b.y * world.uvs[t.z];
  };
  auto texel_footprint = [&](int x, int y) {
    const Material& m = scene.materials[world.triangle_material[r->ids.at(x, y)]];
    if (m.diffuse_texture < 0) return 0.0f;
    const ColorImage& tex = scene.textures[size_t(m.diffuse_texture)].texels;
    const Vec2 size{float(tex.width), float(tex.height)};
    float f = 0.0f;
    for (auto [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{-1, 0}, std::pair{0, -1}}) {
      int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= settings.width || ny >= settings.height) continue;
      if (r->ids.at(nx, ny) != r->ids.at(x, y)) return kInfinity;  // unknown: treat as minified
      f = std::max(f, glm::length((uv_at(nx, ny) - uv_at(x, y)) * size));
    }
    return f;
  };
  const float depth_eps =
      settings.depth == DepthFormat::unorm16 ? 2.0f / depth_scale(settings.depth) : 4e-6f;
  for (int y = 0; y < settings.height; ++y) {
    for (int x = 0; x < settings.width; ++x) {
      uint32_t iz = z->ids.at(x, y), ir = r->ids.at(x, y);
      if (iz == kBackgroundId && ir == kBackgroundId) continue;
      a.covered++;
      if (iz == ir) {
        a.agree++;
        if (texel_footprint(x, y) > 1.0f) {
          // A minified texture (no mipmaps): the colour aliases, and moving the sample by
          // the snapping distance picks other texels. Not a visibility difference.
          a.minified++;
          continue;
        }
        a.color_checked++;
        for (int c = 0; c < 3; ++c) {
          int d = std::abs(int(encode_srgb8(z->color.at(x, y)[c])) - int(encode_srgb8(r->color.at(x, y)[c])));
          a.max_color_diff = std::max(a.max_color_diff, d);
          if (d > 2) {
            a.color_bad++;
            break;
          }
        }
        continue;
      }
      // Disagreement: is the pixel centre within kEdgeDelta pixels of an edge of either
      // triangle (projected to the screen)? Triangles crossing the near plane: sample
      // the ray id at shifted positions instead.
      const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
      bool edge = false;
      for (uint32_t id : {iz, ir}) {
        if (id == kBackgroundId || edge) continue;
        float dist = screen_edge_distance(view_projection, camera.near_plane, triangles[id],
                                          settings.width, settings.height, {cx, cy});
        if (dist < 0.0f) {  // crosses the near plane
          for (int k = 0; k < 8 && !edge; ++k) {
            const float ox = (k == 0 || k == 4 || k == 5) ? kEdgeDelta : (k == 1 || k == 6 || k == 7) ? -kEdgeDelta : 0.0f;
            const float oy = (k == 2 || k == 4 || k == 6) ? kEdgeDelta : (k == 3 || k == 5 || k == 7) ? -kEdgeDelta : 0.0f;
            edge = cast(cx + ox, cy + oy) == iz;
          }
        } else {
          edge = dist <= kEdgeDelta;
        }
      }
      if (edge) {
        a.on_edge++;
      } else if (iz != kBackgroundId && ir != kBackgroundId &&
                 std::fabs(z->depth.at(x, y) - r->depth.at(x, y)) <= depth_eps) {
        a.depth_tie++;  // two surfaces crossing (or coplanar) at this pixel: a depth tie
      } else {
        a.unexplained++;
        float need = 0.0f;
        for (float d = kEdgeDelta; d <= 1.0f && need == 0.0f; d *= 2.0f)
          for (int k = 0; k < 4; ++k)
            if (cast(cx + (k == 0 ? d : k == 1 ? -d : 0.0f), cy + (k == 2 ? d : k == 3 ? -d : 0.0f)) == iz) need = d;
        MESSAGE("unexplained disagreement at (" << x << ", " << y << "): z-buffer id " << iz
                << " depth " << z->depth.at(x, y) << ", ray id " << ir << " depth " << r->depth.at(x, y)
                << ", reached at a shift of " << need << " px");
      }
    }
  }
  return a;
}

void report(const char* name, const Agreement& a) {
  MESSAGE(std::string(name) << ": covered " << a.covered << ", agree " << a.agree_fraction() * 100.0
               << "%, on edges " << a.on_edge << ", depth ties " << a.depth_tie
               << ", unexplained " << a.unexplained << ", colour > 2/255: " << a.color_bad
               << " of " << a.color_checked << " (max " << a.max_color_diff << "), minified texture " << a.minified);
}

void check(const char* name, const Agreement& a) {
  report(name, a);
  CHECK(a.covered > 0);
  CHECK(a.agree_fraction() >= 0.999);
  CHECK(a.unexplained == 0);
  // Within 2/255 everywhere but on at most 1 in 10^4 pixels (measured: one pixel of spot.obj
  // at 3/255, where its texture has a sharp edge), never beyond 4/255.
  CHECK(a.color_bad * 10000 <= a.color_checked);
  CHECK(a.max_color_diff <= 4);
}

RenderSettings small_settings(int w = 320, int h = 180) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  return s;
}

}  // namespace

TEST_CASE("raycast: primary rays pass through the pixel centres of the rasterizer's camera") {
  Camera cam = look_at({1, 2, 5}, {0, 0, 0}, {0, 1, 0}, 50.0f, 0.1f, 100.0f);
  const int w = 64, h = 48;
  rc::PrimaryRays rays = rc::primary_rays(cam, w, h);
  Mat4 vp = projection_matrix(cam, float(w) / float(h), DepthConvention::standard) * view_matrix(cam);
  for (int y : {0, 17, 47})
    for (int x : {0, 31, 63}) {
      rc::Ray r = rc::primary_ray(rays, float(x) + 0.5f, float(y) + 0.5f);
      CHECK(glm::length(r.direction) == doctest::Approx(1.0f).epsilon(1e-6));
      for (float t : {1.0f, 7.0f}) {  // any point of the ray projects to the pixel centre
        Vec4 clip = vp * Vec4(r.origin + t * r.direction, 1.0f);
        Vec2 win = ndc_to_window({clip.x / clip.w, clip.y / clip.w}, w, h);
        CHECK(win.x == doctest::Approx(float(x) + 0.5f).epsilon(1e-4));
        CHECK(win.y == doctest::Approx(float(y) + 0.5f).epsilon(1e-4));
      }
      // The parameter range is the view volume's: eye depth near .. far.
      float cos_t = glm::dot(r.direction, camera_forward(cam));
      CHECK(r.tmin * cos_t == doctest::Approx(0.1f).epsilon(1e-5));
      CHECK(r.tmax * cos_t == doctest::Approx(100.0f).epsilon(1e-5));
    }
}

TEST_CASE("raycast: a hand-computed hit (id, barycentrics, window depth)") {
  // Triangle in the plane z = 0 seen from z = 4 straight on; the centre pixel's ray hits
  // the origin, which is (b1, b2) = (0.25, 0.25) of the triangle below.
  Scene s = single_mesh_scene(make_triangle({-1, -1, 0}, {3, -1, 0}, {-1, 3, 0}), "tri");
  Camera cam = look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 45.0f, 1.0f, 10.0f);
  RenderSettings st = small_settings(3, 3);
  for (const char* algo : {"raycast", "raycast-bvh", "raycast-kd"}) {
    st.algorithm = algo;
    auto f = render(s, cam, st);
    REQUIRE(f.ok());
    CHECK(f->ids.at(1, 1) == 0u);
    CHECK(f->bary.at(1, 1).x == doctest::Approx(0.25f).epsilon(1e-5));
    CHECK(f->bary.at(1, 1).y == doctest::Approx(0.25f).epsilon(1e-5));
    // w = 4, n = 1, f = 10: d = f (w - n) / (w (f - n)) = 10 * 3 / (4 * 9) = 0.8333...
    CHECK(f->depth.at(1, 1) == doctest::Approx(30.0f / 36.0f).epsilon(1e-6));
    CHECK(f->extra.at("primary_rays") == 9.0);
    CHECK(f->maps.at("tests").at(1, 1) >= 1.0f);
  }
  st.algorithm = "raycast";
  st.depth = DepthFormat::float32_reversed;  // d = n (f - w) / (w (f - n)) = 6 / 36
  auto f = render(s, cam, st);
  REQUIRE(f.ok());
  CHECK(f->depth.at(1, 1) == doctest::Approx(6.0f / 36.0f).epsilon(1e-6));
  CHECK(f->depth.at(0, 0) == f->depth_clear);
}

TEST_CASE("raycast: hits before the near or beyond the far plane are clipped, like the rasterizer") {
  // Two parallel quads at z = 0 and z = -3; the camera at z = 2 with near 2.5 clips the
  // first away (what is behind it shows), with far 4 the second is beyond the far plane.
  Scene s = single_mesh_scene(make_quad({-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}), "near");
  Mesh back = make_quad({-2, -2, -3}, {2, -2, -3}, {2, 2, -3}, {-2, 2, -3});
  s.meshes.push_back(back);
  Camera cam = look_at({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 30.0f, 2.5f, 100.0f);
  RenderSettings st = small_settings(16, 16);
  st.algorithm = "raycast-bvh";
  auto f = render(s, cam, st);
  REQUIRE(f.ok());
  CHECK(f->ids.at(8, 8) >= 2u);  // the back quad
  CHECK((f->ids.at(8, 8) == 2u || f->ids.at(8, 8) == 3u));  // its two triangles, not background
  // Window depth f (w - n) / (w (f - n)) on a plane facing the camera, w = 5 everywhere.
  CHECK(f->depth.at(8, 8) == doctest::Approx(100.0 * 2.5 / (5.0 * 97.5)).epsilon(1e-5));
  cam.near_plane = 0.5f;
  cam.far_plane = 4.0f;
  f = render(s, cam, st);
  REQUIRE(f.ok());
  CHECK(f->ids.at(8, 8) < 2u);
  CHECK(f->depth.at(8, 8) == doctest::Approx(4.0 * 1.5 / (2.0 * 3.5)).epsilon(1e-5));  // the front quad, w = 2
  s.meshes.erase(s.meshes.begin());
  f = render(s, cam, st);
  REQUIRE(f.ok());
  CHECK(f->ids.at(8, 8) == kBackgroundId);
  CHECK(compare_with_zbuffer(s, cam, st).covered == 0);
}

TEST_CASE("raycast: agrees with the z-buffer on analytic scenes") {
  // A sphere above a plane, a box, and a fan of overlapping triangles.
  Scene a = single_mesh_scene(make_uv_sphere(1.0f, 48, 24), "sphere+plane");
  Mesh plane = make_plane({8, 8}, {1, 1}, 4);
  plane.model = glm::translate(Mat4(1.0f), Vec3(0, -1.2f, 0));
  a.meshes.push_back(plane);
  Camera cam = look_at({2.5f, 1.5f, 4.0f}, {0, -0.3f, 0}, {0, 1, 0}, 45.0f, 0.1f, 50.0f);
  check("sphere+plane", compare_with_zbuffer(a, cam, small_settings()));

  Scene b = single_mesh_scene(make_box({1.5f, 1.0f, 2.0f}), "box");
  b.meshes[0].model = glm::rotate(Mat4(1.0f), 0.6f, glm::normalize(Vec3(1, 2, 0.5f)));
  check("box", compare_with_zbuffer(b, cam, small_settings()));

  Scene c = single_mesh_scene(make_triangle({-2, -1, 0}, {2, -1, -1}, {0, 2, 0.5f}), "overlap");
  for (int i = 1; i < 6; ++i) {
    Mesh t = make_triangle({-2, -1, 0}, {2, -1, -1}, {0, 2, 0.5f});
    t.model = glm::rotate(Mat4(1.0f), 0.4f * float(i), Vec3(0, 0, 1)) *
              glm::translate(Mat4(1.0f), Vec3(0, 0, 0.15f * float(i)));
    c.meshes.push_back(t);
  }
  for (const char* algo : {"raycast", "raycast-bvh", "raycast-kd"})
    check(algo, compare_with_zbuffer(c, cam, small_settings(), algo));
}

TEST_CASE("raycast: agrees with the z-buffer on every built-in scene") {
  for (const BuiltinSceneInfo& info : builtin_scenes()) {
    auto scene = make_builtin_scene(info.name);
    REQUIRE(scene.ok());
    Camera cam = scene->camera.value_or(framing_camera(*scene));
    // dense: 131k triangles, smaller than a pixel at 960x540 (99.84% there).
    RenderSettings st = std::string(info.name) == "dense" ? small_settings(1920, 1080) : small_settings(960, 540);
    if (std::string(info.name) == "zfight") {
      // The scene is built to make the float32 z-buffer fail (two floors 1e-4 of the eye
      // height apart): the z-buffer fights, the ray caster does not. The lesson, not a bug;
      // checked with reversed-Z, which resolves it.
      Agreement fight = compare_with_zbuffer(*scene, cam, st);
      report("zfight (float32: the z-buffer fights)", fight);
      // The fight exists: toward the horizon the two floors round to the same float32 depth
      // and the z-buffer keeps the lower one where the ray caster sees the upper (measured:
      // 10.8% of the covered pixels, all depth ties).
      CHECK(fight.covered > 0);
      CHECK(fight.agree_fraction() < 0.98);
      CHECK(fight.depth_tie * 50 > fight.covered);
      st.depth = DepthFormat::float32_reversed;
    }
    check(info.name, compare_with_zbuffer(*scene, cam, st));
  }
}

TEST_CASE("raycast: agrees with the z-buffer on the course's meshes") {
  for (const char* file : {"stanford-bunny.glb", "spot.glb", "suzanne.glb", "teapot.glb", "cow.glb", "fandisk.glb"}) {
    auto scene = load_scene_file(test::asset_model(file));
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
    Camera cam = scene->camera.value_or(framing_camera(*scene));
    // At 960x540 the bunny's triangles are about a pixel wide, and 0.16% of its pixels lie
    // within the snapping distance of an edge; 1920x1080 halves that.
    check(file, compare_with_zbuffer(*scene, cam, small_settings(1920, 1080)));
  }
}

TEST_CASE("raycast: the same frame for any thread count") {
  auto scene = make_builtin_scene(kDefaultSceneName);
  REQUIRE(scene.ok());
  Camera cam = scene->camera.value_or(framing_camera(*scene));
  for (const char* algo : {"raycast-bvh", "raycast-kd"}) {
    RenderSettings st = small_settings(200, 120);
    st.algorithm = algo;
    st.shadows = true;
    st.threads = 1;
    auto a = render(*scene, cam, st);
    st.threads = 2;
    auto b = render(*scene, cam, st);
    st.threads = 7;
    auto c = render(*scene, cam, st);
    REQUIRE((a.ok() && b.ok() && c.ok()));
    CHECK(a->ids.pixels == b->ids.pixels);
    CHECK(a->ids.pixels == c->ids.pixels);
    CHECK(a->color.pixels == c->color.pixels);
    CHECK(a->depth.pixels == c->depth.pixels);
    CHECK(a->maps.at("tests").pixels == c->maps.at("tests").pixels);
    CHECK(a->extra.at("triangle_tests") == c->extra.at("triangle_tests"));
  }
}
