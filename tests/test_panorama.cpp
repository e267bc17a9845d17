// Panoramas and photospheres against ground truth: the equirectangular convention at the axes
// and round trips within 1e-5; hand-computed bilinear lookups at texel centres, across the
// u seam and at the clamped poles; mip levels against their box means; a panorama whose texels
// encode their own direction, so that every lookup has an analytic answer (the photosphere
// view, the cube-map conversions and the stitching of views); the fast photosphere against the
// readable one; the ray-cast spherical camera against the perspective ray caster; bad files.
#include "test_support.h"

#include <rlab/base/render.h>
#include <rlab/panorama/capture.h>
#include <rlab/panorama/cubemap.h>
#include <rlab/panorama/equirect.h>
#include <rlab/panorama/panorama_io.h>
#include <rlab/panorama/moviesphere.h>
#include <rlab/panorama/photosphere.h>
#include <rlab/panorama/reproject.h>
#include <rlab/image/metrics.h>
#include <rlab/scene/builtin_scenes.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

using namespace rlab;
using namespace rlab::pano;

namespace {

bool near(Vec3 a, Vec3 b, float tolerance) { return glm::length(a - b) <= tolerance; }

// The texel (i, j) of a W x H panorama holds 0.5 + 0.5 d, d the unit direction of its centre:
// a lookup along d must give about 0.5 + 0.5 d (bilinear error: a texel is pi / H radians).
ColorImage direction_image(int height) {
  ColorImage image(2 * height, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < 2 * height; ++i)
      image.at(i, j) = 0.5f + 0.5f * equirect_to_direction(Vec2((i + 0.5f) / (2 * height), (j + 0.5f) / height));
  return image;
}

Panorama direction_panorama(int height) {
  Expected<Panorama> p = make_panorama(direction_image(height));
  REQUIRE(p.ok());
  return *p;
}

}  // namespace

TEST_CASE("equirect: the convention at the axes (centre -Z, u toward +X, v = 0 at +Y, seam at +Z)") {
  auto uv = [](Vec3 d) { return direction_to_equirect(d); };
  CHECK(uv({0, 0, -1}).x == doctest::Approx(0.5));
  CHECK(uv({0, 0, -1}).y == doctest::Approx(0.5));
  CHECK(uv({1, 0, 0}).x == doctest::Approx(0.75));
  CHECK(uv({-1, 0, 0}).x == doctest::Approx(0.25));
  CHECK(uv({0, 0, 1}).x == doctest::Approx(0.0));  // the seam: u = 0, not 1
  CHECK(uv({1e-8f, 0, 1}).x < 1.0f);               // just on the +X side of it: rounds to the seam, not to 1
  CHECK(uv({0, 1, 0}).y == doctest::Approx(0.0));
  CHECK(uv({0, -1, 0}).y == doctest::Approx(1.0));
  CHECK(uv({0, 3, -3}).y == doctest::Approx(0.25));  // 45 degrees up; length does not matter
  CHECK(near(equirect_to_direction({0.5f, 0.5f}), {0, 0, -1}, 1e-6f));
  CHECK(near(equirect_to_direction({0.75f, 0.5f}), {1, 0, 0}, 1e-6f));
  CHECK(near(equirect_to_direction({1.75f, 0.5f}), {1, 0, 0}, 1e-6f));  // u wraps
  CHECK(near(equirect_to_direction({0.3f, -0.2f}), {0, 1, 0}, 1e-6f));  // v clamps
}

TEST_CASE("equirect: direction -> (u, v) -> direction within 1e-5 on 100000 random directions") {
  std::mt19937 rng(7);
  std::normal_distribution<float> n;
  float worst = 0.0f;
  for (int k = 0; k < 100000; ++k) {
    Vec3 d(n(rng), n(rng), n(rng));
    if (glm::length(d) < 1e-3f) continue;
    d = glm::normalize(d);
    const Vec2 uv = direction_to_equirect(d);
    REQUIRE(uv.x >= 0.0f);
    REQUIRE(uv.x < 1.0f);
    worst = std::max(worst, glm::length(equirect_to_direction(uv) - d));
  }
  INFO("largest |d' - d| = " << worst);
  CHECK(worst < 1e-5f);
}

