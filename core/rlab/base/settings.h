// Every user-visible render setting, with its default, in one struct. The app binds its
// widgets to these fields, the CLI parses flags into them (app/cli/options.cpp), render.json
// records them. Nothing else carries state between frames.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/math.h>
#include <rlab/image/image.h>

#include <optional>
#include <string>
#include <vector>

namespace rlab {

enum class ShadingModel { flat_color, lambert, blinn_phong };
enum class NormalMode { flat, vertex, pixel };  // flat, Gouraud (per vertex), per pixel
enum class InsideTest { edge_function, barycentric };  // barycentric = the lecture's formula
enum class DepthFormat { float32, unorm24, unorm16, float32_reversed };
enum class Interpolation { perspective, affine };
enum class IntersectTest { moller, watertight };  // ray casters: Moller-Trumbore or Woop et al. 2013
enum class PainterSort { farthest, nearest, centroid };  // painter's sort key: --sort far|near|centroid
// Anti-aliasing: supersampling with an n x n ordered grid, the 4-sample rotated grid or a
// jittered stratified grid (every sample shaded), or multisampling (coverage and depth per
// sample, shading once per pixel and triangle), or foveated: variable-rate supersampling by
// eccentricity from a gaze point (16 / 4 / 1 samples a pixel; sampling/foveated.h).
enum class AntiAliasing { none, grid, rotated, jittered, msaa, foveated };
// Texture minification/magnification filter (texture.h): nearest texel, bilinear on the
// full-size image (GL_LINEAR), or trilinear between mip levels (GL_LINEAR_MIPMAP_LINEAR).
enum class TextureFilter { nearest, bilinear, trilinear };

struct RenderSettings {
  std::string algorithm = "zbuffer";
  int width = 960;
  int height = 540;

  ShadingModel shading = ShadingModel::blinn_phong;
  bool ambient = true;  // add L_a
  NormalMode normals = NormalMode::pixel;
  InsideTest inside = InsideTest::edge_function;
  DepthFormat depth = DepthFormat::float32;
  Interpolation interpolation = Interpolation::perspective;
  bool cull_backfaces = false;
  IntersectTest intersect = IntersectTest::watertight;  // ray casters only
  bool shadows = false;  // ray casters only: shadow rays toward every light
  PainterSort painter_sort = PainterSort::farthest;  // painter only: camera-space depth of the farthest / nearest vertex or the centroid

  // Overrides of the scene's own values (unset: keep the scene's).
  std::optional<float> shininess;       // x for every material
  std::optional<Vec3> specular;         // s for every material
  std::optional<Vec3> diffuse;          // d for every material
  std::optional<Vec3> ambient_color;    // L_a
  std::optional<float> near_plane;
  std::optional<float> far_plane;

  AntiAliasing aa = AntiAliasing::none;
  int samples = 1;         // samples per pixel (a square number for grid / jittered); see natural_samples
  uint32_t aa_seed = 1;    // jittered pattern seed
  // Foveated supersampling (aa foveated, samples 16; sampling/foveated.h): the gaze point in
  // pixels (unset: the image centre) and the angular radii, in degrees from the gaze ray, of
  // the fovea (16 samples a pixel, the 4 x 4 grid) and of the ring around it (4 samples, the
  // rotated grid); beyond the ring one sample at the pixel centre.
  std::optional<Vec2> gaze;
  float fovea_degrees = 5.0f;
  float fovea_ring_degrees = 10.0f;

  bool textures = true;  // false: materials use their flat colour (--no-texture)
  bool normal_maps = true;  // false: normal and bump maps off, colour textures kept (--no-normal-maps)
  TextureFilter texture_filter = TextureFilter::trilinear;

  int threads = 0;  // 0: every core. Output is identical for any value.

  // Per-pixel diagnostic maps that cost a pass of their own (the painters' overdraw map).
  // Benchmarks turn them off to time the algorithm itself; the counters stay.
  bool diagnostic_maps = true;

  // Set by the supersampling driver for each pass, never by users: the sample position
  // relative to the pixel centre (pixels, in [-0.5, 0.5)), whether to shade (false:
  // visibility only: ids, bary, depth), and the texture footprint of a sample in pixels
  // (1 / sqrt(N) for N samples a pixel: each pass shades one of N samples, whose spacing
  // is 1 / sqrt(N) of a pixel, so trilinear filtering reads the finer level that spacing
  // calls for; the box filter then averages them).
  Vec2 subpixel_offset{0.0f};
  bool shade = true;
  float footprint_scale = 1.0f;
  // Set by foveated supersampling for the passes only the fovea or the ring read, never by
  // users: the pixels the pass will be read at (a rectangle, bounds inclusive). A renderer
  // may compute only those and give the rest the background's ids, bary and depth (the ray
  // casters trace no ray there, the z-buffer clamps the triangles' pixel boxes to it); inside
  // it the frame is the full frame's, bit for bit.
  struct PixelRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  };
  std::optional<PixelRect> only_pixels;
};

inline constexpr int kMaxSamples = 256;  // 16 x 16, the reference

inline constexpr int kMaxResolution = kMaxImageSide;  // per side
inline constexpr int kMaxThreads = 256;

// Name <-> enum, for flags, render.json and the app's combo boxes.
const char* to_string(ShadingModel v);
const char* to_string(NormalMode v);
const char* to_string(InsideTest v);
const char* to_string(DepthFormat v);
const char* to_string(Interpolation v);
const char* to_string(IntersectTest v);
const char* to_string(PainterSort v);
const char* to_string(AntiAliasing v);
// A pattern's natural sample count, what `--aa PATTERN` alone gives: 4 for every pattern
// (grid 2x2, the rotated grid's 4, jittered 2x2 strata, msaa 4x as GPUs default to),
// so the patterns compare at the same cost; 1 for none.
int natural_samples(AntiAliasing v);
const char* to_string(TextureFilter v);
Expected<ShadingModel> parse_shading_model(const std::string& s);
Expected<NormalMode> parse_normal_mode(const std::string& s);
Expected<InsideTest> parse_inside_test(const std::string& s);
Expected<DepthFormat> parse_depth_format(const std::string& s);
Expected<Interpolation> parse_interpolation(const std::string& s);
Expected<IntersectTest> parse_intersect_test(const std::string& s);
Expected<PainterSort> parse_painter_sort(const std::string& s);
Expected<AntiAliasing> parse_anti_aliasing(const std::string& s);
Expected<TextureFilter> parse_texture_filter(const std::string& s);

bool depth_is_reversed(DepthFormat f);

// The unorm depth formats store round(d * (2^bits - 1)) (OpenGL's conversion of window
// depth d in [0, 1]): this is 2^bits - 1 (unorm24: 16777215, unorm16: 65535; exact in a
// float), and 1 for the float formats, which store d itself.
constexpr float depth_scale(DepthFormat f) {
  return f == DepthFormat::unorm24   ? float((1u << 24) - 1)
         : f == DepthFormat::unorm16 ? float((1u << 16) - 1)
                                     : 1.0f;
}

// Range checks on every field; the message names the setting and the allowed range.
Status validate(const RenderSettings& settings);

}  // namespace rlab
