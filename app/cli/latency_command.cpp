// `renderlab latency`: the motion-to-photon model (core/rlab/latency) over a head trace:
// per-frame records and a summary in JSON, per-frame CSV, PNG charts, and --sweep, a table
// of the mean error against the prediction horizon for every trace and predictor.
#include "commands.h"
#include "latency_charts.h"
#include "options.h"
#include "scene_source.h"

#include <rlab/base/render.h>
#include <rlab/latency/pipeline.h>
#include <rlab/warp/depth_warp.h>
#include <rlab/base/timing.h>
#include <rlab/image/srgb8.h>
#include <rlab/warp/display_warp.h>
#include <rlab/warp/view.h>

#include <bench/bench.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

namespace rlab::cli {

using namespace rlab::latency;

namespace {

template <class... A>
std::string strf(const char* format, A... a) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a...);
  return buf;
}

const char* kLatencyHelp =
    "usage: renderlab latency [--trace NAME|FILE.csv] [--display-hz H] [--vwg-hz V|sync] [--tracker-hz T]\n"
    "                         [--tracker-delay MS] [--tracker-noise DEG] [--render-ms MS | --algo A [--scene S]\n"
    "                         [--width W] [--height H] [--frames N]] [--no-vsync] [--photon-point F]\n"
    "                         [--predict none|velocity|acceleration|filter] [--horizon MS|auto]\n"
    "                         [--filter-alpha A] [--filter-beta B] [--warp none|rotation|depth [--warp-ms MS]]\n"
    "                         [--duration S]\n"
    "                         [--json FILE] [--csv FILE] [--charts DIR] [--sweep]\n\n"
    "Simulates head tracker -> virtual-world generator -> renderer -> display over a head trace and\n"
    "reports, per displayed refresh, the motion-to-photon latency by stage and the angle between the\n"
    "orientation shown and the true one at photon time (docs/latency.md).\n\n"
    "  --trace          a built-in trace or a CSV of t,w,x,y,z[,px,py,pz] (seconds, unit quaternion); default fast-yaw\n"
    "  --display-hz     refresh rate (the lecture's 60, 72, 90, 120, 240); default 90\n"
    "  --vwg-hz         the virtual-world generator's own rate, or sync: a fresh snapshot at each render; default sync\n"
    "  --tracker-hz     tracker sample rate; default 1000\n"
    "  --tracker-delay  ms from the measured instant to the sample being available; default 2\n"
    "  --tracker-noise  std-dev (deg, per axis) of each sample's rotation noise; default 0\n"
    "  --render-ms      the renderer's frame time; default 5\n"
    "  --algo, --scene  measure the frame time instead: the median of --frames N (5) renders of the scene\n"
    "                   at --width x --height (960x540) with the algorithm\n"
    "  --no-vsync       swap each frame when done (tearing) instead of at the next vsync\n"
    "  --photon-point   the fraction of the scan-out at which photons are counted; default 0.5\n"
    "  --predict        the render uses the orientation predicted to the horizon; default none\n"
    "  --horizon        prediction horizon in ms, or auto: each frame's expected photon time; default auto\n"
    "  --filter-alpha/--filter-beta  the alpha-beta filter's gains; default 0.3 and 0.3^2/1.7\n"
    "  --warp           a last-moment warp before each vsync to the newest sample (predicted to the photons\n"
    "                   with --predict); needs vsync; default none\n"
    "  --warp-ms        the warp's cost; default 1, or with --algo/--scene measured: the display rotation warp\n"
    "                   (8-bit sRGB eye buffer in and out) or the depth warp, of the overscan frame (margin\n"
    "                   0.15) to a 3-degree turn\n"
    "  --duration       simulated seconds; default 10\n"
    "  --json FILE      settings, summary (latency_ms, error_deg: mean, p50, p99, max; counts; judder), frames\n"
    "  --csv FILE       one line per displayed refresh\n"
    "  --charts DIR     error_vs_horizon.png, latency_stages.png, timeline.png, error_timeline.png\n"
    "  --sweep          print mean error (deg) against the horizon for every trace and predictor\n";

