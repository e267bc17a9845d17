// Built-in scenes and procedural generators: every scene builds and validates, and each
// scene really has the property it is built to teach (checked geometrically, in double
// precision, independently of the renderers).
#include <rlab/base/render.h>
#include <rlab/raycast/raycast.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene.h>
#include "test_support.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <vector>

using namespace rlab;

namespace {

using DVec3 = glm::dvec3;

constexpr int kImageWidth = 1920, kImageHeight = 1080;  // 16:9
constexpr double kAspect = double(kImageWidth) / double(kImageHeight);

Scene build(const std::string& name) {
  Expected<Scene> s = make_builtin_scene(name);
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? std::string() : s.error()));
  return std::move(s).value();
}

struct Triangle {
  DVec3 a, b, c;
};

Triangle world_triangle(const WorldGeometry& w, size_t t) {
  glm::uvec3 i = w.triangles[t];
  return {DVec3(w.positions[i.x]), DVec3(w.positions[i.y]), DVec3(w.positions[i.z])};
}

// Moller-Trumbore in double: the ray parameter of the hit of o + t d with the triangle.
std::optional<double> intersect(DVec3 o, DVec3 d, const Triangle& tri) {
  DVec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a;
  DVec3 p = glm::cross(d, e2);
  double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-14) return std::nullopt;
  DVec3 s = o - tri.a;
  double u = glm::dot(s, p) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  DVec3 q = glm::cross(s, e1);
  double v = glm::dot(d, q) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  return glm::dot(e2, q) / det;
}

// Where the segment p q crosses the triangle, if it does.
std::optional<DVec3> segment_hit(DVec3 p, DVec3 q, const Triangle& tri) {
  std::optional<double> t = intersect(p, q - p, tri);
  if (!t || *t < 0.0 || *t > 1.0) return std::nullopt;
  return p + *t * (q - p);
}

// All points where an edge of one triangle crosses the other (for non-coplanar triangles,
// they intersect exactly when this is non-empty).
std::vector<DVec3> edge_crossings(const Triangle& s, const Triangle& t) {
  std::vector<DVec3> hits;
  for (auto [x, y] : {std::pair{&s, &t}, std::pair{&t, &s}}) {
    const DVec3 v[3] = {x->a, x->b, x->c};
    for (int e = 0; e < 3; ++e)
      if (auto h = segment_hit(v[e], v[(e + 1) % 3], *y)) hits.push_back(*h);
  }
  return hits;
}

// The scene camera's frame in double precision.
struct CameraFrame {
  DVec3 eye, forward, up, right;
  double tan_half_fov, near_plane, far_plane;
};

CameraFrame frame_of(const Camera& c) {
  return {DVec3(c.position),           DVec3(camera_forward(c)),
          DVec3(camera_up(c)),         DVec3(camera_right(c)),
          std::tan(glm::radians(double(c.fov_y_degrees)) / 2.0),
          double(c.near_plane),        double(c.far_plane)};
}

// Direction (not normalised) of the ray through the centre of pixel (x, y).
DVec3 pixel_ray(const CameraFrame& f, double x, double y) {
  double ndc_x = 2.0 * (x + 0.5) / kImageWidth - 1.0;
  double ndc_y = 1.0 - 2.0 * (y + 0.5) / kImageHeight;
  return f.forward + ndc_x * f.tan_half_fov * kAspect * f.right + ndc_y * f.tan_half_fov * f.up;
}

double eye_depth(const CameraFrame& f, DVec3 p) { return glm::dot(p - f.eye, f.forward); }

// NDC x, y of a point in front of the camera.
glm::dvec2 project(const CameraFrame& f, DVec3 p) {
  double w = eye_depth(f, p);
  return {glm::dot(p - f.eye, f.right) / (w * f.tan_half_fov * kAspect),
          glm::dot(p - f.eye, f.up) / (w * f.tan_half_fov)};
}

// Standard window depth, camera.h: d = f (w - n) / (w (f - n)).
double window_depth(const CameraFrame& f, double w) {
  return f.far_plane * (w - f.near_plane) / (w * (f.far_plane - f.near_plane));
}

// The float32 spacing at the float nearest to d.
double float_step(double d) {
  float x = float(d);
  return double(std::nextafter(x, 2.0f)) - double(x);
}

double area(const Triangle& t) { return 0.5 * glm::length(glm::cross(t.b - t.a, t.c - t.a)); }

}  // namespace

