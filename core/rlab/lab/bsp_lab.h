// LAB07 the BSP tree painter: the back-to-front traversal of Fuchs, Kedem and Naylor 1980
// ("On visible surface generation by a priori tree structures", SIGGRAPH '80), as Foley,
// van Dam, Feiner and Hughes give it (Computer Graphics: Principles and Practice, 2nd ed.,
// 1990, sec. 15.5.2), written to be read, serial, with the lab's functions called through a
// table so that a student's traversal paints the picture the student sees in the app:
//
//   tree = build_bsp(scene triangles)            core (painter/bsp.h): planes, splits
//   displayTree(node):                            table.back_to_front     (LAB07.2)
//     if node is empty: return
//     if eye in front of node's plane:            table.eye_in_front      (LAB07.1)
//       displayTree(node.back); draw node's polygons; displayTree(node.front)
//     else
//       displayTree(node.front); draw node's polygons; displayTree(node.back)
//   paint the pieces in that order, no depth test (the lecture's painter's algorithm),
//   then the shared shading pass colours each pixel once.
//
// Contract: with the reference table, the frame equals render_painter_bsp's (--algo
// painter-bsp) bit for bit: ids, barycentrics, depth and colour (tests/test_lab_paths.cpp).
// The tree is core's build_bsp with its default options; the pieces are projected and
// painted by the painters' shared pipeline (project_pieces, screen_order, finish_painter)
// with one thread. Only the order of the pieces comes from the table.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/painter/bsp.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <vector>

namespace rlab::lab {

// LAB07.1 the side of the plane n . x = d the eye is on: true for the front (the side n
// points to), false for the back. The signed distance is n . eye - d in double, exactly
// painter::Plane::distance, compared with 0 exactly (no epsilon: the build's epsilon sorts
// the pieces; the eye is a point). An eye ON the plane (distance exactly 0) counts as in
// front, as core's back_to_front decides: the node's own pieces are then edge-on and either
// order of its two sides paints the same picture, but the order must be core's.
using EyeInFrontFunction = bool (*)(const painter::Plane& plane, Vec3 eye);

// LAB07.2 the pieces of `tree` from back to front as seen from `eye`: indices into
// tree.pieces, every piece exactly once. At each node (tree.nodes[0] is the root; a child
// index -1 is no child): the subtree on the far side of the eye, then the node's own pieces
// in index order (first, first + 1, ..., first + count - 1), then the subtree on the eye's
// side. The side comes from `eye_in_front` (the tests pass the reference's). An empty tree
// gives an empty order. Recursion is fine: its depth is tree.depth (see labs/07-bsp).
using BackToFrontFunction = std::vector<uint32_t> (*)(const painter::BspTree& tree, Vec3 eye,
                                                      EyeInFrontFunction eye_in_front);

struct BspLab {
  EyeInFrontFunction eye_in_front = nullptr;    // LAB07.1
  BackToFrontFunction back_to_front = nullptr;  // LAB07.2
};

// The piece order of the table from the camera's position: table.back_to_front(tree, eye,
// table.eye_in_front).
std::vector<uint32_t> bsp_order_readable(const painter::BspTree& tree, Vec3 eye, const BspLab& table);

// The BSP painter with the table's traversal: core's tree, the table's order, painted back
// to front with no depth test, one sample per pixel (settings.aa is ignored), shaded. The
// frame carries the painters' extra counters (wrong_pixels against the z-buffer, bsp_*).
Expected<Frame> render_painter_bsp_readable(const Scene& scene, const Camera& camera,
                                            const RenderSettings& settings, const BspLab& table);

}  // namespace rlab::lab
