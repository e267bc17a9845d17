// LAB07 reference solution. Not in the student hand-out (scripts/make-handout.sh compiles it
// into a library instead). The same decisions as core's back_to_front
// (core/rlab/painter/bsp.cpp), so the readable path's frame equals painter-bsp's.
#include "lab07.h"

namespace rlab::labs::lab07 {
namespace {

// LAB07.1 (contracts in student.cpp): the signed distance n . eye - d in double, as
// painter::Plane::distance; on the plane (exactly 0) counts as in front.
bool eye_in_front(const painter::Plane& plane, Vec3 eye) {
  const double distance = glm::dot(plane.n, glm::dvec3(eye)) - plane.d;
  return distance >= 0.0;
}

// LAB07.2, recursively: FKN's in-order walk. The recursion is as deep as the tree
// (tree.depth), a few hundred levels at most for the trees build_bsp makes of a scene.
void display_tree(const painter::BspTree& tree, int32_t n, Vec3 eye, EyeInFrontFunction eye_in_front,
                  std::vector<uint32_t>& order) {
  if (n < 0) return;  // no child here
  const painter::BspNode& node = tree.nodes[size_t(n)];
  const bool in_front = eye_in_front(node.plane, eye);
  const int32_t far_side = in_front ? node.back : node.front;
  const int32_t near_side = in_front ? node.front : node.back;
  display_tree(tree, far_side, eye, eye_in_front, order);                       // behind, from the eye
  for (uint32_t k = node.first; k < node.first + node.count; ++k) order.push_back(k);  // the node's plane
  display_tree(tree, near_side, eye, eye_in_front, order);                      // the eye's side, on top
}

std::vector<uint32_t> back_to_front(const painter::BspTree& tree, Vec3 eye, EyeInFrontFunction eye_in_front) {
  std::vector<uint32_t> order;
  order.reserve(tree.pieces.size());
  if (!tree.nodes.empty()) display_tree(tree, 0, eye, eye_in_front, order);
  return order;
}

Table make() { return Table{eye_in_front, back_to_front}; }

}  // namespace
}  // namespace rlab::labs::lab07

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab07::Table, "reference", "", rlab::labs::lab07::make);
