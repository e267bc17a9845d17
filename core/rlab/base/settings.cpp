#include <rlab/base/settings.h>

#include <array>
#include <cmath>
#include <utility>

namespace rlab {

namespace {

template <class E, size_t N>
using NameTable = std::array<std::pair<E, const char*>, N>;

constexpr NameTable<ShadingModel, 3> kShadingNames{{{ShadingModel::flat_color, "flat"},
                                                    {ShadingModel::lambert, "lambert"},
                                                    {ShadingModel::blinn_phong, "blinn-phong"}}};
constexpr NameTable<NormalMode, 3> kNormalNames{
    {{NormalMode::flat, "flat"}, {NormalMode::vertex, "vertex"}, {NormalMode::pixel, "pixel"}}};
constexpr NameTable<InsideTest, 2> kInsideNames{
    {{InsideTest::edge_function, "edge"}, {InsideTest::barycentric, "barycentric"}}};
constexpr NameTable<DepthFormat, 4> kDepthNames{{{DepthFormat::float32, "float32"},
                                                 {DepthFormat::unorm24, "unorm24"},
                                                 {DepthFormat::unorm16, "unorm16"},
                                                 {DepthFormat::float32_reversed, "reversed"}}};
constexpr NameTable<Interpolation, 2> kInterpNames{
    {{Interpolation::perspective, "perspective"}, {Interpolation::affine, "affine"}}};
constexpr NameTable<IntersectTest, 2> kIntersectNames{
    {{IntersectTest::moller, "moller"}, {IntersectTest::watertight, "watertight"}}};
constexpr NameTable<PainterSort, 3> kPainterSortNames{{{PainterSort::farthest, "far"},
                                                       {PainterSort::nearest, "near"},
                                                       {PainterSort::centroid, "centroid"}}};
constexpr NameTable<AntiAliasing, 6> kAntiAliasingNames{{{AntiAliasing::none, "none"},
                                                         {AntiAliasing::grid, "grid"},
                                                         {AntiAliasing::rotated, "rotated"},
                                                         {AntiAliasing::jittered, "jittered"},
                                                         {AntiAliasing::msaa, "msaa"},
                                                         {AntiAliasing::foveated, "foveated"}}};

constexpr NameTable<TextureFilter, 3> kTextureFilterNames{{{TextureFilter::nearest, "nearest"},
                                                          {TextureFilter::bilinear, "bilinear"},
                                                          {TextureFilter::trilinear, "trilinear"}}};

template <class E, size_t N>
const char* name_of(const NameTable<E, N>& table, E value) {
  for (auto& [v, name] : table)
    if (v == value) return name;
  return "?";
}

template <class E, size_t N>
Expected<E> parse(const NameTable<E, N>& table, const std::string& s, const char* what) {
  std::string allowed;
  for (auto& [v, name] : table) {
    if (s == name) return v;
    if (!allowed.empty()) allowed += '|';
    allowed += name;
  }
  return make_error(std::string(what) + ": unknown value '" + s + "' (expected " + allowed + ")");
}

bool finite_non_negative(Vec3 v) { return is_finite(v) && v.x >= 0 && v.y >= 0 && v.z >= 0; }

}  // namespace

const char* to_string(ShadingModel v) { return name_of(kShadingNames, v); }
const char* to_string(NormalMode v) { return name_of(kNormalNames, v); }
const char* to_string(InsideTest v) { return name_of(kInsideNames, v); }
const char* to_string(DepthFormat v) { return name_of(kDepthNames, v); }
const char* to_string(Interpolation v) { return name_of(kInterpNames, v); }
const char* to_string(IntersectTest v) { return name_of(kIntersectNames, v); }
const char* to_string(PainterSort v) { return name_of(kPainterSortNames, v); }
const char* to_string(AntiAliasing v) { return name_of(kAntiAliasingNames, v); }
const char* to_string(TextureFilter v) { return name_of(kTextureFilterNames, v); }
Expected<ShadingModel> parse_shading_model(const std::string& s) {
  return parse(kShadingNames, s, "--shading");
}
Expected<NormalMode> parse_normal_mode(const std::string& s) {
  return parse(kNormalNames, s, "--normals");
}
Expected<InsideTest> parse_inside_test(const std::string& s) {
  return parse(kInsideNames, s, "--inside");
}
Expected<DepthFormat> parse_depth_format(const std::string& s) {
  return parse(kDepthNames, s, "--depth");
}
Expected<Interpolation> parse_interpolation(const std::string& s) {
  return parse(kInterpNames, s, "--interp");
}
Expected<IntersectTest> parse_intersect_test(const std::string& s) {
  return parse(kIntersectNames, s, "--intersect");
}
Expected<AntiAliasing> parse_anti_aliasing(const std::string& s) {
  return parse(kAntiAliasingNames, s, "--aa");
}
Expected<TextureFilter> parse_texture_filter(const std::string& s) {
  return parse(kTextureFilterNames, s, "--filter");
}
Expected<PainterSort> parse_painter_sort(const std::string& s) {
  return parse(kPainterSortNames, s, "--sort");
}

bool depth_is_reversed(DepthFormat f) { return f == DepthFormat::float32_reversed; }

// none 1; foveated 16 (its fixed rates, sampling/foveated.h); every other pattern 4.
int natural_samples(AntiAliasing v) {
  if (v == AntiAliasing::none) return 1;
  return v == AntiAliasing::foveated ? 16 : 4;
}

Status validate(const RenderSettings& s) {
  auto range = [](const char* name, int v, int lo, int hi) -> Status {
    if (v < lo || v > hi)
      return make_error(std::string(name) + ": " + std::to_string(v) + " is out of range [" +
                        std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return ok_status();
  };
  if (auto st = range("--width", s.width, 1, kMaxResolution); !st) return st;
  if (auto st = range("--height", s.height, 1, kMaxResolution); !st) return st;
  if (auto st = range("--threads", s.threads, 0, kMaxThreads); !st) return st;
  if (auto st = range("--samples", s.samples, 1, kMaxSamples); !st) return st;
  int root = int(std::lround(std::sqrt(double(s.samples))));
  bool square = root * root == s.samples;
  if (s.aa == AntiAliasing::none && s.samples != 1)
    return make_error("--samples: " + std::to_string(s.samples) + " needs an --aa pattern (grid|rotated|jittered|msaa)");
  if ((s.aa == AntiAliasing::grid || s.aa == AntiAliasing::jittered) && !square)
    return make_error("--samples: " + std::to_string(s.samples) + " is not a square number (1, 4, 9, 16, 64, 256) as --aa " +
                      to_string(s.aa) + " needs");
  if (s.aa == AntiAliasing::rotated && s.samples != 4)
    return make_error("--samples: " + std::to_string(s.samples) + ": the rotated grid has exactly 4 samples (leave --samples out for 4)");
  if (s.aa == AntiAliasing::msaa && !square && s.samples != 4)
    return make_error("--samples: msaa takes 4 (rotated grid) or a square number");
  if (s.aa == AntiAliasing::foveated) {
    if (s.samples != 16)
      return make_error("--samples: foveated supersampling takes 16 (the fovea's 4 x 4 grid; 4 in the ring, 1 outside)");
    if (!(std::isfinite(s.fovea_degrees) && s.fovea_degrees >= 0.0f && s.fovea_degrees <= 180.0f))
      return make_error("--fovea: must be a finite number of degrees in [0, 180]");
    if (!(std::isfinite(s.fovea_ring_degrees) && s.fovea_ring_degrees >= s.fovea_degrees && s.fovea_ring_degrees <= 180.0f))
      return make_error("--fovea-ring: must be a finite number of degrees in [--fovea, 180]");
    if (s.gaze && !(std::isfinite(s.gaze->x) && std::isfinite(s.gaze->y)))
      return make_error("--gaze: must be two finite numbers (pixels)");
    if (s.shadows)
      return make_error("--aa foveated: --shadows is not supported (the foveated pass shades outside the ray caster)");
  }
  if (s.shininess && !(std::isfinite(*s.shininess) && *s.shininess >= 0 && *s.shininess <= 1e6f))
    return make_error("--shininess: must be a finite number in [0, 1e6]");
  if (s.specular && !finite_non_negative(*s.specular))
    return make_error("--specular: must be three finite non-negative numbers");
  if (s.diffuse && !finite_non_negative(*s.diffuse))
    return make_error("--diffuse: must be three finite non-negative numbers");
  if (s.ambient_color && !finite_non_negative(*s.ambient_color))
    return make_error("--ambient: must be three finite non-negative numbers");
  if (s.near_plane && !(std::isfinite(*s.near_plane) && *s.near_plane > 0))
    return make_error("--near: must be a finite number > 0");
  if (s.far_plane && !(std::isfinite(*s.far_plane) && *s.far_plane > 0))
    return make_error("--far: must be a finite number > 0");
  return ok_status();
}

}  // namespace rlab
