// The three ray casters: brute force (the lecture's loop), BVH and kd-tree, with primary
// rays through the pixel centres and optional shadow rays; see raycast.h for the contract.
#include <rlab/raycast/raycast.h>

#include <rlab/raycast/accel_cache.h>
#include <rlab/raycast/primary_rows.h>

#include <rlab/base/parallel.h>
#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/shading/shade_pass.h>
#include <rlab/shading/shading.h>

#include <time.h>

namespace rlab {
namespace rc {

PrimaryRays primary_rays(const Camera& camera, int width, int height) {
  PrimaryRays p;
  const float aspect = float(width) / float(height);
  const glm::dmat4 vp = glm::dmat4(projection_matrix(camera, aspect, DepthConvention::standard)) *
                        glm::dmat4(view_matrix(camera));
  p.inverse_view_projection = glm::inverse(vp);
  p.eye = camera.position;
  p.forward = camera_forward(camera);
  p.near_plane = camera.near_plane;
  p.far_plane = camera.far_plane;
  p.width = width;
  p.height = height;
  return p;
}

Ray primary_ray(const PrimaryRays& p, float px, float py) {
  // Window -> NDC (camera.h's viewport inverted), then unproject a point of the ray
  // (z_ndc = 0: any depth lies on the same line through the eye).
  const double nx = 2.0 * double(px) / double(p.width) - 1.0;
  const double ny = 1.0 - 2.0 * double(py) / double(p.height);
  glm::dvec4 q = p.inverse_view_projection * glm::dvec4(nx, ny, 0.0, 1.0);
  glm::dvec3 d = glm::dvec3(q) / q.w - glm::dvec3(p.eye);
  d = glm::normalize(d);
  const double cos_theta = glm::dot(d, glm::dvec3(p.forward));
  Ray ray;
  ray.origin = p.eye;
  ray.direction = Vec3(d);
  ray.tmin = float(double(p.near_plane) / cos_theta);
  ray.tmax = float(double(p.far_plane) / cos_theta);
  return ray;
}

std::vector<TrianglePoints> triangle_points(const WorldGeometry& world) {
  std::vector<TrianglePoints> t(world.triangles.size());
  for (size_t i = 0; i < t.size(); ++i) {
    const glm::uvec3 v = world.triangles[i];
    t[i] = {world.positions[v.x], world.positions[v.y], world.positions[v.z]};
  }
  return t;
}

float hit_window_depth(const Mat4& view_projection, Vec3 p, DepthFormat format) {
  const Vec4 clip = view_projection * Vec4(p, 1.0f);
  const DepthConvention convention =
      depth_is_reversed(format) ? DepthConvention::reversed : DepthConvention::standard;
  float d = std::clamp(window_depth(clip.z, clip.w, convention), 0.0f, 1.0f);
  // Unorm formats store round(d (2^bits - 1)), as the rasterizer does.
  const float scale = depth_scale(format);
  if (scale != 1.0f) d = std::nearbyint(d * scale) / scale;
  return d;
}

template <IntersectTest Test>
Hit brute_closest(const std::vector<TrianglePoints>& triangles, const RayData& ray, RayStats& stats,
                  RayRecord* record) {
  // Lecture 8, slide "Image-Order Rendering Pseudo-Code", lines 003-011. The slide tests
  // `thit < closest` and records the triangle but never updates tclosest, so any later
  // triangle that is hit at all replaces the nearest one found so far (the last triangle
  // hit in list order wins). Fixed below: tclosest = thit with the triangle.
  Hit best;        // line 003-004: tclosest = INFINITY (here: the far plane), no triangle
  best.t = ray.tmax;
  const uint32_t n = uint32_t(triangles.size());
  for (uint32_t id = 0; id < n; ++id) {  // line 005: each triangle in the scene
    float thit, b1, b2;
    stats.triangle_tests++;
    if (record) record->triangles.push_back(id);
    if (intersect<Test>(ray, triangles[id], best.t, thit, b1, b2) && closer(thit, id, best)) {
      best.triangle = id;  // line 009
      best.t = thit;       // the missing update of tclosest
      best.b1 = b1;
      best.b2 = b2;
    }
  }
  if (!best.valid()) best.t = kInfinity;
  return best;
}

template <IntersectTest Test>
bool brute_any(const std::vector<TrianglePoints>& triangles, const RayData& ray, RayStats& stats) {
  for (const TrianglePoints& tri : triangles) {
    float t, b1, b2;
    stats.triangle_tests++;
    if (intersect<Test>(ray, tri, ray.tmax, t, b1, b2)) return true;
  }
  return false;
}

template Hit brute_closest<IntersectTest::moller>(const std::vector<TrianglePoints>&, const RayData&, RayStats&, RayRecord*);
template Hit brute_closest<IntersectTest::watertight>(const std::vector<TrianglePoints>&, const RayData&, RayStats&, RayRecord*);
template bool brute_any<IntersectTest::moller>(const std::vector<TrianglePoints>&, const RayData&, RayStats&);
template bool brute_any<IntersectTest::watertight>(const std::vector<TrianglePoints>&, const RayData&, RayStats&);

}  // namespace rc

namespace {

using namespace rc;

enum class Kind { brute, bvh, bvh4, kd };

// CPU time of the whole process (every thread), in ms: what the trace stage cost on a
// shared machine, where wall time also counts other programs' turns.
double process_cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

struct Accel {
  const std::vector<TrianglePoints>* triangles = nullptr;
  const Bvh* bvh = nullptr;
  const Bvh4* bvh4 = nullptr;
  const KdTree* kd = nullptr;
};

template <Kind K, IntersectTest T>
Hit closest(const Accel& a, const RayData& r, RayStats& s, RayRecord* record) {
  if constexpr (K == Kind::brute) return brute_closest<T>(*a.triangles, r, s, record);
  else if constexpr (K == Kind::bvh) return bvh_closest<T>(*a.bvh, r, s, record);
  else if constexpr (K == Kind::bvh4) return bvh4_closest<T>(*a.bvh4, r, s);  // (no record: trace_pixel)
  else return kd_closest<T>(*a.kd, r, s, record);
}

template <Kind K, IntersectTest T>
bool occluded(const Accel& a, const RayData& r, RayStats& s) {
  if constexpr (K == Kind::brute) return brute_any<T>(*a.triangles, r, s);
  else if constexpr (K == Kind::bvh) return bvh_any<T>(*a.bvh, r, s);
  else if constexpr (K == Kind::bvh4) return bvh4_any<T>(*a.bvh4, r, s);
  else return kd_any<T>(*a.kd, r, s);
}

// The closest hit and, for a hit, its triangle's vertices (the 4-wide BVH copies them from
// the leaf block it just tested, the others read the scene's triangle).
template <Kind K, IntersectTest T>
Hit closest_hit(const Accel& a, const RayData& r, RayStats& s, TrianglePoints& tri) {
  if constexpr (K == Kind::bvh4) {
    return bvh4_closest<T>(*a.bvh4, r, s, &tri);
  } else {
    const Hit hit = closest<K, T>(a, r, s, nullptr);
    if (hit.valid()) tri = (*a.triangles)[hit.triangle];
    return hit;
  }
}

constexpr int kMaxShadowLights = 32;  // one bit each in the visibility mask

// Bit k set when light k is visible from the hit (see raycast.h, "Shadow rays").
template <Kind K, IntersectTest T>
uint32_t light_mask(const Accel& a, const Scene& scene, const TrianglePoints& tri, Vec3 eye,
                    const Hit& hit, RayStats& stats, uint32_t& rays) {
  const float b0 = 1.0f - hit.b1 - hit.b2;
  const Vec3 p = b0 * tri.p0 + hit.b1 * tri.p1 + hit.b2 * tri.p2;
  Vec3 ng = glm::cross(tri.p1 - tri.p0, tri.p2 - tri.p0);
  const float len = glm::length(ng);
  ng = len > 0.0f ? ng / len : Vec3(0, 0, 1);
  if (glm::dot(ng, eye - tri.p0) < 0.0f) ng = -ng;  // the viewer's side (as shade_pass)
  const Vec3 origin = offset_ray_origin(p, ng);
  uint32_t mask = ~0u;
  const int n = std::min<int>(int(scene.lights.size()), kMaxShadowLights);
  for (int k = 0; k < n; ++k) {
    const Light& light = scene.lights[size_t(k)];
    if (glm::dot(ng, direction_to_light(light, p)) <= 0.0f) {  // behind the surface
      mask &= ~(1u << k);
      continue;
    }
    Ray r;
    r.origin = origin;
    if (light.type == LightType::point) {
      r.direction = light.position - origin;  // t = 1 at the light
      r.tmax = 1.0f;
    } else {
      r.direction = -glm::normalize(light.direction);
      r.tmax = kInfinity;
    }
    r.tmin = 0.0f;
    if (!(glm::dot(r.direction, r.direction) > 0.0f)) continue;
    rays++;
    if (occluded<K, T>(a, make_ray_data(r), stats)) mask &= ~(1u << k);
  }
  return mask;
}

struct RowTotals {
  uint64_t primary = 0, shadow = 0, triangle_tests = 0, node_tests = 0, hits = 0;
};

template <Kind K, IntersectTest T>
void trace(const Accel& a, const Scene& scene, const Camera& camera, const RenderSettings& settings,
           Frame& frame, Image<uint32_t>* visible,
           RowTotals& totals, int threads) {
  const int w = settings.width, h = settings.height;
  // The rays of primary_ray and make_ray_data, bit for bit, a chunk of a row at a time
  // (primary_rows.h), the pixel centre moved to the current sample position when supersampling.
  const PrimaryRowTables ray_tables = primary_row_tables(primary_rays(camera, w, h), settings.subpixel_offset);
  const Mat4 view_projection =
      projection_matrix(camera, float(w) / float(h),
                        depth_is_reversed(settings.depth) ? DepthConvention::reversed
                                                          : DepthConvention::standard) *
      view_matrix(camera);
  DepthImage& tests = frame.maps["tests"];
  DepthImage& nodes = frame.maps["nodes"];
  tests = DepthImage::uninitialized(w, h);  // every pixel written below
  nodes = DepthImage::uninitialized(w, h);
  std::vector<RowTotals> rows(static_cast<size_t>(h));
  // The pixels traced: settings.only_pixels (foveated supersampling's fovea and ring passes)
  // within the frame, else all; the others get the background, with 0 tests.
  int x_lo = 0, y_lo = 0, x_hi = w - 1, y_hi = h - 1;
  if (settings.only_pixels) {
    x_lo = std::max(x_lo, settings.only_pixels->x0), y_lo = std::max(y_lo, settings.only_pixels->y0);
    x_hi = std::min(x_hi, settings.only_pixels->x1), y_hi = std::min(y_hi, settings.only_pixels->y1);
  }
  auto background = [&](int x, int y) {
    frame.ids.at(x, y) = kBackgroundId;
    frame.bary.at(x, y) = Vec2(0.0f);
    frame.depth.at(x, y) = frame.depth_clear;
    tests.at(x, y) = 0.0f;
    nodes.at(x, y) = 0.0f;
  };
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int y = 0; y < h; ++y) {
    // Summed on this thread's stack, stored once per row: neighbouring rows' totals share
    // cache lines, and the threads trace neighbouring rows.
    RowTotals row;
    RayData chunk[kPrimaryChunk];
    const bool row_traced = y >= y_lo && y <= y_hi && x_lo <= x_hi;
    for (int x = 0; x < w; ++x) {
      if (!row_traced || x < x_lo || x > x_hi) {
        background(x, y);
        continue;
      }
      // (Chunks from x_lo: a ray is its pixel's whatever the chunk it is made in.)
      if ((x - x_lo) % kPrimaryChunk == 0) primary_ray_chunk(ray_tables, y, x, std::min(kPrimaryChunk, x_hi + 1 - x), chunk);
      const RayData& ray = chunk[(x - x_lo) % kPrimaryChunk];
      RayStats stats;
      TrianglePoints tri;
      const Hit hit = closest_hit<K, T>(a, ray, stats, tri);
      row.primary++;
      if (!hit.valid()) {
        // Every pixel is written here: the images are allocated uninitialised.
        frame.ids.at(x, y) = kBackgroundId;
        frame.bary.at(x, y) = Vec2(0.0f);
        frame.depth.at(x, y) = frame.depth_clear;
      } else {
        const Vec3 p = (1.0f - hit.b1 - hit.b2) * tri.p0 + hit.b1 * tri.p1 + hit.b2 * tri.p2;
        frame.ids.at(x, y) = hit.triangle;
        frame.bary.at(x, y) = {hit.b1, hit.b2};
        frame.depth.at(x, y) = hit_window_depth(view_projection, p, settings.depth);
        row.hits++;
        if (visible) {
          uint32_t shadow_rays = 0;
          visible->at(x, y) = light_mask<K, T>(a, scene, tri, camera.position, hit, stats, shadow_rays);
          row.shadow += shadow_rays;
        }
      }
      row.triangle_tests += stats.triangle_tests;
      row.node_tests += stats.node_tests;
      tests.at(x, y) = float(stats.triangle_tests);
      nodes.at(x, y) = float(stats.node_tests);
    }
    rows[size_t(y)] = row;
  }
  for (const RowTotals& r : rows) {
    totals.primary += r.primary;
    totals.shadow += r.shadow;
    totals.triangle_tests += r.triangle_tests;
    totals.node_tests += r.node_tests;
    totals.hits += r.hits;
  }
}

template <Kind K>
Expected<Frame> render(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                       AccelCache* cache) {
  const auto t0 = Clock::now();
  const int threads = thread_count(settings.threads);
  const WorldGeometry world = flatten(scene);
  const std::vector<TrianglePoints> triangles = triangle_points(world);
  const double vertex_ms = ms_since(t0);

  // The acceleration structure: the cached one when it was built from these triangles
  // (accel_cache.h), else built now. build_ms is the time this frame spent building.
  const auto t1 = Clock::now();
  AccelCache fresh;
  AccelCache& structures = cache ? *cache : fresh;
  double built_ms = 0.0;
  Accel accel;
  accel.triangles = &triangles;
  Frame frame;
  if constexpr (K == Kind::bvh) {
    BvhBuildOptions options;
    options.threads = threads;
    const Bvh& bvh = structures.bvh(triangles, options, built_ms);
    accel.bvh = &bvh;
    frame.extra["accel_bytes_per_triangle"] = bvh.bytes_per_triangle();
    frame.extra["bvh_bytes_per_triangle"] = bvh.bytes_per_triangle();
    frame.extra["tree_depth"] = bvh.depth;
    frame.extra["tree_nodes"] = double(bvh.nodes.size());
  } else if constexpr (K == Kind::bvh4) {
    BvhBuildOptions options;
    options.threads = threads;
    const Bvh4& bvh = structures.bvh4(triangles, options, built_ms);
    accel.bvh4 = &bvh;
    frame.extra["accel_bytes_per_triangle"] = bvh.bytes_per_triangle();
    frame.extra["bvh_bytes_per_triangle"] = bvh.bytes_per_triangle();
    frame.extra["bvh4_block_fill"] = bvh.block_fill();
    frame.extra["tree_depth"] = bvh.depth;
    frame.extra["tree_nodes"] = double(bvh.nodes.size());
  } else if constexpr (K == Kind::kd) {
    const KdTree& kd = structures.kd(triangles, built_ms);
    accel.kd = &kd;
    frame.extra["accel_bytes_per_triangle"] = kd.bytes_per_triangle();
    frame.extra["kd_bytes_per_triangle"] = kd.bytes_per_triangle();
    frame.extra["kd_references_per_triangle"] =
        triangles.empty() ? 0.0 : double(kd.refs.size()) / double(triangles.size());
    frame.extra["tree_depth"] = kd.depth;
    frame.extra["tree_nodes"] = double(kd.nodes.size());
  }
  if constexpr (K != Kind::brute) frame.extra["accel_reused"] = built_ms > 0.0 ? 0.0 : 1.0;
  // The setup stage: the build, or the key comparison when the structure is reused.
  const double build_ms = ms_since(t1);

  // Cast the primary (and shadow) rays.
  const auto t2 = Clock::now();
  const double cpu2 = process_cpu_ms();
  const int w = settings.width, h = settings.height;
  frame.width = w;
  frame.height = h;
  const bool reversed = depth_is_reversed(settings.depth);
  frame.depth_clear = reversed ? 0.0f : 1.0f;
  // Every pixel is written by trace (the clear values where the ray misses).
  frame.depth = DepthImage::uninitialized(w, h);
  frame.ids = IdImage::uninitialized(w, h);
  frame.bary = Image<Vec2>::uninitialized(w, h);
  Image<uint32_t> visible;
  if (settings.shadows) visible = Image<uint32_t>(w, h, ~0u);
  RowTotals totals;
  Image<uint32_t>* vis = settings.shadows ? &visible : nullptr;
  if (settings.intersect == IntersectTest::moller)
    trace<K, IntersectTest::moller>(accel, scene, camera, settings, frame, vis, totals, threads);
  else
    trace<K, IntersectTest::watertight>(accel, scene, camera, settings, frame, vis, totals, threads);
  const double trace_ms = ms_since(t2);
  const double trace_cpu_ms = process_cpu_ms() - cpu2;

  // Shade with the shared pass (the multisampling driver shades itself).
  if (settings.shade) shade_frame(scene, world, camera, settings, frame, vis);

  frame.counters.triangles_in = triangles.size();
  frame.counters.pixels_tested = totals.primary;
  frame.counters.depth_passed = totals.hits;
  frame.times.vertex_ms = vertex_ms;
  frame.times.setup_ms = build_ms;
  frame.times.raster_ms = trace_ms;
  frame.extra["rays"] = double(totals.primary + totals.shadow);
  frame.extra["primary_rays"] = double(totals.primary);
  frame.extra["shadow_rays"] = double(totals.shadow);
  frame.extra["triangle_tests"] = double(totals.triangle_tests);
  frame.extra["node_tests"] = double(totals.node_tests);
  frame.extra["build_ms"] = built_ms;  // 0 when the cached structure was reused
  frame.extra["trace_ms"] = trace_ms;
  frame.extra["trace_cpu_ms"] = trace_cpu_ms;
  frame.extra["mrays_per_s"] = trace_ms > 0 ? double(totals.primary + totals.shadow) / (trace_ms * 1e3) : 0.0;
  frame.times.total_ms = ms_since(t0);
  return frame;
}

}  // namespace

