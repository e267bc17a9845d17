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
// Writes DIR/panorama_speed.csv, DIR/panorama_capture.csv, DIR/panorama_parallax.csv
// (docs/charts/plot_panorama.py charts them).
#include "bench.h"

#include "cli/options.h"
#include "cli/scene_source.h"

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/image/metrics.h>
#include <rlab/panorama/capture.h>
#include <rlab/panorama/photosphere.h>
#include <rlab/panorama/reproject.h>
#include <rlab/scene/builtin_scenes.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace rlab::bench {

namespace {

struct Options {
  std::string out = "bench-out/panorama";
  std::string scene = "showcase";
  std::string only;  // "", speed, capture or parallax
  int width = 960, height = 540, rounds = 7, pano_height = 2048, threads = 0;
};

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
                  "                         [--rounds N] [--threads N] [--only speed|capture|parallax]\n"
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
      if (v != "speed" && v != "capture" && v != "parallax")
        return usage_error("--only: " + v + " is not a part (speed, capture or parallax)");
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
  std::vector<double> fast, readable, zbuffer;
  for (int r = 0; r < o.rounds && part("speed"); ++r) {
    auto t0 = Clock::now();
    Expected<Frame> f = pano::render_photosphere(*sphere, camera, s);
    fast.push_back(ms_since(t0));
    t0 = Clock::now();
    Expected<Frame> g = pano::render_photosphere_readable(*sphere, camera, s);
    readable.push_back(ms_since(t0));
    RenderSettings z = s;
    z.algorithm = "zbuffer";
    t0 = Clock::now();
    Expected<Frame> h = render(*scene, camera, z);
    zbuffer.push_back(ms_since(t0));
    if (!f.ok() || !g.ok() || !h.ok()) return usage_error("a render failed");
  }
  if (part("speed")) {
    const double fast_ms = median(fast), readable_ms = median(readable), zbuffer_ms = median(zbuffer);
    std::ofstream csv(o.out + "/panorama_speed.csv");
    csv << "what,width,height,median_ms\n";
    csv << "photosphere," << o.width << "," << o.height << "," << fast_ms << "\n";
    csv << "photosphere-readable," << o.width << "," << o.height << "," << readable_ms << "\n";
    csv << "zbuffer " << o.scene << "," << o.width << "," << o.height << "," << zbuffer_ms << "\n";
    std::printf("speed (%dx%d, median of %d): photosphere %.2f ms, readable %.2f ms, z-buffer %s %.2f ms: "
              "the z-buffer takes %.1fx the photosphere's time\n",
              o.width, o.height, o.rounds, fast_ms, readable_ms, o.scene.c_str(), zbuffer_ms, zbuffer_ms / fast_ms);
  }
  std::printf("  capture (ray cast, %dx%d): %.0f ms\n", 2 * o.pano_height, o.pano_height, truth->ms);

  // 2. Capture error by rig and overlap.
  if (part("capture")) {
    std::ofstream csv(o.out + "/panorama_capture.csv");
    csv << "rig,views,fov,overlap_degrees,view_size,rmse,holes,ms\n";
    struct Rig {
      const char* name;
      int views;
      float fov;
    };
    std::vector<Rig> rigs;
    for (float fov : {90.0f, 95.0f, 100.0f, 110.0f, 120.0f, 135.0f}) rigs.push_back({"cube", 6, fov});
    for (int views : {4, 6, 8, 12})
      for (float fov : {95.0f, 100.0f, 110.0f, 120.0f, 135.0f})
        if (360.0f / float(views) <= fov) rigs.push_back({"ring", views, fov});
    std::printf("capture (rigs of z-buffer views, RMSE against the ray-cast panorama):\n");
    for (const Rig& rig : rigs) {
      Expected<std::vector<Camera>> cameras = pano::capture_cameras(rig.name, rig.views, rig.fov, camera.position);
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
      csv << rig.name << "," << rig.views << "," << rig.fov << "," << overlap << "," << view_size << "," << rmse << ","
          << holes << "," << stitched->ms << "\n";
      std::printf("  %-4s %2d views of %5.1f deg (overlap %5.1f deg, %4d px): RMSE %.5f, %zu holes, %.0f ms\n", rig.name,
                  int(cameras->size()), rig.fov, overlap, view_size, rmse, holes, stitched->ms);
    }
  }

  // 3. Parallax: the photosphere from moved eyes against the true render there.
  if (part("parallax")) {
    std::ofstream csv(o.out + "/panorama_parallax.csv");
    csv << "direction,distance,relative_distance,rmse,rmse_reprojected,holes\n";
    const float size = glm::length(flatten(*scene).bounds.extent());
    const Vec3 dirs[3] = {camera_forward(camera), camera_right(camera), camera_up(camera)};
    const char* names[3] = {"forward", "sideways", "up"};
    std::printf("parallax (photosphere at the eye vs the z-buffer from a moved eye; scene size %.2f):\n", size);
    for (int k = 0; k < 3; ++k)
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
      }
  }
  std::printf("wrote %s/panorama_{speed,capture,parallax}.csv\n", o.out.c_str());
  return 0;
}

}  // namespace rlab::bench
