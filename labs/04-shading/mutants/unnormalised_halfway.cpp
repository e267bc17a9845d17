// LAB04 mutant 'unnormalised_halfway': returns l + v as the halfway vector without dividing by |l + v|
#include "../lab04.h"

namespace rlab::labs::lab04 {
namespace {

Vec3 halfway(Vec3 l, Vec3 v) { return l + v; }

Table make() { return Table{nullptr, halfway, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab04

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab04::Table, "mutant:unnormalised_halfway",
                        "returns l + v as the halfway vector without dividing by |l + v|", rlab::labs::lab04::make);
