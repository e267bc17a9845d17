// Post-rendering warps and foveated supersampling measured (issue 16, items 4 and 6; the
// lecture's slides "Post-Rendering Image Warp" and "VRSS"):
//   cost        the rotation warp (the readable one with ids and depth, and the fast
//               colour-only one) and the depth warp of an overscan frame against a z-buffer
//               frame at the same size (issue 16's target: the warp >= 10x cheaper), same
//               run, medians of --rounds;
//   rotation    heads turned 1..5 degrees (yaw, with half as much pitch): RMSE against a
//               fresh render of the rotation warp and of the unwarped frame (target: warp
//               <= 1/5 of unwarped, no holes within the margin), pixels off, holes;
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
#include <rlab/warp/depth_warp.h>
#include <rlab/warp/rotation_warp.h>
#include <rlab/warp/warp_error.h>

#include <cmath>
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
};

int usage_error(const std::string& message) {
  std::fprintf(stderr, "renderlab: error: %s\n", message.c_str());
  return 2;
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
                  "  post-rendering warps (rotation, depth) vs a z-buffer frame: cost, error for turned and\n"
                  "  moved heads; foveated vs full 16x supersampling: error in the fovea and outside, cost; CSV\n");
      return 0;
    }
    if (a == "--no-foveated") {
      o.foveated = false;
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

  // Cost.
  const warp::View b3 = turned(a, 3.0f);
  double zb = 0, zb_over = 0, rot = 0, dep = 0, fast = 0;
  {
    std::vector<double> tz, to, tr, td, tf;
    ColorImage fast_out;
    for (int r = 0; r < o.rounds; ++r) {  // interleaved, so load changes hit every method alike
      auto f = render_at(b3.camera, s);
      auto g = render_at(over->view.camera, so);
      auto w1 = warp::warp_rotation(*src, over->view, DepthConvention::standard, b3, wo);
      auto w2 = warp::warp_depth(*src, over->view, DepthConvention::standard, b3, wo);
      const auto t_fast = Clock::now();
      auto w3 = warp::warp_rotation_color(*src, over->view, b3, fast_out, wo);
      tf.push_back(ms_since(t_fast));
      if (!w3.ok()) return usage_error(w3.error());
      if (!f.ok() || !g.ok() || !w1.ok() || !w2.ok()) return usage_error("bench warp: a render or warp failed");
      tz.push_back(f->times.total_ms);
      to.push_back(g->times.total_ms);
      tr.push_back(w1->extra.at("warp_ms"));
      td.push_back(w2->extra.at("warp_ms"));
    }
    zb = median(tz), zb_over = median(to), rot = median(tr), dep = median(td), fast = median(tf);
  }
  std::printf("warp cost, %s %dx%d (source %dx%d, overscan %.2f), medians of %d rounds\n", o.scene.c_str(), o.width,
              o.height, over->view.width, over->view.height, double(o.overscan), o.rounds);
  std::printf("  %-34s %10s %14s\n", "what", "ms", "z-buffer / it");
  std::printf("  %-34s %10.3f %14s\n", "z-buffer frame (target size)", zb, "1.00");
  std::printf("  %-34s %10.3f %14.2f\n", "z-buffer frame (overscan size)", zb_over, zb / zb_over);
  std::printf("  %-34s %10.3f %14.2f\n", "rotation warp", rot, zb / rot);
  std::printf("  %-34s %10.3f %14.2f\n", "rotation warp, colour only (fast)", fast, zb / fast);
  std::printf("  %-34s %10.3f %14.2f\n", "depth warp", dep, zb / dep);
  {
    std::ofstream csv(dir / "warp_cost.csv");
    csv << "what,ms,zbuffer_over_it\n"
        << "zbuffer," << zb << ",1\n"
        << "zbuffer_overscan," << zb_over << "," << zb / zb_over << "\n"
        << "rotation_warp," << rot << "," << zb / rot << "\n"
        << "rotation_warp_color_only," << fast << "," << zb / fast << "\n"
        << "depth_warp," << dep << "," << zb / dep << "\n";
  }

  // Rotation error.
  std::printf("\nturned head (yaw d, pitch d/2): RMSE against a fresh render\n");
  std::printf("  %-6s %12s %12s %10s %10s %12s %8s\n", "deg", "warp RMSE", "unwarped", "ratio", "off warp", "off unwarped",
              "holes");
  {
    std::ofstream csv(dir / "warp_rotation.csv");
    csv << "degrees,warp_rmse,unwarped_rmse,unwarped_over_warp,warp_pixels_off,unwarped_pixels_off,holes\n";
    for (int d = 1; d <= 5; ++d) {
      const warp::View b = turned(a, float(d));
      auto fresh = render_at(b.camera, s);
      auto w = warp::warp_rotation(*src, over->view, DepthConvention::standard, b, wo);
      if (!fresh.ok() || !w.ok()) return usage_error("bench warp: a render or warp failed");
      auto e = warp::warp_error(*w, *fresh), u = warp::warp_error(*unwarped, *fresh);
      std::printf("  %-6d %12.5f %12.5f %10.1f %10llu %12llu %8llu\n", d, e->rmse, u->rmse, u->rmse / e->rmse,
                  (unsigned long long)e->pixels_off, (unsigned long long)u->pixels_off, (unsigned long long)e->holes);
      csv << d << "," << e->rmse << "," << u->rmse << "," << u->rmse / e->rmse << "," << e->pixels_off << ","
          << u->pixels_off << "," << e->holes << "\n";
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
