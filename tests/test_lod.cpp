// Levels of detail (core/rlab/simplify/lod.h): the projected error against hand-computed
// values, the threshold and budget selections against their definitions (the budget against
// every uniform choice and a brute force), a real chain on a sphere, the lod-field layout.
#include "test_support.h"

#include <rlab/scene/procedural.h>
#include <rlab/simplify/lod.h>
#include <rlab/simplify/lod_field.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>

using namespace rlab;
using namespace rlab::simp;

TEST_CASE("projected error: e / d * H / (2 tan(fov / 2)) on hand-computed cases") {
  // fov 90: tan 45 = 1, so 0.01 / 10 * 1000 / 2 = 0.5 px.
  CHECK(projected_error_px(0.01, 10.0, 90.0f, 1000) == doctest::Approx(0.5));
  // fov 60: 540 / (2 tan 30) = 540 / 1.154700538 = 467.6537; 0.1 / 5 of it = 9.353074.
  CHECK(projected_error_px(0.1, 5.0, 60.0f, 540) == doctest::Approx(9.353074).epsilon(1e-6));
}

namespace {
// One object: levels with these triangle counts and pixel errors.
std::vector<LodOption> object(std::vector<size_t> tris, std::vector<double> err) {
  std::vector<LodOption> o;
  for (size_t k = 0; k < tris.size(); ++k) o.push_back({tris[k], err[k]});
  return o;
}
}  // namespace

TEST_CASE("threshold selection: the coarsest level under the threshold, the finest at 0") {
  LodProblem p = {object({1000, 500, 250, 125, 62}, {0, 0.3, 0.8, 1.5, 4.0}),
                  object({1000, 500, 250, 125, 62}, {0, 0.05, 0.1, 0.2, 0.4}),
                  object({1000, 500, 250, 125, 62}, {0, 2, 4, 8, 16})};
  LodSelection s = select_by_error(p, 1.0);
  CHECK(s.level == std::vector<int>{2, 4, 0});
  CHECK(s.triangles == 250 + 62 + 1000);
  CHECK(s.max_error_px == doctest::Approx(0.8));
  CHECK(select_by_error(p, 0.0).level == std::vector<int>{0, 0, 0});
  CHECK(select_by_error(p, 100.0).level == std::vector<int>{4, 4, 4});
}

TEST_CASE("cost model: least squares recovers a line; one triangle count is an error") {
  auto c = fit_cost_model({1000, 5000, 9000}, {2.0 + 0.001 * 1000, 2.0 + 0.001 * 5000, 2.0 + 0.001 * 9000});
  REQUIRE(c);
  CHECK(c->base_ms == doctest::Approx(2.0));
  CHECK(c->ms_per_triangle == doctest::Approx(0.001));
  CHECK_FALSE(fit_cost_model({10, 10}, {1.0, 2.0}));
}

TEST_CASE("budget selection: within the budget, never worse than a uniform level that fits") {
  uint32_t state = 12345;
  auto rnd = [&] { return double((state = state * 1664525u + 1013904223u) >> 8) / double(1u << 24); };
  const LodCostModel cost{1.0, 0.0001};
  for (int trial = 0; trial < 50; ++trial) {
    LodProblem p;
    const int n = 3 + int(rnd() * 20);
    for (int i = 0; i < n; ++i) {
      const size_t t0 = 1000 + size_t(rnd() * 20000);
      const double e = 0.1 + rnd() * 5;  // error doubling per halving, scaled by distance
      p.push_back(object({t0, t0 / 2, t0 / 4, t0 / 8, t0 / 16}, {0, e, 2 * e, 4 * e * (0.5 + rnd()), 9 * e}));
    }
    const double budget = cost.predict(select_uniform(p, 4).triangles) +
                          rnd() * (cost.predict(select_uniform(p, 0).triangles) - cost.predict(select_uniform(p, 4).triangles));
    LodSelection b = select_by_budget(p, cost, budget);
    CAPTURE(trial);
    CHECK_FALSE(b.over_budget);
    CHECK(cost.predict(b.triangles) <= budget);
    CHECK(b.predicted_ms == doctest::Approx(cost.predict(b.triangles)));
    for (int k = 0; k < 5; ++k) {
      LodSelection u = select_uniform(p, k);
      if (cost.predict(u.triangles) <= budget) CHECK(b.total_error_px <= u.total_error_px + 1e-12);
    }
  }
  // Three objects, brute force over all 5^3 choices: greedy is within 25 % of the optimum here.
  LodProblem p = {object({8000, 4000, 2000, 1000, 500}, {0, 0.5, 1, 2, 4}),
                  object({8000, 4000, 2000, 1000, 500}, {0, 3, 6, 12, 24}),
                  object({2000, 1000, 500, 250, 125}, {0, 1, 2, 4, 8})};
  const double budget = cost.predict(9000);
  double best = 1e30;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b)
      for (int c = 0; c < 5; ++c) {
        size_t t = p[0][a].triangles + p[1][b].triangles + p[2][c].triangles;
        if (cost.predict(t) <= budget) best = std::min(best, p[0][a].error_px + p[1][b].error_px + p[2][c].error_px);
      }
  LodSelection g = select_by_budget(p, cost, budget);
  CHECK(g.triangles <= 9000);
  CHECK(g.total_error_px <= 1.25 * best);
  // Even all-coarsest over the budget: all-coarsest, flagged.
  LodSelection over = select_by_budget(p, cost, 0.5);
  CHECK(over.over_budget);
  CHECK(over.level == std::vector<int>{4, 4, 4});
}

