// LAB12 mutant 'nearest_snapshot': the nearest VWG tick instead of the newest at or before the request: a snapshot from the future
#include "../lab12.h"

#include <cmath>

namespace rlab::labs::lab12 {
namespace {


double snapshot_time(const VwgModel& vwg, double t0, double request_s) {
  if (vwg.synchronized) return request_s;
  const long j = long(std::round((request_s - t0) * vwg.rate_hz));  // the mistake: round, not floor
  return t0 + double(j) / vwg.rate_hz;
}

Table make() { return Table{nullptr, nullptr, snapshot_time, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "mutant:nearest_snapshot",
                        "the nearest VWG tick instead of the newest at or before the request: a snapshot from the future", rlab::labs::lab12::make);
