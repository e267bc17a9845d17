#include "options.h"

#include <rlab/base/render.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <cmath>
#include <functional>
#include <sstream>

namespace rlab::cli {

Expected<int> parse_int(const std::string& flag, const std::string& text) {
  int value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    return make_error(flag + ": '" + text + "' is not an integer");
  return value;
}

Expected<float> parse_float(const std::string& flag, const std::string& text) {
  float value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() || !std::isfinite(value))
    return make_error(flag + ": '" + text + "' is not a finite number");
  return value;
}

Expected<Vec3> parse_vec3(const std::string& flag, const std::string& text) {
  Vec3 v(0.0f);
  std::stringstream ss(text);
  std::string part;
  int n = 0;
  while (std::getline(ss, part, ',')) {
    if (n == 3) return make_error(flag + ": '" + text + "' has more than three components (R,G,B)");
    auto f = parse_float(flag, part);
    if (!f) return make_error(flag + ": '" + text + "' is not R,G,B (three numbers)");
    v[n++] = *f;
  }
  if (n == 1) return Vec3(v[0]);  // a single number means grey
  if (n != 3) return make_error(flag + ": '" + text + "' is not R,G,B (three numbers)");
  return v;
}

namespace {

struct Flag {
  const char* name;
  const char* value;  // nullptr: a switch without value
  const char* help;
  bool window_only;
  std::function<Status(RenderOptions&, const std::string&)> apply;
};

template <class T>
Status assign(Expected<T> parsed, T& field) {
  if (!parsed) return make_error(parsed.error());
  field = *parsed;
  return ok_status();
}
template <class T>
Status assign_opt(Expected<T> parsed, std::optional<T>& field) {
  if (!parsed) return make_error(parsed.error());
  field = *parsed;
  return ok_status();
}

// The flags whose values need more than one parse call (the table below).
Status set_aa_seed(RenderOptions& o, const std::string& v) {
  auto n = parse_int("--aa-seed", v);
  if (!n) return Status(make_error(n.error()));
  if (*n < 0) return Status(make_error("--aa-seed: must be >= 0"));
  o.settings.aa_seed = uint32_t(*n);
  return ok_status();
}

Status set_frames(RenderOptions& o, const std::string& v) {
  auto n = parse_int("--frames", v);
  if (!n) return Status(make_error(n.error()));
  if (*n < 1 || *n > kMaxFrames)
    return Status(make_error("--frames: " + v + " is out of range [1, " + std::to_string(kMaxFrames) + "]"));
  o.frames = *n;
  return ok_status();
}

Status set_inspect(RenderOptions& o, const std::string& v) {
  const size_t comma = v.find(',');
  if (comma == std::string::npos) return Status(make_error("--inspect: '" + v + "' is not X,Y"));
  auto x = parse_int("--inspect", v.substr(0, comma)), y = parse_int("--inspect", v.substr(comma + 1));
  if (!x || !y) return Status(make_error("--inspect: '" + v + "' is not X,Y (two integers)"));
  if (*x < 0 || *y < 0) return Status(make_error("--inspect: '" + v + "' must be >= 0"));
  o.inspect_x = *x;
  o.inspect_y = *y;
  return ok_status();
}

Status set_gaze(RenderOptions& o, const std::string& v) {
  const size_t comma = v.find(',');
  if (comma == std::string::npos) return Status(make_error("--gaze: '" + v + "' is not X,Y"));
  auto x = parse_float("--gaze", v.substr(0, comma)), y = parse_float("--gaze", v.substr(comma + 1));
  if (!x || !y) return Status(make_error("--gaze: '" + v + "' is not X,Y (two numbers, pixels)"));
  o.settings.gaze = Vec2(*x, *y);
  return ok_status();
}

Status set_step(RenderOptions& o, const std::string& v) {
  auto k = parse_int("--step", v);
  if (!k) return Status(make_error(k.error()));
  if (*k < 0) return Status(make_error("--step: must be >= 0"));
  o.step = *k;
  return ok_status();
}

const std::vector<Flag>& flags() {
  using O = RenderOptions;
  using S = const std::string&;
  static const std::vector<Flag> kFlags = {
      {"--scene", "NAME|FILE", "built-in scene (see `renderlab scenes`) or a .gltf/.glb/.obj file", false,
       [](O& o, S v) { o.scene = v; return ok_status(); }},
      {"--algo", "NAME", "algorithm (see `renderlab --help`); default zbuffer", false,
       [](O& o, S v) { o.settings.algorithm = v; return ok_status(); }},
      {"--lab", "NN", "render with lab NN's readable path (labs/README.md) on its scene unless --scene", false,
       [](O& o, S v) { o.lab = v; return ok_status(); }},
      {"--impl", "student|reference|mutant:NAME", "with --lab: whose functions; default student", false,
       [](O& o, S v) { o.implementation = v; return ok_status(); }},
      {"--width", "W", "image width in pixels (1..16384); default 960", false,
       [](O& o, S v) { return assign(parse_int("--width", v), o.settings.width); }},
      {"--height", "H", "image height in pixels (1..16384); default 540", false,
       [](O& o, S v) { return assign(parse_int("--height", v), o.settings.height); }},
      {"--shading", "flat|lambert|blinn-phong", "shading model; default blinn-phong", false,
       [](O& o, S v) { return assign(parse_shading_model(v), o.settings.shading); }},
      {"--no-ambient", nullptr, "leave out the ambient term L_a", false,
       [](O& o, S) { o.settings.ambient = false; return ok_status(); }},
      {"--ambient", "R,G,B", "ambient light L_a (overrides the scene's)", false,
       [](O& o, S v) { return assign_opt(parse_vec3("--ambient", v), o.settings.ambient_color); }},
      {"--shininess", "X", "Blinn-Phong exponent x for every material", false,
       [](O& o, S v) { return assign_opt(parse_float("--shininess", v), o.settings.shininess); }},
      {"--specular", "R,G,B", "specular reflectance s for every material", false,
       [](O& o, S v) { return assign_opt(parse_vec3("--specular", v), o.settings.specular); }},
      {"--diffuse", "R,G,B", "diffuse reflectance d for every material", false,
       [](O& o, S v) { return assign_opt(parse_vec3("--diffuse", v), o.settings.diffuse); }},
      {"--normals", "flat|vertex|pixel", "shading normals: face, per vertex (Gouraud), per pixel; default pixel", false,
       [](O& o, S v) { return assign(parse_normal_mode(v), o.settings.normals); }},
      {"--inside", "edge|barycentric", "rasterizers: inside test, edge functions (top-left rule) or the lecture's barycentric formula; default edge", false,
       [](O& o, S v) { return assign(parse_inside_test(v), o.settings.inside); }},
      {"--depth", "float32|unorm24|unorm16|reversed", "depth buffer format; default float32", false,
       [](O& o, S v) { return assign(parse_depth_format(v), o.settings.depth); }},
      {"--interp", "perspective|affine", "rasterizers: attribute interpolation; default perspective", false,
       [](O& o, S v) { return assign(parse_interpolation(v), o.settings.interpolation); }},
      {"--cull", nullptr, "rasterizers: cull back faces (off by default: both faces are drawn)", false,
       [](O& o, S) { o.settings.cull_backfaces = true; return ok_status(); }},
      {"--sort", "far|near|centroid", "painter: sort key, the farthest vertex, the nearest vertex or the centroid; default far", false,
       [](O& o, S v) { return assign(parse_painter_sort(v), o.settings.painter_sort); }},
      {"--intersect", "moller|watertight", "ray casters: Moller-Trumbore or the watertight test (Woop et al. 2013); default watertight", false,
       [](O& o, S v) { return assign(parse_intersect_test(v), o.settings.intersect); }},
      {"--shadows", nullptr, "ray casters: shadow rays toward every light (the rasterizers show no shadows)", false,
       [](O& o, S) { o.settings.shadows = true; return ok_status(); }},
      {"--aa", "none|grid|rotated|jittered|msaa|foveated", "anti-aliasing pattern (supersampling, msaa: shade once per pixel, foveated: 16/4/1 samples by eccentricity from --gaze); default none; 4 samples unless --samples (foveated: 16)", false,
       [](O& o, S v) { return assign(parse_anti_aliasing(v), o.settings.aa); }},
      {"--gaze", "X,Y", "--aa foveated: the gaze point in pixels; default the image centre", false,
       set_gaze},
      {"--fovea", "DEG", "--aa foveated: angular radius of the 16-sample fovea around the gaze ray; default 5", false,
       [](O& o, S v) { return assign(parse_float("--fovea", v), o.settings.fovea_degrees); }},
      {"--fovea-ring", "DEG", "--aa foveated: outer angular radius of the 4-sample ring; beyond it 1 sample; default 10", false,
       [](O& o, S v) { return assign(parse_float("--fovea-ring", v), o.settings.fovea_ring_degrees); }},
      {"--samples", "N", "with --aa: samples per pixel, 1..256; default 4 (grid and jittered 2x2, rotated 4, msaa 4); a square for grid and jittered, 4 for rotated, 4 or a square for msaa (--algo gl: the GPU's counts, 4 on llvmpipe)", false,
       [](O& o, S v) { return assign(parse_int("--samples", v), o.settings.samples); }},
      {"--aa-seed", "N", "seed of the jittered pattern (--aa jittered); default 1", false,
       set_aa_seed},
      {"--filter", "nearest|bilinear|trilinear", "texture filter: nearest texel, bilinear, or trilinear between mipmaps; default trilinear", false,
       [](O& o, S v) { return assign(parse_texture_filter(v), o.settings.texture_filter); }},
      {"--no-texture", nullptr, "materials use their flat colour: no colour, normal or bump maps", false,
       [](O& o, S) { o.settings.textures = false; return ok_status(); }},
      {"--no-normal-maps", nullptr, "normal and bump maps off (the interpolated normal); colour textures stay", false,
       [](O& o, S) { o.settings.normal_maps = false; return ok_status(); }},
      {"--near", "N", "near plane distance (overrides the camera's)", false,
       [](O& o, S v) { return assign_opt(parse_float("--near", v), o.settings.near_plane); }},
      {"--far", "F", "far plane distance (overrides the camera's)", false,
       [](O& o, S v) { return assign_opt(parse_float("--far", v), o.settings.far_plane); }},
      {"--camera", "FILE", "take the camera from a render.json written by `renderlab render`", false,
       [](O& o, S v) { o.camera_file = v; return ok_status(); }},
      {"--warp-from", "FILE", "post-rendering warp: render at the camera of FILE (a render.json) with the overscan, warp to --camera's view", false,
       [](O& o, S v) { o.warp_from = v; return ok_status(); }},
      {"--warp", "rotation|depth", "with --warp-from: rotation only (homography) or depth-based reprojection (parallax, holes); default rotation", false,
       [](O& o, S v) {
         if (v != "rotation" && v != "depth") return Status(make_error("--warp: unknown method '" + v + "' (expected rotation|depth)"));
         o.warp = v;
         return ok_status();
       }},
      {"--overscan", "F", "with --warp-from: margin rendered on each side, a fraction of the width and height in [0, 2]; default 0.1", false,
       [](O& o, S v) {
         auto f = parse_float("--overscan", v);
         if (!f) return Status(make_error(f.error()));
         if (*f < 0.0f || *f > 2.0f) return Status(make_error("--overscan: " + v + " is out of range [0, 2]"));
         o.overscan = *f;
         return ok_status();
       }},
      {"--warp-fill", nullptr, "with --warp depth: fill the disocclusion holes from the farther neighbour on the row (counted all the same)", false,
       [](O& o, S) { o.warp_fill = true; return ok_status(); }},
      {"--compare", nullptr, "with --warp-from: also render fresh at the target view and record the warp's RMSE, pixels off and holes", false,
       [](O& o, S) { o.compare = true; return ok_status(); }},
      {"--threads", "N", "worker threads, 0 = all cores (the output is identical for any N)", false,
       [](O& o, S v) { return assign(parse_int("--threads", v), o.settings.threads); }},
      {"--frames", "N", "render N times and report the median frame time; default 1", false,
       set_frames},
      {"--out", "DIR", "output folder for color.png, depth.pfm, depth.png, ids.u32, render.json; default out", false,
       [](O& o, S v) { o.out_dir = v; return ok_status(); }},
      {"--lod", "auto|N", "levels of detail per mesh (chains of 100..0.2 %, halvings): auto by projected pixel error, or level N (0 full .. 9) for every object", false,
       [](O& o, S v) -> Status {
         if (v != "auto") {
           auto n = parse_int("--lod", v);
           if (!n || *n < 0 || *n > 9) return make_error("--lod: '" + v + "' is not auto or a level 0..9");
         }
         o.lod = v;
         return ok_status();
       }},
      {"--lod-error", "PIXELS", "--lod auto: the largest projected error of a level, in pixels; default 1", false,
       [](O& o, S v) -> Status {
         auto f = parse_float("--lod-error", v);
         if (!f || *f < 0 || *f > 1000) return make_error("--lod-error: '" + v + "' is not a pixel count in [0, 1000]");
         o.lod_error_px = *f;
         return ok_status();
       }},
      {"--frame-budget", "MS", "levels of detail within MS per frame at the least pixel error (cost model fitted per scene); e.g. 11.1", false,
       [](O& o, S v) -> Status {
         auto f = parse_float("--frame-budget", v);
         if (!f || *f <= 0 || *f > 100000) return make_error("--frame-budget: '" + v + "' is not a time in (0, 100000] ms");
         o.frame_budget_ms = *f;
         return ok_status();
       }},
      {"--screenshot", "FILE", "window: save a screenshot of the window to FILE (PNG)", true,
       [](O& o, S v) { o.screenshot = v; return ok_status(); }},
      {"--turntable", nullptr, "window: orbit the camera continuously (frame-rate demos)", true,
       [](O& o, S) { o.turntable = true; return ok_status(); }},
      {"--inspect", "X,Y", "window: pin pixel (X, Y) in the pixel inspector and its sample view", true,
       set_inspect},
      {"--error-vs-reference", nullptr, "window: start with `error vs reference` on (RMSE/PSNR against the 16x16-grid z-buffer)", true,
       [](O& o, S) { o.error_vs_reference = true; return ok_status(); }},
      {"--speed-chart", nullptr, "window: open the Speed vs accuracy chart and sweep view A's alternatives (algorithms, AA patterns, LOD levels) at start", true,
       [](O& o, S) { o.speed_chart = true; return ok_status(); }},
      {"--photosphere", nullptr, "window: view A the scene, view B its photosphere captured at the camera, and their difference", true,
       [](O& o, S) { o.photosphere = true; return ok_status(); }},
      {"--panorama", "FILE", "window: the photosphere view looks around inside FILE (equirectangular PNG, JPEG or .hdr)", true,
       [](O& o, S v) { o.photosphere = true; o.panorama = v; return ok_status(); }},
      {"--latency", "TRACE", "window: the Latency section playing head trace TRACE (slow-pan|fast-yaw|quick-turns|nod, FILE.csv, or mouse; TRACE@S: paused at S seconds): view A the pose shown, B the true pose", true,
       [](O& o, S v) { o.latency = v; return ok_status(); }},
      {"--latency-warp", "none|rotation|depth", "window, with --latency: the last-moment warp: view A rendered at the render's pose with an overscan and warped to the newest sample's (the model's figures with it)", true,
       [](O& o, S v) -> Status {
         if (v != "none" && v != "rotation" && v != "depth")
           return make_error("--latency-warp: unknown kind '" + v + "' (expected none|rotation|depth)");
         o.latency_warp = v;
         return ok_status();
       }},
      {"--latency-predict", "none|velocity|acceleration|filter", "window, with --latency: the predictor of the render (and of the warp)", true,
       [](O& o, S v) -> Status {
         if (v != "none" && v != "velocity" && v != "acceleration" && v != "filter")
           return make_error("--latency-predict: unknown predictor '" + v + "' (expected none|velocity|acceleration|filter)");
         o.latency_predict = v;
         return ok_status();
       }},
      {"--moviesphere", "METHOD", "window: a moviesphere of the animated showcase playing in view B (METHOD rig or turned: one camera turned over time), the scene at the same instant in A", true,
       [](O& o, S v) -> Status {
         if (v != "rig" && v != "turned") return make_error("--moviesphere: '" + v + "' is not rig or turned");
         o.photosphere = true;
         o.moviesphere = v;
         return ok_status();
       }},
      {"--quit-after-frames", "N", "window: quit after N frames (after the screenshot)", true,
       [](O& o, S v) { return assign(parse_int("--quit-after-frames", v), o.quit_after_frames); }},
      {"--step", "K", "window: painters' step-through at K triangles drawn (painter-bsp: the K-th one's splitting planes outlined)", true,
       set_step},
  };
  return kFlags;
}

}  // namespace

