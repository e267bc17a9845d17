// Texture mapping against ground truth: hand-computed filters and mip chains; the checker
// scene's texel lookups against the analytic checkerboard; perspective-correct uv against
// ray-cast uv; the affine error against its closed form (sqrt(r) - 1) / (sqrt(r) + 1); mip
// level selection against the analytic footprint; normal and bump maps against analytic
// normals; a missing or corrupt texture file falls back to the flat colour with a warning.
#include "raster_support.h"
#include "test_support.h"

#include <rlab/base/render.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>
#include <rlab/shading/shade_pass.h>
#include <rlab/texture/texture.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>

using namespace rlab;

namespace {


Frame render_ok(const Scene& scene, const Camera& camera, const RenderSettings& s) {
  auto f = render(scene, camera, s);
  REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
  return std::move(*f);
}

Vec2 uv_of(const WorldGeometry& world, uint32_t id, Vec2 b) {
  const glm::uvec3 t = world.triangles[id];
  return (1.0f - b.x - b.y) * world.uvs[t.x] + b.x * world.uvs[t.y] + b.y * world.uvs[t.z];
}

// The ray through the centre of pixel (x, y), in double (raycast.h's contract).
struct PixelRay {
  glm::dvec3 origin, dir;
};
PixelRay pixel_ray(const Camera& c, int w, int h, double x, double y) {
  const double t = std::tan(0.5 * glm::radians(double(c.fov_y_degrees)));
  const double aspect = double(w) / double(h);
  const double nx = 2.0 * (x + 0.5) / w - 1.0, ny = 1.0 - 2.0 * (y + 0.5) / h;
  glm::dvec3 d = glm::dvec3(camera_forward(c)) + nx * t * aspect * glm::dvec3(camera_right(c)) +
                 ny * t * glm::dvec3(camera_up(c));
  return {glm::dvec3(c.position), d};
}

// A 1 x 1 quad texture-free scene: plane y = 0 of make_plane with `texture` on it.
Scene textured_plane(Texture texture, Vec2 size, Vec2 repeat, const Mat4& model = Mat4(1.0f)) {
  Scene s;
  s.name = "plane";
  s.textures.push_back(std::move(texture));
  Material m;
  m.diffuse = Vec3(1.0f);
  m.diffuse_texture = 0;
  s.materials.push_back(m);
  Mesh mesh = make_plane(size, repeat);
  mesh.model = model;
  s.meshes.push_back(mesh);
  s.lights.push_back({LightType::directional, {}, {0, -1, 0}, Vec3(1.0f)});
  return s;
}

}  // namespace

TEST_CASE("lab05.1-2 nearest and bilinear: hand-computed texels, repeat and clamp") {
  ColorImage t(2, 2);
  t.at(0, 0) = Vec3(0.0f);
  t.at(1, 0) = Vec3(1.0f);
  t.at(0, 1) = Vec3(2.0f);
  t.at(1, 1) = Vec3(3.0f);
  CHECK(sample_nearest(t, {0.1f, 0.1f}).x == 0.0f);
  CHECK(sample_nearest(t, {0.6f, 0.9f}).x == 3.0f);
  CHECK(sample_nearest(t, {1.6f, -0.1f}).x == 3.0f);  // repeat: (0.6, 0.9)
  CHECK(sample_nearest(t, {1.6f, -0.1f}, Wrap::clamp).x == 1.0f);
  // Texel centres at 0.25 and 0.75: the midpoint is the mean of all four.
  CHECK(sample_bilinear(t, {0.5f, 0.5f}).x == doctest::Approx(1.5f));
  CHECK(sample_bilinear(t, {0.25f, 0.25f}).x == doctest::Approx(0.0f));
  CHECK(sample_bilinear(t, {0.5f, 0.25f}).x == doctest::Approx(0.5f));
  // At uv 0 the left neighbour wraps around (repeat) or is the edge texel (clamp).
  CHECK(sample_bilinear(t, {0.0f, 0.25f}).x == doctest::Approx(0.5f));
  CHECK(sample_bilinear(t, {0.0f, 0.25f}, Wrap::clamp).x == doctest::Approx(0.0f));
}

