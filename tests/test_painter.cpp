// Painter's algorithm, depth cycles, Newell-Newell-Sancha and the BSP tree, against ground
// truth: the z-buffer on the same scene and camera, hand-built cycles, areas, orders.
#include "raster_support.h"
#include "test_support.h"

#include <rlab/base/render.h>
#include <rlab/painter/bsp.h>
#include <rlab/painter/depth_cycles.h>
#include <rlab/painter/depth_order.h>
#include <rlab/painter/newell.h>
#include <rlab/painter/painter.h>
#include <rlab/painter/pieces.h>
#include <rlab/raster/barycentric.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <random>

using namespace rlab;
using namespace rlab::painter;

namespace {

// A scene of bare triangles (one mesh each), a light and a camera looking down -Z.
Scene triangle_scene(const std::vector<std::array<Vec3, 3>>& tris, Camera camera) {
  Scene s;
  s.name = "test";
  s.materials.push_back(Material{});
  for (auto& t : tris) s.meshes.push_back(make_triangle(t[0], t[1], t[2]));
  Light l;
  l.type = LightType::directional;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  s.camera = camera;
  return s;
}

// Random triangle soup in the box [-1, 1]^3, edge lengths up to `size` (fixed seed).
Scene random_soup(uint32_t seed, int count, float size) {
  uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  auto uniform = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return float(double(state >> 11) / double(1ull << 53));
  };
  auto in = [&](float lo, float hi) { return lo + (hi - lo) * uniform(); };
  std::vector<std::array<Vec3, 3>> tris;
  for (int i = 0; i < count; ++i) {
    Vec3 c(in(-1, 1), in(-1, 1), in(-1, 1));
    std::array<Vec3, 3> t;
    for (auto& v : t) v = c + size * Vec3(in(-0.5f, 0.5f), in(-0.5f, 0.5f), in(-0.5f, 0.5f));
    tris.push_back(t);
  }
  return triangle_scene(tris, look_at({0.3f, 0.4f, 4.0f}, {0, 0, 0}, {0, 1, 0}, 45.0f, 0.5f, 10.0f));
}

RenderSettings settings_for(const std::string& algo, int w = 320, int h = 180) {
  RenderSettings s;
  s.algorithm = algo;
  s.width = w;
  s.height = h;
  return s;
}

Frame render_ok(const Scene& scene, const RenderSettings& settings) {
  Expected<Frame> f = render(scene, *scene.camera, settings);
  REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
  return std::move(*f);
}

// Hand-built cycle: three sticks, each lying over the next at its tip (as the lecture's
// figure), never touching in 3D.
Scene hand_cycle() {
  std::vector<std::array<Vec3, 3>> tris;
  for (int k = 0; k < 3; ++k) {
    float a0 = glm::radians(90.0f + 120.0f * float(k)), a1 = glm::radians(90.0f + 120.0f * float(k + 1));
    Vec2 from(std::cos(a0), std::sin(a0)), to(std::cos(a1), std::sin(a1));
    Vec2 dir = glm::normalize(to - from), side(-dir.y, dir.x);
    Vec2 base = from - 0.5f * dir, tip = to + 0.5f * dir;
    tris.push_back({Vec3(base - 0.3f * side, -0.5f), Vec3(base + 0.3f * side, -0.5f), Vec3(tip, 0.5f)});
  }
  return triangle_scene(tris, look_at({0, 0, 4.5f}, {0, 0, 0}, {0, 1, 0}, 45.0f, 1.0f, 10.0f));
}

// Hand-built interpenetration: B pierces A.
Scene hand_intersect() {
  return triangle_scene({{Vec3(-1.5f, -1, 0), Vec3(1.5f, -1, 0), Vec3(0, 1.4f, 0)},
                         {Vec3(-1.2f, 1.2f, -1.2f), Vec3(0, -1.3f, 1.2f), Vec3(1.2f, 1.2f, -1.2f)}},
                        look_at({1.4f, 1.0f, 5.0f}, {0, 0, 0}, {0, 1, 0}, 45.0f, 1.0f, 10.0f));
}

std::vector<std::pair<std::string, Scene>> failure_scenes() {
  std::vector<std::pair<std::string, Scene>> out{{"hand cycle", hand_cycle()}, {"hand intersect", hand_intersect()}};
  for (const char* name : {"cycle", "intersect"}) {
    Expected<Scene> s = make_builtin_scene(name);
    if (s) out.push_back({name, std::move(*s)});
    else MESSAGE("built-in scene " << name << " absent: " << s.error());
  }
  return out;
}

ProjectedTriangle project_exact(const Piece& piece, const Camera& camera, int width, int height) {
  glm::dmat4 vp(projection_matrix(camera, float(width) / float(height), DepthConvention::standard) *
                view_matrix(camera));
  ProjectedTriangle t;
  for (int i = 0; i < 3; ++i) {
    glm::dvec4 c = vp * glm::dvec4(glm::dvec3(piece.p[i]), 1.0);
    REQUIRE(c.w > 0.0);
    t.x[i] = (c.x / c.w + 1.0) * 0.5 * width;
    t.y[i] = (1.0 - c.y / c.w) * 0.5 * height;
    t.inv_w[i] = 1.0 / c.w;
  }
  t.min_x = std::min({t.x[0], t.x[1], t.x[2]});
  t.max_x = std::max({t.x[0], t.x[1], t.x[2]});
  t.min_y = std::min({t.y[0], t.y[1], t.y[2]});
  t.max_y = std::max({t.y[0], t.y[1], t.y[2]});
  return t;
}

