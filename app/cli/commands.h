// The subcommands of the renderlab executable.
#pragma once

#include <string>
#include <vector>

namespace rlab::cli {

int run_render(const std::vector<std::string>& args);  // renderlab render
int run_scenes(const std::vector<std::string>& args);  // renderlab scenes
int run_bench(const std::vector<std::string>& args);   // renderlab bench
int run_pano(const std::vector<std::string>& args);          // renderlab pano
int run_pano_convert(const std::vector<std::string>& args);  // renderlab pano-convert
int run_capture(const std::vector<std::string>& args);       // renderlab capture
int run_simplify(const std::vector<std::string>& args);      // renderlab simplify
int run_latency(const std::vector<std::string>& args);       // renderlab latency
int run_window(const std::vector<std::string>& args);  // renderlab (no subcommand)

// One line on stderr, "renderlab: error: ...".
void print_error(const std::string& message);

}  // namespace rlab::cli
