// Painter benchmarks (issue 4): on one mesh (default the Stanford bunny, 69,451 triangles)
// at 1280x720, the BSP build with its split count, the back-to-front draw against the
// z-buffer's frame, the naive painter's sort + draw, Newell-Newell-Sancha, and the wrong
// pixels of each against the z-buffer; then a sweep over procedural meshes of growing size
// (clusters of interpenetrating UV spheres, 1k to 1M triangles): BSP build time and pieces
// per triangle (heuristic and random splitter), and the frame time of every painter and the
// z-buffer. Medians of --frames runs: the z-buffer and the naive painter strictly
// alternating (run_pairs), then the exact painters. CSV files go to --out.
#include "bench.h"
#include "bench_charts.h"

#include "cli/options.h"
#include "cli/scene_source.h"

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/painter/bsp.h>
#include <rlab/painter/newell.h>
#include <rlab/painter/painter.h>
#include <rlab/raster/zbuffer.h>
#include <rlab/scene/procedural.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rlab::bench {

namespace {

struct PainterArgs {
  std::string scene = "stanford-bunny";
  std::string out = "bench-out/painter";
  int width = 1280, height = 720, frames = 5, threads = 0;
  std::vector<int> sizes = {1000, 4000, 16000, 64000, 256000, 1000000};
  int newell_max = 300000;  // Newell is O(n * depth overlaps): skip above this size
  bool sweep = true;
  bool exact = true;  // --pairs-only: false, the z-buffer / naive painter pairs alone
};

Expected<PainterArgs> parse_args(const std::vector<std::string>& args) {
  PainterArgs a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    if (f == "--no-sweep") {
      a.sweep = false;
      continue;
    }
    if (f == "--pairs-only") {  // the ratio alone: no exact painters, no sweep, no accuracy table
      a.sweep = a.exact = false;
      continue;
    }
    if (i + 1 >= args.size()) return make_error(f + ": unknown option or missing value");
    const std::string& v = args[++i];
    if (f == "--scene") a.scene = v;
    else if (f == "--out") a.out = v;
    else if (f == "--sizes") {
      a.sizes.clear();
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ',')) {
        auto n = cli::parse_int(f, item);
        if (!n) return make_error(n.error());
        if (*n < 8 || *n > 2000000) return make_error("--sizes: " + item + " is out of range [8, 2000000]");
        a.sizes.push_back(*n);
      }
    } else {
      auto n = cli::parse_int(f, v);
      if (!n) return make_error(n.error());
      if (f == "--width") a.width = *n;
      else if (f == "--height") a.height = *n;
      else if (f == "--frames") a.frames = *n;
      else if (f == "--threads") a.threads = *n;
      else if (f == "--newell-max") a.newell_max = *n;
      else return make_error(f + ": unknown option");
    }
  }
  if (a.width < 1 || a.height < 1 || a.width > kMaxResolution || a.height > kMaxResolution)
    return make_error("--width/--height: out of range [1, 16384]");
  if (a.frames < 1 || a.frames > 1000) return make_error("--frames: out of range [1, 1000]");
  return a;
}

// Eight interpenetrating UV spheres with about n triangles in all (deterministic layout).
Scene sphere_cluster(int n) {
  Scene s;
  s.name = "spheres-" + std::to_string(n);
  s.materials.push_back(Material{});
  const int per = std::max(8, n / 8);
  const int bands = std::max(2, int(std::lround(std::sqrt(per / 4.0))) + 1);  // 4 (bands-1)^2 triangles
  for (int k = 0; k < 8; ++k) {
    Mesh m = make_uv_sphere(0.55f, 2 * (bands - 1), bands);
    float a = 0.785f * float(k);
    m.model = glm::translate(Mat4(1.0f), Vec3(0.6f * std::cos(a), 0.35f * std::sin(1.7f * a), 0.6f * std::sin(a)));
    s.meshes.push_back(std::move(m));
  }
  Light l;
  l.type = LightType::directional;
  l.direction = glm::normalize(Vec3(-0.3f, -0.6f, -1.0f));
  s.lights.push_back(l);
  s.camera = look_at({0.4f, 0.8f, 3.6f}, {0, 0, 0}, {0, 1, 0}, 45.0f, 0.5f, 10.0f);
  return s;
}