void check_exact(const std::string& label, const Frame& f) {
  INFO(label);
  INFO("covered " << f.extra.at("covered_pixels") << ", equal depth " << f.extra.at("equal_depth_pixels")
                  << ", edge " << f.extra.at("edge_pixels") << ", crossing " << f.extra.at("crossing_pixels"));
  CHECK(f.extra.at("covered_pixels") > 0);
  CHECK(f.extra.at("wrong_pixels") == 0);
  // Pixels whose coverage moved by a split vertex's rounding and sub-pixel snapping: a
  // sliver of ~1/512 px along split edges, never more than 0.2% of the covered pixels
  // (the bunny at 640x360, triangles of 1-2 pixels, is the worst case: ~0.1%).
  CHECK(f.extra.at("edge_pixels") <= 2e-3 * f.extra.at("covered_pixels"));
  CHECK(f.extra.at("crossing_pixels") <= 1e-3 * f.extra.at("covered_pixels"));
}

}  // namespace

TEST_CASE("painter: sort_descending is a stable radix sort on floats") {
  std::vector<float> keys{1.0f, -2.0f, 3.5f, 1.0f, 0.0f, -0.0f, -7.25f, 3.5f, 1e30f, -1e-30f};
  std::vector<uint32_t> order = sort_descending(keys);
  REQUIRE(order.size() == keys.size());
  for (size_t i = 1; i < order.size(); ++i) {
    CHECK(keys[order[i - 1]] >= keys[order[i]]);
    if (keys[order[i - 1]] == keys[order[i]] && std::signbit(keys[order[i - 1]]) == std::signbit(keys[order[i]]))
      CHECK(order[i - 1] < order[i]);
  }
  CHECK(order.front() == 8);
  CHECK(order.back() == 6);
}

TEST_CASE("painter: the radix sort equals a stable comparison sort, for every digit layout") {
  // The sort takes only the bits in which the keys differ, in 0 to 3 digits of up to 12
  // bits. Each key set below needs a different layout: mixed signs with signed zeros and
  // ties (32 bits: 3 x 11), one mesh's depths in [1, 2) (23 bits: 2 x 12), a narrow band
  // (14 bits: 2 x 7), a few neighbours (1 digit), all equal (none), and none at all.
  auto rank = [](float f) {  // ascending with f: the order sort_descending inverts
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
  };
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, 999);
  std::uniform_real_distribution<float> unit(1.0f, 2.0f);
  std::vector<std::vector<float>> sets(6);
  for (int i = 0; i < 100000; ++i) {
    const int r = pick(rng);
    sets[0].push_back(r < 50 ? 0.0f : r < 100 ? -0.0f : float(r % 200 - 100) * (r % 3 == 0 ? 1e-20f : 0.37f));
    sets[1].push_back(unit(rng));
    sets[2].push_back(std::nextafter(1.5f, 2.0f) + float(r % 200) * 0x1p-17f);
  }
  for (int i = 0; i < 500; ++i) sets[3].push_back(1.0f + float(pick(rng) % 9) * 0x1p-23f);
  sets[4].assign(300, 2.5f);
  // Odd counts: each pass splits its input into two halves of n / 2 and n - n / 2 keys.
  sets.push_back(std::vector<float>(sets[0].begin(), sets[0].end() - 1));
  sets.push_back(std::vector<float>(sets[1].begin(), sets[1].begin() + 7777));
  sets.push_back(std::vector<float>(sets[3].begin(), sets[3].begin() + 1));
  for (size_t k = 0; k < sets.size(); ++k) {
    const std::vector<float>& keys = sets[k];
    std::vector<uint32_t> expected(keys.size());
    std::iota(expected.begin(), expected.end(), 0u);
    std::stable_sort(expected.begin(), expected.end(),
                     [&](uint32_t a, uint32_t b) { return rank(keys[a]) > rank(keys[b]); });
    CAPTURE(k);
    CHECK(sort_descending(keys) == expected);
  }
}

TEST_CASE("painter: the radix sort of more keys than a packed word can index") {
  // Two 12-bit digits pack the high digit and the index in one word for up to 2^20 keys;
  // beyond, the sort keeps them in two arrays. Either way: keys non-increasing, ties in
  // index order, every index once. Keys in [1, 2) (23 bits, 2 x 12), a fifth of them tied.
  const size_t n = (size_t(1) << 20) + 3;
  std::vector<float> keys(n);
  for (size_t i = 0; i < n; ++i)
    keys[i] = i % 5 == 0 ? 1.5f : 1.0f + float((i * 7919u) & 0x7fffffu) * 0x1p-23f;
  const std::vector<uint32_t> order = sort_descending(keys);
  REQUIRE(order.size() == n);
  std::vector<char> seen(n, 0);
  bool sorted = true, stable = true, permutation = true;
  for (size_t j = 0; j < n; ++j) {
    permutation &= order[j] < n && !seen[order[j]];
    if (order[j] < n) seen[order[j]] = 1;
    if (j == 0) continue;
    sorted &= keys[order[j - 1]] >= keys[order[j]];
    if (keys[order[j - 1]] == keys[order[j]]) stable &= order[j - 1] < order[j];
  }
  CHECK(permutation);
  CHECK(sorted);
  CHECK(stable);
}