TEST_CASE("equirect: bilinear at texel centres, across the u seam, clamped at the poles") {
  ColorImage image(4, 2);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i) image.at(i, j) = Vec3(float(i), float(j), float(10 * j + i));
  CHECK(sample_equirect_bilinear(image, {0.375f, 0.25f}) == Vec3(1, 0, 1));  // centre of texel (1, 0)
  // u = 0: halfway between the last column (3) and the first (0), across the seam.
  const Vec3 seam = sample_equirect_bilinear(image, {0.0f, 0.25f});
  CHECK(seam.x == doctest::Approx(1.5));
  CHECK(seam.z == doctest::Approx(1.5));
  // v = 0 (the north pole) clamps to the top row: no blend with the bottom row.
  CHECK(sample_equirect_bilinear(image, {0.375f, 0.0f}) == Vec3(1, 0, 1));
  CHECK(sample_equirect_bilinear(image, {0.375f, 1.0f}) == Vec3(1, 1, 11));
  // Halfway between the rows.
  CHECK(sample_equirect_bilinear(image, {0.375f, 0.5f}).y == doctest::Approx(0.5));
}

TEST_CASE("equirect: the mip chain's levels are box means and trilinear blends two of them") {
  Panorama p = direction_panorama(8);
  REQUIRE(p.levels.size() == 5);  // 16x8, 8x4, 4x2, 2x1, 1x1
  CHECK(p.levels[1].width == 8);
  const Vec3 mean = 0.25f * (p.levels[0].at(2, 2) + p.levels[0].at(3, 2) + p.levels[0].at(2, 3) + p.levels[0].at(3, 3));
  CHECK(near(p.levels[1].at(1, 1), mean, 1e-6f));
  const Vec2 uv(0.3f, 0.6f);
  const Vec3 half = sample_equirect(p, uv, 0.5f);
  const Vec3 expected = 0.5f * (sample_equirect_bilinear(p.levels[0], uv) + sample_equirect_bilinear(p.levels[1], uv));
  CHECK(near(half, expected, 1e-6f));
  CHECK(sample_equirect(p, uv, -3.0f) == sample_equirect_bilinear(p.levels[0], uv));
  CHECK(sample_equirect(p, uv, 99.0f) == p.levels[4].at(0, 0));
}

TEST_CASE("equirect: a panorama that is not 2:1 gets a one-line error naming it") {
  Expected<Panorama> p = make_panorama(ColorImage(300, 200), "wide.png");
  REQUIRE(!p.ok());
  CHECK(p.error() == "wide.png: an equirectangular panorama is 2:1 (width = 2 height), this image is 300x200");
}

TEST_CASE("photosphere: every pixel sees the direction of its ray (a panorama encoding directions)") {
  const Panorama p = direction_panorama(256);
  RenderSettings s;
  s.width = 96;
  s.height = 64;
  for (const Camera& camera : {look_at(Vec3(0), {0, 0, -1}), look_at(Vec3(0), {0, 0, 1}),  // the seam
                               look_at(Vec3(0), {0.2f, 1, 0}, {0, 0, -1}, 60.0f),          // the north pole
                               look_at(Vec3(3, 4, 5), {0, -1, -0.1f}, {0, 0, -1}, 90.0f)}) {  // the south pole; position ignored
    Expected<Frame> f = render_photosphere(p, camera, s);
    REQUIRE(f.ok());
    const ViewRays rays = view_rays(camera, s.width, s.height);
    float worst = 0.0f;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const Vec3 want = 0.5f + 0.5f * glm::normalize(pixel_ray(rays, x, y).direction);
        worst = std::max(worst, glm::length(f->color.at(x, y) - want));
      }
    INFO("largest colour error " << worst << " (a texel is " << p.texel_angle() << " rad)");
    // Interpolating a unit vector linearly between texels up to 3 apart (mip levels) shortens
    // it by at most 1 - cos(3 pi / 256 / 2): the error is far below a texel's angle.
    CHECK(worst < 0.02f);
  }
}

