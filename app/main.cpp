// renderlab: the interactive rendering lab. No subcommand opens the window.
#include "cli/commands.h"
#include "cli/options.h"

#include <framework/grader.h>
#include <rlab/base/render.h>

#include <malloc.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

void print_help() {
  std::printf(
      "renderlab: an interactive rendering lab (visibility, rasterization, ray casting, shading)\n\n"
      "usage:\n"
      "  renderlab [options]            open the lab window on a scene (default: the showcase)\n"
      "  renderlab render [options]     render headless to files (see renderlab render --help)\n"
      "  renderlab scenes               list the built-in scenes\n"
      "  renderlab bench [CASE] [...]   run a benchmark (renderlab bench lists the cases)\n"
      "  renderlab pano [options]       look around inside a panorama (equirectangular or cube map)\n"
      "  renderlab pano-convert ...     equirectangular <-> cube map\n"
      "  renderlab capture [options]    a photosphere of a scene: ray cast, or stitched from a rig of views\n"
      "  renderlab simplify MESH ...    quadric-error simplification to an OBJ (renderlab simplify --help)\n"
      "  renderlab latency [options]    motion-to-photon latency, prediction and VWG sync over a head trace\n"
      "  renderlab grade [options]      grade the labs (--lab NN|all --impl student|reference|mutant:NAME\n"
      "                                 --tests visible|all --out results.json --timeout S; labs/README.md)\n\n"
      "algorithms (--algo):\n");
  for (const rlab::AlgorithmInfo& a : rlab::algorithms()) std::printf("  %-16s %s\n", a.name, a.description);
  std::printf("  %-16s %s\n", "gl", "the GPU reference: OpenGL (Mesa), the same formulas in GLSL");
  std::printf("\nwindow options (the window also takes every render option):\n%s",
              rlab::cli::flags_help(true, true).c_str());
  std::printf("\nrun `renderlab render --help` for every render option.\n");
}

}  // namespace

int main(int argc, char** argv) {
  // Keep freed memory in the process: a frame's buffers (tens of MB) are then reused by the
  // next frame instead of being unmapped and faulted in again, which cost as much as the
  // render itself (measured: 180 -> 42 ms CPU per bunny frame at 1280x720).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
    print_help();
    return 0;
  }
  if (!args.empty() && args[0].rfind("-", 0) != 0) {
    std::string command = args[0];
    std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "render") return rlab::cli::run_render(rest);
    if (command == "scenes") return rlab::cli::run_scenes(rest);
    if (command == "bench") return rlab::cli::run_bench(rest);
    if (command == "pano") return rlab::cli::run_pano(rest);
    if (command == "pano-convert") return rlab::cli::run_pano_convert(rest);
    if (command == "capture") return rlab::cli::run_capture(rest);
    if (command == "simplify") return rlab::cli::run_simplify(rest);
    if (command == "latency") return rlab::cli::run_latency(rest);
    if (command == "grade") return rlab::labs::run_grade(rest);
    if (command == "lab-test") return rlab::labs::run_lab_test(rest);
    rlab::cli::print_error("'" + command + "' is not a command (render, scenes, bench, grade, pano, pano-convert, capture, simplify, latency; see --help)");
    return 2;
  }
  return rlab::cli::run_window(args);
}
