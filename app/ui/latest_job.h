// The hand-off between the UI thread and one background worker thread: the newest job wins
// (a submitted job replaces any still waiting) and so does the newest result (one not yet
// taken is replaced). RenderWorker (render_worker.h) and ReferenceWorker
// (reference_error.h) run their loops on it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>

namespace rlab::ui {

// Jobs taken and not yet finished by any worker of the process. core's render() cannot be
// interrupted (a brute-force ray cast of a 1M-triangle scene takes minutes), so the app's
// exit (app.cpp) ends the process instead of joining a worker while this is above 0.
inline std::atomic<int>& jobs_in_flight() {
  static std::atomic<int> count{0};
  return count;
}

template <class Job, class Result>
class LatestJob {
 public:
  // UI side. Replaces any waiting job; locked(rendering) runs under the lock, told whether
  // a job is in flight (a worker that stops its render in flight marks it there, so the
  // mark cannot reach the job it takes next).
  template <class Locked>
  void submit(Job job, Locked locked) {
    {
      std::lock_guard lock(mutex_);
      pending_ = std::move(job);
      locked(rendering_);
    }
    wake_.notify_all();
  }
  void submit(Job job) {
    submit(std::move(job), [](bool) {});
  }
  // Drops the waiting job; locked(rendering) as for submit.
  template <class Locked>
  void cancel(Locked locked) {
    std::lock_guard lock(mutex_);
    pending_.reset();
    locked(rendering_);
  }
  // The newest result finished since the last call, if any.
  std::optional<Result> take_result() {
    std::lock_guard lock(mutex_);
    std::optional<Result> r = std::move(result_);
    result_.reset();
    return r;
  }
  bool busy() const {  // a job waits or renders
    std::lock_guard lock(mutex_);
    return rendering_ || pending_.has_value();
  }
  uint64_t finished() const {  // results published so far
    std::lock_guard lock(mutex_);
    return finished_;
  }
  // Wakes the worker for good: wait() returns no job from now on.
  void stop() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
      pending_.reset();
    }
    wake_.notify_all();
  }

  // Worker side. Blocks until a job waits and takes it (taken() runs under the lock);
  // nothing once stop() was called.
  template <class Taken>
  std::optional<Job> wait(Taken taken) {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return stop_ || pending_.has_value(); });
    if (stop_) return std::nullopt;
    std::optional<Job> job = std::move(pending_);
    pending_.reset();
    rendering_ = true;
    jobs_in_flight().fetch_add(1);
    taken();
    return job;
  }
  // The job taken last has ended; its result, when there is one, replaces any untaken one.
  void finish(std::optional<Result> result) {
    std::lock_guard lock(mutex_);
    if (rendering_) jobs_in_flight().fetch_sub(1);
    rendering_ = false;
    if (!result) return;
    result_ = std::move(result);
    ++finished_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  std::optional<Result> result_;
  bool rendering_ = false;
  bool stop_ = false;
  uint64_t finished_ = 0;
};

}  // namespace rlab::ui
