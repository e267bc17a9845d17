// What LAB07's tests share: the implementation under test, the reference, hand-built trees,
// the orders the classic mistakes give (to name the mistake when an order is wrong), small
// scenes and the frame comparisons.
#pragma once

#include "lab07.h"

#include "../framework/lab_test_support.h"

#include <rlab/base/camera.h>
#include <rlab/base/render.h>
#include <rlab/painter/bsp.h>
#include <rlab/scene/builtin_scenes.h>

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace rlab::labs::lab07 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

// --- hand-built trees --------------------------------------------------------------------

inline painter::Plane plane(glm::dvec3 n, double d) {
  painter::Plane p;
  p.n = n;
  p.d = d;
  return p;
}

// A node with plane n . x = d, pieces [first, first + count) and children (-1: none).
inline painter::BspNode node(glm::dvec3 n, double d, uint32_t first, uint32_t count, int32_t front, int32_t back) {
  painter::BspNode b;
  b.plane = plane(n, d);
  b.first = first;
  b.count = count;
  b.front = front;
  b.back = back;
  return b;
}

// The nodes' own pieces (the order does not look at their corners: placeholders), the depth.
inline painter::BspTree hand_tree(std::vector<painter::BspNode> nodes, int depth) {
  painter::BspTree t;
  uint32_t pieces = 0;
  for (const painter::BspNode& n : nodes) pieces = std::max(pieces, n.first + n.count);
  t.nodes = std::move(nodes);
  t.pieces.resize(pieces);
  for (uint32_t k = 0; k < pieces; ++k) t.pieces[k].source = k;
  t.input_triangles = pieces;
  t.depth = depth;
  return t;
}

// Two planes: the root z = 0 holds pieces 0 and 1 (coplanar), its back child x = 2 piece 2.
inline painter::BspTree two_plane_tree() {
  return hand_tree({node({0, 0, 1}, 0.0, 0, 2, -1, 1), node({1, 0, 0}, 2.0, 2, 1, -1, -1)}, 2);
}

// Four nodes: root x = 0 [piece 0], front child y = 0 [1, 2], back child y = 1 [3]; the
// node y = 0 has a back child z = 0 [4].
inline painter::BspTree four_node_tree() {
  return hand_tree({node({1, 0, 0}, 0.0, 0, 1, 1, 2), node({0, 1, 0}, 0.0, 1, 2, -1, 3),
                    node({0, 1, 0}, 1.0, 3, 1, -1, -1), node({0, 0, 1}, 0.0, 4, 1, -1, -1)},
                   3);
}

// A chain `depth` nodes deep: node i has plane z = i and piece i; its one child is on its
// front for odd i and on its back for even i (so the walk turns at every level).
inline painter::BspTree chain_tree(int depth) {
  std::vector<painter::BspNode> nodes;
  for (int i = 0; i < depth; ++i) {
    const int32_t child = i + 1 < depth ? i + 1 : -1;
    nodes.push_back(node({0, 0, 1}, double(i), uint32_t(i), 1, i % 2 ? child : -1, i % 2 ? -1 : child));
  }
  return hand_tree(std::move(nodes), depth);
}

// --- the orders of the classic mistakes --------------------------------------------------

enum class Walk { right, near_first, node_first, leaves_only, reversed_node, drop_on_plane, on_plane_back };

inline void walk(const painter::BspTree& tree, int32_t n, Vec3 eye, Walk how, std::vector<uint32_t>& out) {
  if (n < 0) return;
  const painter::BspNode& b = tree.nodes[size_t(n)];
  const double distance = b.plane.distance(eye);
  bool in_front = how == Walk::on_plane_back ? distance > 0.0 : distance >= 0.0;
  if (how == Walk::near_first) in_front = !in_front;  // the same as the side test's sign flipped
  const int32_t far_side = in_front ? b.back : b.front, near_side = in_front ? b.front : b.back;
  auto own = [&] {
    if (how == Walk::leaves_only && (b.front >= 0 || b.back >= 0)) return;
    if (how == Walk::drop_on_plane && distance == 0.0) return;
    if (how == Walk::reversed_node)
      for (uint32_t k = b.first + b.count; k-- > b.first;) out.push_back(k);
    else
      for (uint32_t k = b.first; k < b.first + b.count; ++k) out.push_back(k);
  };
  if (how == Walk::node_first) own();
  walk(tree, far_side, eye, how, out);
  if (how != Walk::node_first) own();
  walk(tree, near_side, eye, how, out);
}

