// The speed-against-accuracy sweep (core/rlab/sampling/speed_sweep.h) off the UI thread: one
// background thread, at a lower priority than the views' workers (as the reference's), runs
// the newest submitted sweep; submitting or cancelling stops the one in flight after its
// current point (the error "superseded", no result). No ImGui here.
#pragma once

#include <rlab/sampling/speed_sweep.h>

#include "latest_job.h"

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace rlab::ui {

struct SweepJob {
  std::shared_ptr<const Scene> scene;  // the full scene (LOD levels are made from it)
  Camera camera;                       // before near/far overrides
  RenderSettings settings;             // view A's settings: the current point
  int lod_level = 0;                   // view A's uniform LOD level (0: off)
  SweepOptions options;
  uint64_t id = 0;                     // the caller's tag
};

class SpeedSweepWorker {
 public:
  explicit SpeedSweepWorker(std::function<void()> on_done = {});
  ~SpeedSweepWorker();
  SpeedSweepWorker(const SpeedSweepWorker&) = delete;
  SpeedSweepWorker& operator=(const SpeedSweepWorker&) = delete;

  void submit(SweepJob job);
  void cancel();
  struct Result {
    SweepJob job;
    std::shared_ptr<const SpeedSweep> sweep;  // null on error
    std::string error;
  };
  std::optional<Result> take_result() { return jobs_.take_result(); }
  bool busy() const { return jobs_.busy(); }
  // Of the sweep in flight: points done (the reference counts as one) of total.
  int done() const { return done_.load(); }
  int total() const { return total_.load(); }
  // The points of the sweep in flight measured so far (empty when none is).
  std::vector<SweepPoint> partial() const {
    std::lock_guard lock(partial_mutex_);
    return partial_;
  }

 private:
  void run();

  LatestJob<SweepJob, Result> jobs_;
  std::atomic<bool> superseded_{false};
  std::atomic<int> done_{0}, total_{0};
  mutable std::mutex partial_mutex_;
  std::vector<SweepPoint> partial_;
  std::function<void()> on_done_;
  std::thread thread_;
};

}  // namespace rlab::ui