struct Timing {
  std::vector<double> zbuffer, painter, sort, flatten, newell, bsp_frame, bsp_build;
  // Each painter frame over the mean of the z-buffer frames just before and just after it.
  std::vector<double> paired;
  // The same pairs in process CPU time (all threads): on a loaded machine the wall clock
  // also counts the time the process waited for a core; CPU time does not.
  std::vector<double> zbuffer_cpu, painter_cpu, paired_cpu;
};

// Process CPU time (every thread of the process) in milliseconds.
double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

// The z-buffer and the naive painter, whose ratio is the target: `frames` pairs, strictly
// alternating z p z p ... z (a closing z-buffer frame), each timed by the wall clock from
// the call until its frame is returned (temporaries freed). Each painter frame is compared
// with its two neighbours, which cancels the drift of a shared machine's speed. Strict
// alternation matters: on this VM a frame that follows a frame of the same algorithm takes
// 3-5 % longer, so swapping the order each round (z p, p z, ...) made pairs of unlike
// frames. The pairs are kept apart from the exact painters' rounds (run_exact_round), whose
// BSP build allocates hundreds of MB and would flush the caches between them.
bool run_pairs(const Scene& scene, const Camera& camera, const RenderSettings& base, int frames,
               Timing& t, std::string& error) {
  RenderSettings s = base;
  s.diagnostic_maps = false;  // time the algorithms, not the overdraw map (its own pass)
  raster::ScreenGeometry none;
  // z-buffer: the whole frame (flatten, vertex stage, raster, shade).
  // keep false: the warm-up pair, not recorded.
  auto zbuffer = [&](bool keep) {
    const double c0 = process_cpu_ms();
    auto t0 = Clock::now();
    auto z = render_zbuffer(scene, camera, s);
    if (!z) return error = z.error(), false;
    z = Frame{};  // freed inside the timing, as the painter's frame is
    if (keep) t.zbuffer.push_back(ms_since(t0)), t.zbuffer_cpu.push_back(process_cpu_ms() - c0);
    return true;
  };
  // Naive painter: flatten (with the sort beside it) + vertex stage + draw (no depth test) + shade.
  auto naive_painter = [&](bool keep) {
    const double c0 = process_cpu_ms();
    auto t0 = Clock::now();
    double sort_ms = 0, flatten_ms = 0;
    {
      WorldGeometry w;
      painter::PainterPlan plan = painter::plan_painter(scene, camera, s, w);
      sort_ms = plan.extra["sort_ms"], flatten_ms = plan.extra["flatten_ms"];
      Frame pf = painter::finish_painter(std::move(plan), none, scene, w, camera, s, false);
    }
    if (!keep) return;
    t.painter.push_back(ms_since(t0));
    t.painter_cpu.push_back(process_cpu_ms() - c0);
    t.sort.push_back(sort_ms);
    t.flatten.push_back(flatten_ms);
  };
  // One pair to warm up (the first frame allocates and faults in its buffers).
  if (!zbuffer(false)) return false;
  naive_painter(false);
  const size_t z0 = t.zbuffer.size(), p0 = t.painter.size();
  for (int i = 0; i < frames; ++i) {
    if (!zbuffer(true)) return false;
    naive_painter(true);
  }
  if (!zbuffer(true)) return false;
  for (size_t i = 0; i < size_t(frames); ++i) {  // painter frame i ran between z frames i and i + 1
    t.paired.push_back(t.painter[p0 + i] / (0.5 * (t.zbuffer[z0 + i] + t.zbuffer[z0 + i + 1])));
    t.paired_cpu.push_back(t.painter_cpu[p0 + i] / (0.5 * (t.zbuffer_cpu[z0 + i] + t.zbuffer_cpu[z0 + i + 1])));
  }
  return true;
}