TEST_CASE("builtin scenes: every listed scene builds, validates and sets its camera") {
  const auto& list = builtin_scenes();
  REQUIRE(list.size() >= 7);
  std::set<std::string> names;
  for (const BuiltinSceneInfo& info : list) {
    CAPTURE(info.name);
    names.insert(info.name);
    CHECK(std::strlen(info.description) > 20);
    CHECK(std::strchr(info.description, '\n') == nullptr);
    Scene s = build(info.name);
    Status st = validate(s);
    CHECK_MESSAGE(st.ok(), (st.ok() ? std::string() : st.error()));
    CHECK(s.name == info.name);
    CHECK(!s.meshes.empty());
    CHECK(!s.materials.empty());
    CHECK(!s.lights.empty());
    CHECK(s.ambient.x + s.ambient.y + s.ambient.z > 0.0f);
    REQUIRE(s.camera.has_value());
    CameraFrame f = frame_of(*s.camera);
    CHECK(f.near_plane > 0.0);
    CHECK(f.far_plane > f.near_plane);

    // Tight far plane: no more than twice the deepest vertex; nothing visible clipped.
    WorldGeometry w = flatten(s);
    double max_depth = 0.0;
    for (Vec3 p : w.positions) {
      double depth = eye_depth(f, DVec3(p));
      max_depth = std::max(max_depth, depth);
      if (depth <= 0.0) continue;
      glm::dvec2 ndc = project(f, DVec3(p));
      if (std::abs(ndc.x) <= 1.0 && std::abs(ndc.y) <= 1.0) {
        CHECK(depth >= f.near_plane);
        CHECK(depth <= f.far_plane);
      }
    }
    CHECK(f.far_plane <= 2.0 * max_depth);
    // The scene is in view: the centre of its bounds projects into the image.
    glm::dvec2 c = project(f, DVec3(w.bounds.center()));
    CHECK(eye_depth(f, DVec3(w.bounds.center())) > 0.0);
    CHECK(std::abs(c.x) < 1.0);
    CHECK(std::abs(c.y) < 1.0);
  }
  CHECK(names.size() == list.size());
  for (const char* required :
       {"shading", "cycle", "intersect", "zfight", "checker", "dense", kDefaultSceneName})
    CHECK(names.count(required) == 1);
  CHECK(std::string(list.front().name) == kDefaultSceneName);
}

TEST_CASE("builtin scenes: an unknown name is an error listing the names") {
  Expected<Scene> s = make_builtin_scene("no-such-scene");
  REQUIRE(!s.ok());
  CHECK(s.error().find("no-such-scene") != std::string::npos);
  for (const BuiltinSceneInfo& info : builtin_scenes())
    CHECK(s.error().find(info.name) != std::string::npos);
}

TEST_CASE("builtin scenes: shading has the shininess sweep with equal d and s") {
  Scene s = build("shading");
  std::vector<float> x;
  for (const Mesh& m : s.meshes) {
    const Material& mat = s.materials[size_t(m.material)];
    if (mat.specular.x > 0.0f) {
      x.push_back(mat.shininess);
      CHECK(mat.diffuse == s.materials[size_t(s.meshes[0].material)].diffuse);
      CHECK(mat.specular == s.materials[size_t(s.meshes[0].material)].specular);
    }
  }
  CHECK(x == std::vector<float>{4, 16, 64, 256, 1000});
  REQUIRE(s.lights.size() == 3);
  // Red, green, blue: each light has one non-zero channel, a different one.
  std::set<int> channels;
  for (const Light& l : s.lights)
    for (int c = 0; c < 3; ++c)
      if (l.intensity[c] > 0.0f) channels.insert(c);
  CHECK(channels.size() == 3);
}

