// `renderlab bench lod-scene`: the lod-field scene (core/rlab/simplify/lod_field.h) with the
// z-buffer, levels of detail off, at one level for all, auto by projected pixel error (Luebke
// et al. 2003 ch. 4) and within a frame budget (Funkhouser & Sequin 1993): frame time, FPS and
// image RMSE against LOD off; the chains go down to 0.2 % (--levels 10), where the far field's
// objects, a few pixels tall, still meet 1 px. Writes DIR/lod_scene.csv and DIR/lod_scene.png (frame time
// against RMSE, the 11.1 ms line).
//
// Timing: the machine is shared, so a frame's time is the process CPU time
// (CLOCK_PROCESS_CPUTIME_ID) of the render divided by the threads (--threads 1 by default):
// the work, not the wait; with more threads it assumes they share the work perfectly.
// The budget's cost model is fitted from the same clock. The median of --frames renders.
#include "bench.h"

#include <cli/lod_render.h>
#include <cli/scene_source.h>

#include <rlab/base/render.h>
#include <rlab/image/metrics.h>
#include <rlab/image/plot.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace rlab::bench {

namespace {

double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

struct Row {
  std::string name, mode;
  size_t triangles = 0;
  double cpu_ms = 0, wall_ms = 0, rmse = 0, select_ms = 0, max_error_px = 0;
};

}  // namespace

