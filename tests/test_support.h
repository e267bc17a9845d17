// Helpers shared by the test suites.
#pragma once

#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

namespace rlab::test {

// The course's meshes, shipped in the repository (assets/models, see assets/README.md).
// A missing file is a failure, not a skip: every clone has them.
inline std::string asset_model(const std::string& file) {
  std::string path = std::string(RLAB_SOURCE_DIR) + "/assets/models/" + file;
  REQUIRE_MESSAGE(std::filesystem::exists(path), path << " is missing from assets/models");
  return path;
}

// A test case that cannot run here (no GL context, say) calls skip() and returns. The case
// is then reported as skipped, never as passed: test_main.cpp's main() prints the reason and,
// when every case it ran was skipped (ctest runs one case per process), exits with
// kSkipExitCode, which CMake declares as the suites' SKIP_RETURN_CODE.
inline constexpr int kSkipExitCode = 77;
void skip(const std::string& reason);

// A fresh, empty directory under the system's temp folder, one per process (two test runs at
// once, from two build trees, never share one).
inline std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("rlab_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace rlab::test

// `RLAB_SKIP_UNLESS(gpu_available(), "no GL context")` at the top of a test case.
#define RLAB_SKIP_UNLESS(condition, reason) \
  do {                                      \
    if (!(condition)) {                     \
      ::rlab::test::skip(reason);           \
      return;                               \
    }                                       \
  } while (false)