TEST_CASE("builtin scenes: cycle is a 3-cycle that defeats every painter sort key") {
  Scene s = build("cycle");
  WorldGeometry w = flatten(s);
  REQUIRE(w.triangles.size() == 3);
  CameraFrame f = frame_of(*s.camera);
  Triangle tri[3] = {world_triangle(w, 0), world_triangle(w, 1), world_triangle(w, 2)};

  // No two triangles touch in 3D, and all face the eye (counter-clockwise on screen).
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) CHECK(edge_crossings(tri[i], tri[j]).empty());
    DVec3 n = glm::cross(tri[i].b - tri[i].a, tri[i].c - tri[i].a);
    CHECK(glm::dot(n, f.eye - tri[i].a) > 0.0);
  }

  // Ray-cast a pixel grid: front[i][j] counts the pixels where both are hit and i is nearer.
  constexpr int kStep = 4;  // every 4th pixel of 1920 x 1080
  int front[3][3] = {};
  for (int y = 0; y < kImageHeight; y += kStep)
    for (int x = 0; x < kImageWidth; x += kStep) {
      DVec3 d = pixel_ray(f, x, y);
      std::optional<double> t[3];
      for (int i = 0; i < 3; ++i) t[i] = intersect(f.eye, d, tri[i]);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          if (i != j && t[i] && t[j] && *t[i] < *t[j]) ++front[i][j];
    }
  // Each pair overlaps (in a region of real size) and one is in front everywhere there.
  bool in_front[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      CAPTURE(i);
      CAPTURE(j);
      CHECK(front[i][j] + front[j][i] >= 100);
      CHECK((front[i][j] == 0 || front[j][i] == 0));
      in_front[i][j] = front[i][j] > 0;
      in_front[j][i] = front[j][i] > 0;
    }
  MESSAGE("cycle overlaps (pixels / 16): A over B " << front[0][1] << ", B over C "
                                                   << front[1][2] << ", C over A " << front[2][0]);
  // A over B over C over A.
  CHECK(in_front[0][1]);
  CHECK(in_front[1][2]);
  CHECK(in_front[2][0]);

  // Painter's algorithm: sort by a camera-space z key from far to near, draw in that order;
  // where two overlap the later one stays. Every key must contradict some relation.
  Mat4 view = view_matrix(*s.camera);
  auto z_of = [&](DVec3 p) { return double((view * Vec4(Vec3(p), 1.0f)).z); };
  enum Key { farthest_vertex, nearest_vertex, centroid };
  for (Key key : {farthest_vertex, nearest_vertex, centroid}) {
    CAPTURE(int(key));
    double k[3];
    for (int i = 0; i < 3; ++i) {
      double za = z_of(tri[i].a), zb = z_of(tri[i].b), zc = z_of(tri[i].c);
      k[i] = key == farthest_vertex ? std::min({za, zb, zc})
             : key == nearest_vertex ? std::max({za, zb, zc})
                                     : (za + zb + zc) / 3.0;
    }
    std::array<int, 3> order = {0, 1, 2};  // far (most negative z) first
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return k[a] < k[b]; });
    bool contradicted = false;
    for (int earlier = 0; earlier < 3; ++earlier)
      for (int later = earlier + 1; later < 3; ++later)
        if (in_front[order[earlier]][order[later]]) contradicted = true;  // later paints over
    CHECK(contradicted);
  }
}

TEST_CASE("builtin scenes: intersect has two triangles crossing along a visible segment") {
  Scene s = build("intersect");
  WorldGeometry w = flatten(s);
  REQUIRE(w.triangles.size() == 2);
  REQUIRE(w.triangle_material[0] != w.triangle_material[1]);
  CHECK(s.materials[w.triangle_material[0]].diffuse != s.materials[w.triangle_material[1]].diffuse);
  std::vector<DVec3> hits = edge_crossings(world_triangle(w, 0), world_triangle(w, 1));
  REQUIRE(hits.size() >= 2);
  CameraFrame f = frame_of(*s.camera);
  double longest = 0.0;
  for (const DVec3& a : hits) {
    glm::dvec2 ndc = project(f, a);
    CHECK(std::abs(ndc.x) < 1.0);
    CHECK(std::abs(ndc.y) < 1.0);
    CHECK(eye_depth(f, a) > f.near_plane);
    CHECK(eye_depth(f, a) < f.far_plane);
    for (const DVec3& b : hits) longest = std::max(longest, glm::length(a - b));
  }
  CHECK(longest == doctest::Approx(1.2).epsilon(1e-4));  // the designed crossing |x| <= 0.6
}

