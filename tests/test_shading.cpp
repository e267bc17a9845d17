// The lecture's shading formulas against hand-computed values.
#include "raster_support.h"
#include "test_support.h"

#include <rlab/scene/builtin_scenes.h>
#include <rlab/shading/shade_cache.h>  // ShadeContext::TriangleCache, to call shade_span
#include <rlab/shading/shade_pass.h>
#include <rlab/shading/shading.h>

using namespace rlab;

TEST_CASE("lab03.1 Lambert: d I max(0, n.l), clamped below the horizon") {
  CHECK(lambert_factor({0, 0, 1}, {0, 0, 1}) == doctest::Approx(1.0f));
  CHECK(lambert_factor({0, 0, 1}, {0, 0.6f, 0.8f}) == doctest::Approx(0.8f));
  CHECK(lambert_factor({0, 0, 1}, {0, 0.6f, -0.8f}) == 0.0f);  // n.l < 0 clamps to 0
}

TEST_CASE("lab03.2-3 Blinn-Phong: halfway vector and max(0, n.b)^x") {
  Vec3 b = halfway_vector({0, 0.6f, 0.8f}, {0, 0, 1});
  // l + v = (0, 0.6, 1.8), |l + v| = sqrt(3.6) = 1.897367
  CHECK(b.y == doctest::Approx(0.6 / 1.8973666));
  CHECK(b.z == doctest::Approx(1.8 / 1.8973666));
  CHECK(blinn_phong_factor({0, 0, 1}, b, 10.0f) == doctest::Approx(std::pow(1.8 / 1.8973666, 10.0)));
  CHECK(blinn_phong_factor({0, 0, 1}, b, 1000.0f) < 1e-20f);  // very shiny: a tiny highlight
  CHECK(halfway_vector({0, 0, 1}, {0, 0, -1}) == Vec3(0.0f));  // l = -v: no halfway vector
}

TEST_CASE("lab03.4 the full sum over lights with ambient") {
  Light lights[2] = {{LightType::directional, {}, {0, 0, -1}, {1.0f, 0.5f, 0.25f}},
                     {LightType::point, {0, 3, 4}, {}, {0.2f, 0.2f, 0.2f}}};
  ShadingSetup setup{ShadingModel::blinn_phong, true, Vec3(0.1f, 0.2f, 0.3f), lights, 2};
  Vec3 p{0, 0, 0}, n{0, 0, 1}, v{0, 0, 1}, d{0.5f, 0.5f, 0.5f}, s{0.25f, 0.25f, 0.25f};
  float x = 8;
  // Light 0: l = (0,0,1), n.l = 1, b = (0,0,1), n.b = 1.
  // Light 1: l = (0, 0.6, 0.8), n.l = 0.8, n.b = 1.8 / sqrt(3.6).
  double nb = 1.8 / std::sqrt(3.6);
  Vec3 expected = Vec3(0.1f, 0.2f, 0.3f) + d * lights[0].intensity * 1.0f + s * lights[0].intensity * 1.0f +
                  d * lights[1].intensity * 0.8f + s * lights[1].intensity * float(std::pow(nb, 8.0));
  Vec3 got = shade(setup, p, n, v, d, s, x);
  CHECK(got.x == doctest::Approx(expected.x));
  CHECK(got.y == doctest::Approx(expected.y));
  CHECK(got.z == doctest::Approx(expected.z));
  setup.model = ShadingModel::lambert;
  CHECK(shade(setup, p, n, v, d, s, x).x == doctest::Approx(0.1f + 0.5f * 1.0f + 0.5f * 0.2f * 0.8f));
  setup.use_ambient = false;
  CHECK(shade(setup, p, n, v, d, s, x).x == doctest::Approx(0.5f * 1.0f + 0.5f * 0.2f * 0.8f));
  setup.model = ShadingModel::flat_color;
  CHECK(shade(setup, p, n, v, d, s, x) == d);
  // A light below the surface adds no diffuse (the lecture's specular term is not gated).
  Light below{LightType::directional, {}, {0, 0, 1}, Vec3(1.0f)};
  ShadingSetup under{ShadingModel::lambert, false, Vec3(0.0f), &below, 1};
  CHECK(shade(under, p, n, v, d, s, x) == Vec3(0.0f));
}

