// Ray casting benchmark: primary rays on a mesh (default: the Stanford bunny) at 1280x720
// through core's BVH and kd-tree, and, when built with RLAB_WITH_EMBREE, through Embree 3's
// rtcIntersect1 on the same rays in the same run (rounds interleaved so both sides see the
// same machine load). Reports rays/s, build times, bytes per triangle, and with --sweep the
// time per frame of brute force, BVH and kd-tree against the triangle count (1k..1M).
// Two loops are timed for core: the render path (render() with --algo raycast-bvh4, the
// 4-wide BVH, and --algo raycast-bvh, the binary one, each built once and reused as
// `renderlab render --frames N` and the app do; the trace stage, which also generates the
// rays and writes ids, barycentrics, depth and the per-pixel counters; shading is a stage of
// its own, printed beside it and not in the rays/s), which is what
// users run and what the Embree ratio is for, and a lean loop over precomputed rays that
// keeps only the id (the traversal alone). Embree's rtcIntersect1 is single-ray, as both
// of ours are: the like-for-like comparison.
#include "bench.h"
#include "bench_charts.h"
#include "cli/options.h"
#include "cli/scene_source.h"

#include <rlab/base/parallel.h>
#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/raycast/accel_cache.h>
#include <rlab/raycast/raycast.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>

#ifdef RLAB_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

#include <cstdio>
#include <fstream>
#include <time.h>

namespace rlab::bench {

namespace {

struct Options {
  std::string scene = "stanford-bunny";
  int width = 1280, height = 720, rounds = 5, threads = 0;
  std::string sweep_csv;  // --sweep FILE: the triangle-count sweep, written as CSV
  int sweep_width = 640, sweep_height = 360;
};

std::vector<rc::Ray> make_rays(const Camera& camera, int w, int h) {
  const rc::PrimaryRays pr = rc::primary_rays(camera, w, h);
  std::vector<rc::Ray> rays(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) rays[size_t(y) * size_t(w) + size_t(x)] = rc::primary_ray(pr, float(x) + 0.5f, float(y) + 0.5f);
  return rays;
}

// CPU time of the process (all threads), ms.
double process_cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

// Milliseconds to trace every ray (OpenMP over rows of 64 rays); ids out; *cpu_ms (when
// given) the process CPU time of the same loop.
template <class F>
double trace_all(const std::vector<rc::Ray>& rays, std::vector<uint32_t>& ids, int threads, size_t stride, F&& f,
                 double* cpu_ms = nullptr) {
  const int64_t chunks = int64_t((rays.size() + 63) / 64);
  ids.assign(rays.size(), kBackgroundId);
  const double c0 = process_cpu_ms();
  auto t0 = Clock::now();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
  for (int64_t c = 0; c < chunks; ++c) {
    if (stride > 1 && size_t(c) % stride != 0) continue;
    size_t end = std::min(rays.size(), size_t(c + 1) * 64);
    for (size_t i = size_t(c) * 64; i < end; ++i) ids[i] = f(rays[i]);
  }
  const double wall = ms_since(t0);
  if (cpu_ms) *cpu_ms = process_cpu_ms() - c0;
  return wall;
}

#ifdef RLAB_HAVE_EMBREE
struct Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  double build_ms = 0;
  Embree(const std::vector<rc::TrianglePoints>& tris, RTCBuildQuality quality) {
    device = rtcNewDevice(nullptr);
    auto t0 = Clock::now();
    scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, quality);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geom, quality);
    float* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), tris.size() * 3));
    unsigned* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), tris.size()));
    for (size_t i = 0; i < tris.size(); ++i) {
      const Vec3 p[3] = {tris[i].p0, tris[i].p1, tris[i].p2};
      for (int k = 0; k < 3; ++k) {
        v[9 * i + 3 * size_t(k) + 0] = p[k].x;
        v[9 * i + 3 * size_t(k) + 1] = p[k].y;
        v[9 * i + 3 * size_t(k) + 2] = p[k].z;
        idx[3 * i + size_t(k)] = unsigned(3 * i + size_t(k));
      }
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene);
    build_ms = ms_since(t0);
  }
  ~Embree() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
  uint32_t intersect(const rc::Ray& r, RTCIntersectContext& ctx) const {
    RTCRayHit rh;
    rh.ray.org_x = r.origin.x;
    rh.ray.org_y = r.origin.y;
    rh.ray.org_z = r.origin.z;
    rh.ray.dir_x = r.direction.x;
    rh.ray.dir_y = r.direction.y;
    rh.ray.dir_z = r.direction.z;
    rh.ray.tnear = r.tmin;
    rh.ray.tfar = r.tmax;
    rh.ray.mask = ~0u;
    rh.ray.flags = 0;
    rh.ray.time = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kBackgroundId : rh.hit.primID;
  }
};
#endif