TEST_CASE("builtin scenes: zfight floors are resolved near the eye and fight far away") {
  Scene s = build("zfight");
  REQUIRE(s.meshes.size() == 2);
  WorldGeometry w = flatten(s);
  // The two floors: horizontal, builtin::kZfightGap apart.
  double y[2];
  for (int m = 0; m < 2; ++m) {
    Triangle t = world_triangle(w, size_t(2 * m));
    y[m] = t.a.y;
    CHECK(t.b.y == t.a.y);
    CHECK(t.c.y == t.a.y);
  }
  double gap = y[1] - y[0];
  CHECK(gap == doctest::Approx(builtin::kZfightGap).epsilon(1e-3));
  CameraFrame f = frame_of(*s.camera);
  CHECK(f.eye.y == doctest::Approx(builtin::kZfightEyeHeight));
  CHECK(gap / f.eye.y == doctest::Approx(1e-4).epsilon(1e-3));
  CHECK(f.near_plane == doctest::Approx(builtin::kZfightNear));

  // Along a view ray, the window depths of the two hits in float32 steps.
  auto steps_apart = [&](DVec3 d, double* w_lower) {
    double t_lower = (y[0] - f.eye.y) / d.y, t_upper = (y[1] - f.eye.y) / d.y;
    double wl = eye_depth(f, f.eye + t_lower * d), wu = eye_depth(f, f.eye + t_upper * d);
    *w_lower = wl;
    double dl = window_depth(f, wl), du = window_depth(f, wu);
    CHECK(du < dl);  // the upper floor is nearer
    return (dl - du) / float_step(dl);
  };
  // Near: the bottom-centre pixel. Well over the few steps a rasterizer's interpolation
  // loses, so the upper floor wins cleanly there.
  double w_near = 0.0;
  double near_steps = steps_apart(pixel_ray(f, kImageWidth / 2, kImageHeight - 1), &w_near);
  CHECK(w_near > f.near_plane);
  CHECK(near_steps >= 8.0);
  // Far: the floor 600 m ahead is in view, within the far plane and on both floors, and
  // the two depths are less than half a float32 step apart: they round to the same value.
  DVec3 far_point(0.0, y[0], -600.0);
  glm::dvec2 ndc = project(f, far_point);
  CHECK(std::abs(ndc.y) < 1.0);
  CHECK(w.bounds.lo.z < far_point.z);
  double w_far = 0.0;
  double far_steps = steps_apart(far_point - f.eye, &w_far);
  CHECK(w_far < f.far_plane);
  CHECK(far_steps < 0.5);
  MESSAGE("zfight: " << near_steps << " float32 steps apart at w = " << w_near << ", "
                     << far_steps << " at w = " << w_far);
}

TEST_CASE("builtin scenes: checker has the procedural texture with the squares it claims") {
  Scene s = build("checker");
  REQUIRE(s.meshes.size() == 1);
  const Material& mat = s.materials[size_t(s.meshes[0].material)];
  REQUIRE(mat.diffuse_texture >= 0);
  const Texture& tex = s.textures[size_t(mat.diffuse_texture)];
  REQUIRE(tex.texels.width == builtin::kCheckerTextureSize);
  REQUIRE(tex.texels.height == builtin::kCheckerTextureSize);
  // Sample every texel: within a square uniform, neighbouring squares differ.
  const int cell = builtin::kCheckerTextureSize / builtin::kCheckerTextureSquares;
  Vec3 first = tex.texels.at(0, 0);
  Vec3 other = tex.texels.at(cell, 0);
  CHECK(first != other);
  for (int y = 0; y < tex.texels.height; ++y)
    for (int x = 0; x < tex.texels.width; ++x) {
      bool even = (x / cell + y / cell) % 2 == 0;
      if (tex.texels.at(x, y) != (even ? first : other)) {
        FAIL_CHECK("texel " << x << "," << y << " breaks the checker pattern");
        x = y = 1 << 20;
      }
    }
  // The floor's uvs repeat the tile kCheckerUvRepeat times along its depth: square size 1 m.
  const Mesh& floor = s.meshes[0];
  Aabb uv, pos;
  for (size_t i = 0; i < floor.positions.size(); ++i) {
    uv.extend(Vec3(floor.uvs[i], 0.0f));
    pos.extend(floor.positions[i]);
  }
  CHECK(uv.extent().y == doctest::Approx(builtin::kCheckerUvRepeat));
  double squares_deep = double(uv.extent().y) * builtin::kCheckerTextureSquares;
  double squares_wide = double(uv.extent().x) * builtin::kCheckerTextureSquares;
  CHECK(squares_deep >= 100.0);
  CHECK(pos.extent().z / squares_deep == doctest::Approx(1.0));
  CHECK(pos.extent().x / squares_wide == doctest::Approx(1.0));
}