TEST_CASE("mip chain: box filter of linear texels, floor halving, down to 1 x 1") {
  ColorImage t(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) t.at(x, y) = Vec3(float(x + 4 * y));
  auto chain = build_mip_chain(t);
  REQUIRE(chain.size() == 2);
  CHECK(chain[0].width == 2);
  CHECK(chain[0].at(0, 0).x == doctest::Approx((0 + 1 + 4 + 5) / 4.0f));
  CHECK(chain[0].at(1, 1).x == doctest::Approx((10 + 11 + 14 + 15) / 4.0f));
  CHECK(chain[1].width == 1);
  CHECK(chain[1].at(0, 0).x == doctest::Approx(7.5f));  // the mean of 0..15
  auto npot = build_mip_chain(ColorImage(5, 3));
  REQUIRE(npot.size() == 2);
  CHECK((npot[0].width == 2 && npot[0].height == 1));
  CHECK((npot[1].width == 1 && npot[1].height == 1));
  CHECK(build_mip_chain(ColorImage(1, 1)).empty());
  // The checkerboard's chain ends in its mean colour.
  Texture c = make_checkerboard(256, 8, Vec3(0.8f), Vec3(0.05f));
  REQUIRE(c.mips.size() == 8);
  CHECK(c.mips.back().at(0, 0).x == doctest::Approx(0.425f));
}

TEST_CASE("lab05.3-4 mip level: lambda = log2 of the footprint in texels; trilinear blends levels") {
  CHECK(mip_lambda({1.0f / 256, 0}, {0, 1.0f / 256}, 256, 256) == doctest::Approx(0.0f));
  CHECK(mip_lambda({4.0f / 256, 0}, {0, 1.0f / 256}, 256, 256) == doctest::Approx(2.0f));
  CHECK(mip_lambda({3.0f / 256, 4.0f / 256}, {0, 0}, 256, 256) == doctest::Approx(std::log2(5.0f)));
  Texture c = make_checkerboard(16, 2, Vec3(1.0f), Vec3(0.0f));
  TextureView v{&c.texels, &c.mips, Wrap::repeat};
  const Vec2 uv{0.3f, 0.3f};
  const Vec3 l1 = sample_bilinear(c.mips[0], uv), l2 = sample_bilinear(c.mips[1], uv);
  CHECK(sample_trilinear(v, uv, 1.25f).x == doctest::Approx(0.75f * l1.x + 0.25f * l2.x));
  CHECK(sample_trilinear(v, uv, -3.0f).x == sample_bilinear(c.texels, uv).x);  // magnified
  CHECK(sample_trilinear(v, uv, 100.0f).x == doctest::Approx(0.5f));  // 1 x 1: the mean
  CHECK(mip_level_used(v, 100.0f, TextureFilter::trilinear) == 4.0f);
  CHECK(mip_level_used(v, 2.0f, TextureFilter::bilinear) == 0.0f);
}

TEST_CASE("the batch sampler equals sample_texture bit for bit (both wraps, odd sizes, any lambda)") {
  // sample_texture_batch is the span shader's twin of sample_texture: the same operations
  // with the level table hoisted and a branch-free wrap for power-of-two sizes.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uv(-3.0f, 4.0f), rho(0.0f, 700.0f);
  for (const int w : {256, 37, 64, 1}) {  // both sides, neither, one side a power of two; 1 x 1
    const int h = w == 256 ? 64 : w == 1 ? 1 : 23;
    ColorImage img(w, h);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) img.at(i, j) = Vec3(float(i) / float(w), float(j) / float(h), float((i * 7 + j * 3) % 11) / 11.0f);
    const std::vector<ColorImage> mips = build_mip_chain(img);
    for (const Wrap wrap : {Wrap::repeat, Wrap::clamp})
      for (const TextureFilter filter : {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::trilinear}) {
        const TextureView view{&img, &mips, wrap};
        constexpr int n = 500;
        std::vector<float> u(n), v(n), r(n);
        for (int i = 0; i < n; ++i) u[size_t(i)] = uv(rng), v[size_t(i)] = uv(rng), r[size_t(i)] = rho(rng);
        r[0] = 0.0f;  // zero footprint: log2 = -inf, magnified
        r[1] = std::numeric_limits<float>::infinity();  // beyond the horizon: the last level
        r[2] = 1.0f;  // lambda = 0 exactly
        r[3] = 0.5f * float(w);  // lambda = log2(w) - 1: inside the chain (integer for 256)
        r[4] = -1.0f;  // log2 of a negative: NaN, treated as magnified
        r[5] = std::numeric_limits<float>::quiet_NaN();
        std::vector<Vec3> out(n);
        sample_texture_batch(view, u.data(), v.data(), r.data(), n, filter, out.data());
        int different = 0;
        for (int i = 0; i < n; ++i)
          different += out[size_t(i)] != sample_texture(view, {u[size_t(i)], v[size_t(i)]}, std::log2(r[size_t(i)]), filter);
        CAPTURE(w);
        CAPTURE(int(wrap));
        CAPTURE(int(filter));
        CHECK(different == 0);
      }
  }
}