Expected<Options> parse(const std::vector<std::string>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    const bool known = f == "--scene" || f == "--sweep" || f == "--width" || f == "--height" || f == "--rounds" ||
                       f == "--threads";
    if (!known)
      return make_error("bench raycast: unknown option " + f +
                        " (--scene FILE|NAME --width W --height H --rounds N --threads N --sweep CSV)");
    if (i + 1 >= args.size()) return make_error("bench raycast: " + f + ": missing value");
    const std::string& v = args[++i];
    if (f == "--scene") {
      o.scene = v;
      continue;
    }
    if (f == "--sweep") {
      o.sweep_csv = v;
      continue;
    }
    Expected<int> n = cli::parse_int(f, v);
    if (!n) return make_error("bench raycast: " + n.error());
    int& field = f == "--width" ? o.width : f == "--height" ? o.height : f == "--rounds" ? o.rounds : o.threads;
    const int lo = f == "--threads" ? 0 : 1;
    const int hi = f == "--rounds" ? 1000 : f == "--threads" ? kMaxThreads : kMaxResolution;
    if (*n < lo || *n > hi)
      return make_error("bench raycast: " + f + ": " + v + " is out of range [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "]");
    field = *n;
  }
  return o;
}

// The render path: render() with --algo raycast-bvh and the default settings (shading on),
// the BVH from one cache (built in a warm-up frame, reused in every timed one). Per round:
// the trace stage (Frame::extra trace_ms: primary rays, their ids, barycentrics, depth
// and counters) and the whole frame.
struct RenderPath {
  std::string algorithm;
  rc::AccelCache cache;
  RenderSettings settings;
  std::vector<double> trace_ms, trace_cpu_ms, shade_ms, frame_ms;
  double build_ms = 0, bytes_per_triangle = 0;
  std::vector<uint32_t> ids;

  Status warm_up(const Scene& scene, const Camera& camera, const Options& o) {
    settings.algorithm = algorithm;
    settings.width = o.width;
    settings.height = o.height;
    settings.threads = o.threads;
    Expected<Frame> f = render(scene, camera, settings, cache);
    if (!f) return make_error(f.error());
    build_ms = f->extra.at("build_ms");
    bytes_per_triangle = f->extra.at("bvh_bytes_per_triangle");
    return ok_status();
  }
  Status round(const Scene& scene, const Camera& camera) {
    Expected<Frame> f = render(scene, camera, settings, cache);
    if (!f) return make_error(f.error());
    trace_ms.push_back(f->extra.at("trace_ms"));
    trace_cpu_ms.push_back(f->extra.at("trace_cpu_ms"));
    shade_ms.push_back(f->times.shade_ms);
    frame_ms.push_back(f->times.total_ms);
    ids.assign(f->ids.pixels.begin(), f->ids.pixels.end());
    return ok_status();
  }
};

