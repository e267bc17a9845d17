// The sample view of the pixel inspector (sample_view.h has the tracing, no ImGui): the
// inspected pixel magnified, the triangles that reach into it, the current pattern's
// sample positions coloured by what each sees, the pixel centre, the resolved colour next
// to the frame's, and the coverage count per triangle. It shows the first CPU slot's
// samples (the GPU reference has no supersampling), traced with a BVH built once per scene
// off the UI thread; the samples are traced again when the pixel or the frame changes.
#pragma once

#include "app_state.h"
#include "sample_view.h"

#include <future>
#include <memory>
#include <optional>

namespace rlab::ui {

class SampleViewPanel {
 public:
  explicit SampleViewPanel(const AppState& state) : state_(state) {}
  void draw(int x, int y);
  // Nothing pinned, or the tracer of the shown scene is built (--quit-after-frames waits).
  bool settled() const;

 private:
  const Slot* source_slot() const;  // the first CPU slot with a frame
  // The tracer for the slot's world, or false (and a line saying so) while its BVH builds.
  bool tracer_ready(const Slot& slot);
  void trace(const Slot& slot, int x, int y);  // samples_ of pixel (x, y)

  const AppState& state_;
  std::unique_ptr<SampleTracer> tracer_;
  std::future<std::unique_ptr<SampleTracer>> tracer_build_;  // its BVH, off the UI thread
  std::shared_ptr<const Frame> samples_source_;
  std::unique_ptr<FrameSampler> sampler_;  // for samples_source_
  std::optional<PixelSamples> samples_;
};

}  // namespace rlab::ui