TEST_CASE("checker scene: every nearest-texel lookup is the analytic checkerboard's square") {
  auto scene = make_builtin_scene("checker");
  REQUIRE(scene.ok());
  const Camera cam = *scene->camera;
  RenderSettings s = test::flat_settings(480, 270);
  s.texture_filter = TextureFilter::nearest;
  const Texture& tex = scene->textures[0];
  const float a = tex.texels.at(0, 0).x, b = tex.texels.at(tex.texels.width / 8, 0).x;
  for (const char* algo : {"zbuffer", "raycast-bvh"}) {
    s.algorithm = algo;
    Frame f = render_ok(*scene, cam, s);
    size_t tested = 0, wrong = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        if (f.ids.at(x, y) == kBackgroundId) continue;
        // The floor point: the pixel's ray meets y = 0; squares are 1 m, corner (-400, -380).
        // The rasterizer snaps vertices to 1/256 pixel, which moves the seen point by up to
        // about 1/512 pixel (more near the horizon, where w is large): skip pixels whose
        // square changes within 1/64 pixel of the
        // centre, and points within 0.02 texel (1/1600 m) of a border.
        auto square_at = [&](double px, double py, double& margin) -> int64_t {
          PixelRay r = pixel_ray(cam, s.width, s.height, px, py);
          if (r.dir.y >= 0) return -1;
          glm::dvec3 p = r.origin + r.dir * (-r.origin.y / r.dir.y);
          double gx = p.x + 400.0, gz = p.z + 380.0;
          double fx = gx - std::floor(gx), fz = gz - std::floor(gz);
          margin = std::min({fx, 1 - fx, fz, 1 - fz}) * 32.0;
          return (int64_t(std::floor(gx)) + int64_t(std::floor(gz))) % 2;
        };
        double margin = 0, m2 = 0;
        const int64_t sq = square_at(x, y, margin);
        if (sq < 0 || margin < 0.02) continue;
        const double e = 1.0 / 64.0;
        if (square_at(x - e, y - e, m2) != sq || square_at(x + e, y - e, m2) != sq ||
            square_at(x - e, y + e, m2) != sq || square_at(x + e, y + e, m2) != sq)
          continue;
        const bool even = sq == 0;
        ++tested;
        if (f.color.at(x, y).x != (even ? a : b)) {
          if (++wrong <= 8)
            MESSAGE(std::string(algo) << " pixel " << x << "," << y << " margin " << margin);
        }
      }
    INFO(std::string(algo) << ": " << wrong << " of " << tested);
    MESSAGE(std::string(algo) << ": " << tested << " texel lookups checked, " << wrong << " wrong");
    CHECK(tested > 40000);
    CHECK(wrong == 0);
  }
}

