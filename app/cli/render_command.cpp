// `renderlab render`: a headless render to files (colour, depth, ids, render.json).
#include "commands.h"
#include "lod_render.h"
#include "options.h"
#include "render_json.h"
#include "scene_source.h"

#include "gl/gpu_renderer.h"
#include "gl/multisample.h"

#include <rlab/base/render.h>
#include <rlab/image/depth_view.h>
#include <rlab/raycast/accel_cache.h>
#include <rlab/sampling/sampling.h>
#include <rlab/warp/depth_warp.h>
#include <rlab/warp/rotation_warp.h>
#include <rlab/warp/rotation_warp_fast.h>
#include <rlab/warp/warp_error.h>

#include <bench/bench.h>
#include <framework/labs.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace rlab::cli {

void print_error(const std::string& message) {
  std::fprintf(stderr, "renderlab: error: %s\n", message.c_str());
}

namespace {

// The frames of `--frames N` share one acceleration structure (rc::AccelCache): the ray
// casters build their BVH or kd-tree in the first frame and reuse it in the others, as the
// app does while the camera moves. FrameRun::build_ms is that build (once), and
// median_ms the median frame without it.
struct FrameRun {
  Frame frame;          // the last frame
  double median_ms = 0;  // median over the frames of total - build
  double build_ms = 0;   // summed over the frames (one build: the first frame's)
  int builds = 0;        // frames (or supersampling passes) that built the structure
};

Expected<Frame> render_once(const Scene& scene, const Camera& camera, const RenderOptions& o, rc::AccelCache& cache) {
  const labs::Lab* lab = o.lab.empty() ? nullptr : labs::find_lab(o.lab);
  return lab ? lab->render(o.implementation, scene, camera, o.settings) : render(scene, camera, o.settings, cache);
}

// One frame into the run: its build (if it built) apart from its time.
void add_frame(FrameRun& run, Frame frame, std::vector<double>& totals) {
  const auto built = frame.extra.find("build_ms");
  const double build = built != frame.extra.end() ? built->second : 0.0;
  if (build > 0.0) run.builds++;
  run.build_ms += build;
  totals.push_back(frame.times.total_ms - build);
  run.frame = std::move(frame);
}

// With levels of detail (lod given, and --lod or --frame-budget): the chains are built once
// (and the budget's cost model fitted once, from frames at uniform levels); each frame
// selects, then renders the selected levels. The selection's time is reported apart from the
// frame's (render.json's "lod").
Expected<FrameRun> render_frames(const Scene& scene, const Camera& camera, const RenderOptions& o,
                                 nlohmann::json* lod = nullptr) {
  FrameRun run;
  const LodMode mode = lod ? lod_mode(o.lod, o.lod_error_px, o.frame_budget_ms) : LodMode{};
  if (o.settings.algorithm == "gl" && o.lab.empty() && mode.kind == LodMode::off) {
    Expected<Frame> frame = gl::render_headless(scene, camera, o.settings, o.frames);
    if (!frame) return make_error(frame.error());
    run.frame = std::move(*frame);
    run.median_ms = run.frame.times.total_ms;
    return run;
  }
  rc::AccelCache cache;
  std::vector<double> totals;
  if (mode.kind == LodMode::off) {
    for (int i = 0; i < o.frames; ++i) {
      Expected<Frame> frame = render_once(scene, camera, o, cache);
      if (!frame) return make_error(frame.error());
      add_frame(run, std::move(*frame), totals);
    }
    run.median_ms = bench::median(totals);
    run.frame.times.total_ms = run.median_ms;
    return run;
  }
  const FrameTimer timer = [&](const Scene& s) -> Expected<double> {
    auto f = render_once(s, camera, o, cache);
    if (!f) return make_error(f.error());
    return f->times.total_ms;
  };
  auto r = make_lod_renderer(scene, mode.kind == LodMode::budget ? &timer : nullptr);
  if (!r) return make_error(r.error());
  const Camera used = effective_camera(camera, o.settings);
  std::vector<double> selects;
  for (int i = 0; i < o.frames; ++i) {
    select_lod(*r, scene, used, o.settings.height, mode);
    selects.push_back(r->select_ms);
    Expected<Frame> frame = render_once(r->work, camera, o, cache);
    if (!frame) return make_error(frame.error());
    add_frame(run, std::move(*frame), totals);
  }
  run.median_ms = bench::median(totals);
  run.frame.times.total_ms = run.median_ms;
  const simp::LodSelection& sel = r->selection;
  nlohmann::json histogram = nlohmann::json::array(), levels = nlohmann::json::array();
  for (int level : sel.level) {
    if (size_t(level) >= histogram.size()) histogram.insert(histogram.end(), size_t(level) + 1 - histogram.size(), 0);
    histogram[size_t(level)] = histogram[size_t(level)].get<int>() + 1;
    levels.push_back(level);
  }
  nlohmann::json& j = *lod;
  j["mode"] = to_string(mode);
  if (mode.kind == LodMode::by_error) j["error_px"] = mode.error_px;
  if (mode.kind == LodMode::budget) {
    j["budget_ms"] = mode.budget_ms;
    j["cost_model"] = {{"base_ms", r->cost.base_ms}, {"ms_per_triangle", r->cost.ms_per_triangle},
                       {"fitted_from", "the fastest of 3 frames at each of the uniform levels 2, 3, 4 (times_ms.total)"}};
    j["predicted_ms"] = sel.predicted_ms;
    j["over_budget"] = sel.over_budget;
    j["calibrate_ms"] = r->calibrate_ms;
  }
  j["triangles_full"] = triangle_count(scene);
  j["triangles_drawn"] = sel.triangles;
  j["objects"] = sel.level.size();
  j["level_histogram"] = histogram;
  j["levels"] = levels;
  j["total_error_px"] = sel.total_error_px;
  j["max_error_px"] = sel.max_error_px;
  j["error_is"] = "sampled Hausdorff distance of each level to the full mesh, projected to pixels";
  j["chain_build_ms"] = r->set.build_ms;
  j["median_select_ms"] = bench::median(selects);
  j["select_is"] = "per frame, not in median_frame_ms: the projection of every level's error, the choice and the copy of the chosen meshes";
  return run;
}

nlohmann::json offsets_json(const std::vector<Vec2>& offsets) {
  nlohmann::json a = nlohmann::json::array();
  for (Vec2 p : offsets) a.push_back({p.x, p.y});
  return a;
}

// render.json "multisample" of `--algo gl --aa msaa`: the GL implementation's sample
// positions (GL_SAMPLE_POSITION), the same as offsets in core's convention, core's msaa
// pattern for the same count, and what each output of the frame holds (gl/multisample.h).
nlohmann::json gl_multisample_json(const Frame& frame, const RenderSettings& s) {
  const std::vector<Vec2> gl_positions = gl::recorded_sample_positions(frame.extra);
  std::vector<Vec2> offsets;
  for (Vec2 p : gl_positions) offsets.push_back(gl::sample_offset_from_gl(p, gl::recorded_upper_left_origin(frame.extra)));
  const std::vector<Vec2> core_offsets = sample_positions(AntiAliasing::msaa, s.samples, s.aa_seed);
  bool same = offsets.size() == core_offsets.size();
  for (size_t i = 0; same && i < offsets.size(); ++i) same = glm::length(offsets[i] - core_offsets[i]) < 1e-6f;
  nlohmann::json positions = offsets_json(gl_positions);
  return {{"samples", s.samples},
          {"gl_sample_positions", positions},
          {"gl_sample_positions_are", "GL_SAMPLE_POSITION: window coordinates in the pixel, (0, 0) its lower-left corner"},
          {"offsets", offsets_json(offsets)},
          {"offsets_are", "from the pixel centre in pixels, x right, y down the image (core/sampling.h)"},
          {"core_msaa_offsets", offsets_json(core_offsets)},
          {"same_positions_as_core", same},
          {"color", "glBlitFramebuffer resolve of the linear RGBA32F samples (box filter), before sRGB encoding"},
          {"ids_depth_barycentrics", "sample 0's (texelFetch), barycentrics interpolated at sample 0 as core's first msaa sample"},
          {"shading", "once per pixel and triangle, at the pixel centre"}};
}

// The camera: the scene's, or the one recorded in --camera FILE.
Expected<Camera> render_camera(const Scene& scene, const RenderOptions& o) {
  if (o.camera_file.empty()) return scene_camera(scene);
  return read_camera_file(o.camera_file);
}

// render.json: what was rendered (scene, settings, camera), the frame's times and counters,
// and the command line that renders it again.
nlohmann::json render_json(const RenderOptions& o, const std::string& scene_label, const Camera& used,
                           const FrameRun& run, const nlohmann::json& warp, const nlohmann::json& lod) {
  const Frame& frame = run.frame;
  nlohmann::json j;
  j["renderlab"] = "render";
  j["scene"] = scene_label;
  j["settings"] = settings_json(o.settings);
  j["width"] = o.settings.width;
  j["height"] = o.settings.height;
  j["frames"] = o.frames;
  j["camera"] = camera_json(used, o.settings);
  j["median_frame_ms"] = run.median_ms;
  if (frame.extra.count("build_ms")) {
    // The acceleration structure's build, once for the N frames (the frames' times and
    // median_frame_ms are without it; times_ms is the last frame's, with the structure reused).
    j["build_ms"] = run.build_ms;
    j["builds"] = run.builds;
  }
  nlohmann::json fj = frame_json(frame);
  j["times_ms"] = fj["times_ms"];
  j["counters"] = fj["counters"];
  j["extra"] = fj["extra"];
  j["depth_clear"] = frame.depth_clear;
  if (o.settings.algorithm == "gl" && o.settings.aa == AntiAliasing::msaa && o.settings.samples > 1)
    j["multisample"] = gl_multisample_json(frame, o.settings);
  if (!lod.is_null()) j["lod"] = lod;
  j["command"] = command_line(scene_label, o.settings);
  if (!warp.is_null()) {
    j["warp"] = warp;
    j["warp_ms"] = warp["warp_ms"];
    j["holes"] = warp["holes"];
    j["source_render_ms"] = warp["source_render_ms"];
    std::string c = command_line(scene_label, o.settings, o.camera_file) + " --warp-from " + o.warp_from + " --warp " + o.warp +
                    " --overscan " + std::to_string(o.overscan);
    if (o.warp_fill) c += " --warp-fill";
    if (o.compare) c += " --compare";
    j["command"] = c;
  }
  if (!lod.is_null()) {
    if (!o.lod.empty()) j["command"] = j["command"].get<std::string>() + " --lod " + o.lod;
    if (o.lod == "auto") j["command"] = j["command"].get<std::string>() + " --lod-error " + std::to_string(o.lod_error_px);
    if (o.frame_budget_ms > 0) j["command"] = j["command"].get<std::string>() + " --frame-budget " + std::to_string(o.frame_budget_ms);
  }
  return j;
}

// Encodes every output file, then writes all of them or none (write_files_atomic).
Status write_outputs(const RenderOptions& o, const std::string& scene_label, const Camera& used,
                     const FrameRun& run, const nlohmann::json& warp, const nlohmann::json& lod) {
  const Frame& frame = run.frame;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec || !fs::is_directory(o.out_dir)) return make_error(o.out_dir + ": cannot create the output folder");
  auto color_png = encode_png_srgb(frame.color);
  auto depth_png = encode_png_srgb(visualize_depth(frame, used, {}));
  if (!color_png || !depth_png) return make_error(color_png ? depth_png.error() : color_png.error());
  std::string json_text = render_json(o, scene_label, used, run, warp, lod).dump(2) + "\n";
  fs::path dir(o.out_dir);
  std::vector<FileContent> files = {
      {(dir / "color.png").string(), std::move(*color_png)},
      {(dir / "depth.pfm").string(), encode_pfm(frame.depth)},
      {(dir / "depth.png").string(), std::move(*depth_png)},
      {(dir / "ids.u32").string(), encode_u32(frame.ids)},
      {(dir / "render.json").string(), Bytes(json_text.begin(), json_text.end())}};
  return write_files_atomic(files);
}

