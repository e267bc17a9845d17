// Running the renderlab executable from a test.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace rlab::test {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string renderlab_binary() { return std::string(RLAB_BIN_DIR) + "/renderlab"; }

// Runs `renderlab <args>` through the shell (args are shell words), capturing both streams.
inline RunResult run_renderlab(const std::string& args) {
  static int counter = 0;
  auto err_path = std::filesystem::temp_directory_path() /
                  ("rlab_stderr_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::string command = renderlab_binary() + " " + args + " 2>" + err_path.string();
  RunResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.out.append(buffer.data(), n);
  int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_path);
  std::stringstream ss;
  ss << in.rdbuf();
  result.err = ss.str();
  std::filesystem::remove(err_path);
  return result;
}

inline size_t line_count(const std::string& s) {
  size_t lines = 0;
  for (char c : s) lines += c == '\n';
  return lines;
}

}  // namespace rlab::test