Expected<RenderOptions> parse_options(const std::vector<std::string>& args, bool window) {
  RenderOptions options;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string name = args[i], value;
    bool has_inline_value = false;
    if (size_t eq = name.find('='); name.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_inline_value = true;
    }
    const Flag* flag = nullptr;
    for (const Flag& f : flags())
      if (name == f.name && (window || !f.window_only)) flag = &f;
    if (!flag) return make_error(args[i] + ": unknown option (see --help)");
    if (flag->value && !has_inline_value) {
      if (i + 1 >= args.size()) return make_error(name + ": missing value " + flag->value);
      value = args[++i];
    } else if (!flag->value && has_inline_value) {
      return make_error(name + ": takes no value");
    }
    if (Status st = flag->apply(options, value); !st) return make_error(st.error());
    options.given.push_back(name);
  }
  const auto given = [&](const char* flag) {
    return std::find(options.given.begin(), options.given.end(), flag) != options.given.end();
  };
  // A pattern without --samples takes its natural count (4): `--aa rotated` alone works.
  if (!given("--samples")) options.settings.samples = natural_samples(options.settings.aa);
  if (Status st = validate(options.settings); !st) return make_error(st.error());
  if (options.warp_from.empty() && (!options.warp.empty() || options.compare || options.warp_fill))
    return make_error(std::string(!options.warp.empty() ? "--warp" : options.compare ? "--compare" : "--warp-fill") +
                      ": needs --warp-from FILE (the camera the frame is rendered at)");
  if (!options.warp_from.empty() && options.warp.empty()) options.warp = "rotation";
  if (options.warp_fill && options.warp != "depth") return make_error("--warp-fill: only with --warp depth");
  if (window && !options.warp_from.empty()) return make_error("--warp-from: `renderlab render` only, not the window");
  if (options.latency.empty() && (!options.latency_warp.empty() || !options.latency_predict.empty()))
    return make_error(std::string(!options.latency_warp.empty() ? "--latency-warp" : "--latency-predict") +
                      ": needs --latency TRACE");
  if (given("--impl") && options.lab.empty())
    return make_error("--impl: needs --lab NN (the lab whose functions it picks; labs/README.md)");
  if (window && options.quit_after_frames < -1)
    return make_error("--quit-after-frames: must be >= 0");
  return options;
}