Expected<std::map<std::string, std::string>> parse_flags(const std::vector<std::string>& args, bool* no_vsync, bool* sweep) {
  static const std::vector<std::string> kValued = {
      "--trace", "--display-hz", "--vwg-hz", "--tracker-hz", "--tracker-delay", "--tracker-noise", "--render-ms",
      "--algo", "--scene", "--width", "--height", "--frames", "--photon-point", "--predict", "--horizon",
      "--filter-alpha", "--filter-beta", "--duration", "--json", "--csv", "--charts", "--warp", "--warp-ms"};
  std::map<std::string, std::string> values;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--no-vsync") { *no_vsync = true; continue; }
    if (flag == "--sweep") { *sweep = true; continue; }
    if (std::find(kValued.begin(), kValued.end(), flag) == kValued.end())
      return make_error("latency: unknown option '" + flag + "' (renderlab latency --help lists them)");
    if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) return make_error(flag + ": needs a value");
    if (values.count(flag)) return make_error(flag + ": given twice");
    values[flag] = args[++i];
  }
  return values;
}

Status number(const std::map<std::string, std::string>& v, const std::string& flag, double lo, double hi, double* out) {
  if (!v.count(flag)) return ok_status();
  Expected<float> f = parse_float(flag, v.at(flag));
  if (!f.ok()) return make_error(f.error());
  // Parse as double for the value itself (parse_float checked the syntax).
  const double x = std::stod(v.at(flag));
  if (x < lo || x > hi) return make_error(flag + ": " + v.at(flag) + " is out of range [" + strf("%g", lo) + ", " + strf("%g", hi) + "]");
  *out = x;
  return ok_status();
}

Status integer(const std::map<std::string, std::string>& v, const std::string& flag, int lo, int hi, int* out) {
  if (!v.count(flag)) return ok_status();
  Expected<int> n = parse_int(flag, v.at(flag));
  if (!n.ok()) return make_error(n.error());
  if (*n < lo || *n > hi)
    return make_error(flag + ": " + v.at(flag) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  *out = *n;
  return ok_status();
}

// The renderer's frame time measured: the median of `frames` renders.
Expected<double> measure_render_ms(const std::map<std::string, std::string>& v, std::string* source) {
  RenderSettings rs;
  rs.algorithm = v.count("--algo") ? v.at("--algo") : "zbuffer";
  if (!find_algorithm(rs.algorithm)) {
    std::string names;
    for (const AlgorithmInfo& a : algorithms()) {
      if (!names.empty()) names += '|';
      names += a.name;
    }
    return make_error("--algo: unknown algorithm '" + rs.algorithm + "' (expected " + names + ")");
  }
  int frames = 5;
  if (Status s = integer(v, "--width", 1, kMaxImageSide, &rs.width); !s.ok()) return make_error(s.error());
  if (Status s = integer(v, "--height", 1, kMaxImageSide, &rs.height); !s.ok()) return make_error(s.error());
  if (Status s = integer(v, "--frames", 1, 100, &frames); !s.ok()) return make_error(s.error());
  std::vector<std::string> warnings;
  const std::string scene_name = v.count("--scene") ? v.at("--scene") : "";
  Expected<Scene> scene = load_scene(scene_name, &warnings);
  if (!scene.ok()) return make_error(scene.error());
  const Camera camera = scene_camera(*scene);
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) {
    Expected<Frame> f = render(*scene, camera, rs);
    if (!f.ok()) return make_error(f.error());
    times.push_back(f->times.total_ms);
  }
  const double ms = bench::median(times);
  *source = "measured: " + rs.algorithm + " on " + (scene_name.empty() ? scene->name : scene_name) + " at " +
            std::to_string(rs.width) + "x" + std::to_string(rs.height) + ", median of " + std::to_string(frames) + " renders";
  return ms;
}