TEST_CASE("perspective-correct uv (z-buffer) equals ray-cast uv within 1e-4 of the texture range") {
  // A 1 x 1 uv square on a wall receding at 60 degrees from 2 m to ~9 m: the uv range is [0, 1].
  Mat4 model = glm::translate(Mat4(1.0f), {0.0f, 0.0f, -5.0f}) *
               glm::rotate(Mat4(1.0f), glm::radians(60.0f), Vec3(0, 1, 0)) *
               glm::rotate(Mat4(1.0f), glm::radians(90.0f), Vec3(1, 0, 0));
  Scene scene = textured_plane(make_uv_test_pattern(256), {8.0f, 4.0f}, {1.0f, 1.0f}, model);
  const Camera cam = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0f, 0.1f, 100.0f);
  RenderSettings s = test::flat_settings(320, 240);
  const WorldGeometry world = flatten(scene);
  s.algorithm = "zbuffer";
  Frame z = render_ok(scene, cam, s);
  s.algorithm = "raycast-bvh";
  Frame rc = render_ok(scene, cam, s);
  double worst = 0, worst_exact = 0;
  size_t same = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      uint32_t id = z.ids.at(x, y);
      if (id == kBackgroundId || id != rc.ids.at(x, y)) continue;
      ++same;
      Vec2 uz = uv_of(world, id, z.bary.at(x, y)), ur = uv_of(world, id, rc.bary.at(x, y));
      worst = std::max(worst, double(glm::length(uz - ur)));
      // Both against the exact ray-plane uv in double.
      PixelRay r = pixel_ray(cam, s.width, s.height, x, y);
      const glm::uvec3 t = world.triangles[id];
      glm::dvec3 p0 = world.positions[t.x], e1 = glm::dvec3(world.positions[t.y]) - p0,
                 e2 = glm::dvec3(world.positions[t.z]) - p0, n = glm::cross(e1, e2);
      glm::dvec3 q = r.origin + r.dir * (glm::dot(n, p0 - r.origin) / glm::dot(n, r.dir)) - p0;
      double b1 = glm::dot(glm::cross(q, e2), n) / glm::dot(n, n), b2 = glm::dot(glm::cross(e1, q), n) / glm::dot(n, n);
      glm::dvec2 exact = (1 - b1 - b2) * glm::dvec2(world.uvs[t.x]) + b1 * glm::dvec2(world.uvs[t.y]) +
                         b2 * glm::dvec2(world.uvs[t.z]);
      worst_exact = std::max({worst_exact, glm::length(glm::dvec2(uz) - exact), glm::length(glm::dvec2(ur) - exact)});
    }
  MESSAGE("perspective uv vs ray-cast uv: max |duv| " << worst << ", vs exact " << worst_exact << " over " << same
                                                       << " pixels");
  CHECK(same > 20000);
  CHECK(worst < 1e-4);
  CHECK(worst_exact < 1e-4);
}

TEST_CASE("affine interpolation: worst uv error = (sqrt(r) - 1) / (sqrt(r) + 1) for depth ratio r") {
  // A floor quad y = -1 from depth z0 = 2 to z1 = r z0, u = 0 at the near edge, 1 at the far
  // one, seen by a camera looking down -Z. In each triangle the perspective-correct u is
  // u(s) = s / (r (1 - s) + s) of the affine (screen) parameter s; the error s - u(s) peaks
  // at s = sqrt(r) / (sqrt(r) + 1) with the value (sqrt(r) - 1) / (sqrt(r) + 1).
  for (float r : {2.0f, 4.0f, 10.0f}) {
    const float z0 = 2.0f, z1 = r * z0;
    Scene scene;
    scene.name = "receding";
    scene.materials.push_back(Material{});
    Mesh m;
    m.positions = {{-1, -1, -z0}, {1, -1, -z0}, {1, -1, -z1}, {-1, -1, -z1}};
    m.uvs = {{0, 0}, {0, 0}, {1, 0}, {1, 0}};  // u along depth
    m.indices = {0, 1, 2, 0, 2, 3};
    compute_vertex_normals(m);
    scene.meshes.push_back(m);
    const Camera cam = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0f, 0.5f, 100.0f);
    RenderSettings s = test::flat_settings(512, 1024);
    const WorldGeometry world = flatten(scene);
    Frame persp = render_ok(scene, cam, s);
    s.interpolation = Interpolation::affine;
    Frame affine = render_ok(scene, cam, s);
    double worst = 0;
    for (size_t i = 0; i < persp.ids.pixels.size(); ++i) {
      uint32_t id = persp.ids.pixels[i];
      if (id == kBackgroundId || id != affine.ids.pixels[i]) continue;
      worst = std::max(worst, double(std::abs(uv_of(world, id, affine.bary.pixels[i]).x -
                                              uv_of(world, id, persp.bary.pixels[i]).x)));
    }
    const double closed = (std::sqrt(double(r)) - 1) / (std::sqrt(double(r)) + 1);
    MESSAGE("r = " << r << ": measured worst affine error " << worst << ", closed form " << closed);
    CHECK(worst <= closed + 1e-4);
    CHECK(worst >= closed * 0.995);
  }
}

