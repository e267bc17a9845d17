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
#include <rlab/sampling/sampling.h>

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

Expected<Frame> render_once(const Scene& scene, const Camera& camera, const RenderOptions& o, int frames) {
  if (o.settings.algorithm == "gl" && o.lab.empty()) return gl::render_headless(scene, camera, o.settings, frames);
  const labs::Lab* lab = o.lab.empty() ? nullptr : labs::find_lab(o.lab);
  return lab ? lab->render(o.implementation, scene, camera, o.settings) : render(scene, camera, o.settings);
}

// With levels of detail: the chains are built once (and the budget's cost model fitted once,
// from frames at uniform levels); each frame selects, then renders the selected levels. The
// selection's time is reported apart from the frame's (lod_json).
Expected<Frame> render_frames(const Scene& scene, const Camera& camera, const RenderOptions& o, nlohmann::json* lod) {
  const LodMode mode = lod_mode(o.lod, o.lod_error_px, o.frame_budget_ms);
  if (mode.kind == LodMode::off) {
    if (o.settings.algorithm == "gl" && o.lab.empty()) return render_once(scene, camera, o, o.frames);
    std::vector<double> totals;
    Expected<Frame> frame = make_error("no frame");
    for (int i = 0; i < o.frames; ++i) {
      frame = render_once(scene, camera, o, 1);
      if (!frame) return frame;
      totals.push_back(frame->times.total_ms);
    }
    frame->times.total_ms = bench::median(totals);
    return frame;
  }
  const FrameTimer timer = [&](const Scene& s) -> Expected<double> {
    auto f = render_once(s, camera, o, 1);
    if (!f) return make_error(f.error());
    return f->times.total_ms;
  };
  auto r = make_lod_renderer(scene, mode.kind == LodMode::budget ? &timer : nullptr);
  if (!r) return make_error(r.error());
  const Camera used = effective_camera(camera, o.settings);
  std::vector<double> totals, selects;
  Expected<Frame> frame = make_error("no frame");
  for (int i = 0; i < o.frames; ++i) {
    select_lod(*r, scene, used, o.settings.height, mode);
    selects.push_back(r->select_ms);
    frame = render_once(r->work, camera, o, 1);
    if (!frame) return frame;
    totals.push_back(frame->times.total_ms);
  }
  frame->times.total_ms = bench::median(totals);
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
  return frame;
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
                           const Frame& frame, const nlohmann::json& lod) {
  nlohmann::json j;
  j["renderlab"] = "render";
  j["scene"] = scene_label;
  j["settings"] = settings_json(o.settings);
  j["width"] = o.settings.width;
  j["height"] = o.settings.height;
  j["frames"] = o.frames;
  j["camera"] = camera_json(used, o.settings);
  j["median_frame_ms"] = frame.times.total_ms;
  nlohmann::json fj = frame_json(frame);
  j["times_ms"] = fj["times_ms"];
  j["counters"] = fj["counters"];
  j["extra"] = fj["extra"];
  j["depth_clear"] = frame.depth_clear;
  if (o.settings.algorithm == "gl" && o.settings.aa == AntiAliasing::msaa && o.settings.samples > 1)
    j["multisample"] = gl_multisample_json(frame, o.settings);
  if (!lod.is_null()) j["lod"] = lod;
  j["command"] = command_line(scene_label, o.settings);
  if (!o.lod.empty()) j["command"] = j["command"].get<std::string>() + " --lod " + o.lod;
  if (o.lod == "auto") j["command"] = j["command"].get<std::string>() + " --lod-error " + std::to_string(o.lod_error_px);
  if (o.frame_budget_ms > 0) j["command"] = j["command"].get<std::string>() + " --frame-budget " + std::to_string(o.frame_budget_ms);
  return j;
}

// Encodes every output file, then writes all of them or none (write_files_atomic).
Status write_outputs(const RenderOptions& o, const std::string& scene_label, const Camera& used,
                     const Frame& frame, const nlohmann::json& lod) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec || !fs::is_directory(o.out_dir)) return make_error(o.out_dir + ": cannot create the output folder");
  auto color_png = encode_png_srgb(frame.color);
  auto depth_png = encode_png_srgb(visualize_depth(frame, used, {}));
  if (!color_png || !depth_png) return make_error(color_png ? depth_png.error() : color_png.error());
  std::string json_text = render_json(o, scene_label, used, frame, lod).dump(2) + "\n";
  fs::path dir(o.out_dir);
  std::vector<FileContent> files = {
      {(dir / "color.png").string(), std::move(*color_png)},
      {(dir / "depth.pfm").string(), encode_pfm(frame.depth)},
      {(dir / "depth.png").string(), std::move(*depth_png)},
      {(dir / "ids.u32").string(), encode_u32(frame.ids)},
      {(dir / "render.json").string(), Bytes(json_text.begin(), json_text.end())}};
  return write_files_atomic(files);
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
  if (o.settings.algorithm != "gl" && !find_algorithm(o.settings.algorithm)) {
    std::string names = "gl";
    for (const AlgorithmInfo& a : algorithms()) names += std::string("|") + a.name;
    print_error("--algo: unknown algorithm '" + o.settings.algorithm + "' (expected " + names + ")");
    return 2;
  }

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

  // Render, then write the files.
  nlohmann::json lod;
  auto frame = render_frames(*scene, *camera, o, &lod);
  if (!frame) {
    print_error(frame.error());
    return 1;
  }
  const Camera used = effective_camera(*camera, o.settings);
  const std::string scene_label = o.scene.empty() ? scene->name : o.scene;
  if (Status st = write_outputs(o, scene_label, used, *frame, lod); !st) {
    print_error(st.error());
    return 1;
  }
  const std::filesystem::path dir(o.out_dir);
  std::printf("%s\n", (dir / "color.png").string().c_str());
  std::fprintf(stderr, "renderlab: %s %dx%d, %s, median %.2f ms over %d frame(s); wrote %s/{color.png,depth.pfm,depth.png,ids.u32,render.json}\n",
               scene_label.c_str(), o.settings.width, o.settings.height,
               o.settings.algorithm.c_str(), frame->times.total_ms, o.frames, o.out_dir.c_str());
  if (!lod.is_null())
    std::fprintf(stderr, "renderlab: lod %s: %zu of %zu triangles, chains built in %.0f ms, selection %.3f ms/frame\n",
                 lod["mode"].get<std::string>().c_str(), lod["triangles_drawn"].get<size_t>(),
                 lod["triangles_full"].get<size_t>(), lod["chain_build_ms"].get<double>(),
                 lod["median_select_ms"].get<double>());
  return 0;
}

}  // namespace rlab::cli
