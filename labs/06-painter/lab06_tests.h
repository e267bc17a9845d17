// What LAB06's tests share: the implementation under test, the reference, two-triangle scenes
// with a known right order, the z-buffer's picture as ground truth, a brute-force cycle
// finder, and a thread with a fixed stack for the long chain.
#pragma once

#include "lab06.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/base/render.h>
#include <rlab/painter/painter.h>
#include <rlab/painter/painter_frame.h>
#include <rlab/raster/pipeline.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <pthread.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace rlab::labs::lab06 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

using Edges = std::vector<std::pair<uint32_t, uint32_t>>;
using Components = std::vector<std::vector<uint32_t>>;

inline std::string list_text(const std::vector<uint32_t>& v, size_t max = 12) {
  std::string s = "{";
  for (size_t i = 0; i < v.size() && i < max; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  if (v.size() > max) s += ", ... (" + std::to_string(v.size()) + " in all)";
  return s + "}";
}

// Components with their members ascending, listed by their smallest member: the form the
// tests compare (the student may return them in any order).
inline Components normalised(Components c) {
  for (auto& m : c) std::sort(m.begin(), m.end());
  std::sort(c.begin(), c.end());
  return c;
}

inline std::string components_text(const Components& c, size_t max = 6) {
  std::string s = "[";
  for (size_t i = 0; i < c.size() && i < max; ++i) s += (i ? ", " : "") + list_text(c[i]);
  if (c.size() > max) s += ", ... (" + std::to_string(c.size()) + " in all)";
  return s + "]";
}

// The cycles by definition: u and v are on one cycle when each reaches the other.
inline Components brute_force_cycles(uint32_t nodes, const Edges& edges) {
  std::vector<std::vector<uint32_t>> out(nodes);
  for (const auto& e : edges) out[e.first].push_back(e.second);
  std::vector<std::vector<bool>> reach(nodes, std::vector<bool>(nodes, false));
  for (uint32_t s = 0; s < nodes; ++s) {  // breadth-first from s: reach[s][v] for v reached by a path of >= 1 edge
    std::vector<uint32_t> queue = out[s];
    for (uint32_t v : queue) reach[s][v] = true;
    for (size_t q = 0; q < queue.size(); ++q)
      for (uint32_t w : out[queue[q]])
        if (!reach[s][w]) reach[s][w] = true, queue.push_back(w);
  }
  Components c;
  std::vector<bool> taken(nodes, false);
  for (uint32_t v = 0; v < nodes; ++v) {
    if (taken[v] || !reach[v][v]) continue;
    std::vector<uint32_t> m;
    for (uint32_t u = 0; u < nodes; ++u)
      if (u == v || (reach[v][u] && reach[u][v])) m.push_back(u), taken[u] = true;
    c.push_back(m);
  }
  return normalised(c);
}

// Runs fn on a thread whose call stack is `bytes` (fixed, whatever ulimit -s says), and waits.
inline bool run_with_stack(size_t bytes, const std::function<void()>& fn) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, bytes);
  pthread_t thread;
  auto body = [](void* f) -> void* {
    (*static_cast<const std::function<void()>*>(f))();
    return nullptr;
  };
  const bool started = pthread_create(&thread, &attr, body, const_cast<std::function<void()>*>(&fn)) == 0;
  pthread_attr_destroy(&attr);
  if (started) pthread_join(thread, nullptr);
  return started;
}

inline constexpr size_t kChainStack = size_t(4) << 20;  // 4 MiB: 100000 recursive calls need more

// Calls the table's depth_cycles on a thread with kChainStack of stack, after saying (flushed,
// so that it survives a crash) what a crash here means.
inline Components depth_cycles_on_small_stack(const Table& t, uint32_t nodes, const Edges& edges, const char* what) {
  std::printf("calling depth_cycles on %s (%u nodes) on a thread with a 4 MiB stack; if the test dies here "
              "(SIGSEGV, a stack overflow): classic mistake: a recursive depth-first search makes one call per node "
              "of its path, 100000 deep; keep the path in a std::vector of your own\n",
              what, nodes);
  std::fflush(stdout);
  Components got;
  REQUIRE(run_with_stack(kChainStack, [&] { got = t.depth_cycles(nodes, edges); }));
  return normalised(got);
}

// --- two-triangle scenes ---------------------------------------------------------------------