std::vector<std::string> unused_flag_warnings(const RenderOptions& o) {
  std::vector<std::string> out;
  if (!o.lab.empty()) return out;
  const std::string& a = o.settings.algorithm;
  const bool raycast = a == "raycast" || a == "raycast-bvh" || a == "raycast-bvh4" || a == "raycast-kd";
  const bool rasterizer = a == "zbuffer" || a == "painter" || a == "painter-newell" || a == "painter-bsp";
  struct Use {
    const char* flag;
    bool used;
    const char* by;
  } uses[] = {
      {"--shadows", raycast, "raycast, raycast-bvh, raycast-bvh4, raycast-kd"},
      {"--intersect", raycast, "raycast, raycast-bvh, raycast-bvh4, raycast-kd"},
      {"--sort", a == "painter", "painter"},
      {"--cull", !raycast, "zbuffer, the painters, gl"},
      {"--inside", rasterizer, "zbuffer, painter, painter-newell, painter-bsp"},
      {"--interp", rasterizer || a == "gl", "zbuffer, the painters, gl"},
      {"--aa-seed", o.settings.aa == AntiAliasing::jittered, "--aa jittered"},
  };
  for (const Use& u : uses) {
    if (u.used || std::find(o.given.begin(), o.given.end(), u.flag) == o.given.end()) continue;
    const std::string what = std::string(u.flag) == "--aa-seed" ? std::string("--aa ") + to_string(o.settings.aa)
                                                                : "--algo " + a;
    out.push_back(std::string(u.flag) + ": ignored: " + what + " does not use it (used by " + u.by + ")");
  }
  return out;
}

