#include "gpu_backend.h"

#include "gl/gl_api.h"
#include "gl/gpu_renderer.h"
#include "gl/headless_context.h"

namespace rlab::ui {

namespace {

class GpuBackend : public RenderBackend {
 public:
  GpuBackend() {
    auto context = gl::HeadlessContext::create();
    if (!context) {
      error_ = "GPU reference unavailable: " + context.error();
      return;
    }
    context_ = std::move(context).value();
    auto renderer = gl::GpuRenderer::create();
    if (!renderer) {
      error_ = "GPU reference unavailable: " + renderer.error();
      return;
    }
    renderer_ = std::move(renderer).value();
  }
  ~GpuBackend() override {
    renderer_.reset();  // while its context is current (it is, on this thread)
    context_.reset();
  }

  Expected<Frame> render(const RenderJob& job) override {
    if (!renderer_) return make_error(error_);
    // A scene edit replaces the app's scene object, so the pointer names the version; the
    // one uploaded is held, so its address cannot come back for another scene.
    if (uploaded_ != job.scene) {
      if (Status st = renderer_->set_scene(*job.scene); !st) return make_error(st.error());
      uploaded_ = job.scene;
    }
    Expected<Frame> frame = renderer_->render(job.camera, job.settings);
    if (std::string e = gl::take_gl_errors("GPU reference"); !e.empty() && frame) return make_error(e);
    return frame;
  }

 private:
  std::unique_ptr<gl::HeadlessContext> context_;
  std::unique_ptr<gl::GpuRenderer> renderer_;
  std::shared_ptr<const Scene> uploaded_;
  std::string error_;
};

}  // namespace

std::unique_ptr<RenderBackend> make_gpu_backend() { return std::make_unique<GpuBackend>(); }

}  // namespace rlab::ui
