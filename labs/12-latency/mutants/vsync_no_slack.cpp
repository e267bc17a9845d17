// LAB12 mutant 'vsync_no_slack': ceil without the 1e-9 slack: a render ending on a vsync (up to rounding) waits a whole refresh
#include "../lab12.h"

#include <cmath>

namespace rlab::labs::lab12 {
namespace {


double swap_time(const DisplayModel& display, double t0, double render_end_s) {
  if (!display.vsync) return render_end_s;
  const double period = 1.0 / display.refresh_hz;
  const double m = std::ceil((render_end_s - t0) / period);  // the mistake: no slack
  return t0 + m * period;
}

Table make() { return Table{nullptr, nullptr, nullptr, swap_time}; }

}  // namespace
}  // namespace rlab::labs::lab12

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab12::Table, "mutant:vsync_no_slack",
                        "ceil without the 1e-9 slack: a render ending on a vsync (up to rounding) waits a whole refresh", rlab::labs::lab12::make);
