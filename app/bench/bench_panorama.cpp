// Photospheres measured (lecture, "Immersive Photos and Videos" to "Two Methods to Capture
// Photospheres"; docs/panoramas.md):
//   speed     re-sampling a photosphere at W x H (the fast and the readable lookup) against
//             rendering the scene with the z-buffer at the same size, same run, medians;
//   capture   the panorama stitched from a rig (cube, ring of N) of perspective z-buffer views
//             against the ray-cast panorama (the spherical camera), by rig, field of view and
//             overlap: RMSE (solid-angle weighted), holes, time;
//   parallax  the photosphere captured at the scene camera's eye, seen from eyes moved by d
//             (along the view, sideways, up), plain and reprojected with its depth
//             (reproject.h), against a true z-buffer render from the moved eye: RMSE against
//             d, as a fraction of the scene's size.
//   movie     a moviesphere frame of the animated showcase from one camera turned through the
//             cube's six directions, by the time per view (the rig: 0), against the ray cast
//             of its instant.
// Writes DIR/panorama_{speed,capture,parallax,movie}.csv and the charts
// DIR/panorama_{capture,parallax,movie}.png (core/rlab/image/plot.h).
#include "bench.h"

#include "cli/options.h"
#include "cli/scene_source.h"

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/image/metrics.h>
#include <rlab/image/plot.h>
#include <rlab/panorama/capture.h>
#include <rlab/panorama/moviesphere.h>
#include <rlab/panorama/photosphere.h>
#include <rlab/panorama/reproject.h>
#include <rlab/scene/builtin_scenes.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <time.h>

namespace rlab::bench {

namespace {

struct Options {
  std::string out = "bench-out/panorama";
  std::string scene = "showcase";
  std::string only;  // "", speed, capture, parallax or movie
  int width = 960, height = 540, rounds = 7, pano_height = 2048, threads = 0;
};

// Process CPU time (all threads), milliseconds: on a machine shared with other jobs, the time
// this process ran, not the time it waited.
double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "renderlab: error: %s\n", message.c_str());
  return 2;
}

}  // namespace

