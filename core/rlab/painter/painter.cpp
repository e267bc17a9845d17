// The painter's algorithm: sort by depth, draw back to front, no depth test.
// Sources: lecture 8, "Painter's Algorithm"; Newell, Newell and Sancha 1972, "A solution
// to the hidden surface problem" (the depth sort it starts from); Foley, van Dam, Feiner
// and Hughes, Computer Graphics: Principles and Practice, 2nd ed., sec. 15.5.1.
#include <rlab/painter/painter.h>

#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>
#include <rlab/raster/pipeline.h>

#include <algorithm>
#include <numeric>

namespace rlab::painter {

namespace {

// The depth w = (p - eye) . forward of a world-space point, and a triangle's key from its
// vertices' depths: one formula for both ways of computing keys, so they agree bit for bit.
float eye_depth(Vec3 p, Vec3 eye, Vec3 forward) { return glm::dot(p - eye, forward); }

// The depths of a mesh's vertices in world space, as eye_depth(world_position(m.model, p)).
// An identity model (the course's meshes) skips the matrix: there world_position(p) is
// (1 x + 0 y) + (0 z + 0 1) per axis, which is p + 0 bit for bit (x unless x is -0, then +0),
// so the keys are the flattened world's still. On the bunny the sort thread beside flatten
// takes 0.33 ms instead of 0.36.
void mesh_depths(const Mesh& m, Vec3 eye, Vec3 forward, float* w) {
  if (m.model == Mat4(1.0f))
    for (size_t v = 0; v < m.positions.size(); ++v) w[v] = eye_depth(m.positions[v] + Vec3(0.0f), eye, forward);
  else
    for (size_t v = 0; v < m.positions.size(); ++v) w[v] = eye_depth(world_position(m.model, m.positions[v]), eye, forward);
}

float triangle_key(PainterSort sort, float w0, float w1, float w2) {
  return sort == PainterSort::farthest  ? std::max({w0, w1, w2})
         : sort == PainterSort::nearest ? std::min({w0, w1, w2})
                                        : (w0 + w1 + w2) / 3.0f;
}

// The vertex stage and set-up in the sorted order (a clipped triangle's pieces share its
// key and stay together), so that the draw reads the triangles in sequence.
void project_sorted(const WorldGeometry& world, const Camera& camera, const RenderSettings& settings,
                    const std::vector<uint32_t>& sorted, PainterPlan& plan) {
  plan.geometry = raster::project_triangles(world, camera, settings, &sorted);
  plan.order.resize(plan.geometry.triangles.size());
  std::iota(plan.order.begin(), plan.order.end(), 0u);
}

}  // namespace

std::vector<float> depth_keys(const WorldGeometry& world, const Camera& camera, PainterSort sort,
                              int threads) {
  const Vec3 eye = camera.position, forward = camera_forward(camera);
  threads = thread_count(threads);
  // Each vertex's depth once (a vertex is shared by about six triangles), then each
  // triangle's key from its three: the same dot products, so the same keys.
  std::vector<float> w(world.positions.size());
  const int64_t vertices = int64_t(w.size());
  std::vector<float> keys(world.triangles.size());
  const int64_t n = int64_t(keys.size());
#pragma omp parallel num_threads(threads)
  {
#pragma omp for schedule(static)
    for (int64_t v = 0; v < vertices; ++v) w[size_t(v)] = eye_depth(world.positions[size_t(v)], eye, forward);
#pragma omp for schedule(static)
    for (int64_t i = 0; i < n; ++i) {
      const glm::uvec3 tri = world.triangles[size_t(i)];
      keys[size_t(i)] = triangle_key(sort, w[tri.x], w[tri.y], w[tri.z]);
    }
  }
  return keys;
}

std::vector<float> depth_keys(const Scene& scene, const Camera& camera, PainterSort sort) {
  const Vec3 eye = camera.position, forward = camera_forward(camera);
  // No zeroing first: every key and depth is written before it is read, and zeroing wrote
  // every fresh page twice.
  std::vector<float, raster::UninitializedAllocator<float>> w;
  std::vector<float> keys;
  keys.reserve(triangle_count(scene));
  for (const Mesh& m : scene.meshes) {
    w.resize(m.positions.size());
    mesh_depths(m, eye, forward, w.data());
    const uint32_t* index = m.indices.data();
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
      keys.push_back(triangle_key(sort, w[index[t]], w[index[t + 1]], w[index[t + 2]]));
  }
  return keys;
}

std::vector<uint32_t> depth_order(const WorldGeometry& world, const Camera& camera,
                                  PainterSort sort) {
  const Vec3 eye = camera.position, forward = camera_forward(camera);
  // As depth_keys (the same dot products and triangle_key, so the same floats), written
  // straight as the sort's bits with their range: no zeroed arrays, and no pass of the
  // sort's own over the keys to find lo and hi.
  std::vector<float, raster::UninitializedAllocator<float>> w(world.positions.size());
  for (size_t v = 0; v < w.size(); ++v) w[v] = eye_depth(world.positions[v], eye, forward);
  DescendingKeys keys;
  keys.bits.resize(world.triangles.size());
  uint32_t lo = ~0u, hi = 0;
  for (size_t i = 0; i < keys.bits.size(); ++i) {
    const glm::uvec3 tri = world.triangles[i];
    const uint32_t k = descending_bits(triangle_key(sort, w[tri.x], w[tri.y], w[tri.z]));
    keys.bits[i] = k;
    lo = std::min(lo, k);
    hi = std::max(hi, k);
  }
  keys.lo = lo;
  keys.hi = hi;
  return sort_descending_bits(keys);
}

std::vector<uint32_t> depth_order(const Scene& scene, const Camera& camera, PainterSort sort) {
  const Vec3 eye = camera.position, forward = camera_forward(camera);
  // As depth_keys(scene, ...) (the same world_position, dot products and triangle_key, so
  // the same floats), written as the sort's bits with their range, as depth_order(world)
  // does: the sort thread beside flatten outlasted it by its min/max pass and conversions.
  std::vector<float, raster::UninitializedAllocator<float>> w;
  DescendingKeys keys;
  keys.bits.resize(triangle_count(scene));
  uint32_t lo = ~0u, hi = 0;
  size_t i = 0;
  for (const Mesh& m : scene.meshes) {
    w.resize(m.positions.size());
    mesh_depths(m, eye, forward, w.data());
    const uint32_t* index = m.indices.data();
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3, ++i) {
      const uint32_t k = descending_bits(triangle_key(sort, w[index[t]], w[index[t + 1]], w[index[t + 2]]));
      keys.bits[i] = k;
      lo = std::min(lo, k);
      hi = std::max(hi, k);
    }
  }
  keys.bits.resize(i);
  keys.lo = lo;
  keys.hi = hi;
  return sort_descending_bits(keys);
}