// One round of Newell-Newell-Sancha (when asked) and the BSP; appends their times.
void run_exact_round(const Scene& scene, const Camera& camera, const RenderSettings& base, bool newell,
                     bool build_bsp_each_round, painter::BspTree* tree, Timing& t) {
  RenderSettings s = base;
  s.diagnostic_maps = false;
  raster::ScreenGeometry none;
  const WorldGeometry w = flatten(scene);
  // Newell.
  if (newell) {
    auto t0 = Clock::now();
    painter::PainterPlan np = painter::plan_newell(w, camera, s);
    Frame nf = painter::finish_painter(std::move(np), none, scene, w, camera, s, false);
    t.newell.push_back(ms_since(t0));
  }
  // BSP: the tree is built once per scene (it does not depend on the view); the frame is
  // walk + projection of the pieces + draw + shade.
  if (build_bsp_each_round || tree->nodes.empty()) {
    auto built = painter::build_bsp(w);
    if (!built) {  // over the BSP limits: report and go on without the BSP
      std::printf("note: %s\n", built.error().c_str());
      return;
    }
    *tree = std::move(*built);
    t.bsp_build.push_back(tree->build_ms);
  }
  auto t0 = Clock::now();
  std::vector<uint32_t> pieces = painter::back_to_front(*tree, camera.position);
  painter::PieceGeometry g = painter::project_pieces(tree->pieces, camera, s);
  painter::PainterPlan bp;
  bp.order = painter::screen_order(g, pieces);
  bp.geometry = std::move(g.screen);
  Frame bf = painter::finish_painter(std::move(bp), none, scene, w, camera, s, false);
  t.bsp_frame.push_back(ms_since(t0));
}

// The naive painter against the z-buffer: the medians of the pairs, by the wall clock and
// in process CPU time.
void print_ratio(const Scene& scene, const PainterArgs& args, const Timing& t) {
  if (!args.exact)
    std::printf("scene %s (%zu triangles) at %dx%d, %d pairs, threads %d (0 = all)\n", args.scene.c_str(),
                triangle_count(scene), args.width, args.height, args.frames, args.threads);
  std::printf("naive painter: sort %.2f ms beside flatten %.2f ms (medians)\n", median(t.sort), median(t.flatten));
  std::printf("naive painter sort + draw vs z-buffer frame: %.2f / %.2f ms = %.3f; each painter frame over its "
              "two z-buffer neighbours: median %.3f, %.3f to %.3f (target <= 1)\n",
              median(t.painter), median(t.zbuffer), median(t.painter) / median(t.zbuffer), median(t.paired),
              *std::min_element(t.paired.begin(), t.paired.end()), *std::max_element(t.paired.begin(), t.paired.end()));
  std::printf("in process CPU time (every thread): %.2f / %.2f ms = %.3f; per painter frame: median %.3f, %.3f to %.3f\n",
              median(t.painter_cpu), median(t.zbuffer_cpu), median(t.painter_cpu) / median(t.zbuffer_cpu),
              median(t.paired_cpu), *std::min_element(t.paired_cpu.begin(), t.paired_cpu.end()),
              *std::max_element(t.paired_cpu.begin(), t.paired_cpu.end()));
}

