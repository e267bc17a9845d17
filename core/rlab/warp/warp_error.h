// The error of a warped frame against a fresh render at the same view (issue 16: RMSE,
// pixels off, holes). RMSE is metrics.h color_error (linear colour clamped to [0, 1], every
// pixel, holes included in their hole colour); pixels off are pixels whose triangle ids
// differ (background counts as an id; holes have the background id).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>

#include <cstdint>

namespace rlab::warp {

struct WarpError {
  double rmse = 0;
  uint64_t pixels_off = 0;  // ids differ
  uint64_t holes = 0;       // the warped frame's extra["holes"] (0 when absent)
  uint64_t pixels = 0;
};

// Error when the sizes differ.
Expected<WarpError> warp_error(const Frame& warped, const Frame& fresh);

}  // namespace rlab::warp
