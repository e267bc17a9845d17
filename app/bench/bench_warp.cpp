// Post-rendering warps and foveated supersampling measured (issue 16, items 4 and 6; the
// lecture's slides "Post-Rendering Image Warp" and "VRSS"):
//   cost        the rotation warp (the readable one with ids and depth, the colour-only
//               one, the fast one with colour, ids and depth: rotation_warp_fast.h, the
//               display one on the 8-bit sRGB eye buffer: display_warp.h) and the depth warp
//               of an overscan frame against a z-buffer frame at the same size (issue 16's
//               target: the warp >= 10x cheaper, met by what a display runs, the display
//               warp), the eye buffer's conversion from the float frame (once a render) on
//               its own line; same run, wall and process CPU time, medians of --rounds;
//   rotation    heads turned 1..5 degrees (yaw, with half as much pitch): RMSE against a
//               fresh render of the rotation warps (the display one's 8-bit image decoded)
//               and of the unwarped frame (target: warp <= 1/5 of unwarped, no holes
//               within the margin), pixels off, holes;
//   translation heads moved sideways: RMSE of the depth warp against the rotation warp
//               (target: depth lower), holes;
//   foveated    --aa foveated (gaze at the centre, fovea 5 deg, ring 10 deg) against full
//               16x grid supersampling and no AA: RMSE against the 16 x 16 grid in the fovea
//               and outside the ring, samples shaded, time.
// Writes DIR/warp_cost.csv, DIR/warp_rotation.csv, DIR/warp_translation.csv and
// DIR/warp_foveated.csv and prints the same as tables.
#include "bench.h"

#include "cli/options.h"
#include "cli/scene_source.h"

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/image/metrics.h>
#include <rlab/base/parallel.h>
#include <rlab/image/srgb8.h>
#include <rlab/warp/depth_warp.h>
#include <rlab/warp/display_warp.h>
#include <rlab/warp/rotation_warp.h>
#include <rlab/warp/rotation_warp_fast.h>
#include <rlab/warp/warp_error.h>

#include <cmath>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