// Part 1: the mesh. The exact painters and the z-buffer timed in rounds, then each
// algorithm's accuracy once through the public entry point. Returns the exit code.
int bench_mesh(const PainterArgs& args, const RenderSettings& settings) {
  auto scene = cli::load_scene(args.scene, nullptr);
  if (!scene) {
    std::fprintf(stderr, "renderlab: error: %s\n", scene.error().c_str());
    return 1;
  }
  Camera camera = cli::scene_camera(*scene);
  Timing t;
  painter::BspTree tree;
  std::string error;
  if (!run_pairs(*scene, camera, settings, args.frames, t, error)) {
    std::fprintf(stderr, "renderlab: error: %s\n", error.c_str());
    return 1;
  }
  if (!args.exact) {
    print_ratio(*scene, args, t);
    return 0;
  }
  for (int i = 0; i < args.frames; ++i) run_exact_round(*scene, camera, settings, true, true, &tree, t);
  // Accuracy, once per algorithm, through the public entry point.
  std::ofstream csv(args.out + "/bench_painter_mesh.csv");
  csv << "algorithm,triangles,width,height,frame_ms,sort_or_build_ms,triangles_drawn,overdraw_ratio,"
         "wrong_pixels,equal_depth_pixels,crossing_pixels,edge_pixels,covered_pixels,cycles\n";
  std::printf("scene %s (%zu triangles) at %dx%d, medians of %d frames\n", args.scene.c_str(),
              triangle_count(*scene), args.width, args.height, args.frames);
  std::printf("%-15s %10s %12s %10s %10s %8s %8s %8s %8s\n", "algorithm", "frame ms", "sort/build", "drawn",
              "overdraw", "wrong", "equal", "cross", "edge");
  struct Row {
    const char* algo;
    double frame, prep;
  } rows[] = {{"zbuffer", median(t.zbuffer), 0},
              {"painter", median(t.painter), median(t.sort)},
              {"painter-newell", median(t.newell), 0},
              {"painter-bsp", median(t.bsp_frame), median(t.bsp_build)}};
  for (const Row& r : rows) {
    RenderSettings s = settings;
    s.algorithm = r.algo;
    auto f = render(*scene, camera, s);
    if (!f) {
      std::fprintf(stderr, "renderlab: error: %s\n", f.error().c_str());
      return 1;
    }
    auto x = [&](const char* key) { return f->extra.count(key) ? f->extra.at(key) : 0.0; };
    double prep = r.prep > 0 ? r.prep : x("newell_ms");
    double drawn = std::string(r.algo) == "zbuffer" ? double(f->counters.triangles_rasterized) : x("triangles_drawn");
    std::printf("%-15s %10.2f %12.2f %10.0f %10.3f %8.0f %8.0f %8.0f %8.0f\n", r.algo, r.frame, prep, drawn,
                x("overdraw_ratio"), x("wrong_pixels"), x("equal_depth_pixels"), x("crossing_pixels"), x("edge_pixels"));
    csv << r.algo << ',' << triangle_count(*scene) << ',' << args.width << ',' << args.height << ',' << r.frame
        << ',' << prep << ',' << drawn << ',' << x("overdraw_ratio") << ',' << x("wrong_pixels") << ','
        << x("equal_depth_pixels") << ',' << x("crossing_pixels") << ',' << x("edge_pixels") << ','
        << x("covered_pixels") << ',' << x("cycles") << '\n';
    if (std::string(r.algo) == "painter-bsp")
      std::printf("bsp: %.0f nodes, depth %.0f, %.0f of %zu triangles split (%.0f cuts) into %.0f pieces (%.3f per triangle)\n",
                  x("bsp_nodes"), x("bsp_depth"), x("bsp_split_triangles"), triangle_count(*scene), x("bsp_splits"),
                  x("bsp_pieces"), x("pieces_per_triangle"));
  }
  print_ratio(*scene, args, t);
  return 0;
}

