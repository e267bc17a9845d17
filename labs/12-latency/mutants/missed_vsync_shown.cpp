// LAB12 mutant 'missed_vsync_shown': a render that missed a vsync shown at that vsync (floor, not ceil): on screen before it is finished
#include "../lab12.h"

#include <cmath>

namespace rlab::labs::lab12 {
namespace {


double swap_time(const DisplayModel& display, double t0, double render_end_s) {
  if (!display.vsync) return render_end_s;
  const double period = 1.0 / display.refresh_hz;
  const double m = std::floor((render_end_s - t0) / period + 1e-9);  // the mistake: floor
  return t0 + m * period;
}

Table make() { return Table{nullptr, nullptr, nullptr, swap_time}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "mutant:missed_vsync_shown",
                        "a render that missed a vsync shown at that vsync (floor, not ceil): on screen before it is finished", rlab::labs::lab12::make);
