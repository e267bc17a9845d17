// The sweep's worker thread (contract in speed_sweep_worker.h).
#include "speed_sweep_worker.h"

#include <algorithm>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace rlab::ui {

SpeedSweepWorker::SpeedSweepWorker(std::function<void()> on_done)
    : on_done_(std::move(on_done)), thread_([this] { run(); }) {}

SpeedSweepWorker::~SpeedSweepWorker() {
  jobs_.stop();
  superseded_ = true;
  thread_.join();
}

void SpeedSweepWorker::submit(SweepJob job) {
  jobs_.submit(std::move(job), [this](bool rendering) {
    if (rendering) superseded_ = true;
  });
}

void SpeedSweepWorker::cancel() {
  jobs_.cancel([this](bool rendering) {
    if (rendering) superseded_ = true;
  });
}

void SpeedSweepWorker::run() {
#ifdef __linux__
  // Below the views' renders and the UI (nice + 5, inherited by the OpenMP team it starts).
  const pid_t tid = pid_t(syscall(SYS_gettid));
  setpriority(PRIO_PROCESS, id_t(tid), std::min(19, getpriority(PRIO_PROCESS, id_t(tid)) + 5));
#endif
  while (std::optional<SweepJob> job = jobs_.wait([this] {
           superseded_ = false;
           done_ = 0;
           total_ = 0;
         })) {
    {
      std::lock_guard lock(partial_mutex_);
      partial_.clear();
    }
    auto on_point = [this](const SweepPoint& p) {
      {
        std::lock_guard lock(partial_mutex_);
        partial_.push_back(p);
      }
      if (on_done_) on_done_();  // wake the UI: the chart grows point by point
    };
    auto progress = [this](int done, int total) {
      done_ = done;
      total_ = total;
      return !superseded_.load();
    };
    Expected<SpeedSweep> sweep =
        run_speed_sweep(*job->scene, job->camera, job->settings, job->lod_level, job->options, progress, on_point);
    if (!sweep && superseded_.load()) {
      jobs_.finish(std::nullopt);
      continue;
    }
    Result result;
    if (sweep) result.sweep = std::make_shared<const SpeedSweep>(std::move(sweep).value());
    else result.error = sweep.error();
    result.job = std::move(*job);
    {
      std::lock_guard lock(partial_mutex_);
      partial_.clear();
    }
    jobs_.finish(std::move(result));
    if (on_done_) on_done_();
  }
}

}  // namespace rlab::ui