TEST_CASE("photosphere: the fast lookup equals the readable one within 1e-3 per channel") {
  // A panorama with detail at every texel, so a wrong u or v shows.
  ColorImage image(512, 256);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u01;
  for (Vec3& c : image.pixels) c = Vec3(u01(rng), u01(rng), u01(rng));
  Expected<Panorama> p = make_panorama(image);
  REQUIRE(p.ok());
  RenderSettings s;
  s.width = 200;
  s.height = 120;
  // An oblique view; the seam (+Z) minified so that chunks straddle lambda = 0 and 1 (the
  // pixel-by-pixel fallback and the two-level blend with f = 0); the seam magnified; both
  // poles, looked at straight and nearly straight (the pole inside the view).
  for (const Camera& camera : {look_at(Vec3(0), {0.3f, 0.1f, -1}), look_at(Vec3(0), {0, 0, 1}, {0, 1, 0}, 120.0f),
                               look_at(Vec3(0), {0, 0, 1}, {0, 1, 0}, 20.0f), look_at(Vec3(0), {0, 1, 0.01f}, {0, 0, -1}, 100.0f),
                               look_at(Vec3(0), {0, 1, 0}, {0, 0, -1}, 60.0f), look_at(Vec3(0), {0.01f, -1, 0}, {0, 0, 1}, 150.0f)}) {
    Expected<Frame> fast = render_photosphere(*p, camera, s), readable = render_photosphere_readable(*p, camera, s);
    REQUIRE(fast.ok());
    REQUIRE(readable.ok());
    float worst = 0.0f;
    for (size_t i = 0; i < fast->color.pixels.size(); ++i) {
      const Vec3 d = glm::abs(fast->color.pixels[i] - readable->color.pixels[i]);
      worst = std::max({worst, d.x, d.y, d.z});
    }
    INFO("largest channel difference " << worst << ", fov " << camera.fov_y_degrees);
    CHECK(worst < 1e-3f);
  }
}

TEST_CASE("photosphere: the fast frame's other buffers: depth cleared, ids the panorama's nearest texel's, no barycentrics") {
  ColorImage image(256, 128, Vec3(0.5f));
  Expected<Panorama> p = make_panorama(image);
  REQUIRE(p.ok());
  RenderSettings s;
  s.width = 120;
  s.height = 80;
  const Camera camera = look_at(Vec3(0), {0.2f, 0.3f, 1}, {0, 1, 0}, 90.0f);  // across the seam
  for (DepthFormat depth : {DepthFormat::float32, DepthFormat::float32_reversed}) {
    s.depth = depth;
    Expected<Frame> f = render_photosphere(*p, camera, s);
    REQUIRE(f.ok());
    CHECK(f->bary.empty());
    CHECK(f->depth_clear == (depth == DepthFormat::float32_reversed ? 0.0f : 1.0f));
    REQUIRE(f->depth.width == s.width);
    REQUIRE(f->depth.height == s.height);
    CHECK(std::all_of(f->depth.pixels.begin(), f->depth.pixels.end(), [&](float d) { return d == f->depth_clear; }));
    REQUIRE(f->ids.pixels.size() == size_t(s.width) * size_t(s.height));
    CHECK(std::all_of(f->ids.pixels.begin(), f->ids.pixels.end(), [](uint32_t id) { return id == kBackgroundId; }));
  }
  // A panorama with ids (a captured one): each pixel's id is that of the texel containing its
  // direction, as the readable lookup finds it (a direction within float rounding of a texel
  // border may fall on either side: at most a few pixels).
  p->ids = IdImage(256, 128);
  for (size_t i = 0; i < p->ids.pixels.size(); ++i) p->ids.pixels[i] = uint32_t(i);
  s.depth = DepthFormat::float32;
  Expected<Frame> fast = render_photosphere(*p, camera, s), readable = render_photosphere_readable(*p, camera, s);
  REQUIRE(fast.ok());
  REQUIRE(readable.ok());
  size_t differing = 0;
  for (size_t i = 0; i < fast->ids.pixels.size(); ++i) differing += fast->ids.pixels[i] != readable->ids.pixels[i];
  INFO(differing << " pixels differ");
  CHECK(differing <= 5);
}

TEST_CASE("photosphere: the RGBA copy of the levels gives the same bits as the RGB levels") {
  ColorImage image(256, 128);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u01;
  for (Vec3& c : image.pixels) c = Vec3(u01(rng), u01(rng), u01(rng));
  Expected<Panorama> p = make_panorama(image);
  REQUIRE(p.ok());
  REQUIRE(p->packed.size() == p->levels.size());
  Panorama plain = *p;
  plain.packed.clear();
  RenderSettings s;
  s.width = 150;
  s.height = 90;
  // Magnified (level 0 alone) and minified (two levels blended) views.
  for (float fov : {40.0f, 150.0f}) {
    const Camera camera = look_at(Vec3(0), {0.4f, -0.2f, -1}, {0, 1, 0}, fov);
    Expected<Frame> a = render_photosphere(*p, camera, s), b = render_photosphere(plain, camera, s);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    size_t differing = 0;
    for (size_t i = 0; i < a->color.pixels.size(); ++i) differing += a->color.pixels[i] != b->color.pixels[i];
    INFO("fov " << fov);
    CHECK(differing == 0);
  }
}

