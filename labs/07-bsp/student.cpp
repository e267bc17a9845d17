// LAB07 the BSP tree painter: write the two functions below. README.md explains the task, how
// to see your picture in the app and how to grade it.
//
// Fuchs, Kedem and Naylor 1980: a BSP tree splits space by the plane of a node; whatever is
// on the far side of that plane from the eye can never hide what is on the eye's side. So
// painting, at every node, the far subtree, then the node's own polygons (they lie in its
// plane), then the near subtree is back to front for any eye. renderlab builds the tree
// (core/rlab/painter/bsp.h: BspTree, BspNode, Plane) and paints your order
// (core/rlab/lab/bsp_lab.cpp); you write the side test and the walk.
#include "lab07.h"

namespace rlab::labs::lab07 {
namespace {

// LAB07.1 eye_in_front: is the eye on the front side of the plane n . x = d (the side its
// normal n points to)? The signed distance is n . eye - d, computed in double (as
// painter::Plane::distance); the eye is in front when it is >= 0. Exactly on the plane
// (distance 0) counts as in front, as core's traversal decides.
bool eye_in_front(const painter::Plane& plane, Vec3 eye) {
  // TODO(LAB07.1)
  (void)plane;
  (void)eye;
  return false;
}

// LAB07.2 back_to_front: the indices of tree.pieces from back to front as seen from `eye`,
// each piece exactly once. tree.nodes[0] is the root (no nodes: an empty order); a node's
// children are node.front and node.back (-1: none); its own pieces are first, first + 1, ...,
// first + count - 1. At each node: the subtree on the side away from the eye, then the
// node's own pieces in that index order, then the subtree on the eye's side. Ask
// `eye_in_front` (LAB07.1, passed in) which side the eye is on. Recursive or with your own
// stack: both are fine (README.md, "How deep").
std::vector<uint32_t> back_to_front(const painter::BspTree& tree, Vec3 eye, EyeInFrontFunction eye_in_front) {
  // TODO(LAB07.2)
  (void)tree;
  (void)eye;
  (void)eye_in_front;
  return {};  // nothing painted: the skeleton draws only the background
}

Table make() { return Table{eye_in_front, back_to_front}; }

}  // namespace
}  // namespace rlab::labs::lab07

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab07::Table, "student", "", rlab::labs::lab07::make);
