// The anti-aliasing reference, rendered pass by pass on a worker thread, and the error of
// a frame against it (contract in reference_error.h).
#include "reference_error.h"

#include <rlab/base/render.h>
#include <rlab/sampling/sampling.h>
#include <rlab/sampling/speed_sweep.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace rlab::ui {

RenderSettings reference_settings(const RenderSettings& s) {
  // core's definition of the 16 x 16 reference (speed_sweep.h), on every core, with the
  // current texture footprint scale kept (the sweep's reference resets it to 1).
  RenderSettings r = sweep_reference_settings(s);
  r.threads = 0;
  r.footprint_scale = s.footprint_scale;
  return r;
}

bool same_reference_inputs(const RenderSettings& a_in, const RenderSettings& b_in) {
  const RenderSettings a = reference_settings(a_in), b = reference_settings(b_in);
  auto same = [](const std::optional<Vec3>& p, const std::optional<Vec3>& q) {
    return p.has_value() == q.has_value() && (!p || *p == *q);
  };
  return a.width == b.width && a.height == b.height && a.shading == b.shading && a.ambient == b.ambient &&
         a.normals == b.normals && a.cull_backfaces == b.cull_backfaces && a.shininess == b.shininess &&
         same(a.specular, b.specular) && same(a.diffuse, b.diffuse) && same(a.ambient_color, b.ambient_color) &&
         a.near_plane == b.near_plane && a.far_plane == b.far_plane && a.textures == b.textures &&
         a.normal_maps == b.normal_maps;
}

Expected<ReferenceFrame> render_reference(const Scene& scene, const Camera& camera_in, const RenderSettings& settings,
                                          const std::function<bool(int, int)>& keep_going) {
  const auto t0 = std::chrono::steady_clock::now();
  if (Status st = validate(settings); !st) return make_error(st.error());
  if (Status st = validate(scene); !st) return make_error(st.error());
  const Camera camera = effective_camera(camera_in, settings);
  if (Status st = validate(camera); !st) return make_error(st.error());
  const AlgorithmInfo* algo = find_algorithm(settings.algorithm);
  if (!algo) return make_error("reference: unknown algorithm '" + settings.algorithm + "'");

  // One full pass per sample position, summed per pixel in sample order (as
  // render_supersampled() does), then scaled by 1 / N.
  const std::vector<Vec2> positions = sample_positions(settings.aa, settings.samples, settings.aa_seed);
  RenderSettings pass = settings;
  pass.aa = AntiAliasing::none;
  pass.samples = 1;
  pass.shade = true;
  pass.footprint_scale = 1.0f / std::sqrt(float(positions.size()));  // as the driver: a sample's footprint
  ReferenceFrame ref;
  std::vector<Vec3> sum(size_t(settings.width) * size_t(settings.height), Vec3(0.0f));
  for (size_t s = 0; s < positions.size(); ++s) {
    pass.subpixel_offset = positions[s];
    Expected<Frame> frame = algo->render(scene, camera, pass);
    if (!frame) return make_error(frame.error());
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += frame->color.pixels[i];
    if (s == 0) ref.ids = std::move(frame->ids);
    if (keep_going && !keep_going(int(s) + 1, int(positions.size()))) return make_error("superseded");
  }
  const float inv = 1.0f / float(positions.size());
  ref.color = ColorImage(settings.width, settings.height);
  for (size_t i = 0; i < sum.size(); ++i) ref.color.pixels[i] = sum[i] * inv;
  ref.edges = edge_mask(ref.ids);
  ref.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return ref;
}

FrameError frame_error(const ColorImage& color, const ReferenceFrame& reference) {
  assert(color.width == reference.color.width && color.height == reference.color.height);
  return {color_error(color, reference.color), color_error(color, reference.color, &reference.edges)};
}

// ---------------------------------------------------------------------------------------
// Worker

ReferenceWorker::ReferenceWorker(std::function<void()> on_done)
    : on_done_(std::move(on_done)), thread_([this] { run(); }) {}

ReferenceWorker::~ReferenceWorker() {
  jobs_.stop();
  superseded_ = true;
  thread_.join();
}

void ReferenceWorker::submit(ReferenceJob job) {
  // Stop the one in flight after its pass.
  jobs_.submit(std::move(job), [this](bool rendering) {
    if (rendering) superseded_ = true;
  });
}

void ReferenceWorker::cancel() {
  jobs_.cancel([this](bool rendering) {
    if (rendering) superseded_ = true;
  });
}

void ReferenceWorker::run() {
#ifdef __linux__
  // Lower this thread's priority (Linux nice values are per thread, and the OpenMP team it
  // starts inherits it): the views' own renders and the UI come first, the reference uses
  // what is left.
  const pid_t tid = pid_t(syscall(SYS_gettid));
  setpriority(PRIO_PROCESS, id_t(tid), std::min(19, getpriority(PRIO_PROCESS, id_t(tid)) + 5));
#endif
  while (std::optional<ReferenceJob> job = jobs_.wait([this] {
           superseded_ = false;
           done_ = 0;
         })) {
    auto progress = [this](int done, int) {
      done_ = done;
      return !superseded_.load();
    };
    Expected<ReferenceFrame> ref = render_reference(*job->scene, job->camera, job->settings, progress);
    // A stopped render has no result: its successor is pending. (Only a submit or cancel
    // during the render sets superseded_, and the render stops only when it is set.)
    if (!ref && superseded_.load()) {
      jobs_.finish(std::nullopt);
      continue;
    }
    Result result;
    if (ref) result.frame = std::make_shared<const ReferenceFrame>(std::move(ref).value());
    else result.error = ref.error();
    result.job = std::move(*job);
    jobs_.finish(std::move(result));
    if (on_done_) on_done_();
  }
}

}  // namespace rlab::ui