// The sweep: uv spheres from 1k to 1M triangles seen whole, time per frame of each caster.
int sweep(const Options& o, int threads) {
  std::FILE* csv = std::fopen(o.sweep_csv.c_str(), "w");
  if (!csv) {
    std::fprintf(stderr, "bench raycast: cannot write %s\n", o.sweep_csv.c_str());
    return 1;
  }
  std::fprintf(csv, "triangles,brute_ms,brute_sampled,bvh_ms,kd_ms,bvh_build_ms,kd_build_ms\n");
  std::printf("\nsweep at %dx%d (uv spheres; brute force sampled on big meshes and scaled):\n", o.sweep_width, o.sweep_height);
  std::printf("%10s %12s %10s %10s %12s %12s\n", "triangles", "brute ms", "bvh ms", "kd ms", "bvh build", "kd build");
  for (int segments : {32, 64, 128, 256, 512, 1024}) {
    Mesh m = make_uv_sphere(1.0f, segments, segments / 2 + 1);
    Scene s;
    s.materials.push_back(Material{});
    s.meshes.push_back(m);
    const auto tris = rc::triangle_points(flatten(s));
    Camera cam = look_at({0.4f, 0.5f, 3.2f}, {0, 0, 0});
    const auto rays = make_rays(cam, o.sweep_width, o.sweep_height);
    std::vector<uint32_t> ids;
    rc::Bvh bvh = rc::build_bvh(tris);
    rc::KdTree kd = rc::build_kdtree(tris);
    double bvh_ms = 1e30, kd_ms = 1e30;
    for (int r = 0; r < 3; ++r) {
      bvh_ms = std::min(bvh_ms, trace_all(rays, ids, threads, 1, [&](const rc::Ray& ray) {
        rc::RayStats st;
        return rc::bvh_closest<IntersectTest::watertight>(bvh, rc::make_ray_data(ray), st).triangle;
      }));
      kd_ms = std::min(kd_ms, trace_all(rays, ids, threads, 1, [&](const rc::Ray& ray) {
        rc::RayStats st;
        return rc::kd_closest<IntersectTest::watertight>(kd, rc::make_ray_data(ray), st).triangle;
      }));
    }
    // Brute force: every ray below 20k triangles; above, one chunk of 64 rays in `stride`
    // (spread over the image), scaled back up: the cap keeps the 1M case to seconds.
    const size_t stride = tris.size() <= 20000 ? 1 : std::max<size_t>(1, tris.size() / 4000);
    double brute_ms = trace_all(rays, ids, threads, stride, [&](const rc::Ray& ray) {
      rc::RayStats st;
      return rc::brute_closest<IntersectTest::watertight>(tris, rc::make_ray_data(ray), st).triangle;
    }) * double(stride);
    std::printf("%10zu %12.1f%s %10.2f %10.2f %12.1f %12.1f\n", tris.size(), brute_ms, stride > 1 ? "*" : " ", bvh_ms,
                kd_ms, bvh.build_ms, kd.build_ms);
    std::fprintf(csv, "%zu,%.3f,%d,%.3f,%.3f,%.3f,%.3f\n", tris.size(), brute_ms, stride > 1 ? 1 : 0, bvh_ms, kd_ms,
                 bvh.build_ms, kd.build_ms);
  }
  std::printf("(* brute force sampled: 1 ray chunk in N, time x N)\n");
  std::fclose(csv);
  std::string png = o.sweep_csv;  // FILE.csv -> FILE.png
  png = (png.size() > 4 && png.compare(png.size() - 4, 4, ".csv") == 0 ? png.substr(0, png.size() - 4) : png) + ".png";
  return report_charts(write_raycast_sweep_chart(o.sweep_csv, png));
}

// The core BVH and kd-tree: build times over the rounds (the last build kept), trace times
// per round and the ids the last round found.
struct CoreRuns {
  rc::Bvh bvh;
  rc::KdTree kd;
  rc::Bvh4 bvh4;
  std::vector<double> bvh_build, kd_build, bvh4_build, bvh_ms, bvh_moller_ms, kd_ms, bvh4_ms, bvh4_cpu_ms;
  std::vector<uint32_t> ids_bvh, ids_kd, ids_bvh4, scratch;

  void build(const std::vector<rc::TrianglePoints>& tris, int threads, int rounds) {
    rc::BvhBuildOptions bo;
    bo.threads = threads;
    for (int r = 0; r < rounds; ++r) {
      bvh = rc::build_bvh(tris, bo);
      bvh_build.push_back(bvh.build_ms);
      kd = rc::build_kdtree(tris);
      kd_build.push_back(kd.build_ms);
      bvh4 = rc::build_bvh4(tris, bo);
      bvh4_build.push_back(bvh4.build_ms);
    }
  }

