#include "render_worker.h"

#include <framework/labs.h>
#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/panorama/capture.h>
#include <rlab/panorama/panorama_io.h>
#include <rlab/panorama/photosphere.h>
#include <rlab/panorama/reproject.h>
#include <rlab/raycast/accel_cache.h>

#include <chrono>

namespace rlab::ui {

namespace {

class CoreBackend : public RenderBackend {
 public:
  Expected<Frame> render(const RenderJob& job) override {
    if (job.settings.algorithm == kPhotosphereAlgorithm || job.settings.algorithm == kPhotosphereDepthAlgorithm)
      return photosphere(job);
    if (labs::is_lab_algorithm(job.settings.algorithm))
      return labs::render_lab_algorithm(job.settings.algorithm, *job.scene, job.camera, job.settings);
    return rlab::render(*job.scene, job.camera, job.settings, accel_);
  }

 private:
  // The panorama of job.photosphere (captured once per source version and scene, with its
  // distances), then the view's lookup, or with "photosphere-depth" the reprojection to the
  // camera's eye (reproject.h). extra: capture_ms (the capture's time, once), parallax (the
  // eye's distance from the capture point: what a plain panorama cannot show).
  Expected<Frame> photosphere(const RenderJob& job) {
    const PhotosphereSource& source = job.photosphere;
    if (!panorama_ || source.version != version_ || job.scene != scene_) {
      const auto t0 = Clock::now();
      Expected<pano::Panorama> loaded = make_error("");
      distance_.reset();
      if (!source.file.empty()) {
        loaded = pano::load_panorama(source.file);
      } else {
        Expected<pano::ScenePanorama> captured = pano::raycast_equirect(*job.scene, source.eye, source.height, job.settings);
        if (!captured.ok()) return make_error(captured.error());
        loaded = pano::make_panorama(std::move(captured->color));
        if (loaded.ok()) loaded->ids = std::move(captured->ids);
        distance_ = std::make_shared<DepthImage>(std::move(captured->distance));
      }
      if (!loaded.ok()) return make_error(loaded.error());
      panorama_ = std::make_shared<pano::Panorama>(std::move(*loaded));
      capture_ms_ = ms_since(t0);
      version_ = source.version;
      scene_ = job.scene;
    }
    const Camera camera = effective_camera(job.camera, job.settings);
    Expected<Frame> frame = make_error("");
    if (job.settings.algorithm == kPhotosphereDepthAlgorithm) {
      if (!distance_) return make_error("photosphere-depth: a panorama file has no depth; capture the scene (Photosphere section)");
      frame = pano::reproject_panorama(*panorama_, *distance_, source.eye, camera, job.settings);
    } else {
      frame = pano::render_photosphere(*panorama_, camera, job.settings);
    }
    if (!frame.ok()) return frame;
    frame->extra["capture_ms"] = capture_ms_;
    frame->extra["panorama_height"] = panorama_->height();
    frame->extra["parallax"] = source.file.empty() ? double(glm::length(job.camera.position - source.eye)) : 0.0;
    return frame;
  }

  // The ray casters' BVH and kd-tree, built once per scene geometry and reused while the
  // camera, lights, shading or other settings change. Keyed on the flattened triangles
  // themselves (accel_cache.h), so a new scene or moved geometry rebuilds it and nothing
  // (a light edit copies the scene) rebuilds it needlessly.
  rc::AccelCache accel_;
  std::shared_ptr<const pano::Panorama> panorama_;
  std::shared_ptr<const DepthImage> distance_;  // captured panoramas only
  uint64_t version_ = 0;
  std::shared_ptr<const Scene> scene_;
  double capture_ms_ = 0;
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
