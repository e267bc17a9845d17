// LAB12 mutant 'sync_ignored': synchronised VWG ignored: the render takes the free-running tick before the request, a stale snapshot
#include "../lab12.h"

#include <cmath>

namespace rlab::labs::lab12 {
namespace {


double snapshot_time(const VwgModel& vwg, double t0, double request_s) {
  // The mistake: the newest tick even when the VWG should snapshot at the request.
  const long j = long(std::floor((request_s - t0) * vwg.rate_hz + 1e-9));
  return t0 + double(j) / vwg.rate_hz;
}

Table make() { return Table{nullptr, nullptr, snapshot_time, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "mutant:sync_ignored",
                        "synchronised VWG ignored: the render takes the free-running tick before the request, a stale snapshot", rlab::labs::lab12::make);