TEST_CASE("cube map: OpenGL's face selection and (s, t), and back") {
  CubeCoord c = direction_to_cube({1.0f, 0.5f, 0.25f});  // +X: sc = -z, tc = -y
  CHECK(c.face == kPosX);
  CHECK(c.st.x == doctest::Approx(0.375));
  CHECK(c.st.y == doctest::Approx(0.25));
  c = direction_to_cube({0.2f, -0.4f, -2.0f});  // -Z: sc = -x, tc = -y
  CHECK(c.face == kNegZ);
  CHECK(c.st.x == doctest::Approx(0.45));
  CHECK(c.st.y == doctest::Approx(0.6));
  c = direction_to_cube({0.5f, 1.0f, -0.5f});  // +Y: sc = x, tc = z
  CHECK(c.face == kPosY);
  CHECK(c.st.x == doctest::Approx(0.75));
  CHECK(c.st.y == doctest::Approx(0.25));
  std::mt19937 rng(11);
  std::normal_distribution<float> n;
  float worst = 0.0f;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 d = glm::normalize(Vec3(n(rng), n(rng), n(rng)));
    const CubeCoord cc = direction_to_cube(d);
    worst = std::max(worst, glm::length(cube_to_direction(cc.face, cc.st) - d));
  }
  CHECK(worst < 1e-6f);
}

TEST_CASE("cube map: equirect -> cube -> equirect keeps every direction's colour") {
  const Panorama p = direction_panorama(128);
  const CubeMap cube = equirect_to_cube(p, 64);
  // Each face texel holds its own direction.
  for (int f = 0; f < 6; ++f) {
    const Vec3 want = 0.5f + 0.5f * cube_to_direction(f, {(10 + 0.5f) / 64, (50 + 0.5f) / 64});
    CHECK(near(cube.faces[size_t(f)].at(10, 50), want, 0.02f));
  }
  const ColorImage back = cube_to_equirect(cube, 128);
  CHECK(panorama_rmse(back, p.levels[0]) < 0.005);
}

TEST_CASE("cube map: faces of unequal sizes or not square get a one-line error naming the face") {
  std::array<ColorImage, 6> faces;
  for (ColorImage& f : faces) f = ColorImage(8, 8);
  faces[3] = ColorImage(4, 4);
  Expected<CubeMap> c = make_cube_map(faces, {"px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"});
  REQUIRE(!c.ok());
  CHECK(c.error() == "ny.png: the cube map's faces differ in size (4 here, 8 for px.png)");
  faces[3] = ColorImage(8, 6);
  c = make_cube_map(faces, {"px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"});
  REQUIRE(!c.ok());
  CHECK(c.error() == "ny.png: a cube-map face is square, this one is 8x6");
}

TEST_CASE("panorama files: a PNG and an HDR round trip; missing, broken and non-2:1 files get one line") {
  const auto dir = test::temp_dir("panorama_io");
  const ColorImage image = direction_image(16);
  REQUIRE(write_panorama_image((dir / "p.hdr").string(), image).ok());
  REQUIRE(write_panorama_image((dir / "p.png").string(), image).ok());
  Expected<Panorama> hdr = load_panorama((dir / "p.hdr").string());
  REQUIRE(hdr.ok());
  CHECK(near(hdr->levels[0].at(5, 7), image.at(5, 7), 0.01f));  // RGBE keeps 8 bits of mantissa
  Expected<Panorama> png = load_panorama((dir / "p.png").string());
  REQUIRE(png.ok());
  CHECK(near(png->levels[0].at(5, 7), image.at(5, 7), 0.01f));  // 8-bit sRGB
  CHECK(load_panorama((dir / "none.png").string()).error() == (dir / "none.png").string() + ": cannot open the file");
  { std::ofstream((dir / "broken.png").string()) << "not a png at all"; }
  Expected<Panorama> broken = load_panorama((dir / "broken.png").string());
  REQUIRE(!broken.ok());
  CHECK(broken.error().find((dir / "broken.png").string() + ": not an image") == 0);
  REQUIRE(write_panorama_image((dir / "square.png").string(), ColorImage(16, 16)).ok());
  Expected<Panorama> square = load_panorama((dir / "square.png").string());
  REQUIRE(!square.ok());
  CHECK(square.error().find("is 2:1") != std::string::npos);
}