TEST_CASE("builtin scenes: dense has >= 100k triangles and is deterministic") {
  Scene a = build("dense"), b = build("dense");
  CHECK(triangle_count(a) >= 100000);
  REQUIRE(a.meshes.size() == b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    REQUIRE(a.meshes[m].positions.size() == b.meshes[m].positions.size());
    CHECK(std::memcmp(a.meshes[m].positions.data(), b.meshes[m].positions.data(),
                      a.meshes[m].positions.size() * sizeof(Vec3)) == 0);
    CHECK(a.meshes[m].indices == b.meshes[m].indices);
  }
  // The seed matters and the relief is real (not a flat grid).
  Mesh other = make_noise_terrain(builtin::kDenseCells, 40.0f, 6.0f, builtin::kDenseSeed + 1);
  CHECK(other.positions != a.meshes[0].positions);
  Aabb box;
  for (Vec3 p : a.meshes[0].positions) box.extend(p);
  CHECK(box.extent().y > 2.0f);
}

TEST_CASE("procedural: uv sphere normals are unit and outward, area near 4 pi r^2") {
  constexpr float kRadius = 1.5f;
  constexpr int kSegments = 64, kRings = 32;
  Mesh m = make_uv_sphere(kRadius, kSegments, kRings);
  REQUIRE(m.normals.size() == m.positions.size());
  REQUIRE(m.uvs.size() == m.positions.size());
  CHECK(m.indices.size() == size_t(3 * 2 * kSegments * (kRings - 1)));
  for (size_t i = 0; i < m.positions.size(); ++i) {
    CHECK(glm::length(m.normals[i]) == doctest::Approx(1.0).epsilon(1e-6));
    CHECK(glm::length(m.positions[i]) == doctest::Approx(kRadius).epsilon(1e-6));
    CHECK(glm::dot(m.normals[i], m.positions[i] / kRadius) == doctest::Approx(1.0).epsilon(1e-5));
  }
  // Every face is counter-clockwise seen from outside, and the area is bounded: the mesh
  // is inscribed (convex inside the sphere, so A <= 4 pi r^2), and projecting a face at
  // distance h from the centre onto the sphere magnifies area by at most (r / h)^2, so
  // A >= 4 pi r^2 (h_min / r)^2.
  double total = 0.0, h_min = kRadius;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    Triangle tri{DVec3(m.positions[m.indices[t]]), DVec3(m.positions[m.indices[t + 1]]),
                 DVec3(m.positions[m.indices[t + 2]])};
    DVec3 n = glm::cross(tri.b - tri.a, tri.c - tri.a);
    REQUIRE(glm::length(n) > 0.0);
    CHECK(glm::dot(n, tri.a + tri.b + tri.c) > 0.0);
    h_min = std::min(h_min, glm::dot(glm::normalize(n), tri.a));
    total += area(tri);
  }
  double sphere = 4.0 * M_PI * double(kRadius) * kRadius;
  double lower = sphere * (h_min / kRadius) * (h_min / kRadius);
  MESSAGE("uv sphere area " << total << ", bounds [" << lower << ", " << sphere << "]");
  CHECK(total <= sphere);
  CHECK(total >= lower);
  CHECK(total / sphere > 0.99);  // the bound above is ~1% at 64 x 32
}

TEST_CASE("procedural: plane, box and triangle winding, normals and uvs") {
  Mesh plane = make_plane({4.0f, 2.0f}, {8.0f, 4.0f}, 3);
  CHECK(plane.indices.size() == 3 * 2 * 9);
  for (Vec3 n : plane.normals) CHECK(n == Vec3(0, 1, 0));
  for (size_t t = 0; t < plane.indices.size(); t += 3) {
    Vec3 a = plane.positions[plane.indices[t]], b = plane.positions[plane.indices[t + 1]],
         c = plane.positions[plane.indices[t + 2]];
    CHECK(glm::cross(b - a, c - a).y > 0.0f);
  }
  // uv (0, 0) at the (-X, -Z) corner, uv_repeat at (+X, +Z).
  for (size_t i = 0; i < plane.positions.size(); ++i) {
    CHECK(plane.uvs[i].x == doctest::Approx((plane.positions[i].x + 2.0f) / 4.0f * 8.0f));
    CHECK(plane.uvs[i].y == doctest::Approx((plane.positions[i].z + 1.0f) / 2.0f * 4.0f));
  }

  Mesh box = make_box({1.0f, 2.0f, 3.0f});
  CHECK(box.indices.size() == 36);
  double box_area = 0.0;
  for (size_t t = 0; t < box.indices.size(); t += 3) {
    Triangle tri{DVec3(box.positions[box.indices[t]]), DVec3(box.positions[box.indices[t + 1]]),
                 DVec3(box.positions[box.indices[t + 2]])};
    DVec3 n = glm::normalize(glm::cross(tri.b - tri.a, tri.c - tri.a));
    CHECK(glm::dot(n, tri.a + tri.b + tri.c) > 0.0);  // outward
    CHECK(glm::length(n - DVec3(box.normals[box.indices[t]])) < 1e-6);
    box_area += area(tri);
  }
  CHECK(box_area == doctest::Approx(2.0 * (1 * 2 + 2 * 3 + 3 * 1)));

  Mesh tri = make_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  CHECK(tri.normals[0] == Vec3(0, 0, 1));
}

