// `renderlab scenes`, `renderlab bench` and the window launcher.
#include "assets.h"
#include "commands.h"
#include "options.h"
#include "render_json.h"
#include "scene_source.h"

#include <rlab/scene/builtin_scenes.h>

#include <bench/bench.h>
#include <framework/labs.h>
#include <ui/app.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace rlab::cli {

int run_scenes(const std::vector<std::string>& args) {
  if (!args.empty()) {
    print_error("scenes: takes no arguments");
    return 2;
  }
  for (const BuiltinSceneInfo& s : builtin_scenes())
    std::printf("%-12s %s%s\n", s.name, s.description,
                std::string(s.name) == kDefaultSceneName ? " (default)" : "");
  std::optional<std::string> dir = assets_dir();
  if (!dir) {
    std::printf("\n(no assets folder found: set RLAB_ASSETS to the repository's assets/)\n");
    return 0;
  }
  std::printf("%-12s %s\n", kLodFieldName,
              "120 bunnies and spot cows from 2 to 60 m: levels of detail (--lod auto, --frame-budget)");
  std::printf("\nmeshes in %s/models (--scene NAME):\n", dir->c_str());
  for (const AssetModel& m : asset_models())
    std::printf("%-16s %s\n", m.name.c_str(), std::filesystem::path(m.path).filename().c_str());
  return 0;
}

int run_bench(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::printf("usage: renderlab bench CASE [options]   (CASE --help for its options)\n\ncases:\n");
    for (const bench::BenchCase& c : bench::bench_cases()) std::printf("  %-20s %s\n", c.name, c.description);
    return args.empty() ? 2 : 0;
  }
  for (const bench::BenchCase& c : bench::bench_cases())
    if (args[0] == c.name) return c.run(std::vector<std::string>(args.begin() + 1, args.end()));
  print_error("bench: unknown case '" + args[0] + "' (renderlab bench lists them)");
  return 2;
}

int run_window(const std::vector<std::string>& args) {
  auto options = parse_options(args, true);
  if (!options) {
    print_error(options.error());
    return 2;
  }
  ui::AppLaunch launch;
  launch.scene = options->scene;
  launch.settings = options->settings;
  launch.screenshot = options->screenshot;
  launch.quit_after_frames = options->quit_after_frames;
  launch.turntable = options->turntable;
  launch.step = options->step;
  launch.inspect_x = options->inspect_x;
  launch.inspect_y = options->inspect_y;
  launch.error_vs_reference = options->error_vs_reference;
  launch.photosphere = options->photosphere;
  launch.panorama = options->panorama;
  launch.latency = options->latency;
  launch.latency_warp = options->latency_warp;
  launch.latency_predict = options->latency_predict;
  launch.moviesphere = options->moviesphere;
  launch.speed_chart = options->speed_chart;
  launch.lod = options->lod;
  launch.lod_error_px = options->lod_error_px;
  launch.frame_budget_ms = options->frame_budget_ms;
  if (!options->lab.empty()) {
    const labs::Lab* lab = labs::find_lab(options->lab);
    if (!lab) {
      print_error("--lab: no lab '" + options->lab + "' (labs/README.md lists them)");
      return 2;
    }
    launch.lab = lab->id;
    launch.implementation = options->implementation;
    if (launch.scene.empty()) launch.scene = lab->scene;
  }
  if (!options->camera_file.empty()) {
    auto camera = read_camera_file(options->camera_file);
    if (!camera) {
      print_error(camera.error());
      return 1;
    }
    launch.camera = *camera;
  }
  return ui::run_app(launch);
}

}  // namespace rlab::cli
