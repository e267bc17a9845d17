// `renderlab simplify` end to end: the OBJ (or .glb) it writes loads back with the triangle count its
// JSON claims; bad flags and meshes fail with one line and write nothing.
#include "../test_support.h"
#include "cli_support.h"

#include <rlab/scene/scene.h>
#include <rlab/scene/scene_io.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace rlab;
namespace fs = std::filesystem;

TEST_CASE("simplify writes an OBJ with the triangles its JSON reports") {
  auto dir = test::temp_dir("cli_simplify");
  auto r = test::run_renderlab("simplify spot --ratio 0.25 --samples 5000 --out " + (dir / "spot.obj").string() +
                               " --json " + (dir / "spot.json").string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir / "spot.json");
  nlohmann::json j = nlohmann::json::parse(in);
  auto source = load_scene_file(test::asset_model("spot.glb"));
  REQUIRE(source);
  size_t n = triangle_count(*source);
  CHECK(j["triangles_in"].get<size_t>() == n);
  size_t out = j["triangles_out"].get<size_t>();
  CHECK(out <= size_t(std::llround(0.25 * double(n))));
  CHECK(out + 4 >= size_t(std::llround(0.25 * double(n))));
  CHECK(j["simplify_ms"].get<double>() > 0);
  for (const char* key : {"error", "hausdorff", "mean_distance"}) {
    double v = j[key].get<double>();
    CHECK(std::isfinite(v));
    CHECK(v >= 0);
    CHECK(v < 0.1);  // of the diagonal
  }
  CHECK(j["mean_distance"].get<double>() <= j["hausdorff"].get<double>());
  // The OBJ (and its MTL) load back with that many triangles.
  CHECK(fs::exists(dir / "spot.mtl"));
  std::vector<std::string> warnings;
  auto back = load_scene_file((dir / "spot.obj").string(), &warnings);
  REQUIRE(back);
  CHECK(triangle_count(*back) == out);
  CHECK(warnings.empty());
}

TEST_CASE("simplify --out FILE.glb writes a binary glTF that loads back with those triangles") {
  auto dir = test::temp_dir("cli_simplify_glb");
  auto r = test::run_renderlab("simplify spot --ratio 0.25 --samples 2000 --out " + (dir / "spot.glb").string() +
                               " --json " + (dir / "spot.json").string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir / "spot.json");
  nlohmann::json j = nlohmann::json::parse(in);
  std::vector<std::string> warnings;
  auto back = load_scene_file((dir / "spot.glb").string(), &warnings);
  REQUIRE(back);
  CHECK(triangle_count(*back) == j["triangles_out"].get<size_t>());
  CHECK(warnings.empty());
  CHECK_FALSE(fs::exists(dir / "spot.mtl"));  // a .glb is one file
}

TEST_CASE("simplify: bad flags and meshes get one line and no file") {
  auto dir = test::temp_dir("cli_simplify_bad");
  std::string out = " --out " + (dir / "x.obj").string();
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  for (const Case& c : {Case{"simplify spot --ratio 0" + out, 2, "--ratio"},
                        Case{"simplify spot --ratio 1.5" + out, 2, "--ratio"},
                        Case{"simplify spot" + out, 2, "--ratio R, --target N or --error E"},
                        Case{"simplify spot --target 0" + out, 2, "--target"},
                        Case{"simplify spot --ratio 0.5 --out " + (dir / "x.ply").string(), 2, "only .obj"},
                        Case{"simplify no-such-mesh --ratio 0.5" + out, 1, "no-such-mesh"},
                        Case{"simplify spot --ratio 0.5 --bogus 1" + out, 2, "--bogus"}}) {
    auto r = test::run_renderlab(c.args);
    INFO(c.args << ": " << r.err);
    CHECK(r.exit_code == c.code);
    CHECK(test::line_count(r.err) == 1);
    CHECK(r.err.find(c.message) != std::string::npos);
  }
  CHECK(fs::is_empty(dir));
}
