// Rendering off the UI thread. One worker thread per view slot (CPU algorithms, and the GPU
// reference in its own headless GL context: gpu_backend.h) renders the newest job it was
// given; jobs submitted while it renders replace each other (only the newest waits), so a
// changed setting supersedes every stale request. core's render() cannot be
// interrupted, so the render in flight finishes; the UI keeps showing the last finished
// frame and marks it stale until a frame of the current generation arrives.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include "latest_job.h"
#include <rlab/base/settings.h>
#include <rlab/panorama/moviesphere.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace rlab::ui {

// Where the "photosphere" algorithm's panorama comes from: a file, or a capture of the scene
// with the spherical ray caster at `eye` (core/rlab/panorama/capture.h). The worker keeps the
// panorama until `version` changes, so looking around only re-samples it.
struct PhotosphereSource {
  std::string file;  // empty: capture the scene
  Vec3 eye{0.0f};
  int height = 2048;  // of the captured equirectangular image (width = 2 height)
  uint64_t version = 0;
  // A moviesphere instead (movie_frames > 0, no file): the animated showcase captured
  // frame by frame at `eye` (core/rlab/panorama/moviesphere.h), at movie_height; the worker
  // keeps the frames until `version` changes and shows frame movie_frame.
  int movie_frames = 0;
  double movie_fps = 12.0;
  int movie_height = 512;
  pano::MovieMethod movie_method = pano::MovieMethod::rig;
  int movie_frame = 0;
};
inline constexpr const char* kPhotosphereAlgorithm = "photosphere";
inline constexpr const char* kPhotosphereDepthAlgorithm = "photosphere-depth";  // reprojected with the captured depth

struct RenderJob {
  uint64_t generation = 0;  // the UI's counter of render-relevant changes
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const WorldGeometry> world;  // flatten(*scene), for the inspector
  Camera camera;            // before near/far overrides
  RenderSettings settings;  // settings.algorithm names the CPU algorithm
  PhotosphereSource photosphere;  // for settings.algorithm == "photosphere"
};

struct RenderResult {
  RenderJob job;
  std::shared_ptr<const Frame> frame;  // null on error
  std::string error;
  double wall_ms = 0;  // render() call as seen by the worker (validation + algorithm)
};

// What renders a worker's jobs. It is created, used and destroyed on the worker's own
// thread: a GL context is current on one thread only.
class RenderBackend {
 public:
  virtual ~RenderBackend() = default;
  virtual Expected<Frame> render(const RenderJob& job) = 0;
};
using BackendFactory = std::function<std::unique_ptr<RenderBackend>()>;

class RenderWorker {
 public:
  // on_done runs on the worker thread after each finished render (the app wakes its
  // event loop with it). Without a factory the worker renders with core's render().
  explicit RenderWorker(std::function<void()> on_done = {}, BackendFactory backend = {});
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  // Replaces any job still waiting; the worker starts it when the current render ends.
  void submit(RenderJob job) { jobs_.submit(std::move(job)); }
  // The newest result finished since the last call, if any.
  std::optional<RenderResult> take_result() { return jobs_.take_result(); }
  bool busy() const { return jobs_.busy(); }  // a job waits or renders
  uint64_t frames_finished() const { return jobs_.finished(); }

 private:
  void run();

  LatestJob<RenderJob, RenderResult> jobs_;
  std::function<void()> on_done_;
  BackendFactory backend_factory_;
  std::thread thread_;
};

}  // namespace rlab::ui
