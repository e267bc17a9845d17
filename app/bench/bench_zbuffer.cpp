// z-buffer benchmarks: core's rasterizer against Mesa's llvmpipe (OpenGL on the CPU, the
// speed reference) on the same mesh, camera, resolution and shading, in one run, A/B/A/B
// interleaved so both sides see the same machine load; and the default scene's frame rate.
#include "bench.h"

#include "cli/options.h"
#include "cli/scene_source.h"
#include "gl/gpu_renderer.h"
#include "gl/headless_context.h"

#include <rlab/base/render.h>

#include <sys/resource.h>

#include <cstdio>
#include <optional>

namespace rlab::bench {

namespace {

struct Args {
  std::string scene;
  int width, height, frames, rounds = 3, threads = 0;
};

Expected<Args> parse(const std::vector<std::string>& args, Args a) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    if (i + 1 >= args.size()) return make_error(f + ": unknown option or missing value");
    const std::string& v = args[++i];
    if (f == "--scene") {
      a.scene = v;
      continue;
    }
    auto n = cli::parse_int(f, v);
    if (!n) return make_error(n.error());
    if (f == "--width") a.width = *n;
    else if (f == "--height") a.height = *n;
    else if (f == "--frames") a.frames = *n;
    else if (f == "--rounds") a.rounds = *n;
    else if (f == "--threads") a.threads = *n;
    else return make_error(f + ": unknown option");
  }
  if (a.width < 1 || a.height < 1 || a.width > kMaxResolution || a.height > kMaxResolution)
    return make_error("--width/--height: out of range [1, 16384]");
  if (a.frames < 1 || a.frames > 10000 || a.rounds < 1 || a.rounds > 100)
    return make_error("--frames in [1, 10000] and --rounds in [1, 100]");
  return a;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

// Parses the options, loads the scene and its camera, and fills the settings both cases share.
// On failure prints the error and sets exit_code (2: bad usage, 1: bad scene).
struct Setup {
  Args args;
  Scene scene;
  Camera camera;
  RenderSettings settings;
};
std::optional<Setup> set_up(const std::vector<std::string>& raw, Args defaults, int& exit_code) {
  auto args = parse(raw, defaults);
  if (!args) {
    std::fprintf(stderr, "renderlab: error: %s\n", args.error().c_str());
    exit_code = 2;
    return std::nullopt;
  }
  auto scene = cli::load_scene(args->scene, nullptr);
  if (!scene) {
    std::fprintf(stderr, "renderlab: error: %s\n", scene.error().c_str());
    exit_code = 1;
    return std::nullopt;
  }
  Setup s{*args, std::move(*scene), {}, {}};
  s.camera = cli::scene_camera(s.scene);
  s.settings.width = s.args.width;
  s.settings.height = s.args.height;
  s.settings.threads = s.args.threads;
  return s;
}

}  // namespace

int bench_zbuffer_vs_gl(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::printf("usage: renderlab bench zbuffer-vs-gl [--scene FILE|NAME] [--width W] [--height H]\n"
                "       [--frames N per round] [--rounds R] [--threads N]\n"
                "defaults: stanford-bunny (assets/models), 1280x720, 10 frames, 3 rounds\n");
    return 0;
  }
  int exit_code = 0;
  auto setup = set_up(raw, {"stanford-bunny", 1280, 720, 10}, exit_code);
  if (!setup) return exit_code;
  auto& [args_value, scene_value, camera, settings] = *setup;
  const Args* args = &args_value;
  const Scene* scene = &scene_value;
  settings.shading = ShadingModel::blinn_phong;
  settings.normals = NormalMode::pixel;

  // CPU first (alone in the process), for its peak memory.
  std::vector<double> cpu, gpu;
  auto cpu_round = [&]() -> bool {
    for (int i = 0; i < args->frames; ++i) {
      auto frame = render(*scene, camera, settings);
      if (!frame) {
        std::fprintf(stderr, "renderlab: error: %s\n", frame.error().c_str());
        return false;
      }
      cpu.push_back(frame->times.total_ms);
    }
    return true;
  };
  if (!cpu_round()) return 1;
  double cpu_peak_mb = peak_rss_mb();

  auto context = gl::HeadlessContext::create();
  if (!context) {
    std::fprintf(stderr, "renderlab: error: %s\n", context.error().c_str());
    return 1;
  }
  auto renderer = gl::GpuRenderer::create();
  if (!renderer) {
    std::fprintf(stderr, "renderlab: error: %s\n", renderer.error().c_str());
    return 1;
  }
  if (Status st = (*renderer)->set_scene(*scene); !st) {
    std::fprintf(stderr, "renderlab: error: %s\n", st.error().c_str());
    return 1;
  }
  for (int r = 0; r < args->rounds; ++r) {
    if (r > 0 && !cpu_round()) return 1;
    auto frame = (*renderer)->render(camera, settings, args->frames);
    if (!frame) {
      std::fprintf(stderr, "renderlab: error: %s\n", frame.error().c_str());
      return 1;
    }
    gpu.push_back(frame->times.total_ms);  // median of this round's frames
  }
  double cpu_ms = median(cpu), gpu_ms = median(gpu);
  std::printf("scene              %s (%zu triangles), %dx%d, per-pixel Blinn-Phong\n",
              args->scene.c_str(), triangle_count(*scene), args->width, args->height);
  std::printf("llvmpipe           %s\n", (*context)->renderer_string().c_str());
  std::printf("core zbuffer       median %.2f ms (%zu frames)\n", cpu_ms, cpu.size());
  std::printf("llvmpipe (EGL)     median %.2f ms (%d rounds x %d frames)\n", gpu_ms, args->rounds, args->frames);
  std::printf("ratio              %.3f (zbuffer / llvmpipe; target <= 0.5)\n", cpu_ms / gpu_ms);
  std::printf("peak memory        %.1f MB (CPU render alone, before the GL context; target < 100)\n",
              cpu_peak_mb);
  return 0;
}

int bench_default_scene(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::printf("usage: renderlab bench default-scene [--scene NAME|FILE] [--width W] [--height H] [--frames N] [--threads N]\n");
    return 0;
  }
  int exit_code = 0;
  auto setup = set_up(raw, {"", 960, 540, 100}, exit_code);
  if (!setup) return exit_code;
  auto& [args_value, scene_value, camera, settings] = *setup;
  const Args* args = &args_value;
  const Scene* scene = &scene_value;
  std::vector<double> totals, raster, shade;
  for (int i = 0; i < args->frames; ++i) {
    auto frame = render(*scene, camera, settings);
    if (!frame) {
      std::fprintf(stderr, "renderlab: error: %s\n", frame.error().c_str());
      return 1;
    }
    totals.push_back(frame->times.total_ms);
    raster.push_back(frame->times.raster_ms);
    shade.push_back(frame->times.shade_ms);
  }
  double ms = median(totals);
  std::printf("scene %s (%zu triangles) %dx%d zbuffer: median %.2f ms = %.0f FPS (raster %.2f ms, shade %.2f ms); target >= 90 FPS: %s\n",
              scene->name.c_str(), triangle_count(*scene), args->width, args->height, ms,
              1000.0 / ms, median(raster), median(shade), 1000.0 / ms >= 90.0 ? "met" : "NOT met");
  return 0;
}

}  // namespace rlab::bench