  // One round: the BVH with both intersection tests, the kd-tree with the watertight one.
  void trace_round(const std::vector<rc::Ray>& rays, int threads) {
    bvh_ms.push_back(trace_all(rays, ids_bvh, threads, 1, [&](const rc::Ray& ray) {
      rc::RayStats st;
      return rc::bvh_closest<IntersectTest::watertight>(bvh, rc::make_ray_data(ray), st).triangle;
    }));
    bvh_moller_ms.push_back(trace_all(rays, scratch, threads, 1, [&](const rc::Ray& ray) {
      rc::RayStats st;
      return rc::bvh_closest<IntersectTest::moller>(bvh, rc::make_ray_data(ray), st).triangle;
    }));
    kd_ms.push_back(trace_all(rays, ids_kd, threads, 1, [&](const rc::Ray& ray) {
      rc::RayStats st;
      return rc::kd_closest<IntersectTest::watertight>(kd, rc::make_ray_data(ray), st).triangle;
    }));
    double cpu = 0;
    bvh4_ms.push_back(trace_all(
        rays, ids_bvh4, threads, 1,
        [&](const rc::Ray& ray) {
          rc::RayStats st;
          return rc::bvh4_closest<IntersectTest::watertight>(bvh4, rc::make_ray_data(ray), st).triangle;
        },
        &cpu));
    bvh4_cpu_ms.push_back(cpu);
  }

  void print(size_t rays, size_t triangles) const {
    size_t hits = 0, kd_same = 0, bvh4_same = 0;
    for (size_t i = 0; i < rays; ++i) {
      hits += ids_bvh[i] != kBackgroundId;
      kd_same += ids_kd[i] == ids_bvh[i];
      bvh4_same += ids_bvh4[i] == ids_bvh[i];
    }
    const double mrays = double(rays) / 1e3;  // rays per ms / 1e3 = Mrays/s
    std::printf("hits: %zu of %zu rays (%.1f%%); kd-tree ids equal to BVH ids: %zu; 4-wide BVH ids: %zu\n", hits,
                rays, 100.0 * double(hits) / double(rays), kd_same, bvh4_same);
    std::printf("%-34s %10s %12s %14s\n", "", "build ms", "trace ms", "Mrays/s");
    std::printf("%-34s %10.2f %12.2f %14.2f\n", "core BVH (watertight)", median(bvh_build), median(bvh_ms), mrays / median(bvh_ms));
    std::printf("%-34s %10s %12.2f %14.2f\n", "core BVH (Moller-Trumbore)", "", median(bvh_moller_ms), mrays / median(bvh_moller_ms));
    std::printf("%-34s %10.2f %12.2f %14.2f\n", "core kd-tree (watertight)", median(kd_build), median(kd_ms), mrays / median(kd_ms));
    std::printf("%-34s %10.2f %12.2f %14.2f\n", "core 4-wide BVH (watertight)", median(bvh4_build), median(bvh4_ms),
                mrays / median(bvh4_ms));
    std::printf("BVH: %zu nodes, depth %d, %.1f bytes/triangle; kd-tree: %zu nodes, depth %d, %.2f refs/triangle, %.1f bytes/triangle\n",
                bvh.nodes.size(), bvh.depth, bvh.bytes_per_triangle(), kd.nodes.size(), kd.depth,
                double(kd.refs.size()) / double(std::max<size_t>(1, triangles)), kd.bytes_per_triangle());
    std::printf("4-wide BVH: %zu nodes, depth %d, %zu blocks of 4 triangles (%.0f%% full), %.1f bytes/triangle\n",
                bvh4.nodes.size(), bvh4.depth, bvh4.blocks.size(), 100.0 * bvh4.block_fill(), bvh4.bytes_per_triangle());
  }
};

}  // namespace

