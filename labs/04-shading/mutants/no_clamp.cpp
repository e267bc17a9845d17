// LAB04 mutant 'no_clamp': Lambert without max(0, ...): a light behind the surface subtracts light
#include "../lab04.h"

namespace rlab::labs::lab04 {
namespace {

float lambert(Vec3 n, Vec3 l) { return glm::dot(n, l); }

Table make() { return Table{lambert, nullptr, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab04

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab04::Table, "mutant:no_clamp",
                        "Lambert without max(0, ...): a light behind the surface subtracts light", rlab::labs::lab04::make);
