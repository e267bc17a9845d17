// The live error against the reference (docs/antialiasing.md, "In the app"): the reference
// frame is the same scene and camera rendered by the z-buffer with the 16 x 16 ordered grid
// (kMaxSamples = 256 passes) and bilinear texture filtering, as `renderlab bench quality`
// takes it; the error of a frame is RMSE / PSNR over linear colour clamped to [0, 1]
// (core/metrics.h) over the whole image and over the reference's edge pixels (3 x 3
// neighbourhoods of its first-sample id buffer holding more than one id).
//
// The reference is rendered pass by pass here (the accumulation of render_supersampled():
// the same sample order, the same float sums, then one multiplication by 1/256, so it is
// bit-identical to render() with aa = grid, samples = 256), which gives the worker a
// progress count and a point between passes to stop when the inputs change. No ImGui here.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/image/metrics.h>
#include <rlab/scene/scene.h>

#include "latest_job.h"

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <thread>

namespace rlab::ui {

// The settings of the reference of a frame rendered with `s`: zbuffer, grid 256, bilinear,
// the edge-function inside test, float32 depth, perspective interpolation; size, shading,
// material overrides, near/far, culling and textures stay the frame's.
RenderSettings reference_settings(const RenderSettings& s);

// True when frames rendered with a and b have the same reference (every field
// reference_settings() keeps is equal).
bool same_reference_inputs(const RenderSettings& a, const RenderSettings& b);

struct ReferenceFrame {
  ColorImage color;       // linear, the mean of the 256 passes
  IdImage ids;            // the first pass's (offset (-15/32, -15/32))
  Image<uint8_t> edges;   // edge_mask(ids)
  double ms = 0;          // wall time of the 256 passes
};

// Renders the reference of (scene, camera, settings) (settings as reference_settings()
// returns them; camera before near/far overrides). keep_going(done, total) runs after each
// pass; when it returns false the render stops with the error "superseded".
Expected<ReferenceFrame> render_reference(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                          const std::function<bool(int, int)>& keep_going = {});

struct FrameError {
  ErrorStats whole, edges;
};
// The frame's colour against the reference (same size: asserted).
FrameError frame_error(const ColorImage& color, const ReferenceFrame& reference);

struct ReferenceJob {
  std::shared_ptr<const Scene> scene;
  Camera camera;            // before near/far overrides
  RenderSettings settings;  // reference_settings() of the frame's
};

// One background thread that renders the newest submitted reference. Submitting a job
// stops the one in flight after its current pass (superseded) and starts the new one.
class ReferenceWorker {
 public:
  explicit ReferenceWorker(std::function<void()> on_done = {});
  ~ReferenceWorker();
  ReferenceWorker(const ReferenceWorker&) = delete;
  ReferenceWorker& operator=(const ReferenceWorker&) = delete;

  void submit(ReferenceJob job);
  // Drops the waiting job and stops the one in flight after its current pass.
  void cancel();
  // The last finished reference and its job, if one finished since the last call.
  struct Result {
    ReferenceJob job;
    std::shared_ptr<const ReferenceFrame> frame;  // null on error
    std::string error;
  };
  std::optional<Result> take_result() { return jobs_.take_result(); }
  bool busy() const { return jobs_.busy(); }
  int passes_done() const { return done_.load(); }  // of the render in flight

 private:
  void run();

  LatestJob<ReferenceJob, Result> jobs_;
  std::atomic<bool> superseded_{false};
  std::atomic<int> done_{0};
  std::function<void()> on_done_;
  std::thread thread_;
};

}  // namespace rlab::ui