TEST_CASE("painter: depth and barycentrics equal the z-buffer's where both show a triangle") {
  // The painter writes some triangles' attributes per fragment and resolves the others'
  // once per pixel (rasterize.cpp, kDeferAreaBack/Front); both use the z-buffer's float
  // operations, so where the painter and the z-buffer show the same triangle every bit
  // agrees. showcase at this size has both kinds: the floor and the cube's faces cover
  // thousands of pixels, the spheres' facets a few.
  auto scene = make_builtin_scene("showcase");
  REQUIRE(scene);
  RenderSettings s = settings_for("painter", 480, 270);
  s.depth = DepthFormat::unorm24;
  const raster::ScreenGeometry g = raster::project_triangles(flatten(*scene), *scene->camera, s);
  int large = 0, small = 0;
  for (const raster::ScreenTriangle& t : g.triangles) {
    const int64_t box = int64_t(t.max_x - t.min_x + 1) * (t.max_y - t.min_y + 1);
    large += box >= 1000;
    small += box <= 16;
  }
  CHECK(large >= 4);
  CHECK(small >= 1000);
  const Frame p = render_ok(*scene, s);
  s.algorithm = "zbuffer";
  const Frame z = render_ok(*scene, s);
  size_t same = 0, depth_differs = 0, bary_differs = 0;
  for (size_t i = 0; i < z.ids.pixels.size(); ++i) {
    if (z.ids.pixels[i] == kBackgroundId || p.ids.pixels[i] != z.ids.pixels[i]) continue;
    ++same;
    depth_differs += p.depth.pixels[i] != z.depth.pixels[i];
    bary_differs += p.bary.pixels[i] != z.bary.pixels[i];
  }
  CHECK(same > 80000);  // of 129,600 pixels
  CHECK(depth_differs == 0);
  CHECK(bary_differs == 0);
  // The covered pixels are counted at their first paint: they are the pixels not left
  // to the background.
  const auto covered = std::count_if(p.ids.pixels.begin(), p.ids.pixels.end(),
                                     [](uint32_t id) { return id != kBackgroundId; });
  CHECK(p.counters.pixels_covered == uint64_t(covered));
  CHECK(z.counters.pixels_covered == 0);  // counted by the painters only
}

TEST_CASE("painter: naive painter fails on every depth cycle and interpenetration, every sort key") {
  for (auto& [name, scene] : failure_scenes()) {
    for (PainterSort sort : {PainterSort::farthest, PainterSort::nearest, PainterSort::centroid}) {
      RenderSettings s = settings_for("painter");
      s.painter_sort = sort;
      Frame f = render_ok(scene, s);
      INFO(name << " sort " << to_string(sort));
      CHECK(f.extra.at("wrong_pixels") > 0);
      CHECK(f.extra.at("cycles") == 1);
      CHECK(f.maps.count("cycles") == 1);
      CHECK(f.maps.count("overdraw") == 1);
    }
  }
}

TEST_CASE("painter: the cycle detector finds the three sticks and the piercing pair") {
  for (auto& [name, cycle_scene] : failure_scenes()) {
    INFO(name);
    // Every triangle of these scenes is in the cycle; a backdrop quad behind them all,
    // covering the left half of the view, is not: the mask must leave it out.
    const Camera cam = *cycle_scene.camera;
    const WorldGeometry cycle_world = flatten(cycle_scene);
    const Vec3 forward = cam.orientation * Vec3(0, 0, -1), right = cam.orientation * Vec3(1, 0, 0),
               up = cam.orientation * Vec3(0, 1, 0);
    float farthest = 0.0f;
    for (Vec3 p : cycle_world.positions) farthest = std::max(farthest, glm::dot(p - cam.position, forward));
    const float d = std::min(farthest + 0.5f, 0.5f * (farthest + cam.far_plane));
    REQUIRE(d > farthest + 0.1f);
    const float hh = 2.0f * d * std::tan(glm::radians(cam.fov_y_degrees) * 0.5f), hw = 2.0f * hh;
    auto at = [&](float x, float y) { return cam.position + d * forward + x * right + y * up; };
    Scene scene = cycle_scene;
    scene.meshes.push_back(make_quad(at(-hw, -hh), at(0, -hh), at(0, hh), at(-hw, hh)));
    const uint32_t backdrop_first = uint32_t(cycle_world.triangles.size());

    WorldGeometry world = flatten(scene);
    RenderSettings s = settings_for("painter");
    raster::ScreenGeometry g = raster::project_triangles(world, *scene.camera, s);
    CycleReport r = find_depth_cycles(g, 0);
    REQUIRE(r.cycles.size() == 1);
    const bool pierce = name.find("intersect") != std::string::npos;
    CHECK(r.cycles[0].triangles.size() == (pierce ? 2u : 3u));
    CHECK(r.cycles[0].cycle.size() == (pierce ? 2u : 3u));
    CHECK(r.interpenetrating.size() == (pierce ? 1u : 0u));
    CHECK(r.triangles_in_cycles == r.cycles[0].triangles.size());
    for (uint32_t t : r.cycles[0].triangles) CHECK(t < backdrop_first);
    // The witness cycle: each triangle behind the next where they overlap.
    const auto& c = r.cycles[0].cycle;
    for (size_t i = 0; i < c.size(); ++i) {
      Overlap o = compare_overlap(projected(g.triangles[c[i]]), projected(g.triangles[c[(i + 1) % c.size()]]));
      CHECK((o == Overlap::a_behind_b || o == Overlap::crossing));
    }
    // The mask marks exactly the pixels the cycle's triangles cover, not the backdrop's.
    DepthImage mask = cycle_mask(g, r, s);
    Frame z, cycle_only;
    raster::rasterize(g, {}, z);
    raster::rasterize(raster::project_triangles(cycle_world, cam, s), {}, cycle_only);
    size_t backdrop_only = 0;
    for (size_t i = 0; i < mask.pixels.size(); ++i) {
      CHECK(mask.pixels[i] == (cycle_only.ids.pixels[i] == kBackgroundId ? 0.0f : 1.0f));
      backdrop_only += z.ids.pixels[i] >= backdrop_first && z.ids.pixels[i] != kBackgroundId &&
                       cycle_only.ids.pixels[i] == kBackgroundId;
    }
    CHECK(backdrop_only > 1000);  // the backdrop shows, and there the mask is 0
  }
}

