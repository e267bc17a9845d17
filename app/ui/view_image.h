// CPU-side pictures for the views: a Frame's colour encoded to sRGB, its depth buffer
// through a colour map, and the amplified difference of two frames. No OpenGL here: the
// results are 8-bit RGB images (row 0 at the top) that gl_texture uploads as they are.
//
// Numeric contract:
// - Colour views: each linear channel through rlab::encode_srgb8 (IEC 61966-2-1), so a
//   texture holds display codes and no GL_FRAMEBUFFER_SRGB conversion is applied anywhere.
// - Depth views: value v per pixel is either the stored window depth d in [0, 1]
//   (non-linear: 1/w-affine, most of [0, 1] is spent near the near plane) or the eye-space
//   distance w = eye_depth_from_window(d) (linear). t = (v - lo) / (hi - lo) clamped to
//   [0, 1] goes through the colour map; background pixels (d == Frame::depth_clear) get a
//   grey 8x8 checkerboard so "nothing drawn" never looks like a depth value.
// - Difference view: per channel |A8 - B8| (sRGB codes) times the amplification, clamped
//   to 255. A pixel differs when any channel differs by more than the tolerance (in codes).
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/frame.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rlab::ui {

struct Rgb8Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // 3 bytes per pixel, row 0 at the top
  bool empty() const { return rgb.empty(); }
};

enum class ColorMap { grey, inverted_grey, viridis, turbo };
inline constexpr const char* kColorMapNames[] = {"grey (near dark)", "grey (near bright)",
                                                 "viridis", "turbo"};

enum class DepthRangeMode { automatic, full, manual };  // covered pixels | [0,1] or [n,f] | user

struct DepthViewOptions {
  bool linear = false;  // false: stored window depth d; true: eye-space distance w
  ColorMap map = ColorMap::turbo;
  DepthRangeMode range = DepthRangeMode::automatic;
  float manual_lo = 0.0f;  // in the units of the chosen space (d or eye units)
  float manual_hi = 1.0f;
};

struct DepthStats {
  float lo = 0.0f, hi = 1.0f;  // min / max of v over covered pixels
  uint64_t covered = 0;
};

// Display-code RGB in [0,1] of the map at t in [0,1].
Vec3 color_map(ColorMap map, float t);

// The value shown for a stored depth: d itself, or the eye distance.
float depth_view_value(float d, const Camera& camera, bool reversed, bool linear);

DepthStats depth_stats(const Frame& frame, const Camera& camera, bool linear);

// The range [lo, hi] the options select for this frame (hi > lo guaranteed).
void depth_view_range(const DepthViewOptions& options, const DepthStats& stats,
                      const Camera& camera, float* lo, float* hi);

Rgb8Image encode_color(const ColorImage& image);
Rgb8Image colorize_depth(const Frame& frame, const Camera& camera, const DepthViewOptions& options,
                         float lo, float hi);

struct DiffResult {
  Rgb8Image image;
  uint64_t compared = 0;      // pixels compared (both frames the same size)
  uint64_t differing = 0;     // colour differs by more than the tolerance
  uint64_t id_mismatch = 0;   // triangle ids differ (coverage included)
  uint64_t coverage_mismatch = 0;  // background in one, geometry in the other
  int max_code_diff = 0;      // largest per-channel difference in sRGB codes
  std::string error;          // e.g. the sizes differ
};

// mark_ids: paint pixels whose triangle ids differ in magenta (over the amplified diff).
DiffResult diff_frames(const Frame& a, const Frame& b, float amplify, int tolerance, bool mark_ids);

// The image as displayed, for a per-view PNG screenshot.
inline Rgb8Image blank_image(int w, int h) { return {w, h, std::vector<uint8_t>(size_t(w) * size_t(h) * 3, 0)}; }

}  // namespace rlab::ui
