// The render worker's cache of the ray casters' acceleration structure (app/ui/render_worker.h,
// core/rlab/raycast/accel_cache.h): while the camera or the lights change the worker reuses
// the BVH it built; a scene whose geometry moved gets a new one. Ground truth: core's
// render() without a cache (a fresh build), bit for bit.
#include "../test_support.h"

#include "render_worker.h"

#include <rlab/base/render.h>
#include <rlab/scene/builtin_scenes.h>

#include <glm/gtc/matrix_transform.hpp>

#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>

using namespace rlab;
using namespace rlab::ui;

namespace {

// Submits the job and waits for its result (the worker renders one job at a time).
RenderResult render_on(RenderWorker& worker, RenderJob job) {
  worker.submit(std::move(job));
  for (int i = 0; i < 60000; ++i) {
    if (std::optional<RenderResult> r = worker.take_result()) return *r;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  FAIL("the worker gave no result in 60 s");
  return {};
}

bool same_frame(const Frame& a, const Frame& b) {
  auto same = [](const auto& x, const auto& y) {
    using T = typename std::decay_t<decltype(x.pixels)>::value_type;
    return x.pixels.size() == y.pixels.size() &&
           std::memcmp(x.pixels.data(), y.pixels.data(), x.pixels.size() * sizeof(T)) == 0;
  };
  return same(a.color, b.color) && same(a.ids, b.ids) && same(a.depth, b.depth) && same(a.bary, b.bary);
}

}  // namespace

TEST_CASE("render worker: the BVH is built once per scene geometry, reused while the camera and lights change") {
  auto loaded = make_builtin_scene(kDefaultSceneName);
  REQUIRE(loaded.ok());
  auto scene = std::make_shared<const Scene>(*loaded);
  RenderWorker worker;
  RenderJob job;
  job.scene = scene;
  job.camera = scene->camera.value_or(framing_camera(*scene));
  job.settings.algorithm = "raycast-bvh";
  job.settings.width = 120;
  job.settings.height = 72;
  job.settings.shadows = true;

  RenderResult first = render_on(worker, job);
  REQUIRE(first.frame);
  CHECK(first.frame->extra.at("accel_reused") == 0.0);

  // The camera orbits: reused, and the frame is a fresh build's.
  job.generation = 1;
  job.camera.position += Vec3(0.4f, 0.2f, 0.0f);
  RenderResult moved = render_on(worker, job);
  REQUIRE(moved.frame);
  CHECK(moved.frame->extra.at("accel_reused") == 1.0);
  CHECK(moved.frame->extra.at("build_ms") == 0.0);
  auto fresh = render(*scene, job.camera, job.settings);
  REQUIRE(fresh.ok());
  CHECK(same_frame(*moved.frame, *fresh));

  // A light edit copies the scene (a new pointer, the same triangles): still reused.
  auto lit = std::make_shared<Scene>(*scene);
  if (!lit->lights.empty()) lit->lights[0].intensity *= 0.5f;
  job.scene = lit;
  job.generation = 2;
  RenderResult relit = render_on(worker, job);
  REQUIRE(relit.frame);
  CHECK(relit.frame->extra.at("accel_reused") == 1.0);

  // Moved geometry: rebuilt, and again the fresh build's frame.
  auto shifted = std::make_shared<Scene>(*lit);
  shifted->meshes[0].model = glm::translate(shifted->meshes[0].model, Vec3(0.0f, 0.3f, 0.0f));
  job.scene = shifted;
  job.generation = 3;
  RenderResult rebuilt = render_on(worker, job);
  REQUIRE(rebuilt.frame);
  CHECK(rebuilt.frame->extra.at("accel_reused") == 0.0);
  CHECK(rebuilt.frame->extra.at("build_ms") > 0.0);
  auto fresh_shifted = render(*shifted, job.camera, job.settings);
  REQUIRE(fresh_shifted.ok());
  CHECK(same_frame(*rebuilt.frame, *fresh_shifted));

  // The kd-tree through the same worker: built once too.
  job.settings.algorithm = "raycast-kd";
  job.generation = 4;
  RenderResult kd1 = render_on(worker, job);
  job.generation = 5;
  job.camera.position += Vec3(-0.2f, 0.0f, 0.1f);
  RenderResult kd2 = render_on(worker, job);
  REQUIRE((kd1.frame && kd2.frame));
  CHECK(kd1.frame->extra.at("accel_reused") == 0.0);
  CHECK(kd2.frame->extra.at("accel_reused") == 1.0);
}

namespace {

// A backend that renders nothing until it is let go: a render core cannot interrupt.
struct GatedBackend : RenderBackend {
  std::atomic<bool>* started;
  std::atomic<bool>* release;
  GatedBackend(std::atomic<bool>* s, std::atomic<bool>* r) : started(s), release(r) {}
  Expected<Frame> render(const RenderJob&) override {
    started->store(true);
    while (!release->load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return make_error("released");
  }
};

}  // namespace

TEST_CASE("render worker: jobs_in_flight counts a render from when it is taken to when it ends (the app's exit reads it)") {
  const int before = jobs_in_flight().load();
  std::atomic<bool> started{false}, release{false};
  RenderWorker worker({}, [&] { return std::make_unique<GatedBackend>(&started, &release); });
  CHECK(jobs_in_flight().load() == before);  // an idle worker holds none
  worker.submit(RenderJob{});
  for (int i = 0; i < 60000 && !started.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(started.load());
  CHECK(jobs_in_flight().load() == before + 1);
  CHECK(worker.busy());
  release.store(true);
  RenderResult r = render_on(worker, RenderJob{});  // the first job's error, or the second's
  CHECK(r.error == "released");
  for (int i = 0; i < 60000 && worker.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK(jobs_in_flight().load() == before);
}