TEST_CASE("painter: no cycle in a scene that has a depth order") {
  // Three stacked parallel quads: an order exists; the naive painter gets it right.
  Scene s = triangle_scene({{Vec3(-1, -1, -1), Vec3(1, -1, -1), Vec3(0, 1, -1)},
                            {Vec3(-1, -0.5f, 0), Vec3(1, -0.5f, 0), Vec3(0, 1.5f, 0)},
                            {Vec3(-1, -1.5f, 1), Vec3(1, -1.5f, 1), Vec3(0, 0.5f, 1)}},
                           look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 45.0f, 1.0f, 10.0f));
  Frame f = render_ok(s, settings_for("painter"));
  CHECK(f.extra.at("cycles") == 0);
  CHECK(f.extra.at("wrong_pixels") == 0);
  CHECK(f.extra.at("overlapping_pairs") == 3);
  // Overdraw: the map sums to the pixels written and the ratio is above 1 (they overlap).
  double sum = 0;
  for (float v : f.maps.at("overdraw").pixels) sum += v;
  CHECK(sum == double(f.counters.depth_passed));
  CHECK(f.extra.at("overdraw_ratio") > 1.0);
}

TEST_CASE("painter: bsp and newell have zero wrong pixels on cycles and interpenetration") {
  for (auto& [name, scene] : failure_scenes())
    for (const char* algo : {"painter-bsp", "painter-newell"}) {
      Frame f = render_ok(scene, settings_for(algo, 640, 360));
      check_exact(name + " " + algo, f);
      CHECK(f.extra.at("cycles") == 1);  // the scene still has its cycle: the painter split it
    }
}

TEST_CASE("painter: bsp and newell match the z-buffer on random soups") {
  for (uint32_t seed : {1u, 2u, 3u, 4u, 5u}) {
    Scene scene = random_soup(seed, seed == 5 ? 2000 : 300, seed == 5 ? 0.3f : 0.8f);
    for (const char* algo : {"painter-bsp", "painter-newell"}) {
      Frame f = render_ok(scene, settings_for(algo));
      check_exact("seed " + std::to_string(seed) + " " + algo, f);
    }
    Frame naive = render_ok(scene, settings_for("painter"));
    CHECK(naive.extra.at("cycles") > 0);  // dense soups are full of cycles
    CHECK(naive.extra.at("wrong_pixels") > 0);
  }
}

TEST_CASE("painter: bsp back-to-front traversal is a valid order on random soups") {
  for (uint32_t seed : {11u, 12u, 13u}) {
    Scene scene = random_soup(seed, 200, 0.8f);
    WorldGeometry world = flatten(scene);
    for (BspSplitter splitter : {BspSplitter::heuristic, BspSplitter::random}) {
      BspOptions o;
      o.splitter = splitter;
      Expected<BspTree> tree = build_bsp(world, o);
      REQUIRE(tree.ok());
      std::vector<uint32_t> order = back_to_front(*tree, scene.camera->position);
      REQUIRE(order.size() == tree->pieces.size());
      // Project the pieces (ids are piece indices here) and check every overlapping pair.
      RenderSettings s = settings_for("painter-bsp");
      std::vector<ProjectedTriangle> tris;
      std::vector<uint32_t> position_of_piece(order.size());
      for (uint32_t k = 0; k < order.size(); ++k) position_of_piece[order[k]] = k;
      // Exact projection in double (no snapping: snapped slivers can overlap where the
      // exact pieces only touch). The soup lies wholly in front of the near plane.
      std::vector<uint32_t> position, source;
      for (uint32_t k = 0; k < tree->pieces.size(); ++k) {
        tris.push_back(project_exact(tree->pieces[k], *scene.camera, s.width, s.height));
        position.push_back(position_of_piece[k]);
        source.push_back(tree->pieces[k].source);
      }
      // Pieces of one triangle are coplanar: any order.
      std::vector<OverlapPair> pairs;
      for (const OverlapPair& p : overlapping_pairs(tris, s.width, s.height, 0))
        if (source[p.a] != source[p.b]) pairs.push_back(p);
      CHECK(pairs.size() > 100);
      CHECK(order_violations(pairs, position) == 0);
      // The unsplit soup has violations in any order: its cycles need the splits.
      CHECK(tree->split_triangles > 0);
    }
  }
}