// Part 2: the sweep over sphere clusters of growing size (BSP with the heuristic and the
// random splitter, every painter and the z-buffer). Returns the exit code.
int bench_sweep(const PainterArgs& args, const RenderSettings& settings) {
  std::string error;
  std::ofstream sweep(args.out + "/bench_painter_sweep.csv");
  sweep << "triangles,bsp_build_ms,bsp_pieces_per_triangle,bsp_depth,random_build_ms,random_pieces_per_triangle,"
           "random_depth,zbuffer_ms,painter_ms,painter_bsp_ms,painter_newell_ms\n";
  std::printf("\n%10s %10s %8s %6s %10s %8s %6s %9s %9s %9s %9s\n", "triangles", "bsp build", "pieces/t", "depth",
              "rnd build", "pieces/t", "depth", "zbuffer", "painter", "bsp", "newell");
  for (int n : args.sizes) {
    Scene s = sphere_cluster(n);
    WorldGeometry w = flatten(s);
    painter::BspOptions ro;
    ro.splitter = painter::BspSplitter::random;
    auto rnd = painter::build_bsp(w, ro);
    Timing st;
    painter::BspTree tr;
    bool newell = int(w.triangles.size()) <= args.newell_max;
    int frames = n >= 500000 ? std::min(args.frames, 3) : args.frames;
    if (!run_pairs(s, *s.camera, settings, frames, st, error)) {
      std::fprintf(stderr, "renderlab: error: %s\n", error.c_str());
      return 1;
    }
    for (int i = 0; i < frames; ++i) run_exact_round(s, *s.camera, settings, newell, i == 0, &tr, st);
    double ppt = double(tr.pieces.size()) / double(w.triangles.size());
    double rppt = rnd ? double(rnd->pieces.size()) / double(w.triangles.size()) : 0.0;
    std::printf("%10zu %10.1f %8.3f %6d %10.1f %8.3f %6d %9.2f %9.2f %9.2f %9.2f%s\n", w.triangles.size(),
                median(st.bsp_build), ppt, tr.depth, rnd ? rnd->build_ms : 0.0, rppt, rnd ? rnd->depth : 0,
                median(st.zbuffer), median(st.painter), median(st.bsp_frame), newell ? median(st.newell) : 0.0,
                rnd ? "" : "  (random splitter: over the piece limit)");
    sweep << w.triangles.size() << ',' << median(st.bsp_build) << ',' << ppt << ',' << tr.depth << ','
          << (rnd ? rnd->build_ms : 0.0) << ',' << rppt << ',' << (rnd ? rnd->depth : 0) << ','
          << median(st.zbuffer) << ',' << median(st.painter) << ',' << median(st.bsp_frame) << ','
          << (newell ? median(st.newell) : 0.0) << '\n';
    sweep.flush();
  }
  std::printf("CSV: %s/bench_painter_mesh.csv, %s/bench_painter_sweep.csv\n", args.out.c_str(), args.out.c_str());
  sweep.close();
  return report_charts(write_painter_sweep_chart(args.out + "/bench_painter_sweep.csv", args.out + "/painter_sweep.png"));
}

}  // namespace

int bench_painter(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::printf(
        "usage: renderlab bench painter [--scene FILE|NAME] [--width W] [--height H] [--frames N]\n"
        "       [--threads N] [--out DIR] [--sizes 1000,4000,...] [--newell-max N] [--no-sweep] [--pairs-only]\n"
        "defaults: stanford-bunny (assets/models), 1280x720, 5 frames, out bench-out/painter,\n"
        "          sweep 1000..1000000 triangles (eight interpenetrating spheres)\n"
        "--pairs-only: the z-buffer / naive painter ratio alone (wall clock and CPU time), no exact\n"
        "          painters, accuracy table or sweep\n");
    return 0;
  }
  auto args = parse_args(raw);
  if (!args) {
    std::fprintf(stderr, "renderlab: error: %s\n", args.error().c_str());
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(args->out, ec);
  if (ec) {
    std::fprintf(stderr, "renderlab: error: --out %s: %s\n", args->out.c_str(), ec.message().c_str());
    return 1;
  }
  RenderSettings settings;
  settings.width = args->width;
  settings.height = args->height;
  settings.threads = args->threads;

  if (int code = bench_mesh(*args, settings); code != 0) return code;
  return args->sweep ? bench_sweep(*args, settings) : 0;
}

}  // namespace rlab::bench