TEST_CASE("capture: the spherical ray caster sees what the perspective ray caster sees through its centre pixel") {
  Expected<Scene> scene = make_builtin_scene("showcase");
  REQUIRE(scene.ok());
  // Inside the scene, above the floor: the floor fills the lower half of the sphere.
  const Vec3 eye = flatten(*scene).bounds.center() + Vec3(0.0f, 0.3f, 0.0f);
  RenderSettings s;
  s.algorithm = "raycast-bvh";
  s.texture_filter = TextureFilter::bilinear;  // no mip level: the two cameras' footprints differ
  s.width = s.height = 33;  // odd: pixel (16, 16)'s ray is the camera's forward
  const int height = 256;
  Expected<ScenePanorama> sphere = raycast_equirect(*scene, eye, height, s);
  REQUIRE(sphere.ok());
  int compared = 0, hits = 0;
  for (int j = 20; j < height - 20; j += 23)
    for (int i = 3; i < 2 * height; i += 37) {
      const Vec3 d = equirect_to_direction(Vec2((i + 0.5f) / (2 * height), (j + 0.5f) / height));
      const Camera camera = look_at(eye, eye + d, std::abs(d.y) > 0.99f ? Vec3(1, 0, 0) : Vec3(0, 1, 0), 20.0f, 0.01f, 1000.0f);
      Expected<Frame> f = render(*scene, camera, s);
      REQUIRE(f.ok());
      ++compared;
      const uint32_t want = f->ids.at(16, 16);
      INFO("texel (" << i << ", " << j << ")");
      CHECK(sphere->ids.at(i, j) == want);
      if (want != kBackgroundId) {
        ++hits;
        CHECK(near(sphere->color.at(i, j), f->color.at(16, 16), 1e-3f));
      }
    }
  CHECK(compared > 100);
  CHECK(hits > compared / 4);  // the scene surrounds the eye enough to test something
}

TEST_CASE("capture: stitched views of an analytic world equal it, and more overlap does not leave holes") {
  // The "scene" is the direction panorama itself: each view is its photosphere render, so the
  // stitched result must give back each texel's direction.
  const Panorama world = direction_panorama(256);
  for (const auto& [rig, views, fov] : {std::tuple{"cube", 6, 90.0f}, std::tuple{"cube", 6, 110.0f}, std::tuple{"ring", 8, 100.0f}}) {
    Expected<std::vector<Camera>> cameras = capture_cameras(rig, views, fov, Vec3(0.0f));
    REQUIRE(cameras.ok());
    RenderSettings s;
    s.width = s.height = 128;
    std::vector<ColorImage> images;
    for (const Camera& c : *cameras) images.push_back(render_photosphere(world, c, s)->color);
    const ScenePanorama stitched = stitch_views(*cameras, images, 64);
    size_t holes = 0;
    for (float c : stitched.coverage.pixels) holes += c == 0.0f;
    INFO(rig << " " << views << " views of " << fov << " degrees");
    CHECK(holes == 0);
    CHECK(panorama_rmse(stitched.color, direction_image(64)) < 0.01);
  }
  CHECK(!capture_cameras("cube", 6, 80.0f, Vec3(0)).ok());
  CHECK(!capture_cameras("ring", 3, 100.0f, Vec3(0)).ok());  // 120 degrees between views
  CHECK(capture_cameras("sphere", 6, 90.0f, Vec3(0)).error() == "no capture rig 'sphere' (cube, ring)");
  // A real rig: each lens `radius` out along its own view direction.
  Expected<std::vector<Camera>> rig = capture_cameras("cube", 6, 100.0f, Vec3(1, 2, 3), 0.25f);
  REQUIRE(rig.ok());
  for (const Camera& c : *rig) {
    const Vec3 offset = c.position - Vec3(1, 2, 3);
    CHECK(glm::length(offset) == doctest::Approx(0.25f));
    CHECK(glm::dot(glm::normalize(offset), camera_forward(c)) == doctest::Approx(1.0f));
  }
  CHECK(!capture_cameras("cube", 6, 100.0f, Vec3(0), -1.0f).ok());
}