TEST_CASE("painter: split pieces cover exactly their source triangle") {
  Scene scene = random_soup(21, 400, 0.9f);
  WorldGeometry world = flatten(scene);
  Expected<BspTree> tree = build_bsp(world);
  REQUIRE(tree.ok());
  std::vector<double> area(world.triangles.size(), 0.0);
  for (const Piece& p : tree->pieces) {
    area[p.source] += piece_area(p);
    // Each corner is where its barycentrics say, inside the source triangle.
    const glm::uvec3 t = world.triangles[p.source];
    for (int i = 0; i < 3; ++i) {
      Vec3 b = p.bary[i];
      CHECK(b.x >= -1e-5f);
      CHECK(b.y >= -1e-5f);
      CHECK(b.z >= -1e-5f);
      CHECK(std::abs(b.x + b.y + b.z - 1.0f) < 1e-5f);
      Vec3 q = b.x * world.positions[t.x] + b.y * world.positions[t.y] + b.z * world.positions[t.z];
      CHECK(glm::length(q - p.p[i]) < 1e-5f);
    }
    // Same winding as the source.
    Vec3 n_src = glm::cross(world.positions[t.y] - world.positions[t.x], world.positions[t.z] - world.positions[t.x]);
    Vec3 n = glm::cross(p.p[1] - p.p[0], p.p[2] - p.p[0]);
    if (glm::length(n) > 1e-6f) CHECK(glm::dot(n, n_src) > 0.0f);
  }
  const std::vector<Piece> sources = pieces_from_world(world);
  for (size_t t = 0; t < world.triangles.size(); ++t)
    CHECK(std::abs(area[t] - piece_area(sources[t])) <= 1e-5 * piece_area(sources[t]) + 1e-9);
  // Every source triangle is in the tree, and split_triangles counts exactly those cut
  // into two or more pieces.
  std::vector<size_t> pieces_of(world.triangles.size(), 0);
  for (const Piece& p : tree->pieces) pieces_of[p.source]++;
  size_t split = 0, missing = 0;
  for (size_t c : pieces_of) {
    split += c > 1;
    missing += c == 0;
  }
  CHECK(missing == 0);
  CHECK(tree->input_triangles == world.triangles.size());
  CHECK(split == tree->split_triangles);
  CHECK(tree->split_triangles > 0);
  CHECK(tree->pieces.size() > world.triangles.size());

  // One cut by hand: a right triangle cut by x = 0.25 gives a triangle of area
  // 0.25 * 0.25 / 2 on the left... of its hypotenuse: here the unit right triangle
  // (0,0) (1,0) (0,1) cut at x = 0.5: left part area 0.375, right part 0.125.
  Piece unit{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}, 0};
  std::vector<Piece> f, b;
  CHECK(split_piece(unit, Plane{{1, 0, 0}, 0.5}, 1e-9, f, b) == 3);
  double af = 0, ab = 0;
  for (auto& p : f) af += piece_area(p);
  for (auto& p : b) ab += piece_area(p);
  CHECK(af == doctest::Approx(0.125));
  CHECK(ab == doctest::Approx(0.375));
  // Through a vertex: two triangles of equal area.
  f.clear();
  b.clear();
  CHECK(split_piece(unit, Plane{glm::normalize(glm::dvec3(1, -1, 0)), 0.0}, 1e-9, f, b) == 2);
  REQUIRE(f.size() == 1);
  REQUIRE(b.size() == 1);
  CHECK(piece_area(f[0]) == doctest::Approx(0.25));
  CHECK(piece_area(b[0]) == doctest::Approx(0.25));
}

TEST_CASE("painter: bsp heuristic vs random splitter, and the traversal visits every piece once") {
  Scene scene = random_soup(31, 1500, 0.25f);
  WorldGeometry world = flatten(scene);
  BspOptions h, r;
  r.splitter = BspSplitter::random;
  Expected<BspTree> th = build_bsp(world, h), tr = build_bsp(world, r);
  REQUIRE(th.ok());
  REQUIRE(tr.ok());
  MESSAGE("heuristic: " << th->pieces.size() << " pieces, depth " << th->depth << "; random: "
                        << tr->pieces.size() << " pieces, depth " << tr->depth);
  CHECK(th->pieces.size() <= tr->pieces.size());
  for (const BspTree* t : {&*th, &*tr}) {
    std::vector<uint32_t> order = back_to_front(*t, {0, 0, 4});
    std::vector<int> seen(t->pieces.size(), 0);
    for (uint32_t k : order) seen[k]++;
    for (int v : seen) CHECK(v == 1);
  }
  // A convex surface: every triangle plane leaves all others on one side. The axis-plane
  // candidates keep the tree shallow (a pure autopartition would have depth n).
  Scene sphere;
  sphere.materials.push_back(Material{});
  sphere.meshes.push_back(make_uv_sphere(1.0f, 64, 32));
  WorldGeometry ws = flatten(sphere);
  Expected<BspTree> ts = build_bsp(ws);
  REQUIRE(ts.ok());
  CHECK(ts->depth < int(ws.triangles.size()) / 4);  // a chain would be 4,032 deep
  BspOptions pure;
  pure.axis_planes = false;
  Expected<BspTree> tp = build_bsp(ws, pure);
  REQUIRE(tp.ok());
  CHECK(tp->splits == 0);  // no polygon plane of a convex surface cuts another polygon
  CHECK(tp->depth > ts->depth);
}

TEST_CASE("painter: guards name the limit") {
  WorldGeometry world;
  world.positions = {Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  world.triangles.assign(kMaxBspTriangles + 1, glm::uvec3(0, 1, 2));
  world.triangle_material.assign(world.triangles.size(), 0);
  Expected<BspTree> t = build_bsp(world);
  REQUIRE(!t.ok());
  CHECK(t.error().find("2,097,152") != std::string::npos);
  CHECK(t.error().find("kMaxBspTriangles") != std::string::npos);

  WorldGeometry soup = flatten(random_soup(41, 500, 0.8f));
  BspOptions o;
  o.max_pieces = 600;
  Expected<BspTree> small = build_bsp(soup, o);
  REQUIRE(!small.ok());
  CHECK(small.error().find("600") != std::string::npos);
  CHECK(small.error().find("kMaxBspPieces") != std::string::npos);
}

TEST_CASE("painter: degenerate, sliver, coplanar and near-plane triangles never crash") {
  std::vector<std::array<Vec3, 3>> tris{
      {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)},           // a point
      {Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)},          // collinear
      {Vec3(-1, -1, 0.1f), Vec3(1, 1, 0.1f), Vec3(1, 1.00001f, 0.1f)},  // sliver
      {Vec3(-1, -1, -0.2f), Vec3(1, -1, -0.2f), Vec3(0, 1, -0.2f)},     // coplanar pair,
      {Vec3(-0.5f, -1, -0.2f), Vec3(1.5f, -1, -0.2f), Vec3(0.5f, 1, -0.2f)},  // overlapping
      {Vec3(-1, -1, -0.2f), Vec3(1, -1, -0.2f), Vec3(0, 1, -0.2f)},     // an exact duplicate
      {Vec3(-3, -2, 3.5f), Vec3(3, -2, 3.5f), Vec3(0, -1.2f, -2)},  // crosses the near plane
      {Vec3(-3, -1, 6), Vec3(3, -1, 6), Vec3(0, 1, 5.5f)},      // behind the eye
      {Vec3(0.4f, 0.3f, 4.0f), Vec3(0.6f, 0.3f, 4.0f), Vec3(0.5f, 0.5f, 4.0f)},  // at the near plane
  };
  Scene scene = triangle_scene(tris, look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 60.0f, 1.0f, 20.0f));
  for (const char* algo : {"painter", "painter-bsp", "painter-newell"})
    for (bool cull : {false, true}) {
      RenderSettings s = settings_for(algo);
      s.cull_backfaces = cull;
      Frame f = render_ok(scene, s);
      INFO(std::string(algo) << " cull " << cull);
      // Ground truth for every painter, the naive one too: whatever the order, the union of
      // the drawn triangles is the z-buffer's, pixel for pixel.
      RenderSettings zs = settings_for("zbuffer");
      zs.cull_backfaces = cull;
      const Frame z = render_ok(scene, zs);
      size_t coverage_differs = 0, painted = 0;
      for (size_t i = 0; i < z.ids.pixels.size(); ++i) {
        coverage_differs += (z.ids.pixels[i] == kBackgroundId) != (f.ids.pixels[i] == kBackgroundId);
        painted += f.ids.pixels[i] != kBackgroundId;
      }
      CHECK(painted > 0);
      CHECK(coverage_differs == 0);
      if (std::string(algo) != "painter") {
        CHECK(f.extra.at("wrong_pixels") == 0);
        CHECK(f.extra.at("equal_depth_pixels") > 0);  // the coplanar overlap and the duplicate
      }
    }
  // Only degenerate triangles: a single leaf.
  WorldGeometry w = flatten(triangle_scene({tris[0], tris[1]}, Camera{}));
  Expected<BspTree> t = build_bsp(w);
  REQUIRE(t.ok());
  CHECK(t->nodes.size() == 1);
  CHECK(t->pieces.size() == 2);
  // Empty scene.
  Expected<BspTree> e = build_bsp(WorldGeometry{});
  REQUIRE(e.ok());
  CHECK(back_to_front(*e, Vec3(0)).empty());
}

