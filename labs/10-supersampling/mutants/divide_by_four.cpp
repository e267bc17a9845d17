// LAB10 mutant 'divide_by_four': divides the resolve's sum by a fixed 4 instead of the sample count
#include "../lab10.h"

namespace rlab::labs::lab10 {
namespace {

// Right for 4 samples only: 1 sample is 4 times too dark, 16 samples 4 times too bright.
Vec3 resolve_box(const std::vector<Vec3>& samples) {
  Vec3 sum(0.0f);
  for (const Vec3& s : samples) sum += s;
  return sum * 0.25f;
}

Table make() { return Table{nullptr, nullptr, nullptr, resolve_box, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab10

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab10::Table, "mutant:divide_by_four",
                        "divides the resolve's sum by a fixed 4 instead of the sample count", rlab::labs::lab10::make);
