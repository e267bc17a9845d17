// What LAB03's tests share: the implementation under test, hand-made trees, the ground
// truths (brute force over every triangle, core's ray_box and bvh_closest) and the
// comparison of the lab scene with the fast BVH ray caster.
#pragma once

#include "lab03.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/base/render.h>
#include <rlab/raycast/raycast.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace rlab::labs::lab03 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

inline std::string text(float f) {
  char s[40];
  std::snprintf(s, sizeof s, "%.9g", double(f));
  return s;
}

inline std::string text(Vec3 v) { return "(" + text(v.x) + " " + text(v.y) + " " + text(v.z) + ")"; }

inline std::string describe(const rc::Hit& h) {
  if (!h.valid()) return h.t == kInfinity ? "a miss" : "a miss with t = " + text(h.t) + " (expected infinity)";
  return "triangle " + std::to_string(h.triangle) + " at t = " + text(h.t);
}

inline std::string describe(const lab::BvhCounters& c) {
  return std::to_string(c.nodes_visited) + " nodes visited, " + std::to_string(c.boxes_tested) + " boxes tested, " +
         std::to_string(c.triangles_tested) + " triangles tested";
}

inline rc::RayData ray_data(Vec3 origin, Vec3 direction, float tmin = 0.0f, float tmax = 100.0f) {
  rc::Ray r;
  r.origin = origin;
  r.direction = direction;
  r.tmin = tmin;
  r.tmax = tmax;
  return rc::make_ray_data(r);
}

inline std::string ray_text(const rc::RayData& r) {
  return "ray from " + text(r.origin) + " along " + text(r.direction) + ", t in [" + text(r.tmin) + ", " +
         text(r.tmax) + "]";
}

// The student's (or a mutant's) traversal with the REFERENCE slab test, so that LAB03.2 is
// graded on its own.
inline rc::Hit traverse(const Table& t, const rc::Bvh& bvh, const rc::RayData& ray, lab::BvhCounters& counters) {
  return t.closest_hit(lab::BvhTraversal(bvh, ray, lab::reference_ray_box, counters));
}

// The fast path's answer (bvh.cpp) and its counters.
inline rc::Hit fast_closest(const rc::Bvh& bvh, const rc::RayData& ray, rc::RayStats& stats) {
  return rc::bvh_closest<IntersectTest::watertight>(bvh, ray, stats);
}

// The brute-force answer: every triangle, the tie rule of ray.h.
inline rc::Hit brute_closest(const std::vector<rc::TrianglePoints>& triangles, const rc::RayData& ray) {
  rc::RayStats stats;
  return rc::brute_closest<IntersectTest::watertight>(triangles, ray, stats);
}

// A triangle facing the z axis at z = -depth, around the point (x, y).
inline rc::TrianglePoints facing_triangle(float depth, float x = 0.0f, float y = 0.0f) {
  return {Vec3(x - 1.0f, y - 1.0f, -depth), Vec3(x + 1.0f, y - 1.0f, -depth), Vec3(x, y + 1.0f, -depth)};
}

// A hand-made tree: the root over two leaves of one triangle each. Node 1 (the left child)
// holds scene triangle `left_id`, node 2 (the right child) `right_id`; the boxes are the
// triangles' bounds unless given.
inline rc::Bvh two_leaf_tree(const rc::TrianglePoints& left, uint32_t left_id, const rc::TrianglePoints& right,
                             uint32_t right_id) {
  auto bounds = [](const rc::TrianglePoints& t, Vec3& lo, Vec3& hi) {
    lo = glm::min(t.p0, glm::min(t.p1, t.p2));
    hi = glm::max(t.p0, glm::max(t.p1, t.p2));
  };
  rc::Bvh bvh;
  bvh.nodes.resize(3);
  bounds(left, bvh.nodes[1].lo, bvh.nodes[1].hi);
  bounds(right, bvh.nodes[2].lo, bvh.nodes[2].hi);
  bvh.nodes[0] = {glm::min(bvh.nodes[1].lo, bvh.nodes[2].lo), 1u, glm::max(bvh.nodes[1].hi, bvh.nodes[2].hi), 0u};
  bvh.nodes[1].first = 0;
  bvh.nodes[1].count = 1;
  bvh.nodes[2].first = 1;
  bvh.nodes[2].count = 1;
  bvh.triangles = {left, right};
  bvh.ids = {left_id, right_id};
  bvh.depth = 1;
  return bvh;
}

// `n` random triangles (edges up to `size`) in the cube [-extent, extent]^3.
inline std::vector<rc::TrianglePoints> random_triangles(int n, float extent, float size, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<rc::TrianglePoints> out;
  for (int i = 0; i < n; ++i) {
    const Vec3 c(u(rng) * extent, u(rng) * extent, u(rng) * extent);
    out.push_back({c + size * Vec3(u(rng), u(rng), u(rng)), c + size * Vec3(u(rng), u(rng), u(rng)),
                   c + size * Vec3(u(rng), u(rng), u(rng))});
  }
  return out;
}

struct SceneComparison {
  int pixels = 0, different = 0;
  int first_x = -1, first_y = -1;
  uint32_t first_got = 0, first_expected = 0;
  double got_boxes = 0, got_triangles = 0, got_nodes = 0;
  double want_boxes = 0, want_triangles = 0;
};

// Renders the built-in `scene_name` with the readable BVH ray caster and `table`, and with
// the fast one (render_raycast_bvh, core), and compares the triangle seen in each pixel and
// the traversal counters.
inline SceneComparison compare_with_fast(const Table& table, const char* scene_name, int width, int height) {
  Expected<Scene> scene = make_builtin_scene(scene_name);
  REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error()));
  const Camera camera = scene->camera.value_or(framing_camera(*scene));
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.shade = false;
  Expected<Frame> got = lab::render_raycast_bvh_readable(*scene, camera, settings, table);
  Expected<Frame> want = render_raycast_bvh(*scene, camera, settings);
  REQUIRE_MESSAGE(got.ok(), (got.ok() ? "" : got.error()));
  REQUIRE(want.ok());
  SceneComparison c;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ++c.pixels;
      if (got->ids.at(x, y) == want->ids.at(x, y)) continue;
      if (!c.different++) {
        c.first_x = x;
        c.first_y = y;
        c.first_got = got->ids.at(x, y);
        c.first_expected = want->ids.at(x, y);
      }
    }
  c.got_boxes = got->extra["node_tests"];
  c.got_triangles = got->extra["triangle_tests"];
  c.got_nodes = got->extra["nodes_visited"];
  c.want_boxes = want->extra["node_tests"];
  c.want_triangles = want->extra["triangle_tests"];
  return c;
}

}  // namespace rlab::labs::lab03