// --warp-from A.json: renders at camera A with the overscan margin, warps to `target` (the
// --camera view), --frames times (the median warp time); --compare renders fresh at the
// target and unwarped at A for the errors. The returned frame is the warped one; `record`
// gets render.json's "warp" block.
Expected<FrameRun> render_warped(const Scene& scene, const Camera& target, const RenderOptions& o, nlohmann::json& record) {
  auto camera_a = read_camera_file(o.warp_from);
  if (!camera_a) return make_error("--warp-from: " + camera_a.error());
  const warp::View view_b{effective_camera(target, o.settings), o.settings.width, o.settings.height};
  const warp::View view_a{effective_camera(*camera_a, o.settings), o.settings.width, o.settings.height};
  if (Status st = warp::validate_view(view_a, o.warp_from.c_str()); !st) return make_error(st.error());
  auto over = warp::overscan_view(view_a, o.overscan);
  if (!over) return make_error(over.error());
  RenderOptions source_options = o;
  source_options.settings.width = over->view.width;
  source_options.settings.height = over->view.height;
  auto source_run = render_frames(scene, over->view.camera, source_options);
  if (!source_run) return make_error(source_run.error());
  const Frame* source = &source_run->frame;
  const DepthConvention conv = depth_is_reversed(o.settings.depth) ? DepthConvention::reversed : DepthConvention::standard;
  warp::WarpOptions wo;
  wo.fill_holes = o.warp_fill;
  wo.threads = o.settings.threads;
  const bool depth = o.warp == "depth";
  std::vector<double> times;
  Expected<Frame> out = make_error("no frame");
  Frame fast;  // --warp rotation: the fast warp (rotation_warp_fast.h), into one reused frame
  for (int i = 0; i < o.frames; ++i) {
    if (depth) {
      out = warp::warp_depth(*source, over->view, conv, view_b, wo);
      if (!out) return make_error(out.error());
    } else if (auto holes = warp::warp_rotation_fast(*source, over->view, conv, view_b, fast, wo); !holes) {
      return make_error(holes.error());
    }
    times.push_back(depth ? out->extra.at("warp_ms") : fast.extra.at("warp_ms"));
  }
  if (!depth) out = std::move(fast);
  const double warp_ms = bench::median(times);
  out->extra["warp_ms"] = warp_ms;
  out->times.total_ms = warp_ms;
  out->extra["source_render_ms"] = source->times.total_ms;
  out->counters = source->counters;
  record = {{"method", o.warp},
            {"implementation", depth ? "warp_depth" : "warp_rotation_fast"},
            {"overscan", o.overscan},
            {"margin_px", {over->margin_x, over->margin_y}},
            {"source", {{"width", over->view.width}, {"height", over->view.height},
                        {"camera", camera_json(over->view.camera, source_options.settings)}, {"camera_file", o.warp_from}}},
            {"source_render_ms", source->times.total_ms},
            {"warp_ms", warp_ms},
            {"holes", uint64_t(out->extra.at("holes"))},
            {"fill_holes", o.warp_fill},
            {"depth_convention", conv == DepthConvention::standard ? "standard" : "reversed"}};
  if (o.compare) {
    auto fresh = render(scene, view_b.camera, o.settings);
    if (!fresh) return make_error(fresh.error());
    auto unwarped = render(scene, view_a.camera, o.settings);
    if (!unwarped) return make_error(unwarped.error());
    auto e = warp::warp_error(*out, *fresh);
    auto u = warp::warp_error(*unwarped, *fresh);
    if (!e || !u) return make_error(e ? u.error() : e.error());
    record["compare"] = {{"fresh_render_ms", fresh->times.total_ms},
                         {"rmse", e->rmse},
                         {"pixels_off", e->pixels_off},
                         {"holes", e->holes},
                         {"unwarped_rmse", u->rmse},
                         {"unwarped_pixels_off", u->pixels_off},
                         {"pixels", e->pixels},
                         {"rmse_is", "metrics.h color_error of linear colour clamped to [0,1], every pixel, holes in the hole colour"},
                         {"unwarped_is", "the frame rendered at --warp-from's camera shown as is"}};
  }
  FrameRun run;
  run.frame = std::move(*out);
  run.median_ms = warp_ms;
  run.build_ms = source_run->build_ms;
  run.builds = source_run->builds;
  return run;
}

}  // namespace