Expected<Frame> render_raycast(const Scene& s, const Camera& c, const RenderSettings& r) {
  return render<Kind::brute>(s, c, r, nullptr);
}
Expected<Frame> render_raycast_bvh(const Scene& s, const Camera& c, const RenderSettings& r) {
  return render<Kind::bvh>(s, c, r, nullptr);
}
Expected<Frame> render_raycast_bvh4(const Scene& s, const Camera& c, const RenderSettings& r) {
  return render<Kind::bvh4>(s, c, r, nullptr);
}
Expected<Frame> render_raycast_bvh4_cached(const Scene& s, const Camera& c, const RenderSettings& r,
                                           rc::AccelCache& cache) {
  return render<Kind::bvh4>(s, c, r, &cache);
}
Expected<Frame> render_raycast_kd(const Scene& s, const Camera& c, const RenderSettings& r) {
  return render<Kind::kd>(s, c, r, nullptr);
}
Expected<Frame> render_raycast_bvh_cached(const Scene& s, const Camera& c, const RenderSettings& r,
                                          rc::AccelCache& cache) {
  return render<Kind::bvh>(s, c, r, &cache);
}
Expected<Frame> render_raycast_kd_cached(const Scene& s, const Camera& c, const RenderSettings& r,
                                         rc::AccelCache& cache) {
  return render<Kind::kd>(s, c, r, &cache);
}

