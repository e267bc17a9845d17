// Wall-clock timing of the stages a Frame reports (StageTimes, Frame::extra "*_ms") and of
// the benchmarks: std::chrono::steady_clock (monotonic), read as milliseconds in a double.
#pragma once

#include <chrono>
#include <cstdint>

namespace rlab {

using Clock = std::chrono::steady_clock;

// Milliseconds from t0 to now.
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Whole nanoseconds from t0 to now (for sums kept in an integer atomic).
inline int64_t ns_since(Clock::time_point t0) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count();
}

}  // namespace rlab
