// `renderlab pano` (look around inside a panorama), `renderlab pano-convert` (equirectangular
// <-> cube map) and `renderlab capture` (a photosphere of a scene: ray cast with a spherical
// camera, or stitched from a rig of perspective renders). docs/panoramas.md.
#include "commands.h"
#include "options.h"
#include "render_json.h"
#include "scene_source.h"

#include "gl/headless_context.h"
#include "gl/photosphere_gl.h"

#include <rlab/image/image.h>
#include <rlab/panorama/capture.h>
#include <rlab/panorama/cubemap.h>
#include <rlab/panorama/moviesphere.h>
#include <rlab/panorama/panorama_io.h>
#include <rlab/panorama/photosphere.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace rlab::cli {

namespace {

// --flag value pairs; an error names an unknown flag, a missing value or a repeated flag.
Expected<std::map<std::string, std::string>> flag_values(const std::string& command, const std::vector<std::string>& args,
                                                         const std::vector<std::string>& known) {
  std::map<std::string, std::string> values;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (std::find(known.begin(), known.end(), flag) == known.end())
      return make_error(command + ": unknown option '" + flag + "' (" + command + " --help lists them)");
    if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) return make_error(flag + ": needs a value");
    if (values.count(flag)) return make_error(flag + ": given twice");
    values[flag] = args[++i];
  }
  return values;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) parts.push_back(part);
  return parts;
}

// A panorama from --image FILE (equirectangular) or --cube PX,NX,PY,NY,PZ,NZ (converted).
Expected<pano::Panorama> panorama_source(const std::map<std::string, std::string>& v) {
  if (v.count("--image") == v.count("--cube")) return make_error("pano: give --image FILE or --cube PX,NX,PY,NY,PZ,NZ (one of them)");
  if (v.count("--image")) return pano::load_panorama(v.at("--image"));
  const std::vector<std::string> paths = split_commas(v.at("--cube"));
  if (paths.size() != 6) return make_error("--cube: needs six files (+X,-X,+Y,-Y,+Z,-Z), got " + std::to_string(paths.size()));
  Expected<pano::CubeMap> cube = pano::load_cube_map({paths[0], paths[1], paths[2], paths[3], paths[4], paths[5]});
  if (!cube.ok()) return make_error(cube.error());
  return pano::make_panorama(pano::cube_to_equirect(*cube, 2 * cube->size()), "--cube");
}

Expected<int> int_in(const std::map<std::string, std::string>& v, const std::string& flag, int fallback, int lo, int hi) {
  if (!v.count(flag)) return fallback;
  Expected<int> n = parse_int(flag, v.at(flag));
  if (!n.ok()) return n;
  if (*n < lo || *n > hi)
    return make_error(flag + ": " + v.at(flag) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return n;
}

Expected<float> float_in(const std::map<std::string, std::string>& v, const std::string& flag, float fallback, float lo, float hi) {
  if (!v.count(flag)) return fallback;
  Expected<float> f = parse_float(flag, v.at(flag));
  if (!f.ok()) return f;
  if (*f < lo || *f > hi)
    return make_error(flag + ": " + v.at(flag) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return f;
}

Camera yaw_pitch_camera(float yaw_degrees, float pitch_degrees, float fov) {
  const float yaw = glm::radians(yaw_degrees), pitch = glm::radians(pitch_degrees);
  // yaw 0 looks down -Z (the panorama's centre), positive yaw toward +X; pitch up.
  const Vec3 forward(std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw));
  return look_at(Vec3(0.0f), forward, std::abs(pitch_degrees) > 89.9f ? Vec3(std::sin(yaw), 0, -std::cos(yaw)) : Vec3(0, 1, 0), fov);
}

int fail(const std::string& message, int code) {
  print_error(message);
  return code;
}

const char* kPanoHelp =
    "usage: renderlab pano (--image FILE | --cube PX,NX,PY,NY,PZ,NZ) [--camera render.json | --yaw DEG --pitch DEG]\n"
    "                      [--fov DEG] [--width W] [--height H] [--threads N] [--gpu] [--out DIR]\n\n"
    "Looks around inside a panorama: writes DIR/color.png and DIR/render.json (the camera, resample_ms).\n"
    "FILE is an equirectangular image (PNG, JPEG or Radiance .hdr), exactly 2:1; the cube map's six faces\n"
    "are square and of one size. yaw 0 looks at the image centre (-Z), yaw 90 toward +X; pitch 90 is the\n"
    "top row (+Y). --gpu: the fragment-shader lookup (OpenGL, headless) instead of the CPU's.\n"
    "Defaults: yaw 0, pitch 0, fov 75, 960x540, out 'out'.\n";

}  // namespace

