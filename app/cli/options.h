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
  // Post-rendering warp (core/rlab/warp): render at --warp-from's camera with the overscan
  // margin, warp to --camera's (or the scene's) view.
  std::string warp_from;           // --warp-from render.json: camera A
  std::string warp;                // --warp rotation|depth (rotation when only --warp-from is given)
  float overscan = 0.1f;           // --overscan F: fraction of the width / height added on each side
  bool warp_fill = false;          // --warp-fill: the depth warp fills its holes
  bool compare = false;            // --compare: a fresh render at the target view, and the errors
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
  std::string latency;                 // --latency TRACE (built-in, FILE.csv or mouse)
  std::string latency_warp;            // --latency-warp none|rotation|depth
  std::string latency_predict;         // --latency-predict none|velocity|acceleration|filter
  std::string moviesphere;             // --moviesphere rig|turned
  bool speed_chart = false;            // --speed-chart
  std::vector<std::string> given;      // the flags on the command line, in order (names only)
};

inline constexpr int kMaxFrames = 10000;

// Parses args (without the program and subcommand names). `window` accepts the window-only
// flags. Errors name the flag and the problem, e.g. "--width: 'abc' is not an integer".
Expected<RenderOptions> parse_options(const std::vector<std::string>& args, bool window);

// One line per flag given that the chosen algorithm does not use (--shadows with the
// z-buffer, --sort with a ray caster, ...), for the CLI to print as warnings: the flag is
// accepted (the app's command lines carry every setting) but would otherwise be ignored
// silently. Empty with --lab (a lab's readable path picks its own algorithm).
std::vector<std::string> unused_flag_warnings(const RenderOptions& options);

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
