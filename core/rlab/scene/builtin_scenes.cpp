// The built-in scenes. Shading: lecture 8, "Lambertian Shading", "Blinn-Phong Shading",
// "Ambient Shading" (LaValle, Virtual Reality, sec. 7.1). Depth cycles: lecture 8,
// "Depth Cycles" (LaValle Fig. 7.6; Newell, Newell, Sancha 1972). Depth precision:
// Akeley & Su 2006, "Minimum triangle separation for correct z-buffer occlusion".
#include <rlab/scene/builtin_scenes.h>

#include <rlab/scene/procedural.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>

namespace rlab {

namespace {

Mat4 translation(Vec3 t) { return glm::translate(Mat4(1.0f), t); }

int add_material(Scene& s, std::string name, Vec3 d, Vec3 spec = Vec3(0.0f), float x = 32.0f,
                 int texture = -1) {
  Material m;
  m.name = std::move(name);
  m.diffuse = d;
  m.specular = spec;
  m.shininess = x;
  m.diffuse_texture = texture;
  s.materials.push_back(std::move(m));
  return int(s.materials.size()) - 1;
}

void add_mesh(Scene& s, Mesh mesh, std::string name, int material, Mat4 model = Mat4(1.0f)) {
  mesh.name = std::move(name);
  mesh.material = material;
  mesh.model = model;
  s.meshes.push_back(std::move(mesh));
}

Light point_light(Vec3 position, Vec3 intensity) {
  Light l;
  l.type = LightType::point;
  l.position = position;
  l.intensity = intensity;
  return l;
}

Light directional_light(Vec3 direction, Vec3 intensity) {
  Light l;
  l.type = LightType::directional;
  l.direction = glm::normalize(direction);
  l.intensity = intensity;
  return l;
}

// The lecture's shininess sweep: the same d and s, only x changes from sphere to sphere.
constexpr std::array<float, 5> kShininessSweep = {4.0f, 16.0f, 64.0f, 256.0f, 1000.0f};
constexpr float kSweepRadius = 0.8f;
constexpr float kSweepSpacing = 2.0f;  // centre to centre along X
constexpr Vec3 kSweepDiffuse{0.5f};
constexpr Vec3 kSweepSpecular{0.6f};

// The floor under the row: from z = +8 (below the camera's view) to z = -32.
constexpr Vec2 kFloorSize{24.0f, 40.0f};
constexpr float kFloorCenterZ = -12.0f;

// A row of spheres x = 4 ... 1000 resting on y = 0, centred on x = 0.
void add_shininess_row(Scene& s, float z) {
  // 48 x 24: at 960 x 540 the silhouettes (about 55 px in radius) are within 1/8 pixel of
  // the true sphere (tested); 64 x 32 spent 80 % more triangles on a 0.07 px gain.
  Mesh sphere = make_uv_sphere(kSweepRadius, 48, 24);
  for (size_t i = 0; i < kShininessSweep.size(); ++i) {
    float x = (float(i) - 0.5f * float(kShininessSweep.size() - 1)) * kSweepSpacing;
    std::string label = "x=" + std::to_string(int(kShininessSweep[i]));
    int mat = add_material(s, "sphere " + label, kSweepDiffuse, kSweepSpecular, kShininessSweep[i]);
    add_mesh(s, sphere, "sphere " + label, mat, translation({x, kSweepRadius, z}));
  }
}

// Red, green and blue point lights above and in front of the row: every sphere shows three
// highlights, and where two lights reach the floor their colours add (the sum over i).
void add_rgb_lights(Scene& s) {
  constexpr float kI = 0.9f;
  s.lights.push_back(point_light({-4.5f, 4.0f, 3.5f}, {kI, 0.0f, 0.0f}));
  s.lights.push_back(point_light({0.0f, 4.5f, 3.5f}, {0.0f, kI, 0.0f}));
  s.lights.push_back(point_light({4.5f, 4.0f, 3.5f}, {0.0f, 0.0f, kI}));
}

// --- shading ----------------------------------------------------------------------------
Scene scene_shading() {
  Scene s;
  s.name = "shading";
  add_shininess_row(s, 0.0f);
  int floor = add_material(s, "floor", Vec3(0.35f));
  add_mesh(s, make_plane(kFloorSize), "floor", floor, translation({0.0f, 0.0f, kFloorCenterZ}));
  add_rgb_lights(s);
  s.ambient = Vec3(0.04f);
  s.camera = look_at({0.0f, 3.0f, 10.0f}, {0.0f, 0.7f, 0.0f}, {0, 1, 0}, 38.0f, 1.0f, 50.0f);
  return s;
}

// --- cycle ------------------------------------------------------------------------------
// Three long thin triangles ("sticks") along the sides of an equilateral triangle with
// corners P_k on a circle of radius kCycleRadius in the z = 0 plane. Stick k runs from
// P_k (its wide base, far: z = kStickFarZ) to P_{k+1} (its tip, near: z = kStickNearZ),
// extended by kStickOverhang past both corners. Around corner P_{k+1} the tip of stick k
// lies over the base of stick k+1, ~0.6 nearer the eye: 0 over 1, 1 over 2, 2 over 0.
// No order of the three is right, so the painter's algorithm fails whatever its sort key,
// while the triangles never touch in 3D. kStickDepthStep shifts stick k by k * step so
// the sort keys are not all tied.
Scene scene_cycle() {
  constexpr float kCycleRadius = 1.0f;
  constexpr float kStickOverhang = 0.5f;
  constexpr float kStickHalfWidth = 0.35f;  // at the base; the tip is a point
  constexpr float kStickFarZ = -0.5f, kStickNearZ = 0.5f;
  constexpr float kStickDepthStep = 0.04f;
  const Vec3 colors[3] = {{0.9f, 0.22f, 0.18f}, {0.22f, 0.78f, 0.3f}, {0.2f, 0.4f, 0.95f}};

  Scene s;
  s.name = "cycle";
  Vec2 corner[3];
  for (int k = 0; k < 3; ++k) {
    float angle = glm::radians(90.0f + 120.0f * float(k));
    corner[k] = kCycleRadius * Vec2(std::cos(angle), std::sin(angle));
  }
  for (int k = 0; k < 3; ++k) {
    Vec2 from = corner[k], to = corner[(k + 1) % 3];
    Vec2 dir = glm::normalize(to - from), side(-dir.y, dir.x);
    float dz = kStickDepthStep * float(k);
    Vec2 base = from - kStickOverhang * dir, tip = to + kStickOverhang * dir;
    Vec3 a(base - kStickHalfWidth * side, kStickFarZ + dz);
    Vec3 b(base + kStickHalfWidth * side, kStickFarZ + dz);
    Vec3 c(tip, kStickNearZ + dz);
    // Counter-clockwise seen from the eye on +Z.
    if (glm::cross(b - a, c - a).z < 0.0f) std::swap(a, b);
    const char* names[3] = {"stick A", "stick B", "stick C"};
    int mat = add_material(s, names[k], colors[k]);
    add_mesh(s, make_triangle(a, b, c), names[k], mat);
  }
  s.lights.push_back(directional_light({0.0f, 0.0f, -1.0f}, Vec3(0.85f)));
  s.ambient = Vec3(0.15f);
  s.camera = look_at({0.0f, 0.0f, 4.5f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 45.0f, 3.0f, 6.0f);
  return s;
}

// --- intersect --------------------------------------------------------------------------
// Triangle A stands in the z = 0 plane; triangle B leans from behind A at the top
// (z = -1.2) to in front of it at the bottom (z = +1.2), so it pierces A along the segment
// y = -0.05, |x| <= 0.6. No order of the two is right: only a per-pixel test (z-buffer,
// ray casting) draws the crossing line.
Scene scene_intersect() {
  Scene s;
  s.name = "intersect";
  int orange = add_material(s, "upright", {0.95f, 0.55f, 0.15f}, Vec3(0.15f), 32.0f);
  int violet = add_material(s, "leaning", {0.45f, 0.3f, 0.9f}, Vec3(0.15f), 32.0f);
  add_mesh(s, make_triangle({-1.6f, -1.0f, 0.0f}, {1.6f, -1.0f, 0.0f}, {0.0f, 1.4f, 0.0f}),
           "upright", orange);
  add_mesh(s, make_triangle({-1.2f, 1.2f, -1.2f}, {0.0f, -1.3f, 1.2f}, {1.2f, 1.2f, -1.2f}),
           "leaning", violet);
  s.lights.push_back(directional_light({-0.4f, -0.5f, -1.0f}, Vec3(0.85f)));
  s.ambient = Vec3(0.12f);
  s.camera = look_at({1.4f, 1.0f, 5.0f}, {0.0f, 0.05f, 0.0f}, {0, 1, 0}, 45.0f, 2.5f, 8.0f);
  return s;
}

// --- shadow -----------------------------------------------------------------------------
// Lab 02's scene (line of sight): a floor quad (two triangles sharing the diagonal from
// (-2 0 2) to (2 0 -2), through the middle of the image) and two floating triangles
// ("cards") under a directional light from the upper left, each casting a shadow on the
// floor. The left card faces the eye, so a shadow ray from the floor meets its back; the
// right one is turned away (seen from its back), so a shadow ray meets its front. A ray
// caster that culls back faces loses the right card and the left card's shadow; one with
// no shadow-ray offset speckles the floor (acne); one that leaks at shared edges opens
// the diagonal.
Scene scene_shadow() {
  Scene s;
  s.name = "shadow";
  int floor = add_material(s, "floor", {0.8f, 0.8f, 0.78f});
  int facing = add_material(s, "card facing the eye", {0.95f, 0.55f, 0.15f});
  int turned = add_material(s, "card turned away", {0.45f, 0.3f, 0.9f});
  add_mesh(s, make_quad({-2.0f, 0.0f, 2.0f}, {2.0f, 0.0f, 2.0f}, {2.0f, 0.0f, -2.0f}, {-2.0f, 0.0f, -2.0f}), "floor",
           floor);
  // Counter-clockwise seen from the eye (normal up and toward +z).
  add_mesh(s, make_triangle({-1.2f, 0.6f, 0.4f}, {-0.2f, 0.6f, 0.9f}, {-0.6f, 1.3f, -0.4f}), "card facing the eye",
           facing);
  // Clockwise seen from the eye (normal down and toward -z).
  add_mesh(s, make_triangle({0.4f, 0.7f, 0.6f}, {0.9f, 1.4f, -0.5f}, {1.3f, 0.6f, 0.5f}), "card turned away", turned);
  s.lights.push_back(directional_light({0.5f, -1.0f, -0.4f}, Vec3(0.85f)));
  s.ambient = Vec3(0.15f);
  s.camera = look_at({0.3f, 3.0f, 4.5f}, {0.0f, 0.3f, -0.2f}, {0, 1, 0}, 45.0f, 2.5f, 9.0f);
  return s;
}

// --- zfight -----------------------------------------------------------------------------
// Two floors kZfightGap apart, the eye kZfightEyeHeight above them: along every view ray
// the two hits differ by 1e-4 of their eye depth w. The standard window depth
// d = f (w - n) / (w (f - n)) then differs by about (gap / height) n / w, so with the small
// near plane n = 0.02 the difference is ~11 float32 steps (2^-24 near d = 1) at the
// bottom of the image and falls below one step beyond w ~ 34: resolved near the eye,
// z-fighting toward the horizon. Raising n or using reversed-Z cures it.
Scene scene_zfight() {
  using namespace builtin;
  constexpr float kFloorLength = 1510.0f;  // from z = +10 (behind the eye) to z = -1500
  constexpr float kFloorWidth = 3000.0f;
  constexpr float kPitchDegrees = 15.0f;   // horizon in the upper fifth of the image
  Scene s;
  s.name = "zfight";
  int lower = add_material(s, "lower floor", {0.95f, 0.45f, 0.1f});
  int upper = add_material(s, "upper floor", {0.1f, 0.6f, 0.75f});
  Mesh floor = make_plane({kFloorWidth, kFloorLength});
  float z_center = 10.0f - 0.5f * kFloorLength;
  // The lower floor comes first: where the depths round equal, a less-than test keeps it.
  add_mesh(s, floor, "lower floor", lower, translation({0.0f, 0.0f, z_center}));
  add_mesh(s, floor, "upper floor", upper, translation({0.0f, kZfightGap, z_center}));
  s.lights.push_back(directional_light({0.0f, -1.0f, -0.3f}, Vec3(0.8f)));
  s.ambient = Vec3(0.1f);
  Vec3 eye(0.0f, kZfightEyeHeight, 0.0f);
  Vec3 target = eye + Vec3(0.0f, -std::tan(glm::radians(kPitchDegrees)), -1.0f);
  s.camera = look_at(eye, target, {0, 1, 0}, 45.0f, kZfightNear, kZfightFar);
  return s;
}

// --- checker ----------------------------------------------------------------------------
// A floor of 1 m checker squares running 380 m to the horizon: nearest-texel sampling
// aliases into moire where a square is smaller than a pixel, and affine interpolation
// bends the lines that perspective-correct interpolation keeps straight.
Scene scene_checker() {
  using namespace builtin;
  constexpr Vec2 kFloorSize{800.0f, 400.0f};  // metres; 1 m squares
  Scene s;
  s.name = "checker";
  s.textures.push_back(make_checkerboard(kCheckerTextureSize, kCheckerTextureSquares,
                                         Vec3(0.8f), Vec3(0.05f)));
  int floor = add_material(s, "checker floor", Vec3(1.0f), Vec3(0.0f), 32.0f, 0);
  // kFloorSize / (texture squares per tile) tiles give 1 m squares on both axes.
  Vec2 repeat(kCheckerUvRepeat * kFloorSize.x / kFloorSize.y, kCheckerUvRepeat);
  add_mesh(s, make_plane(kFloorSize, repeat, 8), "checker floor", floor,
           translation({0.0f, 0.0f, 20.0f - 0.5f * kFloorSize.y}));
  s.lights.push_back(directional_light({0.3f, -1.0f, -0.5f}, Vec3(0.9f)));
  s.ambient = Vec3(0.1f);
  s.background = Vec3(0.35f, 0.5f, 0.75f);  // sky
  s.camera = look_at({0.0f, 1.6f, 8.0f}, {0.0f, 0.9f, 0.0f}, {0, 1, 0}, 45.0f, 1.0f, 400.0f);
  return s;
}

// --- dense ------------------------------------------------------------------------------
// 131072 triangles of ridged-fbm mountains under a low warm sun and a cool sky fill: for
// the speed benchmarks (rasterizers, brute-force vs BVH ray casting).
// dense:N is the same terrain with as many cells as give about N triangles (2 per cell):
// the scale tests of the renderers (10 million triangles and beyond).
Scene scene_dense_cells(int cells) {
  using namespace builtin;
  constexpr float kTerrainSize = 40.0f, kTerrainHeight = 6.0f;
  Scene s;
  s.name = cells == kDenseCells ? "dense" : "dense:" + std::to_string(2 * int64_t(cells) * cells);
  int rock = add_material(s, "rock", {0.55f, 0.5f, 0.42f}, Vec3(0.08f), 16.0f);
  add_mesh(s, make_noise_terrain(cells, kTerrainSize, kTerrainHeight, kDenseSeed),
           "terrain", rock);
  s.lights.push_back(directional_light({-1.0f, -0.55f, -0.35f}, {1.0f, 0.88f, 0.72f}));
  s.lights.push_back(directional_light({0.6f, -0.8f, 0.5f}, {0.14f, 0.18f, 0.28f}));
  s.ambient = Vec3(0.03f, 0.035f, 0.05f);
  s.background = Vec3(0.3f, 0.42f, 0.6f);
  s.camera = look_at({0.0f, 26.0f, 44.0f}, {0.0f, -2.0f, 0.0f}, {0, 1, 0}, 45.0f, 20.0f, 90.0f);
  return s;
}

Scene scene_dense() { return scene_dense_cells(builtin::kDenseCells); }

// --- showcase ---------------------------------------------------------------------------
// The shininess sweep on a checker floor under red, green and blue lights, and behind it
// a cube pierced by a tilted bar: Lambert + Blinn-Phong + ambient, the multi-light sum,
// texturing, and an interpenetration that only a depth buffer gets right.
Scene scene_showcase() {
  Scene s;
  s.name = "showcase";
  add_shininess_row(s, 0.0f);
  s.textures.push_back(make_checkerboard(256, 8, Vec3(0.55f), Vec3(0.12f)));
  int floor = add_material(s, "checker floor", Vec3(1.0f), Vec3(0.0f), 32.0f, 0);
  // 8 squares per tile, kFloorSize / 8 tiles: 1 m squares.
  add_mesh(s, make_plane(kFloorSize, kFloorSize / 8.0f), "checker floor", floor,
           translation({0.0f, 0.0f, kFloorCenterZ}));
  int cube = add_material(s, "cube", {0.85f, 0.8f, 0.7f}, Vec3(0.3f), 48.0f);
  int bar = add_material(s, "bar", {0.2f, 0.75f, 0.7f}, Vec3(0.3f), 48.0f);
  const Vec3 kPairCenter{0.0f, 1.0f, -5.0f};
  add_mesh(s, make_box(Vec3(2.0f)), "cube", cube, translation(kPairCenter));
  Mat4 bar_model = translation(kPairCenter + Vec3(0.0f, 0.5f, 0.0f)) *
                   glm::rotate(Mat4(1.0f), glm::radians(30.0f), Vec3(0, 1, 0)) *
                   glm::rotate(Mat4(1.0f), glm::radians(25.0f), Vec3(0, 0, 1));
  add_mesh(s, make_box({4.4f, 0.5f, 0.5f}), "bar", bar, bar_model);
  add_rgb_lights(s);
  s.ambient = Vec3(0.05f);
  s.camera = look_at({0.0f, 3.4f, 10.5f}, {0.0f, 0.8f, -1.0f}, {0, 1, 0}, 40.0f, 1.0f, 50.0f);
  return s;
}

// --- simplify ---------------------------------------------------------------------------
// An open terrain patch (a border that must stay where it is) beside a closed sphere (a
// silhouette that must stay round): lab 11 simplifies both to 10 % by quadric-error edge
// collapse.
Scene scene_simplify() {
  using namespace builtin;
  Scene s;
  s.name = "simplify";
  int ground = add_material(s, "terrain", {0.55f, 0.5f, 0.42f}, Vec3(0.08f), 16.0f);
  int ball = add_material(s, "sphere", {0.3f, 0.45f, 0.8f}, Vec3(0.3f), 48.0f);
  add_mesh(s, make_noise_terrain(16, 3.0f, 0.5f, 7u, 4), "terrain patch", ground, translation({-1.5f, 0.0f, 0.0f}));
  add_mesh(s, make_uv_sphere(1.0f, 24, 12), "sphere", ball, translation({1.4f, 0.6f, 0.0f}));
  s.lights.push_back(directional_light({-0.6f, -1.0f, -0.5f}, {1.0f, 0.95f, 0.85f}));
  s.lights.push_back(directional_light({0.7f, -0.4f, 0.6f}, {0.2f, 0.22f, 0.3f}));
  s.ambient = Vec3(0.05f);
  s.background = Vec3(0.3f, 0.42f, 0.6f);
  s.camera = look_at({0.0f, 3.6f, 3.4f}, {0.0f, 0.1f, 0.0f}, {0, 1, 0}, 45.0f, 0.5f, 10.0f);
  return s;
}

struct Entry {
  BuiltinSceneInfo info;
  Scene (*make)();
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> kEntries = {
      {{"showcase",
        "shininess spheres on a checker floor under red/green/blue lights, and a pierced cube: "
        "the first-day overview"},
       scene_showcase},
      {{"shading",
        "spheres with x = 4..1000 (same d, s) under three coloured lights: Lambert vs "
        "Blinn-Phong, ambient L_a, the sum over lights"},
       scene_shading},
      {{"cycle",
        "three triangles overlapping in a depth cycle (A over B over C over A): painter's "
        "algorithm fails for any sort key"},
       scene_cycle},
      {{"intersect",
        "two triangles that pierce each other: only per-pixel depth draws the crossing line"},
       scene_intersect},
      {{"shadow",
        "a floor quad and two floating triangles, one facing the eye and one turned away, under a "
        "directional light: shadow rays, acne, back faces and a shared edge (lab 02)"},
       scene_shadow},
      {{"zfight",
        "two floors 1e-4 of the eye height apart, near = 0.02: float32 depth resolves them "
        "close up and z-fights toward the horizon"},
       scene_zfight},
      {{"checker",
        "checker floor to the horizon: aliasing/moire, and perspective-correct vs affine "
        "texture interpolation"},
       scene_checker},
      {{"dense",
        "131k-triangle fbm terrain under a low sun: the benchmark scene for rasterizers and "
        "ray-casting accelerators (dense:N: the same terrain with about N triangles, e.g. dense:10M)"},
       scene_dense},
      {{"simplify",
        "an open terrain patch beside a closed sphere: quadric-error simplification to 10 %, "
        "its border and silhouette (lab 11)"},
       scene_simplify},
  };
  return kEntries;
}

}  // namespace

const std::vector<BuiltinSceneInfo>& builtin_scenes() {
  static const std::vector<BuiltinSceneInfo> kInfos = [] {
    std::vector<BuiltinSceneInfo> infos;
    for (const Entry& e : entries()) infos.push_back(e.info);
    return infos;
  }();
  return kInfos;
}

static Expected<int> dense_cells(const std::string& name) {
  // "dense:N": N a positive integer, optionally with a k (thousand) or M (million) suffix.
  const std::string text = name.substr(std::strlen(kDenseSizedPrefix));
  size_t digits = 0;
  while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
  const std::string suffix = text.substr(digits);
  const uint64_t scale = suffix.empty() ? 1 : suffix == "k" || suffix == "K" ? 1000 : suffix == "m" || suffix == "M" ? 1000000 : 0;
  auto bad = [&] {
    return make_error("--scene " + name + ": expected dense:N with N triangles from 2 to " +
                      std::to_string(builtin::kMaxDenseTriangles) + " (a plain number, or with k or M: dense:10M)");
  };
  if (digits == 0 || digits > 9 || scale == 0) return bad();
  const uint64_t triangles = std::stoull(text.substr(0, digits)) * scale;
  if (triangles < 2 || triangles > builtin::kMaxDenseTriangles) return bad();
  return std::max(1, int(std::lround(std::sqrt(double(triangles) / 2.0))));
}

Expected<Scene> make_builtin_scene(const std::string& name) {
  for (const Entry& e : entries())
    if (name == e.info.name) return e.make();
  if (name.rfind(kDenseSizedPrefix, 0) == 0) {
    Expected<int> cells = dense_cells(name);
    if (!cells) return make_error(cells.error());
    return scene_dense_cells(*cells);
  }
  std::string names;
  for (const Entry& e : entries()) names += std::string(names.empty() ? "" : ", ") + e.info.name;
  return make_error("unknown built-in scene '" + name + "' (built-in scenes: " + names + ")");
}

}  // namespace rlab