int bench_raycast(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::printf("usage: renderlab bench raycast [--scene FILE|NAME] [--width W] [--height H] [--rounds N]\n"
                  "       [--threads N] [--sweep CSV]\n"
                  "defaults: stanford-bunny (assets/models), 1280x720, 5 rounds (medians), every core;\n"
                  "rows: the render path (render() with --algo raycast-bvh4 and raycast-bvh, the BVH built once and\n"
                  "reused: the loop users run), the lean loops over precomputed rays (BVH, 4-wide BVH, kd-tree),\n"
                  "Embree 3's rtcIntersect1 if built in\n");
      return 0;
    }
  auto opt = parse(args);
  if (!opt) {
    std::fprintf(stderr, "renderlab: error: %s\n", opt.error().c_str());
    return 2;
  }
  const Options& o = *opt;
  const int threads = thread_count(o.threads);
  Expected<Scene> scene = cli::load_scene(o.scene, nullptr);
  if (!scene) {
    std::fprintf(stderr, "renderlab: error: bench raycast: %s\n", scene.error().c_str());
    return 1;
  }
  const Camera camera = cli::scene_camera(*scene);
  const auto tris = rc::triangle_points(flatten(*scene));
  const auto rays = make_rays(camera, o.width, o.height);
  std::printf("bench raycast: %s, %zu triangles, %dx%d = %zu primary rays, %d threads, %d rounds (median)\n",
              o.scene.c_str(), tris.size(), o.width, o.height, rays.size(), threads, o.rounds);

  // Builds.
  CoreRuns core;
  core.build(tris, threads, o.rounds);
  RenderPath path, path4;
  path.algorithm = "raycast-bvh";
  path4.algorithm = "raycast-bvh4";
  for (RenderPath* p : {&path, &path4})
    if (Status st = p->warm_up(*scene, camera, o); !st) {
      std::fprintf(stderr, "renderlab: error: bench raycast: %s\n", st.error().c_str());
      return 1;
    }
#ifdef RLAB_HAVE_EMBREE
  std::vector<double> embree_hq_build, embree_build;
  for (int r = 0; r < o.rounds; ++r) {
    Embree hq(tris, RTC_BUILD_QUALITY_HIGH);
    embree_hq_build.push_back(hq.build_ms);
    Embree mq(tris, RTC_BUILD_QUALITY_MEDIUM);
    embree_build.push_back(mq.build_ms);
  }
  Embree embree(tris, RTC_BUILD_QUALITY_HIGH);
  std::vector<double> embree_ms, embree_cpu_ms;
  std::vector<uint32_t> ids_embree;
#endif

  // Traversal, rounds interleaved.
  for (int r = 0; r < o.rounds; ++r) {
    for (RenderPath* p : {&path4, &path})
      if (Status st = p->round(*scene, camera); !st) {
        std::fprintf(stderr, "renderlab: error: bench raycast: %s\n", st.error().c_str());
        return 1;
      }
    core.trace_round(rays, threads);
#ifdef RLAB_HAVE_EMBREE
    double cpu = 0;
    embree_ms.push_back(trace_all(
        rays, ids_embree, threads, 1,
        [&](const rc::Ray& ray) {
          RTCIntersectContext ctx;
          rtcInitIntersectContext(&ctx);
          return embree.intersect(ray, ctx);
        },
        &cpu));
    embree_cpu_ms.push_back(cpu);
#endif
  }

  // Results.
  core.print(rays.size(), tris.size());
  const double mrays_all = double(rays.size()) / 1e3;
  size_t path_same = 0, path4_same = 0;
  for (size_t i = 0; i < rays.size() && i < path.ids.size(); ++i) path_same += path.ids[i] == core.ids_bvh[i];
  for (size_t i = 0; i < rays.size() && i < path4.ids.size(); ++i) path4_same += path4.ids[i] == core.ids_bvh[i];
  std::printf("%-34s %10.2f %12.2f %14.2f   (the loop users run; frame %.2f ms, BVH built once, reused)\n",
              "render path raycast-bvh (trace)", path.build_ms, median(path.trace_ms), mrays_all / median(path.trace_ms),
              median(path.frame_ms));
  std::printf("%-34s %10.2f %12.2f %14.2f   (frame %.2f ms, of which shade %.2f ms; %.1f bytes/triangle)\n",
              "render path raycast-bvh4 (trace)", path4.build_ms, median(path4.trace_ms),
              mrays_all / median(path4.trace_ms), median(path4.frame_ms), median(path4.shade_ms),
              path4.bytes_per_triangle);
  std::printf("(trace stage: ray generation, traversal, and the ids, barycentrics, depth and two counter maps "
              "written; shading is its own stage, not in the rays/s)\n");
  std::printf("render path ids equal to the lean loop's: raycast-bvh %zu, raycast-bvh4 %zu of %zu\n", path_same,
              path4_same, rays.size());
  std::printf("raycast-bvh4 trace = %.2fx raycast-bvh's rays/s (same run)\n", median(path.trace_ms) / median(path4.trace_ms));
