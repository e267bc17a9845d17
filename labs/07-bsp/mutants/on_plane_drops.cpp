// LAB07 mutant 'on_plane_drops': drops a node's own polygons when the eye lies exactly on its plane (they are edge-on, but they must still be drawn, exactly once)
#include "../lab07.h"

namespace rlab::labs::lab07 {
namespace {

void walk(const painter::BspTree& tree, int32_t n, Vec3 eye, EyeInFrontFunction eye_in_front, std::vector<uint32_t>& order) {
  if (n < 0) return;
  const painter::BspNode& node = tree.nodes[size_t(n)];
  const bool in_front = eye_in_front(node.plane, eye);
  walk(tree, in_front ? node.back : node.front, eye, eye_in_front, order);
  if (node.plane.distance(eye) != 0.0)  // "edge-on, invisible": skipped
    for (uint32_t k = node.first; k < node.first + node.count; ++k) order.push_back(k);
  walk(tree, in_front ? node.front : node.back, eye, eye_in_front, order);
}

std::vector<uint32_t> back_to_front(const painter::BspTree& tree, Vec3 eye, EyeInFrontFunction eye_in_front) {
  std::vector<uint32_t> order;
  if (!tree.nodes.empty()) walk(tree, 0, eye, eye_in_front, order);
  return order;
}

Table make() { return Table{nullptr, back_to_front}; }

}  // namespace
}  // namespace rlab::labs::lab07

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab07::Table, "mutant:on_plane_drops",
                        "drops a node's own polygons when the eye lies exactly on its plane (they are edge-on, but they must still be drawn, exactly once)", rlab::labs::lab07::make);
