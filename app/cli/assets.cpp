#include "assets.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <system_error>

namespace fs = std::filesystem;

namespace rlab::cli {

namespace {

bool has_models(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "models", ec);
}

fs::path executable_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// Lower rank = preferred extension for a model of a given name.
int extension_rank(const std::string& ext) {
  if (ext == ".glb") return 0;
  if (ext == ".gltf") return 1;
  if (ext == ".obj") return 2;
  return -1;
}

}  // namespace

std::optional<std::string> assets_dir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("RLAB_ASSETS"); env && *env) candidates.emplace_back(env);
  fs::path exe = executable_dir();
  if (!exe.empty()) {
    candidates.push_back(exe / ".." / ".." / "assets");
    candidates.push_back(exe / ".." / "share" / "renderlab" / "assets");
  }
#ifdef RLAB_SOURCE_ASSETS
  candidates.emplace_back(RLAB_SOURCE_ASSETS);
#endif
  for (const fs::path& dir : candidates)
    if (has_models(dir)) return fs::weakly_canonical(dir).string();
  return std::nullopt;
}

std::vector<AssetModel> asset_models() {
  std::optional<std::string> dir = assets_dir();
  if (!dir) return {};
  std::map<std::string, std::pair<int, std::string>> best;  // name -> (rank, path)
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(*dir) / "models", ec)) {
    int rank = extension_rank(e.path().extension().string());
    if (rank < 0) continue;
    std::string name = e.path().stem().string();
    auto it = best.find(name);
    if (it == best.end() || rank < it->second.first) best[name] = {rank, e.path().string()};
  }
  std::vector<AssetModel> models;
  for (const auto& [name, entry] : best) models.push_back({name, entry.second});
  return models;  // sorted by name (std::map)
}

std::optional<std::string> find_asset_model(const std::string& name) {
  for (const AssetModel& m : asset_models())
    if (m.name == name) return m.path;
  return std::nullopt;
}

}  // namespace rlab::cli
