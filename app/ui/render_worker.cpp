#include "render_worker.h"

#include <framework/labs.h>
#include <rlab/base/render.h>

#include <chrono>

namespace rlab::ui {

namespace {

class CoreBackend : public RenderBackend {
 public:
  Expected<Frame> render(const RenderJob& job) override {
    if (labs::is_lab_algorithm(job.settings.algorithm))
      return labs::render_lab_algorithm(job.settings.algorithm, *job.scene, job.camera, job.settings);
    return rlab::render(*job.scene, job.camera, job.settings);
  }
};

}  // namespace

RenderWorker::RenderWorker(std::function<void()> on_done, BackendFactory backend)
    : on_done_(std::move(on_done)), backend_factory_(std::move(backend)), thread_([this] { run(); }) {}

RenderWorker::~RenderWorker() {
  jobs_.stop();
  thread_.join();
}

void RenderWorker::run() {
  std::unique_ptr<RenderBackend> backend =
      backend_factory_ ? backend_factory_() : std::make_unique<CoreBackend>();
  while (std::optional<RenderJob> job = jobs_.wait([] {})) {
    RenderResult result;
    auto t0 = std::chrono::steady_clock::now();
    Expected<Frame> frame = backend->render(*job);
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
