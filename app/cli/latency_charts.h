// The PNG charts of `renderlab latency --charts DIR`: error against the prediction horizon
// per predictor, latency stacked by stage for the first frames, and timelines of the true
// and shown head orientation and of the error (rlab/image/plot.h draws them).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/image/image.h>
#include <rlab/latency/pipeline.h>

#include <string>
#include <vector>

namespace rlab::cli {

// Mean error (deg) per predictor (PredictorKind order) for each horizon in horizons_ms.
struct HorizonSweep {
  std::vector<double> horizons_ms;
  std::vector<std::vector<double>> mean_error_deg;  // [predictor][horizon]
};
Expected<HorizonSweep> sweep_horizons(const latency::HeadTrace& trace, const latency::LatencySettings& settings,
                                      const std::vector<double>& horizons_ms);

// The charts as PNG files in dir: error_vs_horizon.png, latency_stages.png, timeline.png,
// error_timeline.png (encoded, not yet written: the caller writes all files at once).
Expected<std::vector<FileContent>> latency_charts(const latency::HeadTrace& trace, const latency::LatencyResult& result,
                                                  const HorizonSweep& sweep, const std::string& dir);

}  // namespace rlab::cli