int run_pano(const std::vector<std::string>& all_args) {
  std::vector<std::string> args;
  bool gpu = false;
  for (const std::string& a : all_args) {
    if (a == "--help" || a == "-h") return std::printf("%s", kPanoHelp), 0;
    if (a == "--gpu") gpu = true;
    else args.push_back(a);
  }
  auto v = flag_values("pano", args, {"--image", "--cube", "--camera", "--yaw", "--pitch", "--fov", "--width", "--height", "--threads", "--out"});
  if (!v.ok()) return fail(v.error(), 2);
  if (v->count("--camera") && (v->count("--yaw") || v->count("--pitch"))) return fail("pano: --camera and --yaw/--pitch exclude each other", 2);
  RenderSettings settings;
  auto width = int_in(*v, "--width", 960, 1, kMaxImageSide), height = int_in(*v, "--height", 540, 1, kMaxImageSide);
  auto threads = int_in(*v, "--threads", 0, 0, 256);
  auto yaw = float_in(*v, "--yaw", 0.0f, -3600.0f, 3600.0f), pitch = float_in(*v, "--pitch", 0.0f, -90.0f, 90.0f);
  auto fov = float_in(*v, "--fov", 75.0f, 1.0f, 170.0f);
  for (const auto* e : {&width, &height, &threads})
    if (!e->ok()) return fail(e->error(), 2);
  for (const auto* e : {&yaw, &pitch, &fov})
    if (!e->ok()) return fail(e->error(), 2);
  settings.width = *width, settings.height = *height, settings.threads = *threads;
  Camera camera = yaw_pitch_camera(*yaw, *pitch, *fov);
  if (v->count("--camera")) {
    Expected<Camera> c = read_camera_file(v->at("--camera"));
    if (!c.ok()) return fail(c.error(), 1);
    camera = *c;
  }
  Expected<pano::Panorama> panorama = panorama_source(*v);
  if (!panorama.ok()) return fail(panorama.error(), v->count("--image") || v->count("--cube") ? 1 : 2);
  Expected<Frame> frame = make_error("");
  if (gpu) {
    // The fragment-shader lookup (app/gl/photosphere_gl.h) in a headless context.
    auto context = gl::HeadlessContext::create();
    if (!context.ok()) return fail("--gpu: " + context.error(), 1);
    auto renderer = gl::GpuPhotosphere::create();
    if (!renderer.ok()) return fail("--gpu: " + renderer.error(), 1);
    if (Status s = (*renderer)->set_panorama(*panorama); !s.ok()) return fail("--gpu: " + s.error(), 1);
    frame = (*renderer)->render(camera, settings, 5);
    renderer->reset();
  } else {
    frame = pano::render_photosphere(*panorama, camera, settings);
  }
  if (!frame.ok()) return fail(frame.error(), 1);

  const std::string out = v->count("--out") ? v->at("--out") : "out";
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out)) return fail(out + ": cannot create the output folder", 1);
  Expected<Bytes> png = encode_png_srgb(frame->color);
  if (!png.ok()) return fail(png.error(), 1);
  nlohmann::json j;
  j["command"] = "pano";
  j["panorama"] = v->count("--image") ? v->at("--image") : v->at("--cube");
  j["panorama_width"] = panorama->width();
  j["panorama_height"] = panorama->height();
  j["width"] = settings.width;
  j["height"] = settings.height;
  j["camera"] = camera_json(camera, settings);
  j["resample_ms"] = frame->extra["resample_ms"];
  j["path"] = gpu ? "gpu" : "cpu";
  const std::string text = j.dump(2) + "\n";
  const std::filesystem::path dir(out);
  if (Status s = write_files_atomic({{(dir / "color.png").string(), std::move(*png)},
                                     {(dir / "render.json").string(), Bytes(text.begin(), text.end())}});
      !s.ok())
    return fail(s.error(), 1);
  std::printf("%s\n", (dir / "color.png").string().c_str());
  std::fprintf(stderr, "renderlab: panorama %dx%d seen at %dx%d, resampled in %.2f ms; wrote %s/{color.png,render.json}\n",
               panorama->width(), panorama->height(), settings.width, settings.height, frame->extra["resample_ms"], out.c_str());
  return 0;
}