// A scene of the triangles given (one mesh each, ids 0, 1, ...) seen from the origin down -Z.
inline Scene triangles_scene(const std::vector<std::array<Vec3, 3>>& triangles) {
  Scene s;
  s.name = "lab06 triangles";
  s.materials.push_back(Material{});
  for (size_t k = 0; k < triangles.size(); ++k) {
    Mesh m;
    m.name = "triangle " + std::to_string(k);
    m.positions = {triangles[k][0], triangles[k][1], triangles[k][2]};
    m.indices = {0, 1, 2};
    s.meshes.push_back(m);
  }
  s.camera = look_at(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f), {0, 1, 0}, 60.0f, 0.5f, 50.0f);
  return s;
}

// Triangle 0: a small one facing the eye at depth 5. Triangle 1: a long one whose wide end is
// near (depth 3, off to the left) and whose tip reaches far behind triangle 0 (depth 7): where
// they overlap, 1 is behind 0. Keys (farthest, nearest, centroid): 0 has 5, 5, 5; 1 has 7, 3,
// 4.33. Only the farthest key draws 1 first, which is right.
inline Scene farthest_right_scene() {
  return triangles_scene({{Vec3(-0.8f, -0.8f, -5.0f), Vec3(0.8f, -0.8f, -5.0f), Vec3(0.0f, 0.8f, -5.0f)},
                          {Vec3(-5.0f, -4.0f, -3.0f), Vec3(0.6f, 0.0f, -7.0f), Vec3(-5.0f, 4.0f, -3.0f)}});
}

// Triangle 0: the same small one at depth 5. Triangle 1: a long one whose wide end is far
// (depth 12, off to the right) and whose tip comes in front of triangle 0 (depth 4): where
// they overlap, 1 is in front. Its farthest key 12 > 5 draws it first, and 0 paints over it:
// wrong. The pairwise test (0 behind 1) draws 0 first.
inline Scene farthest_wrong_scene() {
  return triangles_scene({{Vec3(-0.8f, -0.8f, -5.0f), Vec3(0.8f, -0.8f, -5.0f), Vec3(0.0f, 0.8f, -5.0f)},
                          {Vec3(12.0f, -4.0f, -12.0f), Vec3(12.0f, 4.0f, -12.0f), Vec3(-0.6f, 0.0f, -4.0f)}});
}

inline RenderSettings small_settings(int width = 160, int height = 120) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.shade = false;
  return s;
}

inline Camera camera_of(const Scene& scene) { return scene.camera.value_or(framing_camera(scene)); }

// The z-buffer's picture: which triangle is nearest at every pixel (the ground truth).
inline Frame zbuffer_frame(const Scene& scene, RenderSettings settings) {
  settings.algorithm = "zbuffer";
  Expected<Frame> f = render(scene, camera_of(scene), settings);
  REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
  return *f;
}

struct IdComparison {
  int covered = 0, different = 0;
  int first_x = -1, first_y = -1;
  uint32_t got = 0, want = 0;
};

inline std::string id_text(uint32_t id) { return id == kBackgroundId ? "background" : "triangle " + std::to_string(id); }

inline IdComparison compare_ids(const Frame& got, const Frame& want) {
  IdComparison c;
  for (int y = 0; y < want.height; ++y)
    for (int x = 0; x < want.width; ++x) {
      const uint32_t g = got.ids.at(x, y), w = want.ids.at(x, y);
      c.covered += w != kBackgroundId;
      if (g == w) continue;
      if (!c.different++) c.first_x = x, c.first_y = y, c.got = g, c.want = w;
    }
  return c;
}

inline std::string describe(const IdComparison& c) {
  std::string s = std::to_string(c.different) + " pixels show another triangle than the z-buffer's (of " +
                  std::to_string(c.covered) + " it covers)";
  if (c.different)
    s += "; first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) + ": yours " +
         id_text(c.got) + ", the z-buffer's " + id_text(c.want);
  return s;
}

inline Frame readable_frame(const Table& t, const Scene& scene, const RenderSettings& settings) {
  Expected<Frame> f = lab::render_painter_readable(scene, camera_of(scene), settings, t);
  REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
  return *f;
}

// render_painter itself (--algo painter --sort far): the ground truth of the readable path.
inline Frame fast_painter_frame(const Scene& scene, RenderSettings settings) {
  settings.algorithm = "painter";
  settings.painter_sort = PainterSort::farthest;
  Expected<Frame> f = render(scene, camera_of(scene), settings);
  REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error()));
  return *f;
}

inline double extra(const Frame& f, const char* key) {
  auto it = f.extra.find(key);
  return it == f.extra.end() ? -1.0 : it->second;
}

}  // namespace rlab::labs::lab06