TEST_CASE("procedural: checkerboard and uv test pattern texels") {
  Texture t = make_checkerboard(64, 4, Vec3(1.0f), Vec3(0.0f));
  REQUIRE(t.texels.width == 64);
  CHECK(t.texels.at(0, 0) == Vec3(1.0f));
  CHECK(t.texels.at(15, 15) == Vec3(1.0f));
  CHECK(t.texels.at(16, 0) == Vec3(0.0f));
  CHECK(t.texels.at(0, 16) == Vec3(0.0f));
  CHECK(t.texels.at(16, 16) == Vec3(1.0f));
  CHECK(t.texels.at(63, 63) == Vec3(1.0f));  // cell (3, 3): even

  Texture uv = make_uv_test_pattern(256);
  REQUIRE(uv.texels.width == 256);
  CHECK(uv.texels.at(10, 10) == Vec3(1.0f));  // the uv (0, 0) marker cell
  Vec3 c = uv.texels.at(200, 100);             // red = u, green = v at the texel centre
  CHECK(c.x == doctest::Approx(200.5 / 256));
  CHECK(c.y == doctest::Approx(100.5 / 256));
  CHECK(uv.texels.at(32, 100).x < 0.1f);  // a grid line
}

TEST_CASE("builtin scenes: the sweep spheres are tessellated within 1/8 pixel at 960x540") {
  // Model no more than the scene needs: a uv sphere of S segments lies inside the true
  // sphere, by at most the sagitta R (1 - cos(pi / S)) pixels at a silhouette of R pixels.
  // showcase is rasterized at the default size and each pixel centre's coverage by a
  // sphere's triangles is compared with the analytic ray-sphere test (the renderer's
  // primary ray, solved in double): the pixels that disagree must fit in a band of 1/8
  // pixel along the silhouette, perimeter / 8 (48 segments: about 27 of 43 allowed; 32
  // segments would give about 61).
  Scene s = build("showcase");
  RenderSettings settings;  // 960 x 540
  auto frame = render(s, *s.camera, settings);
  REQUIRE(frame);
  const WorldGeometry world = flatten(s);
  const rc::PrimaryRays rays = rc::primary_rays(effective_camera(*s.camera, settings), settings.width, settings.height);
  int spheres = 0;
  for (const Mesh& m : s.meshes) {
    if (m.name.rfind("sphere", 0) != 0) continue;
    ++spheres;
    const glm::dvec3 centre = glm::dvec3(m.model * Vec4(0, 0, 0, 1));
    double radius = 0;
    for (const Vec3& p : m.positions) radius = std::max(radius, double(glm::length(p)));
    int inside = 0, missed = 0, extra = 0;
    for (int y = 0; y < settings.height; ++y)
      for (int x = 0; x < settings.width; ++x) {
        const rc::Ray ray = rc::primary_ray(rays, float(x) + 0.5f, float(y) + 0.5f);
        const glm::dvec3 o = glm::dvec3(ray.origin) - centre, d = glm::dvec3(ray.direction);
        const double b = glm::dot(o, d), c = glm::dot(o, o) - radius * radius;
        const bool hit = b * b - glm::dot(d, d) * c >= 0.0 && b < 0.0;
        const uint32_t id = frame->ids.at(x, y);
        const bool covered = id != kBackgroundId && int(world.triangle_material[id]) == m.material;
        inside += hit;
        missed += hit && !covered;
        extra += covered && !hit;
      }
    const double perimeter = 2.0 * std::sqrt(kPi * inside);
    CAPTURE(m.name);
    MESSAGE(m.name << ": " << inside << " px, silhouette " << perimeter << " px, " << missed
                   << " missed, " << extra << " outside the sphere");
    CHECK(inside > 5000);
    CHECK(missed <= perimeter / 8.0);
    CHECK(extra <= 2);  // inscribed: only rounding at the silhouette can cover a pixel outside
  }
  CHECK(spheres == 5);
}