namespace {
const char* kConvertHelp =
    "usage: renderlab pano-convert (--image FILE --to-cube DIR [--face-size N] |\n"
    "                               --cube PX,NX,PY,NY,PZ,NZ --to-equirect FILE [--height H])\n\n"
    "Converts an equirectangular panorama to a cube map (DIR/px.png ... nz.png; OpenGL's face order and\n"
    "orientation) or a cube map to an equirectangular image (PNG, or .hdr to keep linear values).\n"
    "Defaults: face size = height / 2, height = 2 x face size.\n";
}

int run_pano_convert(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") return std::printf("%s", kConvertHelp), 0;
  auto v = flag_values("pano-convert", args, {"--image", "--cube", "--to-cube", "--to-equirect", "--face-size", "--height"});
  if (!v.ok()) return fail(v.error(), 2);
  if (v->count("--to-cube") == v->count("--to-equirect")) return fail("pano-convert: give --to-cube DIR or --to-equirect FILE (one of them)", 2);
  if (v->count("--to-cube")) {
    if (!v->count("--image")) return fail("pano-convert: --to-cube needs --image FILE", 2);
    Expected<pano::Panorama> panorama = pano::load_panorama(v->at("--image"));
    if (!panorama.ok()) return fail(panorama.error(), 1);
    auto size = int_in(*v, "--face-size", std::max(1, panorama->height() / 2), 1, kMaxImageSide);
    if (!size.ok()) return fail(size.error(), 2);
    const pano::CubeMap cube = pano::equirect_to_cube(*panorama, *size);
    const std::string dir = v->at("--to-cube");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) return fail(dir + ": cannot create the output folder", 1);
    std::vector<FileContent> files;
    for (int f = 0; f < 6; ++f) {
      Expected<Bytes> png = encode_png_srgb(cube.faces[size_t(f)]);
      if (!png.ok()) return fail(png.error(), 1);
      files.push_back({(std::filesystem::path(dir) / (std::string(pano::kCubeFaceNames[f]) + ".png")).string(), std::move(*png)});
    }
    if (Status s = write_files_atomic(files); !s.ok()) return fail(s.error(), 1);
    std::printf("%s\n", dir.c_str());
    return 0;
  }
  if (!v->count("--cube")) return fail("pano-convert: --to-equirect needs --cube PX,NX,PY,NY,PZ,NZ", 2);
  Expected<pano::Panorama> panorama = panorama_source(*v);
  if (!panorama.ok()) return fail(panorama.error(), 1);
  auto height = int_in(*v, "--height", panorama->height(), 1, kMaxImageSide / 2);
  if (!height.ok()) return fail(height.error(), 2);
  const std::vector<std::string> paths = split_commas(v->at("--cube"));
  Expected<pano::CubeMap> cube = pano::load_cube_map({paths[0], paths[1], paths[2], paths[3], paths[4], paths[5]});
  if (!cube.ok()) return fail(cube.error(), 1);
  if (Status s = pano::write_panorama_image(v->at("--to-equirect"), pano::cube_to_equirect(*cube, *height)); !s.ok())
    return fail(s.error(), 1);
  std::printf("%s\n", v->at("--to-equirect").c_str());
  return 0;
}

namespace {
const char* kCaptureHelp =
    "usage: renderlab capture [--scene NAME|FILE] [--eye X,Y,Z] [--rig raycast|cube|ring] [--views N]\n"
    "                         [--fov DEG] [--view-size S] [--height H] [--algo A] [--threads N]\n"
    "                         [--out FILE.png|FILE.hdr] [--json FILE]\n"
    "       renderlab capture --frames N [--fps F] [--turned] [--dwell MS] [the options above] --out DIR\n\n"
    "A photosphere of a scene from the point --eye: 'raycast' casts one ray per texel (the ground truth);\n"
    "'cube' (six views) and 'ring' (N views about the vertical axis plus up and down) render perspective\n"
    "views of fov DEG at SxS with --algo and stitch them with feathered blending. The JSON holds the\n"
    "time, the views, the holes and, for a rig, the RMSE against the ray-cast panorama.\n"
    "Defaults: showcase, the scene camera's position, raycast, 8 views, fov 100, view size = height, height 512.\n\n"
    "A moviesphere (--frames N): the animated showcase (its bar turning at 90 deg/s, its spheres gliding)\n"
    "captured N times at F fps (default 12), each frame by the rig at once or, with --turned, by one camera\n"
    "turned through the rig's directions, MS milliseconds a view (default: one turn a frame): the world moves\n"
    "while it turns. Writes DIR/frame_0000.png ... and DIR/movie.json (times, capture time, each frame's RMSE\n"
    "against the ray-cast panorama of its instant); `renderlab --moviesphere rig|turned` plays one.\n";
}

