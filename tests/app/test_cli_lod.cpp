// `renderlab render --lod`: render.json's lod block against the chain's definition (a fixed
// level draws that level's share of the triangles; auto at 0 px draws everything; an
// impossible budget falls back to the coarsest level and says so); bad flags get one line.
#include "../test_support.h"
#include "cli_support.h"

#include <nlohmann/json.hpp>

#include <fstream>

using namespace rlab;

namespace {
nlohmann::json render_lod(const std::string& flags, const std::string& name) {
  auto dir = test::temp_dir(name);
  auto r = test::run_renderlab("render --scene spot --width 96 --height 54 --threads 1 " + flags + " --out " + dir.string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir / "render.json");
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("render --lod N draws level N's triangles; --lod auto --lod-error 0 draws all") {
  nlohmann::json j = render_lod("--lod 2", "cli_lod_fixed");
  const nlohmann::json& lod = j["lod"];
  const double full = lod["triangles_full"].get<double>();
  CHECK(lod["mode"] == "level 2");
  CHECK(lod["levels"] == nlohmann::json::array({2}));
  CHECK(lod["triangles_drawn"].get<double>() == doctest::Approx(0.25 * full).epsilon(0.01));
  CHECK(lod["chain_build_ms"].get<double>() > 0);
  CHECK(lod["median_select_ms"].get<double>() >= 0);
  nlohmann::json a = render_lod("--lod auto --lod-error 0", "cli_lod_auto0")["lod"];
  CHECK(a["triangles_drawn"] == a["triangles_full"]);
  CHECK(a["max_error_px"].get<double>() == 0);
}

TEST_CASE("render --frame-budget below any frame: the coarsest level, over_budget") {
  nlohmann::json lod = render_lod("--frame-budget 0.001", "cli_lod_budget")["lod"];
  CHECK(lod["mode"] == "budget");
  CHECK(lod["over_budget"] == true);
  CHECK(lod["levels"] == nlohmann::json::array({9}));  // the coarsest of the 10 levels
  CHECK(lod["cost_model"]["ms_per_triangle"].get<double>() >= 0);
}

TEST_CASE("render --lod: bad values get one line and exit 2") {
  for (const char* flags : {"--lod 10", "--lod fine", "--lod-error -1", "--frame-budget 0", "--frame-budget abc"}) {
    auto r = test::run_renderlab(std::string("render --scene spot ") + flags + " --out " +
                                 test::temp_dir("cli_lod_bad").string());
    CAPTURE(flags);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(std::string(flags).substr(0, std::string(flags).find(' '))) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}