// Where the model's warp cost comes from: set, the default, or measured (with --algo/
// --scene) by the warp a display runs before each vsync.
struct WarpCost {
  std::string source = "set (--warp-ms)";
  std::string method;           // measured: warp_rotation_display | warp_depth
  double conversion_ms = -1.0;  // measured rotation: the eye buffer's sRGB8 conversion, once a render
};

// The warp's cost measured (with --algo/--scene): the median of `frames` warps of the scene's
// overscan frame (margin 0.15) to the view turned 3 degrees. Rotation: the display warp
// (display_warp.h: the 8-bit sRGB eye buffer to the 8-bit display image, colour only, what a
// display's last-moment warp does), the frame's conversion to 8-bit measured beside it and
// not counted (paid once a render, not a refresh; a renderer writing 8-bit never pays it).
// Depth: the depth warp (float frame with depth; no 8-bit path).
Expected<double> measure_warp_ms(const std::map<std::string, std::string>& v, WarpKind kind, WarpCost* cost) {
  RenderSettings rs;
  rs.algorithm = v.count("--algo") ? v.at("--algo") : "zbuffer";
  int frames = 5;
  if (Status s = integer(v, "--width", 1, kMaxImageSide, &rs.width); !s.ok()) return make_error(s.error());
  if (Status s = integer(v, "--height", 1, kMaxImageSide, &rs.height); !s.ok()) return make_error(s.error());
  if (Status s = integer(v, "--frames", 1, 100, &frames); !s.ok()) return make_error(s.error());
  std::vector<std::string> warnings;
  const std::string scene_name = v.count("--scene") ? v.at("--scene") : "";
  Expected<Scene> scene = load_scene(scene_name, &warnings);
  if (!scene.ok()) return make_error(scene.error());
  const warp::View target{effective_camera(scene_camera(*scene), rs), rs.width, rs.height};
  Expected<warp::Overscan> over = warp::overscan_view(target, 0.15f);
  if (!over.ok()) return make_error(over.error());
  RenderSettings so = rs;
  so.width = over->view.width;
  so.height = over->view.height;
  Expected<Frame> src = render(*scene, over->view.camera, so);
  if (!src.ok()) return make_error(src.error());
  warp::View turned = target;
  turned.camera.orientation = glm::normalize(target.camera.orientation * glm::angleAxis(glm::radians(3.0f), Vec3(0, 1, 0)));
  const DepthConvention conv = depth_is_reversed(rs.depth) ? DepthConvention::reversed : DepthConvention::standard;
  std::vector<double> times, conversions;
  Rgba8Image eye_buffer, shown;
  for (int i = 0; i < frames; ++i) {
    if (kind == WarpKind::rotation) {
      const auto c0 = Clock::now();
      encode_srgb8_image(src->color, eye_buffer);
      conversions.push_back(ms_since(c0));
      const auto t0 = Clock::now();
      auto h = warp::warp_rotation_display(eye_buffer, over->view, turned, shown);
      times.push_back(ms_since(t0));
      if (!h.ok()) return make_error(h.error());
    } else {
      auto d = warp::warp_depth(*src, over->view, conv, turned);
      if (!d.ok()) return make_error(d.error());
      times.push_back(d->extra.at("warp_ms"));
    }
  }
  cost->method = kind == WarpKind::rotation ? "warp_rotation_display" : "warp_depth";
  cost->source = "measured: " + cost->method + " of " + rs.algorithm + "'s " + std::to_string(so.width) + "x" +
                 std::to_string(so.height) + " overscan frame to " + std::to_string(rs.width) + "x" +
                 std::to_string(rs.height) + ", median of " + std::to_string(frames);
  if (kind == WarpKind::rotation) {
    cost->conversion_ms = bench::median(conversions);
    cost->source += strf(" (8-bit sRGB eye buffer in and out; its conversion from the float frame, %.3f ms, is paid "
                         "once a render and not counted)",
                         cost->conversion_ms);
  }
  return bench::median(times);
}