inline std::vector<uint32_t> walk(const painter::BspTree& tree, Vec3 eye, Walk how) {
  std::vector<uint32_t> out;
  if (!tree.nodes.empty()) walk(tree, 0, eye, how, out);
  return out;
}

inline std::string text(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%.9g", v);
  return s;
}

inline std::string text(Vec3 p) { return "(" + text(double(p.x)) + ", " + text(double(p.y)) + ", " + text(double(p.z)) + ")"; }

inline std::string text(const std::vector<uint32_t>& order) {
  std::string s = "[";
  for (size_t i = 0; i < order.size() && i < 24; ++i) s += (i ? ", " : "") + std::to_string(order[i]);
  if (order.size() > 24) s += ", ... (" + std::to_string(order.size()) + " in all)";
  return s + "]";
}

// Why `got` is not `want` (the right order from `eye`), naming the classic mistake whose
// order it is; empty when they are equal.
inline std::string diagnose(const painter::BspTree& tree, Vec3 eye, const std::vector<uint32_t>& got,
                            const std::vector<uint32_t>& want) {
  if (got == want) return "";
  if (got.empty() && !want.empty()) return "the order is empty: nothing is painted (the skeleton's return {})";
  struct Known {
    Walk how;
    std::string mistake;
  };
  const Known known[] = {
      {Walk::near_first, "classic mistake: the eye's side first (front to back): at each node draw the far subtree, "
                         "then the node, then the near one; the farthest surfaces end on top"},
      {Walk::node_first, "classic mistake: the node's own polygons before its far subtree: whatever lies behind "
                         "the plane paints over them"},
      {Walk::leaves_only, "classic mistake: only the leaves' polygons: in a BSP tree every node holds the polygons "
                          "in its plane, draw them between the far and the near subtree"},
      {Walk::reversed_node, "classic mistake: a node's own pieces in reverse; draw first, first + 1, ..., "
                            "first + count - 1 (of two overlapping coplanar pieces the later one stays on top)"},
      {Walk::drop_on_plane, "classic mistake: a node's polygons dropped when the eye lies on its plane: they are "
                            "edge-on but must still be drawn, exactly once"},
      {Walk::on_plane_back, "classic mistake: an eye exactly on a plane counted as behind it; the contract (core's "
                            "back_to_front) counts distance >= 0 as in front"},
  };
  std::string matches;  // on a small tree two mistakes can give the same order
  for (const Known& k : known)
    if (got == walk(tree, eye, k.how)) matches += (matches.empty() ? "" : "; or ") + std::string(k.mistake);
  if (!matches.empty()) return matches;
  std::vector<uint32_t> sorted = got;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    return "a piece appears more than once: each piece must be drawn exactly once";
  if (got.size() != want.size())
    return "the order has " + std::to_string(got.size()) + " pieces, the tree " + std::to_string(want.size()) +
           ": every node's pieces must be drawn";
  return "";
}

// The table's order against `want`, with what was called, what came back and why.
inline void check_order(const Table& t, const painter::BspTree& tree, Vec3 eye, const std::vector<uint32_t>& want,
                        const std::string& what) {
  const std::vector<uint32_t> got = t.back_to_front(tree, eye, reference().eye_in_front);
  INFO("back_to_front(" << what << ", eye " << text(eye) << ", the reference's eye_in_front) returned " << text(got));
  INFO("expected " << text(want));
  const std::string hint = diagnose(tree, eye, got, want);
  INFO(hint);
  CHECK(got == want);
}

