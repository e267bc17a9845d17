// The benches' own PNG charts (core/rlab/image/plot.h), drawn from the CSV each bench has
// just written, so no chart needs a tool beyond the build (they replace docs/*.py):
//   bench painter      DIR/bench_painter_sweep.csv -> DIR/painter_sweep.png
//                      (BSP build time, pieces per triangle, frame time, against triangles)
//   bench raycast      --sweep FILE.csv           -> FILE.png (time per frame against triangles)
//   bench quality      DIR/quality.csv            -> DIR/quality_frontier_SCENE.png (RMSE against
//                      time, log-log, the frontier) and DIR/quality_samples_SCENE.png (RMSE
//                      against samples per pixel, z-buffer, per pattern), whole image and edges
// Each returns the PNGs written, or an error naming the file and the problem. `renderlab bench
// charts quality|raycast|painter CSV OUT` redraws them from a CSV without measuring again.
#pragma once

#include <rlab/base/expected.h>

#include <string>
#include <vector>

namespace rlab::bench {

Expected<std::vector<std::string>> write_painter_sweep_chart(const std::string& csv, const std::string& png);
Expected<std::vector<std::string>> write_raycast_sweep_chart(const std::string& csv, const std::string& png);
Expected<std::vector<std::string>> write_quality_charts(const std::string& csv, const std::string& out_dir);

// Prints "chart: PATH" per PNG, or the error on stderr; the bench's exit code (0 or 1).
int report_charts(const Expected<std::vector<std::string>>& written);

}  // namespace rlab::bench