namespace rlab::bench {

namespace {

struct Options {
  std::string out = "bench-out/warp";
  std::string scene = "showcase";
  int width = 960, height = 540, rounds = 7, threads = 0;
  float overscan = 0.15f;  // covers 5 deg of yaw with 2.5 of pitch at 960x540, fov 40
  bool foveated = true;
  bool cost_only = false;  // the cost table alone
};

int usage_error(const std::string& message) {
  std::fprintf(stderr, "renderlab: error: %s\n", message.c_str());
  return 2;
}

// CPU time of the whole process (every thread), ms.
double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

double median_ms(int rounds, const std::function<double()>& once) {
  std::vector<double> t;
  for (int i = 0; i < rounds; ++i) t.push_back(once());
  return median(t);
}

warp::View turned(const warp::View& v, float degrees) {
  warp::View b = v;
  const Quat yaw = glm::angleAxis(glm::radians(degrees), Vec3(0, 1, 0));
  const Quat pitch = glm::angleAxis(glm::radians(0.5f * degrees), Vec3(1, 0, 0));
  b.camera.orientation = glm::normalize(yaw * v.camera.orientation * pitch);
  return b;
}

}  // namespace

int bench_warp(const std::vector<std::string>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help") {
      std::printf("renderlab bench warp [--out DIR] [--scene NAME] [--width W] [--height H] [--rounds N]\n"
                  "                     [--overscan F (default 0.15)] [--threads N] [--no-foveated]\n"
                  "                     [--cost-only]\n"
                  "  post-rendering warps (rotation, depth) vs a z-buffer frame: cost, error for turned and\n"
                  "  moved heads; foveated vs full 16x supersampling: error in the fovea and outside, cost; CSV\n"
                  "  --cost-only: the cost table alone (wall and process CPU time, medians of the rounds)\n");
      return 0;
    }
    if (a == "--no-foveated") {
      o.foveated = false;
      continue;
    }
    if (a == "--cost-only") {
      o.cost_only = true;
      continue;
    }
    if (i + 1 >= args.size()) return usage_error(a + ": needs a value");
    const std::string& v = args[++i];
    if (a == "--out") { o.out = v; continue; }
    if (a == "--scene") { o.scene = v; continue; }
    if (a == "--overscan") {
      Expected<float> f = cli::parse_float(a, v);
      if (!f.ok()) return usage_error(f.error());
      if (*f < 0.0f || *f > 2.0f) return usage_error("--overscan: " + v + " is out of range [0, 2]");
      o.overscan = *f;
      continue;
    }
    Expected<int> n = cli::parse_int(a, v);
    if (a != "--width" && a != "--height" && a != "--rounds" && a != "--threads")
      return usage_error("bench warp: unknown option " + a + " (see --help)");
    if (!n.ok()) return usage_error(n.error());
    if (*n < (a == "--threads" ? 0 : 1) || *n > kMaxImageSide / 2) return usage_error(a + ": " + v + " is out of range");
    if (a == "--width") o.width = *n;
    else if (a == "--height") o.height = *n;
    else if (a == "--rounds") o.rounds = *n;
    else o.threads = *n;
  }
  std::vector<std::string> warnings;
  Expected<Scene> scene = cli::load_scene(o.scene, &warnings);
  if (!scene.ok()) return usage_error(scene.error());
  RenderSettings s;
  s.width = o.width;
  s.height = o.height;
  s.threads = o.threads;
  const warp::View a{effective_camera(cli::scene_camera(*scene), s), o.width, o.height};
  Expected<warp::Overscan> over = warp::overscan_view(a, o.overscan);
  if (!over.ok()) return usage_error(over.error());
  RenderSettings so = s;
  so.width = over->view.width;
  so.height = over->view.height;
  auto render_at = [&](const Camera& c, const RenderSettings& settings) { return render(*scene, c, settings); };
  Expected<Frame> src = render_at(over->view.camera, so);
  Expected<Frame> unwarped = render_at(a.camera, s);
  if (!src.ok() || !unwarped.ok()) return usage_error(src.ok() ? unwarped.error() : src.error());
  warp::WarpOptions wo;
  wo.threads = o.threads;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (!std::filesystem::is_directory(o.out)) return usage_error(o.out + ": cannot create the output folder");
  const std::filesystem::path dir(o.out);

  // Cost: every method interleaved in each round (so load changes hit them alike), timed
  // outside the call in wall time and in the process's CPU time (all threads; on a shared
  // machine the CPU time is the steadier one), medians over the rounds.
  const warp::View b3 = turned(a, 3.0f);
  struct Cost {
    const char* name;
    const char* csv;
    std::vector<double> wall, cpu;
  };
  std::vector<Cost> costs = {{"z-buffer frame (target size)", "zbuffer", {}, {}},
                             {"z-buffer frame (overscan size)", "zbuffer_overscan", {}, {}},
                             {"rotation warp (readable)", "rotation_warp", {}, {}},
                             {"rotation warp, colour only", "rotation_warp_color_only", {}, {}},
                             {"rotation warp, fast (reused frame)", "rotation_warp_fast", {}, {}},
                             {"rotation warp, fast (new frame)", "rotation_warp_fast_new_frame", {}, {}},
                             {"depth warp", "depth_warp", {}, {}},
                             {"display warp (sRGB8 in and out)", "rotation_warp_display", {}, {}},
                             {"sRGB8 source (once a render)", "srgb8_source_conversion", {}, {}}};
  {
    ColorImage fast_out;
    Frame fast_frame;
    Rgba8Image eye_buffer, display_out;  // the display warp's source and result, re-used
    bool failed = false;
    auto check = [&](bool ok) { failed = failed || !ok; };
    const std::vector<std::function<void()>> runs = {
        [&] { check(render_at(b3.camera, s).ok()); },
        [&] { check(render_at(over->view.camera, so).ok()); },
        [&] { check(warp::warp_rotation(*src, over->view, DepthConvention::standard, b3, wo).ok()); },
        [&] { check(warp::warp_rotation_color(*src, over->view, b3, fast_out, wo).ok()); },
        [&] { check(warp::warp_rotation_fast(*src, over->view, DepthConvention::standard, b3, fast_frame, wo).ok()); },
        [&] { check(warp::warp_rotation_fast(*src, over->view, DepthConvention::standard, b3, wo).ok()); },
        [&] { check(warp::warp_depth(*src, over->view, DepthConvention::standard, b3, wo).ok()); },
        [&] { check(warp::warp_rotation_display(eye_buffer, over->view, b3, display_out, wo).ok()); },
        [&] { encode_srgb8_image(src->color, eye_buffer, o.threads); }};
    runs[4]();  // the reused frame's buffers allocated once, before the rounds
    runs[8]();  // the eye buffer, before the display warp reads it
    runs[7]();
    for (int r = 0; r < o.rounds; ++r)
      for (size_t k = 0; k < runs.size(); ++k) {
        const auto t0 = Clock::now();
        const double c0 = process_cpu_ms();
        runs[k]();
        costs[k].cpu.push_back(process_cpu_ms() - c0);
        costs[k].wall.push_back(ms_since(t0));
      }
    if (failed) return usage_error("bench warp: a render or warp failed");
  }
  const double zb_wall = median(costs[0].wall), zb_cpu = median(costs[0].cpu);
  std::printf("warp cost, %s %dx%d (source %dx%d, overscan %.2f), threads %d, medians of %d rounds; fast kernel: %s;"
              " display kernel: %s\n",
              o.scene.c_str(), o.width, o.height, over->view.width, over->view.height, double(o.overscan),
              thread_count(o.threads), o.rounds, warp::warp_fast_kernel(), warp::display_warp_kernel());
  std::printf("  %-36s %10s %12s %10s %12s\n", "what", "wall ms", "zbuf / it", "cpu ms", "zbuf / it");
  std::ofstream cost_csv(dir / "warp_cost.csv");
  cost_csv << "what,wall_ms,zbuffer_over_it_wall,cpu_ms,zbuffer_over_it_cpu\n";
  for (const Cost& c : costs) {
    const double wall = median(c.wall), cpu = median(c.cpu);
    std::printf("  %-36s %10.3f %12.2f %10.3f %12.2f\n", c.name, wall, zb_wall / wall, cpu, zb_cpu / cpu);
    cost_csv << c.csv << "," << wall << "," << zb_wall / wall << "," << cpu << "," << zb_cpu / cpu << "\n";
  }
  // Issue 16's target on what a display runs each refresh: the display warp (the eye
  // buffer's conversion is paid once a render, by a renderer writing 8-bit not at all).
  const double display_cpu = median(costs[7].cpu);
  std::printf("  display warp %.3f ms cpu: the z-buffer frame / it = %.2f (target >= 10: %s); the sRGB8 source %.3f ms\n",
              display_cpu, zb_cpu / display_cpu, zb_cpu / display_cpu >= 10.0 ? "met" : "not met", median(costs[8].cpu));
  if (o.cost_only) {
    std::printf("\nwrote %s/warp_cost.csv\n", o.out.c_str());
    return 0;
  }

  // Rotation error.
  std::printf("\nturned head (yaw d, pitch d/2): RMSE against a fresh render\n");
  std::printf("  %-6s %12s %12s %12s %12s %10s %10s %12s %8s\n", "deg", "warp RMSE", "fast RMSE", "display RMSE",
              "unwarped", "ratio", "off warp", "off unwarped", "holes");
  {
    // The display warp's 8-bit image decoded to linear for the RMSE (its 8-bit quantisation
    // and encoded blend included).
    const Rgba8Image eye_buffer = encode_srgb8_image(src->color, o.threads);
    Rgba8Image shown;
    std::ofstream csv(dir / "warp_rotation.csv");
    csv << "degrees,warp_rmse,fast_warp_rmse,display_warp_rmse,unwarped_rmse,unwarped_over_warp,warp_pixels_off,"
           "unwarped_pixels_off,holes\n";
    for (int d = 1; d <= 5; ++d) {
      const warp::View b = turned(a, float(d));
      auto fresh = render_at(b.camera, s);
      auto w = warp::warp_rotation(*src, over->view, DepthConvention::standard, b, wo);
      auto wf = warp::warp_rotation_fast(*src, over->view, DepthConvention::standard, b, wo);
      if (!fresh.ok() || !w.ok() || !wf.ok()) return usage_error("bench warp: a render or warp failed");
      auto e = warp::warp_error(*w, *fresh), u = warp::warp_error(*unwarped, *fresh), ef = warp::warp_error(*wf, *fresh);
      if (!warp::warp_rotation_display(eye_buffer, over->view, b, shown, wo).ok())
        return usage_error("bench warp: the display warp failed");
      const double ed = color_error(decode_srgb8_image(shown), fresh->color).rmse;
      std::printf("  %-6d %12.5f %12.5f %12.5f %12.5f %10.1f %10llu %12llu %8llu\n", d, e->rmse, ef->rmse, ed, u->rmse,
                  u->rmse / e->rmse, (unsigned long long)e->pixels_off, (unsigned long long)u->pixels_off,
                  (unsigned long long)e->holes);
      csv << d << "," << e->rmse << "," << ef->rmse << "," << ed << "," << u->rmse << "," << u->rmse / e->rmse << ","
          << e->pixels_off << "," << u->pixels_off << "," << e->holes << "\n";
    }
  }

  // Translation error.
  std::printf("\nmoved head (sideways, m): RMSE against a fresh render\n");
  std::printf("  %-6s %12s %12s %12s %10s %10s %8s\n", "m", "unwarped", "rotation", "depth", "off rot", "off depth", "holes");
  {
    std::ofstream csv(dir / "warp_translation.csv");
    csv << "metres,unwarped_rmse,rotation_rmse,depth_rmse,rotation_pixels_off,depth_pixels_off,depth_holes\n";
    for (float m : {0.05f, 0.1f, 0.2f, 0.4f, 0.8f}) {
      warp::View b = a;
      b.camera.position += m * camera_right(a.camera);
      auto fresh = render_at(b.camera, s);
      auto wr = warp::warp_rotation(*src, over->view, DepthConvention::standard, b, wo);
      auto wd = warp::warp_depth(*src, over->view, DepthConvention::standard, b, wo);
      if (!fresh.ok() || !wr.ok() || !wd.ok()) return usage_error("bench warp: a render or warp failed");
      auto er = warp::warp_error(*wr, *fresh), ed = warp::warp_error(*wd, *fresh), u = warp::warp_error(*unwarped, *fresh);
      std::printf("  %-6.2f %12.5f %12.5f %12.5f %10llu %10llu %8llu\n", double(m), u->rmse, er->rmse, ed->rmse,
                  (unsigned long long)er->pixels_off, (unsigned long long)ed->pixels_off, (unsigned long long)ed->holes);
      csv << m << "," << u->rmse << "," << er->rmse << "," << ed->rmse << "," << er->pixels_off << "," << ed->pixels_off
          << "," << ed->holes << "\n";
    }
  }

  if (!o.foveated) return 0;
  // Foveated against full supersampling.
  RenderSettings ref = s, full = s, fov = s, none = s;
  ref.aa = AntiAliasing::grid;
  ref.samples = 256;
  full.aa = AntiAliasing::grid;
  full.samples = 16;
  fov.aa = AntiAliasing::foveated;
  fov.samples = 16;
  auto reference = render_at(a.camera, ref);
  if (!reference.ok()) return usage_error(reference.error());
  struct Row {
    const char* name;
    RenderSettings settings;
    double ms = 0, shaded = 0, rmse_fovea = 0, rmse_outside = 0, rmse_all = 0;
  };
  std::vector<Row> rows = {{"none (1 spp)", none}, {"foveated 16/4/1", fov}, {"grid 16 (full)", full}};
  const int fov_rounds = std::max(1, std::min(o.rounds, 3));
  Image<uint8_t> in_fovea(o.width, o.height, 0), outside(o.width, o.height, 0);
  std::vector<ColorImage> colors;
  for (Row& r : rows) {
    Expected<Frame> last = make_error("no frame");
    r.ms = median_ms(fov_rounds, [&] {
      last = render_at(a.camera, r.settings);
      return last.ok() ? last->times.total_ms : 0.0;
    });
    if (!last.ok()) return usage_error(last.error());
    if (r.settings.aa == AntiAliasing::foveated) {
      const DepthImage& rate = last->maps.at("rate");
      for (size_t i = 0; i < rate.pixels.size(); ++i) {
        in_fovea.pixels[i] = rate.pixels[i] == 16.0f;
        outside.pixels[i] = rate.pixels[i] == 1.0f;
      }
      r.shaded = last->extra.at("samples_shaded");
    } else {
      r.shaded = double(r.settings.samples) * o.width * o.height;
    }
    r.rmse_all = color_error(last->color, reference->color).rmse;
    colors.push_back(std::move(last->color));
  }
  for (size_t k = 0; k < rows.size(); ++k) {
    rows[k].rmse_fovea = color_error(colors[k], reference->color, &in_fovea).rmse;
    rows[k].rmse_outside = color_error(colors[k], reference->color, &outside).rmse;
  }
  std::printf("\nfoveated vs full supersampling (gaze at the centre, fovea %.1f deg, ring %.1f deg): RMSE against the "
              "16x16 grid, medians of %d\n",
              double(fov.fovea_degrees), double(fov.fovea_ring_degrees), fov_rounds);
  std::printf("  %-18s %10s %14s %12s %12s %12s\n", "pattern", "ms", "samples shaded", "RMSE fovea", "RMSE outside",
              "RMSE all");
  std::ofstream csv(dir / "warp_foveated.csv");
  csv << "pattern,ms,samples_shaded,rmse_fovea,rmse_outside,rmse_all\n";
  for (const Row& r : rows) {
    std::printf("  %-18s %10.2f %14.0f %12.5f %12.5f %12.5f\n", r.name, r.ms, r.shaded, r.rmse_fovea, r.rmse_outside,
                r.rmse_all);
    csv << r.name << "," << r.ms << "," << r.shaded << "," << r.rmse_fovea << "," << r.rmse_outside << "," << r.rmse_all
        << "\n";
  }
  std::printf("\nwrote %s/{warp_cost,warp_rotation,warp_translation,warp_foveated}.csv\n", o.out.c_str());
  return 0;
}

}  // namespace rlab::bench