// --- scenes and frames -------------------------------------------------------------------

inline Mesh quad(Vec3 center, float half) {
  Mesh m;
  m.positions = {center + Vec3(-half, -half, 0), center + Vec3(half, -half, 0), center + Vec3(half, half, 0),
                 center + Vec3(-half, half, 0)};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// Three parallel squares facing the eye at the origin, at z = -2, -4, -6, each shifted so
// that each covers part of the ones behind it: no interpenetration, no cycle, no split, and
// the nearest square at each pixel is known.
inline Scene parallel_squares() {
  Scene s;
  s.name = "parallel squares";
  s.materials.push_back(Material{});
  const Vec3 centers[3] = {{0.3f, 0.2f, -2.0f}, {-0.4f, 0.0f, -4.0f}, {0.5f, -0.6f, -6.0f}};
  // Drawn far to near in the scene's order would be right by luck: list the near one first.
  for (int k = 0; k < 3; ++k) {
    Mesh m = quad(centers[k], 0.5f * float(k + 1));
    m.name = "square " + std::to_string(k);
    s.meshes.push_back(m);
  }
  s.camera = look_at(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f), {0, 1, 0}, 60.0f, 0.5f, 20.0f);
  return s;
}

inline RenderSettings small_settings(int width, int height, const char* algorithm) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.shade = false;
  settings.algorithm = algorithm;
  return settings;
}

inline Camera camera_of(const Scene& scene) { return scene.camera.value_or(framing_camera(scene)); }

struct IdComparison {
  int pixels = 0, covered = 0, different = 0;
  int first_x = -1, first_y = -1;
  uint32_t first_got = 0, first_expected = 0;
};

inline IdComparison compare_ids(const Frame& got, const Frame& want, bool with_depth) {
  IdComparison c;
  for (int y = 0; y < want.height; ++y)
    for (int x = 0; x < want.width; ++x) {
      ++c.pixels;
      c.covered += want.ids.at(x, y) != kBackgroundId;
      if (got.ids.at(x, y) == want.ids.at(x, y) && (!with_depth || got.depth.at(x, y) == want.depth.at(x, y))) continue;
      if (!c.different++) c.first_x = x, c.first_y = y, c.first_got = got.ids.at(x, y), c.first_expected = want.ids.at(x, y);
    }
  return c;
}

inline std::string id_text(uint32_t id) { return id == kBackgroundId ? "background" : "triangle " + std::to_string(id); }

inline std::string describe(const IdComparison& c, const char* other) {
  std::string s = std::to_string(c.different) + " of " + std::to_string(c.pixels) + " pixels differ from " + other;
  if (c.different)
    s += " (first at x = " + std::to_string(c.first_x) + ", y = " + std::to_string(c.first_y) + ": yours " +
         id_text(c.first_got) + ", expected " + id_text(c.first_expected) + ")";
  return s;
}

// The table's order on the tree build_bsp makes of `scene`, from its camera, diagnosed
// against core's back_to_front: the classic mistake behind a wrong frame.
inline std::string diagnose_scene(const Table& t, const Scene& scene) {
  Expected<painter::BspTree> tree = painter::build_bsp(flatten(scene));
  if (!tree) return tree.error();
  const Vec3 eye = camera_of(scene).position;
  const std::vector<uint32_t> got = t.back_to_front(*tree, eye, t.eye_in_front);
  const std::vector<uint32_t> want = painter::back_to_front(*tree, eye);
  if (got == want) return "";
  const std::vector<uint32_t> with_reference_side = t.back_to_front(*tree, eye, reference().eye_in_front);
  if (with_reference_side == want)
    return "back_to_front is right with the reference's eye_in_front, so eye_in_front (LAB07.1) is wrong: "
           "classic mistake: the side test with the wrong sign puts the eye on the side it is not on";
  return diagnose(*tree, eye, with_reference_side, want);
}

}  // namespace rlab::labs::lab07