int run_render(const std::vector<std::string>& args) {
  // Parse the flags.
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::printf("usage: renderlab render [options]\n\nRenders a scene headless and writes "
                  "DIR/color.png, DIR/depth.pfm, DIR/depth.png,\nDIR/ids.u32 and DIR/render.json.\n\n"
                  "options:\n%s",
                  flags_help(false).c_str());
      return 0;
    }
  auto options = parse_options(args, false);
  if (!options) {
    print_error(options.error());
    return 2;
  }
  RenderOptions& o = *options;
  if (!o.lab.empty()) {
    const labs::Lab* lab = labs::find_lab(o.lab);
    if (!lab) {
      print_error("--lab: no lab '" + o.lab + "' (labs/README.md lists them)");
      return 2;
    }
    if (o.scene.empty()) o.scene = lab->scene;
  }
  if (o.settings.algorithm == "gl" && o.settings.aa == AntiAliasing::foveated) {
    print_error("--aa foveated: not with --algo gl (core's algorithms only)");
    return 2;
  }
  if (o.settings.algorithm != "gl" && !find_algorithm(o.settings.algorithm)) {
    std::string names = "gl";
    for (const AlgorithmInfo& a : algorithms()) names += std::string("|") + a.name;
    print_error("--algo: unknown algorithm '" + o.settings.algorithm + "' (expected " + names + ")");
    return 2;
  }

  for (const std::string& w : unused_flag_warnings(o)) std::fprintf(stderr, "renderlab: warning: %s\n", w.c_str());

  // Load the scene and its camera.
  std::vector<std::string> warnings;
  auto scene = load_scene(o.scene, &warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "renderlab: warning: %s\n", w.c_str());
  if (!scene) {
    print_error(scene.error());
    return 1;
  }
  if (size_t degenerate = count_degenerate_triangles(*scene))
    std::fprintf(stderr, "renderlab: warning: %s: %zu degenerate (zero-area) triangle(s), skipped\n",
                 scene->name.c_str(), degenerate);
  auto camera = render_camera(*scene, o);
  if (!camera) {
    print_error(camera.error());
    return 1;
  }

  // --near / --far against the other plane (the camera's when only one is given).
  if (o.settings.near_plane || o.settings.far_plane) {
    const Camera c = effective_camera(*camera, o.settings);
    if (!(c.near_plane < c.far_plane)) {
      char line[256];
      std::snprintf(line, sizeof line, "%s: the near plane %g must be closer than the far plane %g%s",
                    o.settings.near_plane ? "--near" : "--far", double(c.near_plane), double(c.far_plane),
                    o.settings.near_plane && o.settings.far_plane ? " (--far)"
                    : o.settings.near_plane                      ? " (the camera's; see --far)"
                                                                 : " (the camera's near; see --near)");
      print_error(line);
      return 2;
    }
  }

  // Render (or render at --warp-from's camera and warp), then write the files.
  nlohmann::json warp_record;
  nlohmann::json lod;
  if (!o.warp_from.empty() && (!o.lod.empty() || o.frame_budget_ms > 0)) {
    print_error("--warp-from: renders the full scene; leave out --lod and --frame-budget");
    return 2;
  }
  auto run = o.warp_from.empty() ? render_frames(*scene, *camera, o, &lod) : render_warped(*scene, *camera, o, warp_record);
  if (!run) {
    print_error(run.error());
    return 1;
  }
  const Camera used = effective_camera(*camera, o.settings);
  const std::string scene_label = o.scene.empty() ? scene->name : o.scene;
  if (!warp_record.is_null()) {
    Frame* frame = &run->frame;
    std::fprintf(stderr, "renderlab: %s warp from %s (source %.2f ms): %.3f ms, %llu hole(s)", o.warp.c_str(),
                 o.warp_from.c_str(), frame->extra["source_render_ms"], frame->extra["warp_ms"],
                 (unsigned long long)frame->extra["holes"]);
    if (warp_record.contains("compare"))
      std::fprintf(stderr, "; vs a fresh render: RMSE %.5f (unwarped %.5f), %llu pixel(s) off",
                   warp_record["compare"]["rmse"].get<double>(), warp_record["compare"]["unwarped_rmse"].get<double>(),
                   (unsigned long long)warp_record["compare"]["pixels_off"].get<uint64_t>());
    std::fprintf(stderr, "\n");
  }
  if (Status st = write_outputs(o, scene_label, used, *run, warp_record, lod); !st) {
    print_error(st.error());
    return 1;
  }
  const std::filesystem::path dir(o.out_dir);
  std::printf("%s\n", (dir / "color.png").string().c_str());
  char build[64] = "";
  if (run->frame.extra.count("build_ms")) std::snprintf(build, sizeof build, ", build %.1f ms once", run->build_ms);
  std::fprintf(stderr, "renderlab: %s %dx%d, %s, median %.2f ms over %d frame(s)%s; wrote %s/{color.png,depth.pfm,depth.png,ids.u32,render.json}\n",
               scene_label.c_str(), o.settings.width, o.settings.height,
               o.settings.algorithm.c_str(), run->median_ms, o.frames, build, o.out_dir.c_str());
  if (!lod.is_null())
    std::fprintf(stderr, "renderlab: lod %s: %zu of %zu triangles, chains built in %.0f ms, selection %.3f ms/frame\n",
                 lod["mode"].get<std::string>().c_str(), lod["triangles_drawn"].get<size_t>(),
                 lod["triangles_full"].get<size_t>(), lod["chain_build_ms"].get<double>(),
                 lod["median_select_ms"].get<double>());
  return 0;
}

}  // namespace rlab::cli