TEST_CASE("shade pass: a triangle facing a directional light has the analytic colour") {
  Scene scene = test::triangle_scene({{-10, -10, 0}, {10, -10, 0}, {0, 10, 0}});
  scene.lights = {{LightType::directional, {}, glm::normalize(Vec3(0, -0.6f, -0.8f)), Vec3(1.0f, 0.8f, 0.6f)}};
  scene.materials[0].diffuse = {0.5f, 0.4f, 0.3f};
  scene.ambient = Vec3(0.05f);
  Camera camera = look_at({0, 0, 5}, {0, 0, 0});
  RenderSettings s;
  s.width = 16;
  s.height = 16;
  s.shading = ShadingModel::lambert;
  for (NormalMode mode : {NormalMode::flat, NormalMode::vertex, NormalMode::pixel}) {
    s.normals = mode;
    auto frame = render(scene, camera, s);
    REQUIRE(frame);
    Vec3 c = frame->color.at(8, 8);
    CAPTURE(to_string(mode));
    CHECK(c.x == doctest::Approx(0.05f + 0.5f * 1.0f * 0.8f));
    CHECK(c.y == doctest::Approx(0.05f + 0.4f * 0.8f * 0.8f));
    CHECK(c.z == doctest::Approx(0.05f + 0.3f * 0.6f * 0.8f));
  }
  // Seen from behind, the normal flips toward the viewer (two-sided lighting): the light
  // is then on the far side and only ambient remains.
  auto back = render(scene, look_at({0, 0, -5}, {0, 0, 0}), s);
  REQUIRE(back);
  CHECK(back->color.at(8, 8).x == doctest::Approx(0.05f));
}

TEST_CASE("shade pass: the SIMD span path equals the per-pixel path bit for bit") {
  // shade_frame shades runs of pixels that see one triangle in vectorised batches
  // (shade_span.cpp); ShadeContext::shade is the per-pixel reference it must equal exactly.
  struct Case {
    const char* scene;
    NormalMode normals;
    TextureFilter filter;
    ShadingModel model;
  };
  const Case cases[] = {{"showcase", NormalMode::pixel, TextureFilter::trilinear, ShadingModel::blinn_phong},
                        {"showcase", NormalMode::flat, TextureFilter::bilinear, ShadingModel::blinn_phong},
                        {"checker", NormalMode::pixel, TextureFilter::nearest, ShadingModel::lambert},
                        {"shading", NormalMode::pixel, TextureFilter::trilinear, ShadingModel::blinn_phong},
                        {"dense", NormalMode::pixel, TextureFilter::trilinear, ShadingModel::blinn_phong},
                        {"cycle", NormalMode::flat, TextureFilter::trilinear, ShadingModel::flat_color}};
  for (const Case& c : cases) {
    auto scene = make_builtin_scene(c.scene);
    REQUIRE(scene);
    RenderSettings s;
    s.width = 160;
    s.height = 90;
    s.normals = c.normals;
    s.texture_filter = c.filter;
    s.shading = c.model;
    auto frame = render(*scene, *scene->camera, s);
    REQUIRE(frame);
    const WorldGeometry world = flatten(*scene);
    const Camera camera = effective_camera(*scene->camera, s);
    const ShadeContext context(*scene, world, camera, s);
    int covered = 0, different = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const uint32_t id = frame->ids.at(x, y);
        if (id == kBackgroundId) continue;
        ++covered;
        different += context.shade(id, frame->bary.at(x, y)) != frame->color.at(x, y);
      }
    CAPTURE(c.scene);
    CHECK(covered > 1000);
    CHECK(different == 0);
    // The span path itself, run by run as shade_rows calls it: it must apply (return true)
    // on every run here (it declines only Gouraud shading and normal- or bump-mapped
    // materials, none of these) and equal shade(cache, bary) bit for bit, so the equality
    // above is not that of the per-pixel path with itself.
    ShadeContext::TriangleCache cache;
    size_t span_pixels = 0, declined_pixels = 0, span_different = 0;
    std::vector<Vec3> out(size_t(s.width));
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width;) {
        const uint32_t id = frame->ids.at(x, y);
        int end = x + 1;
        while (end < s.width && frame->ids.at(end, y) == id) ++end;
        if (id != kBackgroundId) {
          context.prepare(cache, id);
          if (context.shade_span(cache, &frame->bary.at(x, y), end - x, out.data())) {
            span_pixels += size_t(end - x);
            for (int i = x; i < end; ++i) {
              const Vec3 ref = context.shade(cache, frame->bary.at(i, y));
              span_different += out[size_t(i - x)] != ref || ref != frame->color.at(i, y);
            }
          } else {
            declined_pixels += size_t(end - x);
          }
        }
        x = end;
      }
    MESSAGE(std::string(c.scene) << ": span path on " << span_pixels << " px, declined on " << declined_pixels << " px");
    CHECK(declined_pixels == 0);
    CHECK(span_pixels == size_t(covered));
    CHECK(span_different == 0);
  }
}