TEST_CASE("reprojection: with depth the moved eye's view is closer to the truth than the photosphere, and holes are counted") {
  Expected<Scene> scene = make_builtin_scene("showcase");
  REQUIRE(scene.ok());
  const Vec3 eye(0.0f, 1.2f, 3.0f);
  RenderSettings s;
  s.texture_filter = TextureFilter::bilinear;
  Expected<ScenePanorama> captured = raycast_equirect(*scene, eye, 512, s);
  REQUIRE(captured.ok());
  Expected<Panorama> sphere = make_panorama(captured->color);
  REQUIRE(sphere.ok());
  sphere->ids = captured->ids;
  s.width = 160;
  s.height = 90;
  s.algorithm = "raycast-bvh";
  const Camera at_capture = look_at(eye, Vec3(0.0f, 0.8f, 0.0f), {0, 1, 0}, 60.0f);
  // At the capture point every iteration settles at once on the pixel's own ray.
  Expected<Frame> same = reproject_panorama(*sphere, captured->distance, eye, at_capture, s);
  REQUIRE(same.ok());
  Expected<Frame> truth0 = render(*scene, at_capture, s);
  REQUIRE(truth0.ok());
  Expected<Frame> plain0 = render_photosphere(*sphere, at_capture, s);
  REQUIRE(plain0.ok());
  size_t same_ids = 0;
  for (size_t i = 0; i < truth0->ids.pixels.size(); ++i) same_ids += same->ids.pixels[i] == truth0->ids.pixels[i];
  const double rmse0 = color_error(same->color, truth0->color).rmse, plain_rmse0 = color_error(plain0->color, truth0->color).rmse;
  INFO("at the capture point: RMSE " << rmse0 << " (the photosphere's lookup " << plain_rmse0 << "), same surface in "
                                     << same_ids << " of " << truth0->ids.pixels.size() << " pixels, " << same->extra.at("holes") << " holes");
  CHECK(std::abs(rmse0 - plain_rmse0) < 1e-4);  // at the capture point: the photosphere view itself
  CHECK(same_ids > 0.9 * double(truth0->ids.pixels.size()));  // the nearest texel vs the pixel centre: tiny sphere triangles differ at their edges
  CHECK(same->extra.at("holes") == 0);
  // Moved sideways by 0.3: the plain photosphere has no parallax, the reprojection has.
  Camera moved = at_capture;
  moved.position += Vec3(0.3f, 0.0f, 0.0f);
  Expected<Frame> truth = render(*scene, moved, s);
  Expected<Frame> plain = render_photosphere(*sphere, moved, s);
  Expected<Frame> depth = reproject_panorama(*sphere, captured->distance, eye, moved, s);
  REQUIRE(truth.ok());
  REQUIRE(plain.ok());
  REQUIRE(depth.ok());
  const double e_plain = color_error(plain->color, truth->color).rmse, e_depth = color_error(depth->color, truth->color).rmse;
  // Ids: the surfaces seen, against the ray caster's.
  size_t plain_ids = 0, depth_ids = 0;
  for (size_t i = 0; i < truth->ids.pixels.size(); ++i) {
    plain_ids += plain->ids.pixels[i] == truth->ids.pixels[i];
    depth_ids += depth->ids.pixels[i] == truth->ids.pixels[i];
  }
  INFO("moved 0.3: RMSE " << e_plain << " plain, " << e_depth << " reprojected; same surface in " << plain_ids << " vs "
                          << depth_ids << " of " << truth->ids.pixels.size() << " pixels; " << depth->extra.at("holes") << " holes");
  MESSAGE("moved 0.3: RMSE " << e_plain << " plain, " << e_depth << " reprojected; same surface " << plain_ids << " vs " << depth_ids);
  CHECK(e_depth < 0.6 * e_plain);
  CHECK(depth_ids > plain_ids);
  // Distances of another size than the colours are refused.
  CHECK(!reproject_panorama(*sphere, DepthImage(8, 4), eye, moved, s).ok());
}