PainterPlan plan_painter(const WorldGeometry& world, const Camera& camera,
                         const RenderSettings& settings) {
  auto t0 = Clock::now();
  PainterPlan plan;
  const std::vector<uint32_t> sorted =
      thread_count(settings.threads) == 1
          ? depth_order(world, camera, settings.painter_sort)
          : sort_descending(depth_keys(world, camera, settings.painter_sort, settings.threads));
  plan.extra["sort_ms"] = ms_since(t0);
  project_sorted(world, camera, settings, sorted, plan);
  plan.plan_ms = ms_since(t0);
  return plan;
}

PainterPlan plan_painter(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                         WorldGeometry& world) {
  auto t0 = Clock::now();
  PainterPlan plan;
  std::vector<uint32_t> sorted;
  double sort_ms = 0, flatten_ms = 0;
  auto sort = [&] {
    auto t = Clock::now();
    sorted = depth_order(scene, camera, settings.painter_sort);
    sort_ms = ms_since(t);
  };
  auto flatten_scene = [&] {
    auto t = Clock::now();
    world = flatten(scene);
    flatten_ms = ms_since(t);
  };
  const int threads = thread_count(settings.threads);
  if (threads >= 2) {
    // flatten is serial: the sort takes the core it would leave idle.
#pragma omp parallel sections num_threads(2)
    {
#pragma omp section
      flatten_scene();
#pragma omp section
      sort();
    }
  } else {
    // One core: the keys from the flattened positions (the same floats as from the scene,
    // world_position being what flatten stores), so the vertices are not transformed twice.
    flatten_scene();
    auto t = Clock::now();
    sorted = depth_order(world, camera, settings.painter_sort);
    sort_ms = ms_since(t);
  }
  plan.extra["sort_ms"] = sort_ms;
  plan.extra["flatten_ms"] = flatten_ms;
  project_sorted(world, camera, settings, sorted, plan);
  plan.plan_ms = ms_since(t0);
  return plan;
}

}  // namespace rlab::painter

namespace rlab {

Expected<Frame> render_painter(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  WorldGeometry world;
  painter::PainterPlan plan = painter::plan_painter(scene, camera, settings, world);
  // The analysis reads the screen triangles in scene order.
  const raster::ScreenGeometry original = raster::project_triangles(world, camera, settings);
  return painter::finish_painter(std::move(plan), original, scene, world, camera, settings);
}

}  // namespace rlab