TEST_CASE("painter: depth_order is the stable sort of depth_keys, for every digit layout") {
  // depth_order computes the keys as the radix sort's bits in its own pass; its order must
  // be a stable comparison sort of depth_keys by decreasing key. Layouts: a soup seen from
  // outside (positive depths), the same soup from its centre (mixed signs: three digits), a
  // plane facing the camera (every key equal: no digit), and no triangles.
  const WorldGeometry soup = flatten(random_soup(11, 3001, 0.5f));
  WorldGeometry plane;
  for (int i = 0; i < 40; ++i) {
    const float x = float(i % 8), y = float(i / 8);
    const uint32_t v = uint32_t(plane.positions.size());
    plane.positions.insert(plane.positions.end(),
                           {Vec3(x, y, -3), Vec3(x + 1, y, -3), Vec3(x, y + 1, -3)});
    plane.triangles.push_back({v, v + 1, v + 2});
  }
  const Camera outside = look_at({0.3f, 0.4f, 4.0f}, {0, 0, 0});
  const Camera centre = look_at({0.05f, -0.02f, 0.01f}, {1, 0.2f, 0.3f});
  const Camera facing = look_at({0, 0, 0}, {0, 0, -1});
  struct Case {
    const WorldGeometry& world;
    Camera camera;
  };
  const WorldGeometry none;
  for (const Case& c :
       {Case{soup, outside}, Case{soup, centre}, Case{plane, facing}, Case{none, facing}}) {
    for (PainterSort sort : {PainterSort::farthest, PainterSort::nearest, PainterSort::centroid}) {
      const std::vector<float> keys = depth_keys(c.world, c.camera, sort, 1);
      std::vector<uint32_t> expected(keys.size());
      std::iota(expected.begin(), expected.end(), 0u);
      auto rank = [](float f) {  // ascending with f, -0 below +0 (as the radix sort orders them)
        uint32_t u;
        std::memcpy(&u, &f, 4);
        return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
      };
      std::stable_sort(expected.begin(), expected.end(),
                       [&](uint32_t a, uint32_t b) { return rank(keys[a]) > rank(keys[b]); });
      CAPTURE(int(sort));
      CHECK(depth_order(c.world, c.camera, sort) == expected);
    }
  }
  // The layouts are the ones named: mixed signs from the centre, one key on the plane.
  const std::vector<float> mixed = depth_keys(soup, centre, PainterSort::centroid, 1);
  CHECK(*std::min_element(mixed.begin(), mixed.end()) < 0.0f);
  CHECK(*std::max_element(mixed.begin(), mixed.end()) > 0.0f);
  const std::vector<float> flat = depth_keys(plane, facing, PainterSort::farthest, 1);
  CHECK(std::all_of(flat.begin(), flat.end(), [&](float k) { return k == flat[0]; }));
}

TEST_CASE("painter: keys from the scene equal the flattened world's, and so does the plan") {
  // The scene overload of plan_painter sorts while flatten runs, from positions it
  // transforms itself: its keys and its plan must be exactly the world overload's. showcase
  // has several meshes, each with its own model matrix, and random_soup ties and crossings.
  std::vector<Scene> scenes = {random_soup(7, 300, 0.6f)};
  auto showcase = make_builtin_scene("showcase");
  REQUIRE(showcase);
  scenes.push_back(*showcase);
  for (const Scene& scene : scenes) {
    const Camera camera = scene.camera ? *scene.camera : framing_camera(scene);
    const WorldGeometry flat = flatten(scene);
    for (PainterSort sort : {PainterSort::farthest, PainterSort::nearest, PainterSort::centroid}) {
      const std::vector<float> a = depth_keys(scene, camera, sort), b = depth_keys(flat, camera, sort);
      REQUIRE(a.size() == b.size());
      CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
      CHECK(depth_order(scene, camera, sort) == sort_descending(a));
      for (int threads : {1, 2}) {
        RenderSettings s = settings_for("painter");
        s.painter_sort = sort;
        s.threads = threads;
        WorldGeometry world;
        const PainterPlan from_scene = plan_painter(scene, camera, s, world);
        const PainterPlan from_world = plan_painter(flat, camera, s);
        CHECK(world.positions == flat.positions);
        CHECK(world.triangles == flat.triangles);
        REQUIRE(from_scene.geometry.triangles.size() == from_world.geometry.triangles.size());
        bool same = true;
        for (size_t i = 0; i < from_scene.geometry.triangles.size(); ++i)
          same = same && test::same_screen_triangle(from_scene.geometry.triangles[i], from_world.geometry.triangles[i]);
        CHECK(same);
        CHECK(from_scene.order == from_world.order);
      }
    }
  }
}