TEST_CASE("flatten: meshes concatenated in world space, indices offset, materials per triangle") {
  // Hand-computed: mesh A (one triangle, normals and uvs given) moved by (1, 2, 3); mesh B (a
  // quad, no normals: computed, area-weighted, +z for its counter-clockwise faces; no uvs:
  // zero) stretched by 2 along x, material 1, its indices offset by A's three vertices.
  Scene s;
  Mesh a;
  a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  a.normals = {{0, 0, 2}, {0, 0, 1}, {0, 3, 0}};  // not unit: flatten normalises
  a.uvs = {{0, 0}, {1, 0}, {0, 1}};
  a.indices = {0, 1, 2};
  a.model = Mat4(1.0f);
  a.model[3] = Vec4(1, 2, 3, 1);
  Mesh b;
  b.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  b.indices = {0, 1, 2, 0, 2, 3};
  b.material = 1;
  b.model = Mat4(1.0f);
  b.model[0][0] = 2.0f;
  s.meshes = {a, b};
  const WorldGeometry w = flatten(s);
  REQUIRE(w.positions.size() == 7);
  REQUIRE(w.normals.size() == 7);
  REQUIRE(w.uvs.size() == 7);
  REQUIRE(w.triangles.size() == 3);
  REQUIRE(w.triangle_material.size() == 3);
  const std::vector<Vec3> positions = {{1, 2, 3}, {2, 2, 3}, {1, 3, 3}, {0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  for (size_t i = 0; i < positions.size(); ++i) CHECK(w.positions[i] == positions[i]);
  CHECK(w.normals[0] == Vec3(0, 0, 1));
  CHECK(w.normals[2] == Vec3(0, 1, 0));
  for (size_t i = 3; i < 7; ++i) {
    CHECK(w.normals[i] == Vec3(0, 0, 1));
    CHECK(w.uvs[i] == Vec2(0, 0));
  }
  CHECK(w.uvs[1] == Vec2(1, 0));
  CHECK(w.triangles[0] == glm::uvec3(0, 1, 2));
  CHECK(w.triangles[1] == glm::uvec3(3, 4, 5));
  CHECK(w.triangles[2] == glm::uvec3(3, 5, 6));
  CHECK(w.triangle_material == std::vector<uint32_t>{0, 1, 1});
  CHECK(w.bounds.lo == Vec3(0, 0, 0));
  CHECK(w.bounds.hi == Vec3(2, 3, 3));
}

TEST_CASE("builtin scenes: dense:N is the dense terrain with about N triangles") {
  // 2 * round(sqrt(N / 2))^2 triangles: 5000 -> 50 cells a side, 5000; 7k -> 59, 6962.
  Scene a = build("dense:5000");
  CHECK(triangle_count(a) == 5000);
  CHECK(a.name == "dense:5000");
  CHECK(validate(a).ok());
  CHECK(triangle_count(build("dense:7k")) == 2 * 59 * 59);
  // The same terrain, camera and lights as dense, only finer.
  Scene d = build("dense");
  CHECK(triangle_count(d) == 2 * size_t(builtin::kDenseCells) * builtin::kDenseCells);
  CHECK(a.lights.size() == d.lights.size());
  REQUIRE(a.camera.has_value());
  CHECK(a.camera->position == d.camera->position);
  CHECK(a.meshes[0].positions.front() == d.meshes[0].positions.front());  // the same corner
  for (const char* bad : {"dense:", "dense:0", "dense:1", "dense:x", "dense:10G", "dense:-5", "dense:40M",
                          "dense:99999999999", "dense:5 k"}) {
    CAPTURE(bad);
    Expected<Scene> s = make_builtin_scene(bad);
    REQUIRE(!s.ok());
    CHECK(s.error().find(bad) != std::string::npos);
    CHECK(s.error().find('\n') == std::string::npos);
  }
}