TEST_CASE("mip level on receding planes: lambda = log2 of the analytic footprint") {
  const int W = 256, H = 256;
  const Camera cam = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0f, 0.1f, 1000.0f);
  RenderSettings s = test::flat_settings(W, H);
  // World size of one pixel at eye depth w: 2 w tan(45 deg) / H = w / 128.
  const double k = 2.0 / H;
  SUBCASE("a fronto-parallel wall: one level per doubling of the distance") {
    // 256 texels over 4 m: T = 64 texels per metre; lambda = log2(w k T) = log2(w / 2).
    for (float w : {2.0f, 4.0f, 8.0f, 16.0f, 32.0f}) {
      Mat4 model = glm::translate(Mat4(1.0f), {0, 0, -w}) * glm::rotate(Mat4(1.0f), glm::radians(90.0f), Vec3(1, 0, 0));
      Scene scene = textured_plane(make_checkerboard(256, 8, Vec3(1), Vec3(0)), {4, 4}, {1, 1}, model);
      const WorldGeometry world = flatten(scene);
      Frame f = render_ok(scene, cam, s);
      uint32_t id = f.ids.at(W / 2 + 3, H / 2 + 3);
      REQUIRE(id != kBackgroundId);
      SurfacePoint sp = surface_point(scene, world, cam, s, id, f.bary.at(W / 2 + 3, H / 2 + 3));
      CHECK(sp.mip_level == doctest::Approx(std::log2(w * k * 64.0)).epsilon(1e-4));
      // A pass of 4 x 4 supersampling shades one of 16 samples 1/4 pixel apart
      // (footprint_scale = 1/4, set by the driver): two levels finer.
      RenderSettings pass = s;
      pass.footprint_scale = 0.25f;
      SurfacePoint fine = surface_point(scene, world, cam, pass, id, f.bary.at(W / 2 + 3, H / 2 + 3));
      CHECK(fine.mip_level == doctest::Approx(std::max(0.0, std::log2(w * k * 64.0) - 2.0)).epsilon(1e-4));
    }
  }
  SUBCASE("a floor: the footprint down the screen grows as w^2 / h") {
    // Floor y = -1, 400 m x 400 m, 100 uv repeats of 256 texels: T = 64 texels per metre.
    Scene scene = textured_plane(make_checkerboard(256, 8, Vec3(1), Vec3(0)), {400, 400}, {100, 100},
                                 glm::translate(Mat4(1.0f), {0, -1, -200}));
    const WorldGeometry world = flatten(scene);
    Frame f = render_ok(scene, cam, s);
    const int x = W / 2;
    int checked = 0;
    for (int y = H / 2 + 1; y < H; y += 3) {
      uint32_t id = f.ids.at(x, y);
      if (id == kBackgroundId) continue;
      // Row y looks down by a = 1 - 2 (y + 0.5) / H (negative); it meets the floor at
      // w = 1 / -a; the next row at w' = 1 / -(a - 2 / H). Footprint: max(w - w', w k) T.
      const double a = 1.0 - 2.0 * (y + 0.5) / H, a1 = a - 2.0 / H;
      const double wd = 1.0 / -a, wd1 = 1.0 / -a1;
      const double dz = wd - wd1, dx = wd * k;
      const double lambda = std::log2(std::max(dz, dx) * 64.0);
      SurfacePoint sp = surface_point(scene, world, cam, s, id, f.bary.at(x, y));
      CHECK(sp.mip_level == doctest::Approx(std::clamp(lambda, 0.0, 8.0)).epsilon(1e-3));
      ++checked;
    }
    CHECK(checked > 30);
  }
}

