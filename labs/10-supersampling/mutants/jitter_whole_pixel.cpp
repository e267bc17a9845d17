// LAB10 mutant 'jitter_whole_pixel': draws each jittered sample uniformly over the whole pixel instead of inside its own cell
#include "../lab10.h"

#include <rlab/sampling/sampling.h>

namespace rlab::labs::lab10 {
namespace {

// Plain random sampling, not stratified: samples clump and leave holes, and the error falls
// more slowly with the sample count.
std::vector<Vec2> jittered_offsets(int n, uint32_t seed) {
  std::vector<Vec2> out;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t k = uint32_t(j * n + i);
      out.push_back({jitter_unit(seed, 2 * k) - 0.5f, jitter_unit(seed, 2 * k + 1) - 0.5f});
    }
  return out;
}

Table make() { return Table{nullptr, nullptr, jittered_offsets, nullptr, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab10

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab10::Table, "mutant:jitter_whole_pixel",
                        "draws each jittered sample uniformly over the whole pixel instead of inside its own cell",
                        rlab::labs::lab10::make);
