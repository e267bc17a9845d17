// LAB06 mutant 'reversed_before': draws the nearer triangle of an overlapping pair first (A behind B gives B -> A)
#include "../lab06.h"

namespace rlab::labs::lab06 {
namespace {

lab::DrawnBefore drawn_before(painter::Overlap relation) {
  switch (relation) {
    case painter::Overlap::a_behind_b: return {false, true};
    case painter::Overlap::b_behind_a: return {true, false};
    case painter::Overlap::crossing: return {true, true};
    default: return {false, false};
  }
}

Table make() { return Table{nullptr, drawn_before, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab06

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab06::Table, "mutant:reversed_before",
                        "draws the nearer triangle of an overlapping pair first (A behind B gives B -> A)",
                        rlab::labs::lab06::make);