int bench_lod_scene(const std::vector<std::string>& args) {
  std::string out = "bench-out/lod-scene";
  RenderSettings settings;
  settings.algorithm = "zbuffer";
  settings.width = 960;
  settings.height = 540;
  settings.threads = 1;
  int frames = 3;
  double budget_ms = 11.1;
  // 10 levels: 100 % down to 0.2 % (halvings). The far field's objects are a few pixels to a
  // few tens of pixels tall; at the 6.25 % of 5 levels they were the frame (lod-field auto 1 px:
  // 89k triangles with 7 levels, 40-44k with 9 or 10, where 11.1 ms allows about 50k).
  int levels = cli::kLodLevels;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help") {
      std::printf("renderlab bench lod-scene [--out DIR] [--frames N] [--threads N] [--budget MS] [--levels N]\n"
                  "  lod-field at 960x540, z-buffer: LOD off, each level (N: default 10 = 100..0.2 %%, halvings), auto 0.5/1/2/4 px, budget MS (11.1):\n"
                  "  CPU ms per frame (process CPU time, --threads 1 by default), FPS, RMSE against off;\n"
                  "  writes DIR/lod_scene.csv and DIR/lod_scene.png\n");
      return 0;
    }
    if (i + 1 >= args.size()) {
      std::fprintf(stderr, "renderlab: error: %s needs a value\n", args[i].c_str());
      return 2;
    }
    const std::string& a = args[i];
    const std::string& v = args[++i];
    try {
      if (a == "--out") out = v;
      else if (a == "--frames") frames = std::clamp(std::stoi(v), 1, 100);
      else if (a == "--threads") settings.threads = std::clamp(std::stoi(v), 0, 256);
      else if (a == "--budget") budget_ms = std::clamp(std::stod(v), 0.1, 1e5);
      else if (a == "--levels") levels = std::clamp(std::stoi(v), 2, 10);
      else {
        std::fprintf(stderr, "renderlab: error: unknown option %s (see --help)\n", a.c_str());
        return 2;
      }
    } catch (...) {
      std::fprintf(stderr, "renderlab: error: %s: '%s' is not a number\n", a.c_str(), v.c_str());
      return 2;
    }
  }
  std::vector<std::string> warnings;
  auto scene = cli::load_lod_field(&warnings);
  if (!scene) {
    std::fprintf(stderr, "renderlab: error: %s\n", scene.error().c_str());
    return 1;
  }
  const Camera camera = effective_camera(*scene->camera, settings);
  const int threads = settings.threads > 0 ? settings.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  // One frame's CPU ms and wall ms (the colour kept for the RMSE).
  ColorImage last;
  auto time_frame = [&](const Scene& s, double* wall) -> Expected<double> {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_ms();
    auto f = render(s, camera, settings);
    const double c1 = process_cpu_ms();
    if (!f) return make_error(f.error());
    if (wall) *wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
    last = std::move(f->color);
    return (c1 - c0) / double(threads);  // per thread: the time on one core of an unloaded machine
  };
  const cli::FrameTimer timer = [&](const Scene& s) { return time_frame(s, nullptr); };
  auto lod = cli::make_lod_renderer(*scene, &timer, levels);
  if (!lod) {
    std::fprintf(stderr, "renderlab: error: %s\n", lod.error().c_str());
    return 1;
  }
  std::printf("lod-field: %zu objects, %zu triangles; chains built in %.0f ms (%zu distinct meshes); cost model "
              "%.3f ms + %.3f ms per 1k triangles (fitted in %.0f ms)\n",
              scene->meshes.size(), triangle_count(*scene), lod->set.build_ms, lod->set.chains.size(),
              lod->cost.base_ms, lod->cost.ms_per_triangle * 1e3, lod->calibrate_ms);
  struct Config {
    std::string name;
    cli::LodMode mode;
  };
  std::vector<Config> configs = {{"off", {}}};
  for (int k = 1; k < levels; ++k) configs.push_back({"level " + std::to_string(k), {cli::LodMode::fixed, k}});
  for (double px : {0.5, 1.0, 2.0, 4.0})
    configs.push_back({"auto " + plot::tick_label(px, 0.5) + " px", {cli::LodMode::by_error, 0, px}});
  configs.push_back({"budget " + plot::tick_label(budget_ms, 0.1) + " ms", {cli::LodMode::budget, 0, 1.0, budget_ms}});
  std::vector<Row> rows;
  ColorImage reference;
  for (const Config& c : configs) {
    Row row;
    row.name = c.name;
    row.mode = cli::to_string(c.mode);
    std::vector<double> cpu, wall, select;
    for (int i = 0; i < frames; ++i) {
      cli::select_lod(*lod, *scene, camera, settings.height, c.mode);
      select.push_back(lod->select_ms);
      double w = 0;
      auto t = time_frame(lod->work, &w);
      if (!t) {
        std::fprintf(stderr, "renderlab: error: %s\n", t.error().c_str());
        return 1;
      }
      cpu.push_back(*t);
      wall.push_back(w);
    }
    if (rows.empty()) reference = last;
    row.triangles = lod->selection.triangles;
    row.max_error_px = lod->selection.max_error_px;
    row.cpu_ms = median(cpu), row.wall_ms = median(wall), row.select_ms = median(select);
    row.rmse = color_error(last, reference).rmse;
    rows.push_back(row);
  }
  std::filesystem::create_directories(out);
  const std::string csv = out + "/lod_scene.csv", png = out + "/lod_scene.png";
  std::ofstream f(csv);
  f << "config,mode,triangles,cpu_ms,fps_cpu,wall_ms,rmse_vs_off,select_ms,max_error_px\n";
  std::printf("\n%-14s %10s %9s %8s %9s %9s %9s %8s\n", "LOD", "triangles", "CPU ms", "FPS", "wall ms", "RMSE",
              "select ms", "max px");
  for (const Row& r : rows) {
    std::printf("%-14s %10zu %9.2f %8.1f %9.2f %9.5f %9.3f %8.2f\n", r.name.c_str(), r.triangles, r.cpu_ms,
                1e3 / r.cpu_ms, r.wall_ms, r.rmse, r.select_ms, r.max_error_px);
    f << r.name << "," << r.mode << "," << r.triangles << "," << r.cpu_ms << "," << 1e3 / r.cpu_ms << ","
      << r.wall_ms << "," << r.rmse << "," << r.select_ms << "," << r.max_error_px << "\n";
  }
  // The chart: x frame time, y RMSE; one series per kind, the budget line vertical.
  plot::LineChart chart;
  chart.title = "lod-field 960x540 z-buffer: CPU ms per frame (threads " + std::to_string(settings.threads) +
                ") against RMSE vs LOD off";
  chart.x_label = "CPU ms per frame / threads";
  chart.y_label = "RMSE vs LOD off";
  plot::Series uniform{"one level for all", {}, {}, plot::palette(0)}, autos{"auto 0.5..4 px", {}, {}, plot::palette(1)},
      budget{"budget", {}, {}, plot::palette(2), 6};
  // The axis ends at 5x the budget (where the choices lie); slower rows are left out and the
  // full scene's time is given in the title.
  const double x_max = 5 * budget_ms;
  chart.title += "; LOD off: " + plot::tick_label(rows[0].cpu_ms, 0.1) + " ms";
  double y_max = 0;
  for (const Row& r : rows) {
    if (r.cpu_ms > x_max) continue;
    plot::Series& s = r.mode == "auto" ? autos : r.mode == "budget" ? budget : uniform;
    s.x.push_back(r.cpu_ms);
    s.y.push_back(r.rmse);
    y_max = std::max(y_max, r.rmse);
  }
  if (!budget.x.empty()) {
    budget.x.push_back(budget.x.back() * 1.01);  // a visible dot
    budget.y.push_back(budget.y.back());
  }
  plot::Series line{plot::tick_label(budget_ms, 0.1) + " ms (90 FPS)", {budget_ms, budget_ms}, {0, y_max * 1.05},
                    plot::palette(3), 1};
  chart.series = {uniform, autos, budget, line};
  chart.x_min = 0;
  chart.x_max = x_max;
  if (Status st = plot::draw_line_chart(chart).write_png(png); !st) {
    std::fprintf(stderr, "renderlab: error: %s\n", st.error().c_str());
    return 1;
  }
  std::printf("\nwrote %s and %s\n", csv.c_str(), png.c_str());
  return 0;
}

}  // namespace rlab::bench