std::string flags_help(bool window, bool window_only) {
  std::string out;
  for (const Flag& f : flags()) {
    if ((f.window_only && !window) || (window_only && !f.window_only)) continue;
    std::string left = std::string("  ") + f.name + (f.value ? std::string(" ") + f.value : "");
    if (left.size() < 40) left.resize(40, ' ');
    else left += "\n" + std::string(40, ' ');
    out += left + f.help + "\n";
  }
  return out;
}

namespace {
// The shortest text that parses back to the same float (std::to_chars), so that the
// command line reproduces the settings exactly (0.1f is "0.1", not "0.100000001").
std::string float_text(float v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}
std::string vec3_text(Vec3 v) { return float_text(v.x) + "," + float_text(v.y) + "," + float_text(v.z); }
// One shell word: as is when every character is safe in a POSIX shell, else single-quoted
// (an empty string too).
std::string quoted(const std::string& s) {
  bool safe = !s.empty();
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || (c != 0 && std::strchr("_./,:=+@%-", c)))) safe = false;
  if (safe) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string command_line(const std::string& scene, const RenderSettings& s,
                         const std::string& camera_file) {
  const RenderSettings d;
  std::ostringstream c;
  c << "build/bin/renderlab render";
  if (!scene.empty()) c << " --scene " << quoted(scene);  // empty: the default scene
  c << " --algo " << quoted(s.algorithm) << " --width " << s.width << " --height " << s.height;
  if (s.shading != d.shading) c << " --shading " << to_string(s.shading);
  if (!s.ambient) c << " --no-ambient";
  if (s.ambient_color) c << " --ambient " << vec3_text(*s.ambient_color);
  if (s.shininess) c << " --shininess " << float_text(*s.shininess);
  if (s.specular) c << " --specular " << vec3_text(*s.specular);
  if (s.diffuse) c << " --diffuse " << vec3_text(*s.diffuse);
  if (s.normals != d.normals) c << " --normals " << to_string(s.normals);
  if (s.inside != d.inside) c << " --inside " << to_string(s.inside);
  if (s.depth != d.depth) c << " --depth " << to_string(s.depth);
  if (s.interpolation != d.interpolation) c << " --interp " << to_string(s.interpolation);
  if (s.cull_backfaces) c << " --cull";
  if (s.painter_sort != d.painter_sort) c << " --sort " << to_string(s.painter_sort);
  if (s.intersect != d.intersect) c << " --intersect " << to_string(s.intersect);
  if (s.shadows) c << " --shadows";
  if (s.aa != d.aa) c << " --aa " << to_string(s.aa) << " --samples " << s.samples;
  if (s.aa == AntiAliasing::jittered && s.aa_seed != d.aa_seed) c << " --aa-seed " << s.aa_seed;
  if (s.aa == AntiAliasing::foveated) {
    if (s.gaze) c << " --gaze " << s.gaze->x << "," << s.gaze->y;
    c << " --fovea " << s.fovea_degrees << " --fovea-ring " << s.fovea_ring_degrees;
  }
  if (s.texture_filter != d.texture_filter) c << " --filter " << to_string(s.texture_filter);
  if (!s.textures) c << " --no-texture";
  if (!s.normal_maps) c << " --no-normal-maps";
  if (s.near_plane) c << " --near " << float_text(*s.near_plane);
  if (s.far_plane) c << " --far " << float_text(*s.far_plane);
  if (!camera_file.empty()) c << " --camera " << quoted(camera_file);
  return c.str();
}

}  // namespace rlab::cli