int bench_panorama(const std::vector<std::string>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help") {
      std::printf("renderlab bench panorama [--out DIR] [--scene NAME] [--width W] [--height H] [--pano-height P]\n"
                  "                         [--rounds N] [--threads N] [--only speed|capture|parallax|movie]\n"
                  "  photosphere re-sampling vs the z-buffer (speed), stitched rigs vs the ray-cast panorama\n"
                  "  (capture error by overlap) and the parallax error against the eye's distance, as CSV\n");
      return 0;
    }
    if (i + 1 >= args.size()) return usage_error(a + ": needs a value");
    const std::string& v = args[++i];
    Expected<int> n = cli::parse_int(a, v);
    if (a == "--out") o.out = v;
    else if (a == "--scene") o.scene = v;
    else if (a == "--only") {
      if (v != "speed" && v != "capture" && v != "parallax" && v != "movie")
        return usage_error("--only: " + v + " is not a part (speed, capture, parallax or movie)");
      o.only = v;
    }
    else if (a != "--width" && a != "--height" && a != "--rounds" && a != "--pano-height" && a != "--threads")
      return usage_error("bench panorama: unknown option " + a + " (see --help)");
    else if (!n.ok()) return usage_error(n.error());
    else if (*n < (a == "--threads" ? 0 : 1) || *n > kMaxImageSide / 2) return usage_error(a + ": " + v + " is out of range");
    else if (a == "--width") o.width = *n;
    else if (a == "--height") o.height = *n;
    else if (a == "--rounds") o.rounds = *n;
    else if (a == "--pano-height") o.pano_height = *n;
    else o.threads = *n;
  }
  std::vector<std::string> warnings;
  Expected<Scene> scene = cli::load_scene(o.scene, &warnings);
  if (!scene.ok()) return usage_error(scene.error());
  const Camera camera = cli::scene_camera(*scene);
  const float scene_size = glm::length(flatten(*scene).bounds.extent());
  RenderSettings s;
  s.width = o.width;
  s.height = o.height;
  s.threads = o.threads;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);

  // The photosphere of the scene at the camera's eye (the ray caster's spherical camera).
  Expected<pano::ScenePanorama> truth = pano::raycast_equirect(*scene, camera.position, o.pano_height, s);
  if (!truth.ok()) return usage_error(truth.error());
  Expected<pano::Panorama> sphere = pano::make_panorama(truth->color);
  if (!sphere.ok()) return usage_error(sphere.error());

  const auto part = [&](const char* name) { return o.only.empty() || o.only == name; };
  // 1. Speed: medians of the same rounds, interleaved.
  // Wall time, and process CPU time (with --threads 1 the loaded machine's fairer measure).
  std::vector<double> fast, readable, zbuffer, fast_cpu, readable_cpu, zbuffer_cpu;
  for (int r = 0; r < o.rounds && part("speed"); ++r) {
    double c0 = process_cpu_ms();
    auto t0 = Clock::now();
    Expected<Frame> f = pano::render_photosphere(*sphere, camera, s);
    fast.push_back(ms_since(t0));
    fast_cpu.push_back(process_cpu_ms() - c0);
    c0 = process_cpu_ms();
    t0 = Clock::now();
    Expected<Frame> g = pano::render_photosphere_readable(*sphere, camera, s);
    readable.push_back(ms_since(t0));
    readable_cpu.push_back(process_cpu_ms() - c0);
    RenderSettings z = s;
    z.algorithm = "zbuffer";
    c0 = process_cpu_ms();
    t0 = Clock::now();
    Expected<Frame> h = render(*scene, camera, z);
    zbuffer.push_back(ms_since(t0));
    zbuffer_cpu.push_back(process_cpu_ms() - c0);
    if (!f.ok() || !g.ok() || !h.ok()) return usage_error("a render failed");
  }
  if (part("speed")) {
    const double fast_ms = median(fast), readable_ms = median(readable), zbuffer_ms = median(zbuffer);
    const double fast_cpu_ms = median(fast_cpu), readable_cpu_ms = median(readable_cpu), zbuffer_cpu_ms = median(zbuffer_cpu);
    std::ofstream csv(o.out + "/panorama_speed.csv");
    csv << "what,width,height,median_ms,median_cpu_ms\n";
    csv << "photosphere," << o.width << "," << o.height << "," << fast_ms << "," << fast_cpu_ms << "\n";
    csv << "photosphere-readable," << o.width << "," << o.height << "," << readable_ms << "," << readable_cpu_ms << "\n";
    csv << "zbuffer " << o.scene << "," << o.width << "," << o.height << "," << zbuffer_ms << "," << zbuffer_cpu_ms << "\n";
    std::printf("speed (%dx%d, median of %d): photosphere %.2f ms, readable %.2f ms, z-buffer %s %.2f ms: "
              "the z-buffer takes %.1fx the photosphere's time\n",
              o.width, o.height, o.rounds, fast_ms, readable_ms, o.scene.c_str(), zbuffer_ms, zbuffer_ms / fast_ms);
    std::printf("  process CPU time: photosphere %.2f ms, readable %.2f ms, z-buffer %.2f ms: %.1fx\n", fast_cpu_ms,
                readable_cpu_ms, zbuffer_cpu_ms, zbuffer_cpu_ms / fast_cpu_ms);
  }
  std::printf("  capture (ray cast, %dx%d): %.0f ms\n", 2 * o.pano_height, o.pano_height, truth->ms);

  // 2. Capture error by rig and overlap.
  if (part("capture")) {
    std::ofstream csv(o.out + "/panorama_capture.csv");
    csv << "rig,views,fov,radius,overlap_degrees,view_size,rmse,holes,ms\n";
    struct Rig {
      const char* name;
      int views;
      float fov;
      float radius = 0.0f;
    };
    std::vector<Rig> rigs;
    std::map<std::string, plot::Series> by_rig;
    // A real rig's lenses sit off its centre (radius): 0.2 % of the scene's size, 9 cm in the
    // showcase; the ring of 4 + up + down is the cube, so it is left out.
    const float lens_radius = 0.002f * scene_size;
    for (float fov : {90.0f, 95.0f, 100.0f, 110.0f, 120.0f, 135.0f}) rigs.push_back({"cube", 6, fov});
    for (float fov : {90.0f, 95.0f, 100.0f, 110.0f, 120.0f, 135.0f}) rigs.push_back({"cube", 6, fov, lens_radius});
    for (int views : {6, 8, 12})
      for (float fov : {95.0f, 100.0f, 110.0f, 120.0f, 135.0f})
        if (360.0f / float(views) <= fov) rigs.push_back({"ring", views, fov});
    std::printf("capture (rigs of z-buffer views, RMSE against the ray-cast panorama):\n");
    for (const Rig& rig : rigs) {
      Expected<std::vector<Camera>> cameras = pano::capture_cameras(rig.name, rig.views, rig.fov, camera.position, rig.radius);
      if (!cameras.ok()) continue;
      // Views with the panorama's angular resolution at their centre: pi / H per pixel.
      const int view_size = int(std::lround(2.0 * std::tan(glm::radians(rig.fov) * 0.5) * o.pano_height / 3.14159265358979));
      RenderSettings v = s;
      v.algorithm = "zbuffer";
      Expected<pano::ScenePanorama> stitched = pano::capture_equirect(*scene, *cameras, view_size, o.pano_height, v);
      if (!stitched.ok()) return usage_error(stitched.error());
      size_t holes = 0;
      for (float c : stitched->coverage.pixels) holes += c == 0.0f;
      const double overlap = rig.name == std::string("cube") ? rig.fov - 90.0 : rig.fov - 360.0 / rig.views;
      const double rmse = pano::panorama_rmse(stitched->color, truth->color);
      csv << rig.name << "," << rig.views << "," << rig.fov << "," << rig.radius << "," << overlap << "," << view_size << ","
          << rmse << "," << holes << "," << stitched->ms << "\n";
      std::printf("  %-4s %2d cameras of %5.1f deg, lenses %.3f out (overlap %5.1f deg, %4d px): RMSE %.5f, %zu holes, %.0f ms\n",
                  rig.name, int(cameras->size()), rig.fov, rig.radius, overlap, view_size, rmse, holes, stitched->ms);
      if (holes > 0) continue;
      std::string key = rig.name == std::string("cube") ? "cube (6 views)" : "ring of " + std::to_string(rig.views) + " + up + down";
      if (rig.radius > 0.0f) {
        char lens[64];
        std::snprintf(lens, sizeof lens, ", lenses %.2f out", rig.radius);
        key += lens;
      }
      plot::Series& series = by_rig[key];
      series.label = key;
      series.x.push_back(overlap);
      series.y.push_back(rmse);
    }
    plot::LineChart chart;
    chart.title = "Stitched photosphere vs the spherical ray caster";
    chart.x_label = "overlap between neighbouring views (degrees)";
    chart.y_label = "RMSE (linear RGB)";
    chart.y_min = 0.0;
    for (auto& [key, series] : by_rig) {
      series.color = plot::palette(int(chart.series.size()));
      chart.series.push_back(series);
    }
    if (Status st = plot::draw_line_chart(chart).write_png(o.out + "/panorama_capture.png"); !st.ok()) return usage_error(st.error());
  }

  // 3. Parallax: the photosphere from moved eyes against the true render there.
  if (part("parallax")) {
    std::ofstream csv(o.out + "/panorama_parallax.csv");
    csv << "direction,distance,relative_distance,rmse,rmse_reprojected,holes\n";
    const float size = scene_size;
    const Vec3 dirs[3] = {camera_forward(camera), camera_right(camera), camera_up(camera)};
    const char* names[3] = {"forward", "sideways", "up"};
    std::printf("parallax (photosphere at the eye vs the z-buffer from a moved eye; scene size %.2f):\n", size);
    plot::LineChart chart;
    chart.title = "The moving user: a photosphere has no parallax";
    chart.x_label = "distance from the capture point (fraction of the scene's size)";
    chart.y_label = "RMSE against a render from there";
    for (int k = 0; k < 3; ++k) {
      plot::Series plain{std::string("eye moved ") + names[k], {}, {}, plot::palette(k)};
      plot::Series depth{std::string("reprojected with depth, ") + names[k], {}, {}, plot::palette(k + 3), 2};
      for (float fraction : {0.0f, 0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.2f}) {
        Camera moved = camera;
        moved.position += dirs[k] * (fraction * size);
        RenderSettings z = s;
        z.algorithm = "zbuffer";
        Expected<Frame> true_view = render(*scene, moved, z);
        Expected<Frame> shown = pano::render_photosphere(*sphere, moved, s);
        Expected<Frame> reprojected = pano::reproject_panorama(*sphere, truth->distance, camera.position, moved, s);
        if (!true_view.ok() || !shown.ok() || !reprojected.ok()) return usage_error("a render failed");
        const double rmse = color_error(shown->color, true_view->color).rmse;
        const double rmse_depth = color_error(reprojected->color, true_view->color).rmse;
        csv << names[k] << "," << fraction * size << "," << fraction << "," << rmse << "," << rmse_depth << ","
            << reprojected->extra["holes"] << "\n";
        std::printf("  %-8s %.3f of the scene's size: RMSE %.4f, reprojected with depth %.4f (%.0f holes filled)\n", names[k],
                    fraction, rmse, rmse_depth, reprojected->extra["holes"]);
        plain.x.push_back(fraction);
        plain.y.push_back(rmse);
        depth.x.push_back(fraction);
        depth.y.push_back(rmse_depth);
      }
      chart.series.push_back(plain);
      chart.series.push_back(depth);
    }
    if (Status st = plot::draw_line_chart(chart).write_png(o.out + "/panorama_parallax.png"); !st.ok()) return usage_error(st.error());
  }

  // 4. The moviesphere: one camera turned over time against the rig at once.
  if (part("movie")) {
    Expected<pano::AnimatedScene> animated = pano::animated_scene("showcase");
    if (!animated.ok()) return usage_error(animated.error());
    std::ofstream csv(o.out + "/panorama_movie.csv");
    csv << "dwell_ms,bar_degrees_per_view,rmse\n";
    std::printf("moviesphere (the animated showcase, cube rig of 100 deg at %dx%d; one camera turned, ms a view):\n",
                2 * std::min(o.pano_height, 512), std::min(o.pano_height, 512));
    plot::Series series{"one camera turned (0: the rig at once)", {}, {}, plot::palette(0)};
    for (double dwell_ms : {0.0, 5.0, 10.0, 20.0, 40.0, 80.0, 160.0}) {
      pano::MovieSettings m;
      m.frames = 1;
      m.method = pano::MovieMethod::turned;
      m.dwell = dwell_ms / 1000.0;
      m.height = std::min(o.pano_height, 512);
      RenderSettings v = s;
      v.algorithm = "zbuffer";
      Expected<pano::Moviesphere> movie = pano::capture_moviesphere(*animated, camera.position, m, v);
      if (!movie.ok()) return usage_error(movie.error());
      const double degrees = pano::kShowcaseBarDegreesPerSecond * dwell_ms / 1000.0;
      csv << dwell_ms << "," << degrees << "," << movie->rmse[0] << "\n";
      std::printf("  %5.0f ms a view (the bar turns %5.2f deg a view): RMSE %.5f\n", dwell_ms, degrees, movie->rmse[0]);
      series.x.push_back(dwell_ms);
      series.y.push_back(movie->rmse[0]);
    }
    plot::LineChart chart;
    chart.title = "Moviesphere: the world moves while one camera turns";
    chart.x_label = "time per view (ms; the bar turns 90 deg/s)";
    chart.y_label = "RMSE against the ray cast at t";
    chart.series.push_back(series);
    if (Status st = plot::draw_line_chart(chart).write_png(o.out + "/panorama_movie.png"); !st.ok()) return usage_error(st.error());
  }
  std::printf("wrote %s/panorama_{speed,capture,parallax,movie}.csv and the charts panorama_{capture,parallax,movie}.png\n", o.out.c_str());
  return 0;
}

}  // namespace rlab::bench