TEST_CASE("lab05.5 a normal map of a flat height field gives the unperturbed normal") {
  ColorImage flat(32, 32, Vec3(0.3f));
  Texture nm = make_normal_map(flat, 0.1f, 1.0f);
  for (const Vec3& c : nm.texels.pixels) CHECK(glm::length(c - Vec3(0.5f, 0.5f, 1.0f)) < 1e-6f);
  // Through the shade pass: the same picture with and without it.
  Scene scene = textured_plane(make_uv_test_pattern(64), {4, 4}, {2, 2});
  scene.textures.push_back(nm);
  const Camera cam = look_at({0, 3, 3}, {0, 0, 0}, {0, 1, 0}, 60.0f, 0.1f, 100.0f);
  RenderSettings s;
  s.width = 160;
  s.height = 120;
  Frame plain = render_ok(scene, cam, s);
  scene.materials[0].normal_texture = 1;
  Frame mapped = render_ok(scene, cam, s);
  float worst = 0;
  for (size_t i = 0; i < plain.color.pixels.size(); ++i)
    worst = std::max(worst, glm::length(plain.color.pixels[i] - mapped.color.pixels[i]));
  CHECK(worst < 1e-5f);
}

TEST_CASE("lab05.6 bump and normal maps of a known slope tilt the normal by atan(slope)") {
  // Plane y = 0, 2 m along X for one uv unit: dp/du = (2, 0, 0). Height texel value = u
  // (a ramp, clamped at the ends), bump_scale 0.5 m: F_u = 0.5 per uv unit, slope
  // 0.5 / 2 = 0.25 along +X. The normal tilts by atan(0.25) toward -X.
  const int N = 64;
  ColorImage ramp(N, N);
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) ramp.at(x, y) = Vec3((float(x) + 0.5f) / float(N));
  Texture height;
  height.name = "ramp";
  height.texels = ramp;
  height.wrap = Wrap::clamp;
  build_mipmaps(height);
  Scene scene = textured_plane(make_checkerboard(8, 2, Vec3(1), Vec3(1)), {2, 2}, {1, 1});
  scene.textures.push_back(height);
  scene.materials[0].bump_texture = 1;
  scene.materials[0].bump_scale = 0.5f;
  const Camera cam = look_at({0, 4, 0.01f}, {0, 0, 0}, {0, 0, -1}, 40.0f, 0.1f, 100.0f);
  RenderSettings s;
  s.width = 64;
  s.height = 64;
  const WorldGeometry world = flatten(scene);
  Frame f = render_ok(scene, cam, s);
  uint32_t id = f.ids.at(32, 32);
  REQUIRE(id != kBackgroundId);
  const double expected = std::atan(0.25);
  SurfacePoint bump = surface_point(scene, world, cam, s, id, f.bary.at(32, 32));
  CHECK(std::acos(double(bump.normal.y)) == doctest::Approx(expected).epsilon(1e-4));
  CHECK(bump.normal.x < 0.0f);
  CHECK(std::abs(bump.normal.z) < 1e-5f);
  // The normal map of the same height field (texel 2 m / 64 wide, height 0.5 m * value) gives
  // the same normal (central differences of a ramp are exact).
  scene.textures.push_back(make_normal_map(ramp, 2.0f / N, 0.5f, Wrap::clamp));
  scene.materials[0].normal_texture = 2;
  SurfacePoint nm = surface_point(scene, world, cam, s, id, f.bary.at(32, 32));
  CHECK(glm::length(nm.normal - bump.normal) < 1e-4f);
  // --no-normal-maps: the geometric normal, the colour texture kept.
  s.normal_maps = false;
  CHECK(surface_point(scene, world, cam, s, id, f.bary.at(32, 32)).normal.y == doctest::Approx(1.0f));
  s.normal_maps = true;
  // --no-texture: the geometric normal.
  s.textures = false;
  CHECK(surface_point(scene, world, cam, s, id, f.bary.at(32, 32)).normal.y == doctest::Approx(1.0f));
}