namespace rc {

namespace {
template <Kind K, IntersectTest T>
void trace_one(const Accel& a, const Scene& scene, const Camera& camera, const RenderSettings& settings,
               const std::vector<TrianglePoints>& triangles, int x, int y, PixelTrace& out) {
  const PrimaryRays rays = primary_rays(camera, settings.width, settings.height);
  out.ray = primary_ray(rays, float(x) + 0.5f, float(y) + 0.5f);
  RayStats stats;
  out.hit = closest<K, T>(a, make_ray_data(out.ray), stats, &out.record);
  out.light_visible.assign(scene.lights.size(), false);
  if (!out.hit.valid()) {
    out.hit.triangle = kBackgroundId;
    out.depth = depth_is_reversed(settings.depth) ? 0.0f : 1.0f;
    return;
  }
  const TrianglePoints& tri = triangles[out.hit.triangle];
  out.position = (1.0f - out.hit.b1 - out.hit.b2) * tri.p0 + out.hit.b1 * tri.p1 + out.hit.b2 * tri.p2;
  const Mat4 vp = projection_matrix(camera, float(settings.width) / float(settings.height),
                                    depth_is_reversed(settings.depth) ? DepthConvention::reversed
                                                                      : DepthConvention::standard) *
                  view_matrix(camera);
  out.depth = hit_window_depth(vp, out.position, settings.depth);
  uint32_t shadow_rays = 0;
  uint32_t mask = light_mask<K, T>(a, scene, tri, camera.position, out.hit, stats, shadow_rays);
  for (size_t k = 0; k < out.light_visible.size(); ++k)
    out.light_visible[k] = k >= size_t(kMaxShadowLights) || ((mask >> k) & 1u);
}
}  // namespace

Expected<PixelTrace> trace_pixel(const Scene& scene, const Camera& camera_in,
                                 const RenderSettings& settings, int x, int y) {
  if (Status st = validate(scene); !st) return make_error(st.error());
  if (x < 0 || y < 0 || x >= settings.width || y >= settings.height)
    return make_error("trace_pixel: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                      ") is outside the " + std::to_string(settings.width) + "x" +
                      std::to_string(settings.height) + " image");
  const Camera camera = effective_camera(camera_in, settings);
  const WorldGeometry world = flatten(scene);
  const std::vector<TrianglePoints> triangles = triangle_points(world);
  Accel accel;
  accel.triangles = &triangles;
  Bvh bvh;
  KdTree kd;
  PixelTrace out;
  const bool moller = settings.intersect == IntersectTest::moller;
  if (settings.algorithm == "raycast") {
    if (moller) trace_one<Kind::brute, IntersectTest::moller>(accel, scene, camera, settings, triangles, x, y, out);
    else trace_one<Kind::brute, IntersectTest::watertight>(accel, scene, camera, settings, triangles, x, y, out);
  } else if (settings.algorithm == "raycast-kd") {
    kd = build_kdtree(triangles);
    accel.kd = &kd;
    if (moller) trace_one<Kind::kd, IntersectTest::moller>(accel, scene, camera, settings, triangles, x, y, out);
    else trace_one<Kind::kd, IntersectTest::watertight>(accel, scene, camera, settings, triangles, x, y, out);
  } else {
    bvh = build_bvh(triangles);
    accel.bvh = &bvh;
    if (moller) trace_one<Kind::bvh, IntersectTest::moller>(accel, scene, camera, settings, triangles, x, y, out);
    else trace_one<Kind::bvh, IntersectTest::watertight>(accel, scene, camera, settings, triangles, x, y, out);
  }
  return out;
}

}  // namespace rc
}  // namespace rlab