TEST_CASE("painter: an identity model's keys skip the matrix and stay the world's, signed zeros included") {
  // depth_keys(scene) and depth_order(scene) read an identity model's positions as p + 0
  // instead of world_position(I, p): the claim is that the two are the same bits (-0 -> +0,
  // everything else as is), so the keys equal the flattened world's. Coordinates that test
  // it: signed zeros, subnormals, the extremes of float's range, a camera on the axes.
  const float values[] = {0.0f, -0.0f, 1e-40f, -1e-40f, 1.0f, -2.5f, 3.4e38f, -3.4e38f, 1e-30f};
  std::vector<Vec3> points;
  for (float x : values)
    for (float y : values)
      for (float z : values) points.push_back({x, y, z});
  size_t different = 0;
  for (const Vec3& p : points) {
    const Vec3 a = world_position(Mat4(1.0f), p), b = p + Vec3(0.0f);
    different += std::memcmp(&a, &b, sizeof a) != 0;
  }
  CHECK(different == 0);
  // A mesh through the origin with -0 coordinates, seen along an axis (keys of exactly
  // 0 and -0 where the sum of the products is zero).
  Scene scene;
  Mesh m;
  m.name = "signed-zeros";
  // (Vertex 5 seen down -z: (-0 0) + (-0 0) + (+0 -1) sums to -0 from the raw position, to +0
  // from world_position's; triangle 4 has only zero depths, 5 first.)
  m.positions = {{-0.0f, 0.0f, -0.0f}, {1.0f, -0.0f, 0.0f}, {-0.0f, 1.0f, -0.0f},
                 {0.0f, -0.0f, 1.0f},  {-1.0f, -0.0f, -0.0f}, {-0.0f, -0.0f, 0.0f}};
  m.indices = {0, 1, 2, 0, 2, 3, 0, 3, 4, 1, 3, 4, 5, 1, 2};
  scene.meshes.push_back(m);
  Camera camera;  // looking down -z
  camera.position = {0.0f, 0.0f, 0.0f};
  const WorldGeometry flat = flatten(scene);
  for (PainterSort sort : {PainterSort::farthest, PainterSort::nearest, PainterSort::centroid}) {
    const std::vector<float> a = depth_keys(scene, camera, sort), b = depth_keys(flat, camera, sort, 1);
    REQUIRE(a.size() == b.size());
    CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
    CHECK(depth_order(scene, camera, sort) == depth_order(flat, camera, sort));
  }
}

TEST_CASE("painter: output does not depend on the thread count") {
  Scene scene = random_soup(51, 400, 0.6f);
  for (const char* algo : {"painter", "painter-bsp", "painter-newell"}) {
    RenderSettings a = settings_for(algo), b = settings_for(algo);
    a.threads = 1;
    b.threads = 2;
    Frame fa = render_ok(scene, a), fb = render_ok(scene, b);
    CHECK(fa.ids.pixels == fb.ids.pixels);
    CHECK(fa.depth.pixels == fb.depth.pixels);
    CHECK(fa.extra.at("cycles") == fb.extra.at("cycles"));
  }
}

TEST_CASE("painter: the course's meshes match the z-buffer with bsp and newell") {
  for (const char* file : {"spot.glb", "cow.glb", "fandisk.glb", "stanford-bunny.glb"}) {
    std::string path = test::asset_model(file);
    Expected<Scene> scene = load_scene_file(path);
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
    Camera camera = scene->camera ? *scene->camera : framing_camera(*scene);
    Expected<Frame> z = render(*scene, camera, settings_for("zbuffer", 640, 360));
    REQUIRE_MESSAGE(z.ok(), (z.ok() ? "" : z.error()));
    for (const char* algo : {"painter-bsp", "painter-newell", "painter"}) {
      RenderSettings s = settings_for(algo, 640, 360);
      Expected<Frame> f = render(*scene, camera, s);
      REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
      size_t coverage_differs = 0, painted = 0;
      for (size_t i = 0; i < z->ids.pixels.size(); ++i) {
        coverage_differs += (z->ids.pixels[i] == kBackgroundId) != (f->ids.pixels[i] == kBackgroundId);
        painted += f->ids.pixels[i] != kBackgroundId;
      }
      MESSAGE(std::string(file) << " " << std::string(algo) << ": wrong " << f->extra.at("wrong_pixels") << ", equal depth "
                   << f->extra.at("equal_depth_pixels") << ", edge " << f->extra.at("edge_pixels")
                   << " of " << f->extra.at("covered_pixels") << ", cycles " << f->extra.at("cycles")
                   << ", coverage differs from the z-buffer's on " << coverage_differs << " px");
      if (std::string(algo) != "painter") {
        check_exact(std::string(file) + " " + algo, *f);
      } else {
        // The naive painter draws the same triangles, unsplit, in another order: whatever
        // the order, the union of its pixels is the z-buffer's, pixel for pixel.
        INFO(file);
        CHECK(painted > 1000);
        CHECK(coverage_differs == 0);
      }
    }
  }
}