namespace {

// capture --frames N: a moviesphere of the animated showcase into the directory `out`.
int capture_movie(const std::map<std::string, std::string>& v, bool turned, Vec3 eye, int height, int view_size,
                  int views, float fov, const RenderSettings& settings) {
  const std::string rig = v.count("--rig") ? v.at("--rig") : "raycast";
  if (turned && rig == "raycast") return fail("--turned: turns a camera through a rig's directions; give --rig cube or ring", 2);
  if (v.count("--dwell") && !turned) return fail("--dwell: the time per view of a turned camera; add --turned", 2);
  auto frames = int_in(v, "--frames", 24, 1, 10000);
  auto fps = float_in(v, "--fps", 12.0f, 0.01f, 1000.0f);
  auto dwell = float_in(v, "--dwell", -1.0f, 0.0f, 10000.0f);
  if (!frames.ok()) return fail(frames.error(), 2);
  if (!fps.ok()) return fail(fps.error(), 2);
  if (!dwell.ok()) return fail(dwell.error(), 2);
  const std::string scene_name = v.count("--scene") ? v.at("--scene") : "showcase";
  Expected<pano::AnimatedScene> animated = pano::animated_scene(scene_name);
  if (!animated.ok()) return fail("--frames: " + animated.error(), 2);
  if (!v.count("--out")) return fail("--frames: needs --out DIR (a folder for frame_0000.png ...)", 2);
  const std::string out = v.at("--out");
  pano::MovieSettings m;
  m.frames = *frames;
  m.fps = *fps;
  m.method = rig == "raycast" ? pano::MovieMethod::raycast : turned ? pano::MovieMethod::turned : pano::MovieMethod::rig;
  m.rig = rig == "raycast" ? "cube" : rig;
  m.views = views;
  m.fov = fov;
  m.view_size = view_size;
  m.height = height;
  m.dwell = *dwell < 0.0f ? -1.0 : *dwell / 1000.0;
  Expected<pano::Moviesphere> movie = pano::capture_moviesphere(*animated, eye, m, settings);
  if (!movie.ok()) return fail(movie.error(), 1);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return fail(out + ": cannot create the folder (" + ec.message() + ")", 1);
  nlohmann::json j;
  j["command"] = "capture";
  j["scene"] = scene_name;
  j["eye"] = {eye.x, eye.y, eye.z};
  j["method"] = rig == "raycast" ? "raycast" : turned ? "turned" : "rig";
  j["rig"] = rig;
  j["frames"] = movie->frames.size();
  j["fps"] = movie->fps;
  j["dwell_ms"] = movie->dwell * 1000.0;
  j["width"] = 2 * height;
  j["height"] = height;
  j["capture_ms"] = movie->ms;
  j["times"] = movie->times;
  j["rmse_vs_raycast"] = movie->rmse;
  double mean = 0.0;
  for (double r : movie->rmse) mean += r / double(movie->rmse.size());
  j["mean_rmse_vs_raycast"] = mean;
  for (size_t f = 0; f < movie->frames.size(); ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04zu.png", f);
    if (Status s = pano::write_panorama_image(out + name, movie->frames[f]); !s.ok()) return fail(s.error(), 1);
  }
  const std::string text = j.dump(2) + "\n";
  if (Status s = write_file_atomic(out + "/movie.json", text.data(), text.size()); !s.ok()) return fail(s.error(), 1);
  std::printf("%s/movie.json\n", out.c_str());
  std::fprintf(stderr, "renderlab: moviesphere: %zu frames at %.3g fps (%s), mean RMSE %.5f against the ray cast, %.0f ms\n",
               movie->frames.size(), movie->fps, j["method"].get<std::string>().c_str(), mean, movie->ms);
  return 0;
}

}  // namespace

