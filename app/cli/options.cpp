#include "options.h"

#include <rlab/base/render.h>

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
      {"--inside", "edge|barycentric", "inside test: edge functions (top-left rule) or the lecture's barycentric formula", false,
       [](O& o, S v) { return assign(parse_inside_test(v), o.settings.inside); }},
      {"--depth", "float32|unorm24|unorm16|reversed", "depth buffer format; default float32", false,
       [](O& o, S v) { return assign(parse_depth_format(v), o.settings.depth); }},
      {"--interp", "perspective|affine", "attribute interpolation; default perspective", false,
       [](O& o, S v) { return assign(parse_interpolation(v), o.settings.interpolation); }},
      {"--cull", nullptr, "cull back faces (off by default: both faces are drawn)", false,
       [](O& o, S) { o.settings.cull_backfaces = true; return ok_status(); }},
      {"--sort", "far|near|centroid", "painter: sort key, the farthest vertex, the nearest vertex or the centroid", false,
       [](O& o, S v) { return assign(parse_painter_sort(v), o.settings.painter_sort); }},
      {"--intersect", "moller|watertight", "ray casters: Moller-Trumbore or the watertight test (Woop et al. 2013)", false,
       [](O& o, S v) { return assign(parse_intersect_test(v), o.settings.intersect); }},
      {"--shadows", nullptr, "ray casters: shadow rays toward every light (the rasterizers show no shadows)", false,
       [](O& o, S) { o.settings.shadows = true; return ok_status(); }},
      {"--aa", "none|grid|rotated|jittered|msaa", "anti-aliasing pattern (supersampling, or msaa: shade once per pixel)", false,
       [](O& o, S v) { return assign(parse_anti_aliasing(v), o.settings.aa); }},
      {"--samples", "N", "samples per pixel, 1..256 (a square for grid and jittered, 4 for rotated; --algo gl --aa msaa: the GPU's counts, 4 on llvmpipe)", false,
       [](O& o, S v) { return assign(parse_int("--samples", v), o.settings.samples); }},
      {"--aa-seed", "N", "seed of the jittered pattern", false,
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
      {"--threads", "N", "worker threads, 0 = all cores (the output is identical for any N)", false,
       [](O& o, S v) { return assign(parse_int("--threads", v), o.settings.threads); }},
      {"--frames", "N", "render N times and report the median frame time; default 1", false,
       set_frames},
      {"--out", "DIR", "output folder for color.png, depth.pfm, depth.png, ids.u32, render.json; default out", false,
       [](O& o, S v) { o.out_dir = v; return ok_status(); }},
      {"--screenshot", "FILE", "window: save a screenshot of the window to FILE (PNG)", true,
       [](O& o, S v) { o.screenshot = v; return ok_status(); }},
      {"--turntable", nullptr, "window: orbit the camera continuously (frame-rate demos)", true,
       [](O& o, S) { o.turntable = true; return ok_status(); }},
      {"--inspect", "X,Y", "window: pin pixel (X, Y) in the pixel inspector and its sample view", true,
       set_inspect},
      {"--error-vs-reference", nullptr, "window: start with `error vs reference` on (RMSE/PSNR against the 16x16-grid z-buffer)", true,
       [](O& o, S) { o.error_vs_reference = true; return ok_status(); }},
      {"--photosphere", nullptr, "window: view A the scene, view B its photosphere captured at the camera, and their difference", true,
       [](O& o, S) { o.photosphere = true; return ok_status(); }},
      {"--panorama", "FILE", "window: the photosphere view looks around inside FILE (equirectangular PNG, JPEG or .hdr)", true,
       [](O& o, S v) { o.photosphere = true; o.panorama = v; return ok_status(); }},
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
  }
  if (Status st = validate(options.settings); !st) return make_error(st.error());
  if (window && options.quit_after_frames < -1)
    return make_error("--quit-after-frames: must be >= 0");
  return options;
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
  if (s.texture_filter != d.texture_filter) c << " --filter " << to_string(s.texture_filter);
  if (!s.textures) c << " --no-texture";
  if (!s.normal_maps) c << " --no-normal-maps";
  if (s.near_plane) c << " --near " << float_text(*s.near_plane);
  if (s.far_plane) c << " --far " << float_text(*s.far_plane);
  if (!camera_file.empty()) c << " --camera " << quoted(camera_file);
  return c.str();
}

}  // namespace rlab::cli