namespace {

// An OBJ scene whose first material names a missing texture and whose second a corrupt one.
std::filesystem::path write_bad_texture_scene(const std::string& name) {
  auto dir = test::temp_dir(name);
  std::ofstream(dir / "bad.png") << "not a png at all";
  std::ofstream(dir / "scene.mtl") << "newmtl missing\nKd 0.2 0.4 0.6\nmap_Kd nowhere.png\n"
                                      "newmtl corrupt\nKd 0.6 0.4 0.2\nmap_Kd bad.png\nbump bad.png\n";
  std::ofstream(dir / "scene.obj") << "mtllib scene.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nv -1 -1 -1\nv 1 -1 -1\nv 0 1 -1\n"
                                      "vt 0 0\nvt 1 0\nvt 0.5 1\nusemtl missing\nf 1/1 2/2 3/3\n"
                                      "usemtl corrupt\nf 4/1 5/2 6/3\n";
  return dir;
}

}  // namespace

TEST_CASE("a missing or corrupt texture file: a warning naming it, the flat colour, no crash") {
  auto dir = write_bad_texture_scene("texture_bad");
  std::vector<std::string> warnings;
  auto scene = load_scene_file((dir / "scene.obj").string(), &warnings);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  std::string all;
  for (auto& w : warnings) all += w + "\n";
  INFO(all);
  CHECK(all.find("nowhere.png") != std::string::npos);
  CHECK(all.find("bad.png") != std::string::npos);
  CHECK(all.find("flat colour") != std::string::npos);
  for (const Material& m : scene->materials) {
    CHECK(m.diffuse_texture == -1);
    CHECK(m.bump_texture == -1);
  }
}

TEST_CASE("a missing texture through `renderlab render`: exit 0, the warning on stderr") {
  const std::string bin = std::string(RLAB_BIN_DIR) + "/renderlab";
  RLAB_SKIP_UNLESS(std::filesystem::exists(bin), bin + " is absent (this build has no app)");
  auto dir = write_bad_texture_scene("texture_bad_cli");
  const std::string cmd = bin + " render --scene " + (dir / "scene.obj").string() + " --width 64 --height 48 --out " +
                          (dir / "out").string() + " 2> " + (dir / "stderr.txt").string() + " > /dev/null";
  CHECK(std::system(cmd.c_str()) == 0);
  std::ifstream in(dir / "stderr.txt");
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  INFO(err);
  CHECK(err.find("nowhere.png") != std::string::npos);
  CHECK(err.find("flat colour") != std::string::npos);
  CHECK(std::filesystem::exists(dir / "out" / "color.png"));
}

TEST_CASE("OBJ norm and bump maps load as data (no sRGB decoding), with -bm as the bump scale") {
  auto dir = test::temp_dir("texture_maps");
  // Linear 0.5 is stored as sRGB code 188; code 128 is what a data texture holds for 0.5.
  ColorImage flat(4, 4, Vec3(srgb_to_linear(128.0f / 255.0f), srgb_to_linear(128.0f / 255.0f), 1.0f));
  REQUIRE(write_png_srgb((dir / "flat_n.png").string(), flat).ok());
  std::ofstream(dir / "m.mtl") << "newmtl mapped\nKd 1 1 1\nnorm flat_n.png\nbump -bm 0.25 flat_n.png\n";
  std::ofstream(dir / "m.obj") << "mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0.5 1\n"
                                  "usemtl mapped\nf 1/1 2/2 3/3\n";
  std::vector<std::string> warnings;
  auto scene = load_scene_file((dir / "m.obj").string(), &warnings);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  CHECK(warnings.empty());
  const Material& m = scene->materials.at(0);
  REQUIRE(m.normal_texture >= 0);
  REQUIRE(m.bump_texture >= 0);
  CHECK(m.bump_scale == doctest::Approx(0.25f));
  const Texture& t = scene->textures[size_t(m.normal_texture)];
  CHECK(t.texels.at(1, 1).x == doctest::Approx(128.0f / 255.0f).epsilon(1e-3));
  CHECK(t.texels.at(1, 1).z == doctest::Approx(1.0f));
  CHECK(t.mips.size() == 2);
}
