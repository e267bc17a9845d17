// LAB06 mutant 'crossing_no_edge': an interpenetrating (crossing) pair gets no edge, as if any order would do, so its 2-cycle is missed
#include "../lab06.h"

namespace rlab::labs::lab06 {
namespace {

lab::DrawnBefore drawn_before(painter::Overlap relation) {
  switch (relation) {
    case painter::Overlap::a_behind_b: return {true, false};
    case painter::Overlap::b_behind_a: return {false, true};
    default: return {false, false};
  }
}

Table make() { return Table{nullptr, drawn_before, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab06

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab06::Table, "mutant:crossing_no_edge",
                        "an interpenetrating (crossing) pair gets no edge, as if any order would do, so its 2-cycle is missed",
                        rlab::labs::lab06::make);
