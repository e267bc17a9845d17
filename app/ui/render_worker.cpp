#include "render_worker.h"

#include <framework/labs.h>
#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/panorama/capture.h>
#include <rlab/panorama/panorama_io.h>
#include <rlab/panorama/photosphere.h>
#include <rlab/panorama/reproject.h>
#include <rlab/raycast/accel_cache.h>

#include <algorithm>
#include <chrono>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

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
    if (source.movie_frames > 0 && source.file.empty()) {
      if (Status s = capture_movie(job); !s.ok()) return make_error(s.error());
    } else if (!panorama_ || source.version != version_ || job.scene != scene_ || !movie_.empty()) {
      movie_.clear();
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
      if (!distance_ || !movie_.empty()) return make_error("photosphere-depth: a panorama file or a moviesphere has no depth; capture the scene (Photosphere section)");
      frame = pano::reproject_panorama(*panorama_, *distance_, source.eye, camera, job.settings);
    } else {
      frame = pano::render_photosphere(*panorama_, camera, job.settings);
    }
    if (!frame.ok()) return frame;
    if (!movie_.empty()) frame->extra["movie_frame"] = double(size_t(std::max(0, source.movie_frame)) % movie_.size());
    frame->extra["capture_ms"] = capture_ms_;
    frame->extra["panorama_height"] = panorama_->height();
    if (panorama_->ids.empty()) frame->extra["no_ids"] = 1.0;  // the difference view marks no ids
    frame->extra["parallax"] = source.file.empty() ? double(glm::length(job.camera.position - source.eye)) : 0.0;
    return frame;
  }

  // The moviesphere of job.photosphere (captured once per version, the scene's own motion:
  // the animated showcase), and panorama_ pointed at the frame to show.
  Status capture_movie(const RenderJob& job) {
    const PhotosphereSource& source = job.photosphere;
    if (movie_.empty() || source.version != version_) {
      movie_.clear();
      distance_.reset();
      const auto t0 = Clock::now();
      Expected<pano::AnimatedScene> animated = pano::animated_scene("showcase");
      if (!animated.ok()) return make_error(animated.error());
      pano::MovieSettings m;
      m.frames = source.movie_frames;
      m.fps = source.movie_fps;
      m.height = source.movie_height;
      m.method = source.movie_method;
      m.measure = false;
      RenderSettings settings = job.settings;
      settings.algorithm = "zbuffer";
      Expected<pano::Moviesphere> movie = pano::capture_moviesphere(*animated, source.eye, m, settings);
      if (!movie.ok()) return make_error(movie.error());
      for (ColorImage& image : movie->frames) {
        Expected<pano::Panorama> p = pano::make_panorama(std::move(image));
        if (!p.ok()) return make_error(p.error());
        movie_.push_back(std::make_shared<const pano::Panorama>(std::move(*p)));
      }
      capture_ms_ = ms_since(t0);
      version_ = source.version;
      scene_ = job.scene;
    }
    panorama_ = movie_[size_t(std::max(0, source.movie_frame)) % movie_.size()];
    return ok_status();
  }

  std::vector<std::shared_ptr<const pano::Panorama>> movie_;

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
#ifdef __linux__
  // Below the UI thread (Linux nice values are per thread, and the OpenMP team this thread
  // starts inherits it): a long render (a brute-force ray cast of a 1M-triangle scene takes
  // minutes) then takes the cores the UI loop leaves, not the UI loop's share. Measured under
  // Xvfb on 2 shared cores, dense:1M with raycast: 4.9 FPS UI loop before. The reference
  // worker (reference_error.cpp) stays below these, at +5.
  const pid_t tid = pid_t(syscall(SYS_gettid));
  setpriority(PRIO_PROCESS, id_t(tid), std::min(19, getpriority(PRIO_PROCESS, id_t(tid)) + 3));
#endif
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
