// Command-line flags of `renderlab` and `renderlab render`, parsed into RenderSettings (the
// one settings struct) plus what only the command line has (scene, output, frames).
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/settings.h>

#include <optional>
#include <string>
#include <vector>

namespace rlab::cli {

struct RenderOptions {
  std::string scene;               // built-in name or file; empty: the default scene
  RenderSettings settings;
  std::string camera_file;         // --camera render.json
  int frames = 1;                  // --frames N: median of N renders
  std::string out_dir = "out";     // --out DIR
  std::string lab;                 // --lab NN: the lab's readable path instead of --algo
  std::string implementation = "student";  // --impl: the lab functions' implementation
  // Levels of detail (core/rlab/simplify/lod.h): lod "" off, "auto" by pixel error, or a
  // level index for every object; frame_budget_ms > 0: the budget mode (implies lod).
  std::string lod;                 // --lod auto|N
  double lod_error_px = 1.0;       // --lod-error PIXELS
  double frame_budget_ms = 0;      // --frame-budget MS
  // The window only:
  std::string screenshot;          // --screenshot FILE
  int quit_after_frames = -1;      // --quit-after-frames N
  bool turntable = false;          // --turntable
  int step = -1;                   // --step K: painters' step-through at K triangles drawn
  int inspect_x = -1, inspect_y = -1;  // --inspect X,Y
  bool error_vs_reference = false;     // --error-vs-reference
  bool photosphere = false;            // --photosphere (or --panorama FILE)
  std::string panorama;                // --panorama FILE
  std::string moviesphere;             // --moviesphere rig|turned
};

inline constexpr int kMaxFrames = 10000;

// Parses args (without the program and subcommand names). `window` accepts the window-only
// flags. Errors name the flag and the problem, e.g. "--width: 'abc' is not an integer".
Expected<RenderOptions> parse_options(const std::vector<std::string>& args, bool window);

// The flags table as help text, one flag a line; window_only: only the window's own flags.
std::string flags_help(bool window, bool window_only = false);

// The `renderlab render ...` command line that reproduces settings on scene (for the app's
// "copy command line" button and for render.json).
std::string command_line(const std::string& scene, const RenderSettings& settings,
                         const std::string& camera_file = "");

// Parsing helpers shared with the bench cases.
Expected<int> parse_int(const std::string& flag, const std::string& text);
Expected<float> parse_float(const std::string& flag, const std::string& text);
Expected<Vec3> parse_vec3(const std::string& flag, const std::string& text);

}  // namespace rlab::cli
