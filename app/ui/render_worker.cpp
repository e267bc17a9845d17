#include "render_worker.h"

#include "render.h"

#include <chrono>

namespace rlab::ui {

RenderWorker::RenderWorker(std::function<void()> on_done)
    : on_done_(std::move(on_done)), thread_([this] { run(); }) {}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    pending_.reset();
  }
  wake_.notify_all();
  thread_.join();
}

void RenderWorker::submit(RenderJob job) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(job);
  }
  wake_.notify_all();
}

std::optional<RenderResult> RenderWorker::take_result() {
  std::lock_guard lock(mutex_);
  std::optional<RenderResult> r = std::move(result_);
  result_.reset();
  return r;
}

bool RenderWorker::busy() const {
  std::lock_guard lock(mutex_);
  return rendering_ || pending_.has_value();
}

uint64_t RenderWorker::frames_finished() const {
  std::lock_guard lock(mutex_);
  return finished_;
}

void RenderWorker::run() {
  for (;;) {
    RenderJob job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      job = std::move(*pending_);
      pending_.reset();
      rendering_ = true;
    }
    RenderResult result;
    auto t0 = std::chrono::steady_clock::now();
    Expected<Frame> frame = render(*job.scene, job.camera, job.settings);
    result.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (frame)
      result.frame = std::make_shared<const Frame>(std::move(frame).value());
    else
      result.error = frame.error();
    result.job = std::move(job);
    {
      std::lock_guard lock(mutex_);
      result_ = std::move(result);  // an untaken older result is superseded
      rendering_ = false;
      ++finished_;
    }
    if (on_done_) on_done_();
  }
}

}  // namespace rlab::ui