nlohmann::ordered_json stats_json(const Stats& s) { return {{"mean", s.mean}, {"p50", s.p50}, {"p99", s.p99}, {"max", s.max}}; }
nlohmann::ordered_json quat_json(const DQuat& q) { return {q.w, q.x, q.y, q.z}; }

nlohmann::ordered_json settings_json(const LatencySettings& s, const std::string& render_source,
                                     const WarpCost& warp_cost) {
  nlohmann::ordered_json j;
  j["tracker"] = {{"rate_hz", s.tracker.rate_hz}, {"delay_ms", s.tracker.delay_ms}, {"noise_deg", s.tracker.noise_deg}, {"seed", s.tracker.seed}};
  j["vwg"] = {{"synchronized", s.vwg.synchronized}};
  if (!s.vwg.synchronized) j["vwg"]["rate_hz"] = s.vwg.rate_hz;
  j["render_ms"] = s.render_ms;
  j["render_ms_source"] = render_source;
  j["display"] = {{"refresh_hz", s.display.refresh_hz}, {"vsync", s.display.vsync}, {"photon_point", s.display.photon_point},
                  {"scanout_ms", 1000.0 / s.display.refresh_hz}};
  j["prediction"] = {{"predictor", predictor_name(s.prediction.predictor)},
                     {"horizon", s.prediction.auto_horizon ? nlohmann::ordered_json("auto") : nlohmann::ordered_json(s.prediction.horizon_ms)},
                     {"filter_alpha", s.prediction.gains.alpha}, {"filter_beta", s.prediction.gains.beta}};
  j["warp"] = {{"kind", warp_kind_name(s.warp.kind)}};
  if (s.warp.kind != WarpKind::none) {
    j["warp"]["warp_ms"] = s.warp.warp_ms;
    j["warp"]["warp_ms_source"] = warp_cost.source;
    if (!warp_cost.method.empty()) j["warp"]["warp_ms_method"] = warp_cost.method;  // which warp was timed
    if (warp_cost.conversion_ms >= 0) j["warp"]["source_conversion_ms"] = warp_cost.conversion_ms;
  }
  j["duration_s"] = s.duration_s;
  return j;
}

nlohmann::ordered_json summary_json(const LatencySummary& s) {
  return {{"latency_ms", stats_json(s.latency_ms)}, {"error_deg", stats_json(s.error_deg)},
          {"refreshes", s.refreshes}, {"renders", s.renders}, {"repeated_frames", s.repeated_frames},
          {"dropped_frames", s.dropped_frames}, {"stale_snapshots", s.stale_snapshots},
          {"repeated_snapshots", s.repeated_snapshots}, {"skipped_snapshots", s.skipped_snapshots},
          {"judder_deg", s.judder_deg}, {"mean_true_step_deg", s.mean_true_step_deg}};
}

nlohmann::ordered_json frames_json(const std::vector<FrameRecord>& frames) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const FrameRecord& f : frames) {
    a.push_back({{"refresh", f.refresh}, {"frame", f.frame}, {"repeated", f.repeated}, {"photon_s", f.photon_s},
                 {"sample_s", f.sample_s}, {"snapshot_s", f.snapshot_s}, {"render_start_s", f.render_start_s},
                 {"render_end_s", f.render_end_s}, {"horizon_ms", f.horizon_ms},
                 {"stages_ms", {{"tracker_delay", f.tracker_delay_ms}, {"vwg_wait", f.vwg_wait_ms}, {"render", f.render_ms},
                                {"warp", f.warp_ms}, {"vsync_wait", f.vsync_wait_ms}, {"scanout", f.scanout_ms}}},
                 {"latency_ms", f.latency_ms}, {"error_deg", f.error_deg},
                 {"shown", quat_json(f.shown)}, {"truth", quat_json(f.truth)},
                 {"shown_yaw_deg", yaw_deg(f.shown)}, {"true_yaw_deg", yaw_deg(f.truth)}});
    if (f.warped)
      a.back()["warp"] = {{"sample_s", f.warp_sample_s}, {"horizon_ms", f.warp_horizon_ms}, {"warp_ms", f.warp_ms},
                          {"rendered", quat_json(f.rendered)}, {"render_latency_ms", f.render_latency_ms},
                          {"render_error_deg", f.render_error_deg}};
  }
  return a;
}