TEST_CASE("moviesphere: the animated showcase turns its bar about the cube at the stated rate") {
  Expected<AnimatedScene> movie = animated_scene("showcase");
  REQUIRE(movie.ok());
  Expected<Scene> still = make_builtin_scene("showcase");
  REQUIRE(still.ok());
  const Scene at0 = (*movie)(0.0), at1 = (*movie)(1.0);
  REQUIRE(at0.meshes.size() == still->meshes.size());
  for (size_t m = 0; m < at0.meshes.size(); ++m) CHECK(at0.meshes[m].model == still->meshes[m].model);
  // After one second the bar has turned kShowcaseBarDegreesPerSecond about the vertical axis
  // through the cube's centre (0, 1, -5): (x, z) relative to it rotate, y stays.
  const auto bar = std::find_if(at0.meshes.begin(), at0.meshes.end(), [](const Mesh& m) { return m.name == "bar"; });
  REQUIRE(bar != at0.meshes.end());
  const size_t index = size_t(bar - at0.meshes.begin());
  const Vec3 p0 = world_position(at0.meshes[index].model, at0.meshes[index].positions[0]);
  const Vec3 p1 = world_position(at1.meshes[index].model, at1.meshes[index].positions[0]);
  const double a = glm::radians(kShowcaseBarDegreesPerSecond);
  const double rx = p0.x - 0.0, rz = p0.z + 5.0;
  // glm::rotate about +Y by a: x' = x cos a + z sin a, z' = -x sin a + z cos a.
  CHECK(p1.x == doctest::Approx(rx * std::cos(a) + rz * std::sin(a)).epsilon(1e-5));
  CHECK(p1.z + 5.0 == doctest::Approx(-rx * std::sin(a) + rz * std::cos(a)).epsilon(1e-5));
  CHECK(p1.y == doctest::Approx(p0.y));
  CHECK(!animated_scene("teapot").ok());
  CHECK(animated_scene("teapot").error() == "no animated scene 'teapot' (showcase)");
}

TEST_CASE("moviesphere: a rig sees one instant, a turned camera tears the moving bar") {
  Expected<AnimatedScene> movie = animated_scene("showcase");
  REQUIRE(movie.ok());
  const Vec3 eye = (*movie)(0.0).camera->position;
  RenderSettings s;
  s.algorithm = "zbuffer";
  MovieSettings m;
  m.frames = 2;
  m.fps = 2.0;
  m.height = 48;
  m.method = MovieMethod::rig;
  Expected<Moviesphere> rig = capture_moviesphere(*movie, eye, m, s);
  REQUIRE(rig.ok());
  REQUIRE(rig->frames.size() == 2);
  CHECK(rig->times[1] == doctest::Approx(0.5));
  // A turned camera with no dwell is the rig: the same views, stitched the same way.
  m.method = MovieMethod::turned;
  m.dwell = 0.0;
  Expected<Moviesphere> still = capture_moviesphere(*movie, eye, m, s);
  REQUIRE(still.ok());
  CHECK(still->frames[1].pixels == rig->frames[1].pixels);
  // A quarter second per view: the bar has turned 22.5 degrees a view, the row moved.
  m.dwell = 0.25;
  Expected<Moviesphere> turned = capture_moviesphere(*movie, eye, m, s);
  REQUIRE(turned.ok());
  INFO("rig RMSE " << rig->rmse[0] << ", " << rig->rmse[1] << "; turned " << turned->rmse[0] << ", " << turned->rmse[1]);
  CHECK(turned->rmse[0] > 1.5 * rig->rmse[0]);
  CHECK(turned->rmse[1] > 1.5 * rig->rmse[1]);
  // Bad settings.
  m.frames = 0;
  CHECK(capture_moviesphere(*movie, eye, m, s).error() == "a moviesphere of 0 frames (1 to 10000)");
  m.frames = 1;
  m.fps = 0.0;
  CHECK(!capture_moviesphere(*movie, eye, m, s).ok());
  CHECK(parse_movie_method("film").error() == "no capture method 'film' (raycast, rig, turned)");
}

TEST_CASE("panorama files: an HDR header declaring 16384 x 8192 or 100000 x 50000 is refused before any pixel is allocated") {
  const auto dir = test::temp_dir("panorama_bounded");
  // Before the header check, 16384 x 8192 allocated its 1.6 GB linear image, then failed to decode.
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n";
  { std::ofstream((dir / "dense.hdr").string(), std::ios::binary) << header << "-Y 8192 +X 16384\n"; }
  Expected<Panorama> dense = load_panorama((dir / "dense.hdr").string());
  REQUIRE(!dense.ok());
  CHECK(dense.error().rfind((dir / "dense.hdr").string() + ": header declares 16384x8192 pixels, more than", 0) == 0);
  { std::ofstream((dir / "huge.hdr").string(), std::ios::binary) << header << "-Y 50000 +X 100000\n"; }
  Expected<Panorama> huge = load_panorama((dir / "huge.hdr").string());
  REQUIRE(!huge.ok());
  CHECK(huge.error() == (dir / "huge.hdr").string() + ": 100000x50000 image exceeds 16384 pixels per side");
  // The same bytes from memory, as the fuzz target decodes them.
  const std::string bytes = header + "-Y 8192 +X 16384\n";
  Expected<ColorImage> image = decode_linear_image(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), "mem.hdr");
  REQUIRE(!image.ok());
  CHECK(image.error().rfind("mem.hdr: header declares", 0) == 0);
}

