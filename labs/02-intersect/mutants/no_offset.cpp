// LAB02 mutant 'no_offset': the shadow ray starts on the surface point itself, which rounding puts below the surface about half the time, so the surface shadows itself (acne)
#include "../lab02.h"

namespace rlab::labs::lab02 {
namespace {

Vec3 shadow_origin(Vec3 p, Vec3 n) {
  (void)n;
  return p;  // the mistake: no offset
}

Table make() { return Table{nullptr, shadow_origin}; }

}  // namespace
}  // namespace rlab::labs::lab02

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab02::Table, "mutant:no_offset",
                        "the shadow ray starts on the surface point itself, which rounding puts below the surface about half the time, so the surface shadows itself (acne)", rlab::labs::lab02::make);