namespace {

// The naive painter written the plainest way, as a second algorithm for the rasterizer's:
// every screen triangle in the plan's order, every pixel centre of its box tested with
// the edge functions and the top-left rule, and every fragment inside and within [0, 1]
// in depth written over what was there (id, depth, perspective-correct barycentrics),
// with the float operations pipeline.h and rasterize.cpp specify (lambda_i = E_i / area2,
// z = sum lambda_i z_i, b = sum (lambda_i / w_i) bary_i / sum lambda_i / w_i). Float32
// depth, edge functions, perspective interpolation: the defaults.
struct PlainPainter {
  std::vector<uint32_t> ids;
  std::vector<float> depth;
  std::vector<Vec2> bary;
  uint64_t fragments = 0;
};

PlainPainter paint_plainly(const raster::ScreenGeometry& g, const std::vector<uint32_t>& order) {
  const int w = g.width, h = g.height;
  PlainPainter p{std::vector<uint32_t>(size_t(w) * h, kBackgroundId), std::vector<float>(size_t(w) * h, 1.0f),
                 std::vector<Vec2>(size_t(w) * h, Vec2(0.0f)), 0};
  constexpr int64_t S = raster::kSubpixelScale;
  for (uint32_t k : order) {
    const raster::ScreenTriangle& t = g.triangles[k];
    for (int y = t.min_y; y <= t.max_y; ++y)
      for (int x = t.min_x; x <= t.max_x; ++x) {
        int64_t e[3];
        bool inside = true;
        for (int i = 0; i < 3; ++i) {
          const int a = (i + 1) % 3, b = (i + 2) % 3;
          e[i] = edge_function(t.x[a], t.y[a], t.x[b], t.y[b], int64_t(x) * S + S / 2, int64_t(y) * S + S / 2);
          inside = inside && e[i] + (is_top_left_edge(t.x[a], t.y[a], t.x[b], t.y[b]) ? 0 : -1) >= 0;
        }
        if (!inside) continue;
        const Vec3 lambda = Vec3(float(e[0]), float(e[1]), float(e[2])) * (1.0f / float(t.area2));
        const float z = lambda.x * t.z[0] + lambda.y * t.z[1] + lambda.z * t.z[2];
        if (!(z >= 0.0f && z <= 1.0f)) continue;
        Vec3 v = lambda * Vec3(t.inv_w[0], t.inv_w[1], t.inv_w[2]);
        v /= v.x + v.y + v.z;
        const Vec3 b = v.x * t.bary[0] + v.y * t.bary[1] + v.z * t.bary[2];
        const size_t i = size_t(y) * size_t(w) + size_t(x);
        p.ids[i] = t.id;
        p.depth[i] = z;
        p.bary[i] = {b.y, b.z};
        p.fragments++;
      }
  }
  return p;
}

}  // namespace

TEST_CASE("painter: the draw equals the plainest painter bit for bit, large and small triangles") {
  // The rasterizer writes some triangles' fragments directly and defers the others' (large
  // front faces, all but the smallest back faces) to a resolve over the columns its band's
  // deferred triangles span (rasterize.cpp): every pixel must end up as if each fragment
  // had been written in turn. Heights that are not a multiple of the 16-row bands, meshes
  // off the screen's edges (showcase's floor), large triangles (suzanne, showcase) and
  // small ones (the bunny), one and two threads.
  struct Case {
    std::string name;
    int width, height;
  };
  for (const Case& c : {Case{"showcase", 333, 187}, Case{"suzanne.glb", 301, 170}, Case{"fandisk.glb", 640, 361},
                        Case{"stanford-bunny.glb", 800, 451}}) {
    Expected<Scene> scene = c.name == "showcase" ? make_builtin_scene(c.name) : load_scene_file(test::asset_model(c.name));
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
    const Camera camera = scene->camera ? *scene->camera : framing_camera(*scene);
    for (int threads : {1, 2}) {
      INFO(c.name << " at " << c.width << "x" << c.height << ", threads " << threads);
      RenderSettings s = settings_for("painter", c.width, c.height);
      s.threads = threads;
      const PainterPlan plan = plan_painter(flatten(*scene), camera, s);
      // Both paths are taken: triangles that defer (back faces of 16 box pixels or more,
      // front faces of 1024) and triangles written directly.
      int64_t deferring = 0, direct = 0;
      for (const raster::ScreenTriangle& t : plan.geometry.triangles) {
        const int64_t box = int64_t(t.max_x - t.min_x + 1) * (t.max_y - t.min_y + 1);
        (box >= (t.front_facing ? 1024 : 16) ? deferring : direct)++;
      }
      CHECK(deferring >= 4);
      CHECK(direct >= 4);
      const Frame f = draw_in_order(plan.geometry, plan.order, s);
      const PlainPainter p = paint_plainly(plan.geometry, plan.order);
      size_t ids_differ = 0, depth_differs = 0, bary_differs = 0, painted = 0;
      for (size_t i = 0; i < p.ids.size(); ++i) {
        ids_differ += f.ids.pixels[i] != p.ids[i];
        depth_differs += std::memcmp(&f.depth.pixels[i], &p.depth[i], sizeof(float)) != 0;
        bary_differs += std::memcmp(&f.bary.pixels[i], &p.bary[i], sizeof(Vec2)) != 0;
        painted += p.ids[i] != kBackgroundId;
      }
      CHECK(painted > 1000);
      CHECK(ids_differ == 0);
      CHECK(depth_differs == 0);
      CHECK(bary_differs == 0);
      // Every fragment counted, deferred or not; the covered pixels at their first paint.
      CHECK(f.counters.depth_passed == p.fragments);
      CHECK(f.counters.pixels_covered == painted);
    }
  }
}