std::string frames_csv(const std::vector<FrameRecord>& frames) {
  std::string out = "refresh,frame,repeated,photon_s,sample_s,latency_ms,tracker_delay_ms,vwg_wait_ms,render_ms,vsync_wait_ms,"
                    "scanout_ms,horizon_ms,error_deg,shown_w,shown_x,shown_y,shown_z,true_w,true_x,true_y,true_z\n";
  char buf[512];
  for (const FrameRecord& f : frames) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,%.9f,%.9f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.9g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n",
                  f.refresh, f.frame, int(f.repeated), f.photon_s, f.sample_s, f.latency_ms, f.tracker_delay_ms, f.vwg_wait_ms,
                  f.render_ms, f.vsync_wait_ms, f.scanout_ms, f.horizon_ms, f.error_deg, f.shown.w, f.shown.x, f.shown.y,
                  f.shown.z, f.truth.w, f.truth.x, f.truth.y, f.truth.z);
    out += buf;
  }
  return out;
}

Bytes bytes_of(const std::string& s) { return Bytes(s.begin(), s.end()); }

int fail(const std::string& message, int code) {
  print_error(message);
  return code;
}

// --sweep: mean error against horizon, every trace x predictor, the other settings as given.
int print_sweep(const LatencySettings& settings, const std::vector<HeadTrace>& traces) {
  const std::vector<double> horizons = {0, 5, 10, 15, 20, 25, 30, 40, 50};
  std::printf("mean angular error (deg) against the prediction horizon (ms); %g Hz display, %s VWG, render %g ms, tracker %g Hz +%g ms%s\n",
              settings.display.refresh_hz, settings.vwg.synchronized ? "synchronised" : strf("%g Hz", settings.vwg.rate_hz).c_str(),
              settings.render_ms, settings.tracker.rate_hz, settings.tracker.delay_ms,
              settings.tracker.noise_deg > 0 ? strf(", noise %g deg", settings.tracker.noise_deg).c_str() : "");
  std::printf("%-13s %-13s", "trace", "predictor");
  for (double h : horizons) std::printf(" %7g", h);
  std::printf(" %7s %9s\n", "auto", "latency");
  for (const HeadTrace& trace : traces) {
    Expected<HorizonSweep> sweep = sweep_horizons(trace, settings, horizons);
    if (!sweep.ok()) return fail(sweep.error(), 1);
    const std::vector<PredictorKind> kinds = all_predictors();
    for (size_t p = 0; p < kinds.size(); ++p) {
      LatencySettings s = settings;
      s.prediction.predictor = kinds[p];
      s.prediction.auto_horizon = true;
      Expected<LatencyResult> r = simulate(trace, s);
      if (!r.ok()) return fail(r.error(), 1);
      std::printf("%-13s %-13s", trace.name.c_str(), predictor_name(kinds[p]));
      for (double e : sweep->mean_error_deg[p]) std::printf(" %7.4f", e);
      std::printf(" %7.4f %6.2f ms\n", r->summary.error_deg.mean, r->summary.latency_ms.mean);
    }
  }
  return 0;
}

}  // namespace