TEST_CASE("panorama files: a JPEG with a 257-code Huffman table gets one line (fuzz_panorama finding)") {
  // The fuzzer's input reached stb_image's table builder through stbi_load_16 (an
  // out-of-bounds write in Debian's stb_image); refused by the header check now.
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/panorama/jpeg_huffman_257.jpg";
  Expected<Panorama> p = load_panorama(found);
  REQUIRE(!p.ok());
  CHECK(p.error().rfind(found + ": corrupt JPEG: a Huffman table declares ", 0) == 0);
  CHECK(p.error().find("codes (at most 256)") != std::string::npos);
}

TEST_CASE("panorama files: a PNG whose unknown chunk type holds control bytes gets one printable line (fuzz_panorama finding)") {
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/panorama/png_chunk_type_control.png";
  Expected<Panorama> p = load_panorama(found);
  REQUIRE(!p.ok());
  CHECK(p.error().rfind(found + ": cannot decode the image (", 0) == 0);
  for (char c : p.error()) CHECK(static_cast<unsigned char>(c) >= 0x20);
}

TEST_CASE("panorama files: a truncated run-length HDR gets one line instead of a hang (fuzz_panorama finding)") {
  const auto dir = test::temp_dir("panorama_truncated_hdr");
  // stb_image reads zeros past the end of the file, and a zero count never advances its
  // scanline loop: the 10 s timeout of fuzz_panorama.
  REQUIRE(write_panorama_image((dir / "full.hdr").string(), direction_image(16)).ok());
  std::ifstream in((dir / "full.hdr").string(), std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  REQUIRE(load_panorama((dir / "full.hdr").string()).ok());  // run-length scanlines (width 32)
  { std::ofstream((dir / "cut.hdr").string(), std::ios::binary) << bytes.substr(0, bytes.size() / 2); }
  Expected<Panorama> cut = load_panorama((dir / "cut.hdr").string());
  REQUIRE(!cut.ok());
  CHECK(cut.error().rfind((dir / "cut.hdr").string() + ": corrupt HDR: scanline ", 0) == 0);
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/panorama/hdr_rle_timeout.hdr";
  Expected<Panorama> p = load_panorama(found);
  REQUIRE(!p.ok());
  CHECK(p.error().rfind(found + ": ", 0) == 0);
}

TEST_CASE("panorama files: a PNG whose first IDAT chunk is empty gets one line (fuzz_panorama finding)") {
  // stb_image copied the empty chunk to its not yet allocated buffer: memcpy(NULL, p, 0).
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/panorama/png_empty_first_idat.png";
  Expected<Panorama> p = load_panorama(found);
  REQUIRE(!p.ok());
  CHECK(p.error() == found + ": corrupt PNG: the first IDAT chunk is empty");
  // The panorama PNGs this project writes still load (the round trip above), and so does
  // the committed grid.
  CHECK(load_panorama(std::string(RLAB_SOURCE_DIR) + "/assets/panoramas/grid.png").ok());
}

TEST_CASE("panorama files: a PNM header number stb_image would overflow gets one line (fuzz_panorama finding)") {
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/panorama/pnm_header_int_overflow.ppm";
  Expected<Panorama> p = load_panorama(found);
  REQUIRE(!p.ok());
  CHECK(p.error() == found + ": corrupt PNM: a header number has more than 9 digits");
  // Nine digits pass this check (stb_image then refuses the size itself).
  const std::string nine = "P6\n# c\n123456789 2\n255\n";
  Expected<ColorImage> image = decode_linear_image(reinterpret_cast<const unsigned char*>(nine.data()), nine.size(), "nine.ppm");
  REQUIRE(!image.ok());
  CHECK(image.error().find("more than 9 digits") == std::string::npos);
}
