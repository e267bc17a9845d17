// `renderlab bench lod` end to end on the smallest course mesh: both collapse orders run and
// write their rows; a bad --order gets one line.
#include "../test_support.h"
#include "cli_support.h"

#include <fstream>
#include <sstream>

using namespace rlab;
namespace fs = std::filesystem;

TEST_CASE("bench lod: --order heap and passes both write suzanne's rows, on the asked counts") {
  for (const char* order : {"passes", "heap"}) {
    auto dir = test::temp_dir(std::string("cli_bench_lod_") + order);
    auto r = test::run_renderlab(std::string("bench lod --meshes suzanne --ratios 0.5 --runs 1 --views 1 --width 32 "
                                             "--height 18 --samples 500 --order ") +
                                 order + " --out " + dir.string());
    INFO(order << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    std::ifstream csv(dir / "lod.csv");
    REQUIRE(csv);
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    // mesh,ratio,method,triangles_in,triangles_out,...: half of the input, less at most one
    // collapse's worth (simplify.h).
    std::stringstream ss(row);
    std::string mesh, ratio, method, in, out;
    std::getline(ss, mesh, ','), std::getline(ss, ratio, ','), std::getline(ss, method, ',');
    std::getline(ss, in, ','), std::getline(ss, out, ',');
    CHECK(mesh == "suzanne");
    CHECK(method == "ours");
    long n = std::stol(in), m = std::stol(out);
    CHECK(m <= (n + 1) / 2);
    CHECK(m + 4 >= n / 2);
  }
}

TEST_CASE("bench lod: a bad --order gets one line") {
  auto r = test::run_renderlab("bench lod --order fastest --out " + test::temp_dir("cli_bench_lod_bad").string());
  CHECK(r.exit_code == 2);
  CHECK(test::line_count(r.err) == 1);
  CHECK(r.err.find("--order") != std::string::npos);
}