int run_latency(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") return std::printf("%s", kLatencyHelp), 0;
  bool no_vsync = false, sweep = false;
  auto v = parse_flags(args, &no_vsync, &sweep);
  if (!v.ok()) return fail(v.error(), 2);

  LatencySettings s;
  s.display.vsync = !no_vsync;
  const std::vector<std::pair<const char*, std::pair<double*, std::pair<double, double>>>> numbers = {
      {"--display-hz", {&s.display.refresh_hz, {1, 1000}}},   {"--tracker-hz", {&s.tracker.rate_hz, {1, 100000}}},
      {"--tracker-delay", {&s.tracker.delay_ms, {0, 1000}}},  {"--tracker-noise", {&s.tracker.noise_deg, {0, 10}}},
      {"--render-ms", {&s.render_ms, {0.001, 10000}}},        {"--photon-point", {&s.display.photon_point, {0, 1}}},
      {"--filter-alpha", {&s.prediction.gains.alpha, {1e-6, 1}}}, {"--filter-beta", {&s.prediction.gains.beta, {0, 1.999}}},
      {"--duration", {&s.duration_s, {0.001, 3600}}}};
  for (const auto& [flag, target] : numbers)
    if (Status st = number(*v, flag, target.second.first, target.second.second, target.first); !st.ok()) return fail(st.error(), 2);
  if (v->count("--vwg-hz") && v->at("--vwg-hz") != "sync") {
    s.vwg.synchronized = false;
    if (Status st = number(*v, "--vwg-hz", 0.1, 10000, &s.vwg.rate_hz); !st.ok())
      return fail("--vwg-hz: '" + v->at("--vwg-hz") + "' is neither sync nor a rate in [0.1, 10000] Hz", 2);
  }
  if (v->count("--predict")) {
    Expected<PredictorKind> p = parse_predictor(v->at("--predict"));
    if (!p.ok()) return fail(p.error(), 2);
    s.prediction.predictor = *p;
  }
  if (v->count("--horizon") && v->at("--horizon") != "auto") {
    s.prediction.auto_horizon = false;
    if (Status st = number(*v, "--horizon", -1000, 1000, &s.prediction.horizon_ms); !st.ok())
      return fail("--horizon: '" + v->at("--horizon") + "' is neither auto nor a number of ms in [-1000, 1000]", 2);
  }
  if (v->count("--warp")) {
    Expected<WarpKind> w = parse_warp_kind(v->at("--warp"));
    if (!w.ok()) return fail("--" + w.error(), 2);
    s.warp.kind = *w;
  }
  if (v->count("--warp-ms")) {
    if (s.warp.kind == WarpKind::none) return fail("--warp-ms: needs --warp rotation|depth", 2);
    if (Status st = number(*v, "--warp-ms", 0.001, 1000, &s.warp.warp_ms); !st.ok()) return fail(st.error(), 2);
  }
  const bool measure = v->count("--algo") || v->count("--scene");
  if (measure && v->count("--render-ms")) return fail("latency: --render-ms and --algo/--scene exclude each other (a set cost, or a measured one)", 2);
  if (!measure && (v->count("--width") || v->count("--height") || v->count("--frames")))
    return fail("latency: --width, --height and --frames need --algo or --scene (they size the measured render)", 2);
  if (Status st = validate(s); !st.ok()) return fail(st.error(), 2);

  // The traces.
  const std::string trace_name = v->count("--trace") ? v->at("--trace") : "fast-yaw";
  Expected<HeadTrace> trace = load_trace(trace_name);
  if (!trace.ok()) return fail(trace.error(), trace_name.size() > 4 && trace_name.ends_with(".csv") ? 1 : 2);

  // The render cost.
  std::string render_source = "set (--render-ms)";
  if (measure) {
    Expected<double> ms = measure_render_ms(*v, &render_source);
    if (!ms.ok()) return fail(ms.error(), 1);
    s.render_ms = *ms;
    std::fprintf(stderr, "renderlab: render %.3f ms (%s)\n", s.render_ms, render_source.c_str());
  }
  WarpCost warp_cost;
  if (s.warp.kind != WarpKind::none && !v->count("--warp-ms")) warp_cost.source = "default";
  if (measure && s.warp.kind != WarpKind::none && !v->count("--warp-ms")) {
    Expected<double> ms = measure_warp_ms(*v, s.warp.kind, &warp_cost);
    if (!ms.ok()) return fail(ms.error(), 1);
    s.warp.warp_ms = *ms;
    std::fprintf(stderr, "renderlab: warp %.3f ms (%s)\n", s.warp.warp_ms, warp_cost.source.c_str());
    if (Status st = validate(s); !st.ok()) return fail(st.error(), 1);
  }

  if (sweep) {
    std::vector<HeadTrace> traces;
    for (const std::string& name : builtin_trace_names()) traces.push_back(builtin_trace(name).value());
    if (!trace->analytic) traces.push_back(*trace);
    return print_sweep(s, traces);
  }

  Expected<LatencyResult> result = simulate(*trace, s);
  if (!result.ok()) return fail(result.error(), 1);
  const LatencySummary& sum = result->summary;

  std::vector<FileContent> files;
  if (v->count("--json")) {
    nlohmann::ordered_json j;
    j["renderlab"] = "latency";
    j["trace"] = trace->name;
    j["settings"] = settings_json(s, render_source, warp_cost);
    j["summary"] = summary_json(sum);
    j["frames"] = frames_json(result->frames);
    std::string command = "renderlab latency";
    for (const std::string& a : args) command += " " + a;
    j["command"] = command;
    files.push_back({v->at("--json"), bytes_of(j.dump(1) + "\n")});
  }
  if (v->count("--csv")) files.push_back({v->at("--csv"), bytes_of(frames_csv(result->frames))});
  if (v->count("--charts")) {
    const std::string dir = v->at("--charts");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) return fail(dir + ": cannot create the charts folder", 1);
    std::vector<double> horizons;
    for (int h = 0; h <= 50; ++h) horizons.push_back(h);
    Expected<HorizonSweep> hs = sweep_horizons(*trace, s, horizons);
    if (!hs.ok()) return fail(hs.error(), 1);
    Expected<std::vector<FileContent>> charts = latency_charts(*trace, *result, *hs, dir);
    if (!charts.ok()) return fail(charts.error(), 1);
    for (FileContent& f : *charts) files.push_back(std::move(f));
  }
  if (!files.empty())
    if (Status st = write_files_atomic(files); !st.ok()) return fail(st.error(), 1);

  std::printf("%s: %d refreshes at %g Hz, %d renders of %.3f ms, prediction %s%s\n", trace->name.c_str(), sum.refreshes,
              s.display.refresh_hz, sum.renders, s.render_ms, predictor_name(s.prediction.predictor),
              s.prediction.predictor == PredictorKind::none ? ""
              : s.prediction.auto_horizon                   ? " (auto horizon)"
                                                            : strf(" (%g ms)", s.prediction.horizon_ms).c_str());
  if (s.warp.kind != WarpKind::none)
    std::printf("warp %s, %.3f ms before each vsync (%s)\n", warp_kind_name(s.warp.kind), s.warp.warp_ms, warp_cost.source.c_str());
  std::printf("latency_ms  mean %.3f  p50 %.3f  p99 %.3f  max %.3f\n", sum.latency_ms.mean, sum.latency_ms.p50, sum.latency_ms.p99, sum.latency_ms.max);
  std::printf("error_deg   mean %.4f  p50 %.4f  p99 %.4f  max %.4f\n", sum.error_deg.mean, sum.error_deg.p50, sum.error_deg.p99, sum.error_deg.max);
  std::printf("repeated frames %d, dropped frames %d, stale VWG snapshots %d, repeated snapshots %d, skipped snapshots %d, judder %.4f deg\n",
              sum.repeated_frames, sum.dropped_frames, sum.stale_snapshots, sum.repeated_snapshots, sum.skipped_snapshots, sum.judder_deg);
  for (const FileContent& f : files) std::fprintf(stderr, "renderlab: wrote %s\n", f.path.c_str());
  return 0;
}

}  // namespace rlab::cli