int run_capture(const std::vector<std::string>& all_args) {
  std::vector<std::string> args;
  bool turned = false;
  for (const std::string& a : all_args) {
    if (a == "--help" || a == "-h") return std::printf("%s", kCaptureHelp), 0;
    if (a == "--turned") turned = true;
    else args.push_back(a);
  }
  auto v = flag_values("capture", args, {"--scene", "--eye", "--rig", "--views", "--fov", "--view-size", "--height", "--algo", "--threads", "--out", "--json",
                                         "--frames", "--fps", "--dwell"});
  if (!v.ok()) return fail(v.error(), 2);
  auto height = int_in(*v, "--height", 512, 2, kMaxImageSide / 2);
  auto views = int_in(*v, "--views", 8, 3, 360);
  auto threads = int_in(*v, "--threads", 0, 0, 256);
  auto fov = float_in(*v, "--fov", 100.0f, 1.0f, 178.0f);
  for (const auto* e : {&height, &views, &threads})
    if (!e->ok()) return fail(e->error(), 2);
  if (!fov.ok()) return fail(fov.error(), 2);
  auto view_size = int_in(*v, "--view-size", *height, 2, kMaxImageSide);
  if (!view_size.ok()) return fail(view_size.error(), 2);
  const std::string rig = v->count("--rig") ? v->at("--rig") : "raycast";
  if (rig != "raycast" && rig != "cube" && rig != "ring") return fail("--rig: '" + rig + "' is not raycast, cube or ring", 2);
  RenderSettings settings;
  settings.threads = *threads;
  if (v->count("--algo")) settings.algorithm = v->at("--algo");

  std::vector<std::string> warnings;
  Expected<Scene> scene = load_scene(v->count("--scene") ? v->at("--scene") : "", &warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "renderlab: warning: %s\n", w.c_str());
  if (!scene.ok()) return fail(scene.error(), 1);
  Vec3 eye = scene->camera ? scene->camera->position : framing_camera(*scene).position;
  if (v->count("--eye")) {
    Expected<Vec3> e = parse_vec3("--eye", v->at("--eye"));
    if (!e.ok()) return fail(e.error(), 2);
    eye = *e;
  }

  if (v->count("--frames")) return capture_movie(*v, turned, eye, *height, *view_size, *views, *fov, settings);
  if (turned || v->count("--fps") || v->count("--dwell"))
    return fail("--turned, --fps and --dwell are for a moviesphere: add --frames N", 2);
  std::vector<Camera> cameras;
  if (rig != "raycast") {
    Expected<std::vector<Camera>> c = pano::capture_cameras(rig, *views, *fov, eye);
    if (!c.ok()) return fail(c.error(), 2);
    cameras = std::move(*c);
  }
  Expected<pano::ScenePanorama> truth = pano::raycast_equirect(*scene, eye, *height, settings);
  if (!truth.ok()) return fail(truth.error(), 1);
  nlohmann::json j;
  j["command"] = "capture";
  j["scene"] = scene->name;
  j["eye"] = {eye.x, eye.y, eye.z};
  j["rig"] = rig;
  j["width"] = 2 * *height;
  j["height"] = *height;
  j["raycast_ms"] = truth->ms;
  const pano::ScenePanorama* result = &*truth;
  Expected<pano::ScenePanorama> stitched = make_error("");
  if (rig != "raycast") {
    stitched = pano::capture_equirect(*scene, cameras, *view_size, *height, settings);
    if (!stitched.ok()) return fail(stitched.error(), 1);
    size_t holes = 0;
    for (float c : stitched->coverage.pixels) holes += c == 0.0f;
    j["views"] = stitched->views;
    j["fov"] = *fov;
    j["view_size"] = *view_size;
    j["algorithm"] = settings.algorithm;
    j["capture_ms"] = stitched->ms;
    j["holes"] = holes;
    j["rmse_vs_raycast"] = pano::panorama_rmse(stitched->color, truth->color);
    result = &*stitched;
  }
  const std::string out = v->count("--out") ? v->at("--out") : "panorama.png";
  if (Status s = pano::write_panorama_image(out, result->color); !s.ok()) return fail(s.error(), 1);
  if (v->count("--json")) {
    const std::string text = j.dump(2) + "\n";
    if (Status s = write_file_atomic(v->at("--json"), text.data(), text.size()); !s.ok()) return fail(s.error(), 1);
  }
  std::printf("%s\n", out.c_str());
  std::fprintf(stderr, "renderlab: %s\n", j.dump().c_str());
  return 0;
}

}  // namespace rlab::cli