TEST_CASE("a sphere's chain: errors grow, instances share it, the far one gets a coarser level") {
  Scene s;
  s.materials.push_back(Material{});
  Mesh sphere = make_uv_sphere(1.0f, 48, 24);
  sphere.name = "near";
  sphere.model = glm::translate(Mat4(1.0f), Vec3(0, 0, -3));
  s.meshes.push_back(sphere);
  sphere.name = "far";
  sphere.model = glm::translate(Mat4(1.0f), Vec3(0, 0, -80));
  s.meshes.push_back(sphere);
  LodOptions o;
  o.hausdorff_samples = 2000;
  auto set = build_lod_set(s, o);
  REQUIRE(set);
  REQUIRE(set->chains.size() == 1);
  CHECK(set->chain_of_object == std::vector<int>{0, 0});
  const LodChain& c = set->chains[0];
  REQUIRE(c.levels.size() == 5);
  CHECK(c.levels[0].error == 0);
  CHECK(c.radius == doctest::Approx(std::sqrt(3.0f)).epsilon(1e-3));
  for (size_t k = 1; k < 5; ++k) {
    CHECK(c.levels[k].triangles < c.levels[k - 1].triangles);
    CHECK(c.levels[k].error >= c.levels[k - 1].error);
    CHECK(c.levels[k].error < 1.0);  // below the radius: still a closed blob round the centre
  }
  CHECK(c.levels[4].error > 0);
  Camera cam = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.1f, 200.0f);
  LodProblem p = lod_problem(s, *set, cam, 540);
  // Near: d = 3 - sqrt(3); far: 80 - sqrt(3); the same world error, so the ratio of their
  // projected errors is the inverse ratio of those distances.
  CHECK(p[0][4].error_px / p[1][4].error_px == doctest::Approx((80.0 - std::sqrt(3.0)) / (3.0 - std::sqrt(3.0))).epsilon(1e-4));
  LodSelection sel = select_by_error(p, 1.0);
  CHECK(sel.level[1] > sel.level[0]);
  Scene work = s;
  apply_lod(s, *set, sel.level, work);
  CHECK(work.meshes[1].indices.size() / 3 == c.levels[size_t(sel.level[1])].triangles);
  CHECK(work.meshes[1].model == s.meshes[1].model);
  CHECK(work.meshes[1].name == "far");
}

TEST_CASE("lod-field: every instance stands in front of the camera, inside its view") {
  Scene a, b;
  a.name = "ball";
  a.materials.push_back(Material{});
  a.meshes.push_back(make_uv_sphere(3.0f, 8, 4));
  b.name = "box";
  b.materials.push_back(Material{});
  b.meshes.push_back(make_box(Vec3(2.0f, 0.5f, 1.0f)));
  auto f = make_lod_field({a, b}, 60);
  REQUIRE(f);
  REQUIRE(f->meshes.size() == 61);  // the ground and 60 instances
  REQUIRE(f->camera);
  const Mat4 vp = projection_matrix(*f->camera, 16.0f / 9.0f, DepthConvention::standard) * view_matrix(*f->camera);
  for (size_t i = 1; i < f->meshes.size(); ++i) {
    const Vec4 clip = vp * f->meshes[i].model * Vec4(0, 0, 0, 1);  // the source box centre: the instance's middle
    CAPTURE(i);
    REQUIRE(clip.w > 0);
    CHECK(std::abs(clip.x / clip.w) < 1.0f);
    CHECK(std::abs(clip.y / clip.w) < 1.0f);
  }
  CHECK_FALSE(make_lod_field({}, 10));
  CHECK_FALSE(make_lod_field({a}, 0));
}
