// Helpers shared by the test suites.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

namespace rlab::test {

// ../shared/models is there for CI and developers, not for users: a test that needs it
// calls this and skips (with a message) when it is absent.
inline bool shared_models_available() {
  bool ok = std::filesystem::is_directory(RLAB_SHARED_MODELS);
  if (!ok) MESSAGE("skipped: " << RLAB_SHARED_MODELS << " is absent");
  return ok;
}
inline std::string shared_model(const std::string& file) {
  return std::string(RLAB_SHARED_MODELS) + "/" + file;
}

// A fresh, empty directory under the build tree's temp folder.
inline std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("rlab_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace rlab::test
