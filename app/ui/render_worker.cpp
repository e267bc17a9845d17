#include "render_worker.h"

#include "render.h"

#include <chrono>

namespace rlab::ui {

RenderWorker::RenderWorker(std::function<void()> on_done)
    : on_done_(std::move(on_done)), thread_([this] { run(); }) {}

RenderWorker::~RenderWorker() {
  jobs_.stop();
  thread_.join();
}

void RenderWorker::run() {
  while (std::optional<RenderJob> job = jobs_.wait([] {})) {
    RenderResult result;
    auto t0 = std::chrono::steady_clock::now();
    Expected<Frame> frame = render(*job->scene, job->camera, job->settings);
    result.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (frame)
      result.frame = std::make_shared<const Frame>(std::move(frame).value());
    else
      result.error = frame.error();
    result.job = std::move(*job);
    jobs_.finish(std::move(result));  // an untaken older result is superseded
    if (on_done_) on_done_();
  }
}

}  // namespace rlab::ui