#ifdef RLAB_HAVE_EMBREE
  size_t embree_same = 0;
  for (size_t i = 0; i < rays.size(); ++i) embree_same += ids_embree[i] == core.ids_bvh[i];
  const double mrays = double(rays.size()) / 1e3;
  std::printf("%-34s %10.2f %12.2f %14.2f\n", "Embree 3 rtcIntersect1 (high q.)", median(embree_hq_build), median(embree_ms),
              mrays / median(embree_ms));
  std::printf("%-34s %10.2f\n", "Embree 3 build (medium quality)", median(embree_build));
  std::printf("ratios: render path raycast-bvh4 rays/s = %.2fx Embree rtcIntersect1's (issue 18: >= 0.8; raycast-bvh "
              "%.2fx); lean loop 4-wide = %.2fx (binary %.2fx); BVH build = %.2fx Embree's high-quality build (target <= 2)\n",
              median(embree_ms) / median(path4.trace_ms), median(embree_ms) / median(path.trace_ms),
              median(embree_ms) / median(core.bvh4_ms), median(embree_ms) / median(core.bvh_ms),
              median(core.bvh_build) / median(embree_hq_build));
  // The same ratio round by round (each round's Embree time over the same round's trace).
  std::vector<double> per_round;
  for (size_t r = 0; r < embree_ms.size() && r < path4.trace_ms.size(); ++r)
    per_round.push_back(embree_ms[r] / path4.trace_ms[r]);
  std::printf("render path raycast-bvh4 / Embree per round, wall:");
  for (double x : per_round) std::printf(" %.2f", x);
  std::printf(" (median %.2f)\n", median(per_round));
  // In CPU time (all threads of the process), the figure a loaded machine does not blur.
  std::vector<double> cpu_round, cpu_lean;
  for (size_t r = 0; r < embree_cpu_ms.size() && r < path4.trace_cpu_ms.size(); ++r) {
    cpu_round.push_back(embree_cpu_ms[r] / path4.trace_cpu_ms[r]);
    cpu_lean.push_back(embree_cpu_ms[r] / core.bvh4_cpu_ms[r]);
  }
  std::printf("CPU time: render path raycast-bvh4 trace %.2f ms (%.2f Mrays per CPU-s), lean 4-wide %.2f ms, Embree "
              "rtcIntersect1 %.2f ms (%.2f Mrays per CPU-s)\n",
              median(path4.trace_cpu_ms), mrays / median(path4.trace_cpu_ms), median(core.bvh4_cpu_ms),
              median(embree_cpu_ms), mrays / median(embree_cpu_ms));
  std::printf("CPU-time ratio, render path raycast-bvh4 / Embree rtcIntersect1, per round:");
  for (double x : cpu_round) std::printf(" %.2f", x);
  std::printf(" (median %.2f; issue 18: >= 0.8); lean loop median %.2f\n", median(cpu_round), median(cpu_lean));
  std::printf("Embree ids equal to BVH ids: %zu of %zu (%.4f%%)\n", embree_same, rays.size(),
              100.0 * double(embree_same) / double(rays.size()));
#else
  std::printf("Embree: not built in (configure with -DRLAB_WITH_EMBREE=ON)\n");
#endif
  if (!o.sweep_csv.empty()) return sweep(o, threads);
  return 0;
}

}  // namespace rlab::bench
