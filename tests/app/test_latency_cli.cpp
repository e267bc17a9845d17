// `renderlab latency` end to end: the JSON's settings, summary and per-frame records, the
// per-frame CSV, the PNG charts, --sweep's table, a measured render cost, and bad input
// (a broken CSV trace, a bad flag) as one line on stderr with nothing written.
#include "../test_support.h"
#include "cli_support.h"

#include <rlab/image/image.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace rlab;
namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("latency --json: settings, summary statistics and per-frame records whose stages sum to the latency") {
  auto dir = test::temp_dir("latency_json");
  auto r = test::run_renderlab("latency --trace fast-yaw --tracker-hz 1000 --tracker-delay 2 --render-ms 5 --display-hz 90 "
                               "--predict velocity --horizon auto --duration 2 --json " + (dir / "l.json").string() +
                               " --csv " + (dir / "l.csv").string() + " --charts " + (dir / "charts").string());
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("latency_ms  mean") != std::string::npos);
  auto j = read_json(dir / "l.json");
  CHECK(j["renderlab"] == "latency");
  CHECK(j["trace"] == "fast-yaw");
  CHECK(j["settings"]["display"]["refresh_hz"] == 90.0);
  CHECK(j["settings"]["vwg"]["synchronized"] == true);
  CHECK(j["settings"]["prediction"]["predictor"] == "velocity");
  CHECK(j["settings"]["prediction"]["horizon"] == "auto");
  for (const char* key : {"latency_ms", "error_deg"})
    for (const char* stat : {"mean", "p50", "p99", "max"}) {
      CAPTURE(key);
      CAPTURE(stat);
      CHECK(j["summary"][key][stat].is_number());
    }
  for (const char* key : {"stale_snapshots", "repeated_frames", "repeated_snapshots", "dropped_frames", "judder_deg"})
    CHECK(j["summary"][key].is_number());
  const auto& frames = j["frames"];
  REQUIRE(frames.size() == j["summary"]["refreshes"].get<size_t>());
  REQUIRE(frames.size() > 170);  // 2 s at 90 Hz, less the first two refreshes
  // The hand-computed first frame (tests/test_latency.cpp): rendered at vsync 1 from the
  // 9 ms sample, seen at 2.5 refreshes: 27.778 - 9 = 18.778 ms.
  CHECK(frames[0]["latency_ms"].get<double>() == doctest::Approx(18.7778).epsilon(1e-5));
  CHECK(frames[0]["sample_s"].get<double>() == doctest::Approx(0.009));
  double max_latency = 0;
  for (const auto& f : frames) {
    const auto& st = f["stages_ms"];
    const double sum = st["tracker_delay"].get<double>() + st["vwg_wait"].get<double>() + st["render"].get<double>() +
                       st["vsync_wait"].get<double>() + st["scanout"].get<double>();
    CHECK(sum == doctest::Approx(f["latency_ms"].get<double>()).epsilon(1e-9));
    CHECK(f["shown"].size() == 4);
    max_latency = std::max(max_latency, f["latency_ms"].get<double>());
  }
  CHECK(j["summary"]["latency_ms"]["max"].get<double>() == max_latency);
  // The CSV: a header and one line per frame.
  std::ifstream csv(dir / "l.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header.rfind("refresh,frame,repeated,photon_s,sample_s,latency_ms", 0) == 0);
  size_t lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  CHECK(lines == frames.size());
  // The charts decode as PNGs.
  for (const char* name : {"error_vs_horizon.png", "latency_stages.png", "timeline.png", "error_timeline.png"}) {
    int w = 0, h = 0;
    CAPTURE(name);
    auto png = read_png_rgb8((dir / "charts" / name).string(), &w, &h);
    REQUIRE(png.ok());
    CHECK(w == 900);
    CHECK(h == 520);
  }
}

TEST_CASE("latency: a free-running VWG under the render rate has stale snapshots, a synchronised one none") {
  auto dir = test::temp_dir("latency_vwg");
  auto a = test::run_renderlab("latency --trace slow-pan --vwg-hz 30 --duration 1 --json " + (dir / "a.json").string());
  auto b = test::run_renderlab("latency --trace slow-pan --vwg-hz sync --duration 1 --json " + (dir / "b.json").string());
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  // 30 Hz under 90 Hz: two renders in three reuse the last snapshot (tests/test_latency.cpp).
  auto ja = read_json(dir / "a.json"), jb = read_json(dir / "b.json");
  const int renders = ja["summary"]["renders"];
  CHECK(ja["summary"]["stale_snapshots"].get<int>() >= renders * 2 / 3 - 1);
  CHECK(jb["summary"]["stale_snapshots"] == 0);
  CHECK(ja["settings"]["vwg"]["rate_hz"] == 30.0);
}

TEST_CASE("latency --sweep prints error against horizon for every trace and predictor") {
  auto r = test::run_renderlab("latency --sweep --duration 1");
  REQUIRE(r.exit_code == 0);
  CHECK(test::line_count(r.out) == 2 + 4 * 4);  // title, header, 4 traces x 4 predictors
  CHECK(r.out.find("quick-turns   acceleration") != std::string::npos);
}

TEST_CASE("latency --algo measures the render cost through the render path") {
  auto dir = test::temp_dir("latency_algo");
  auto r = test::run_renderlab("latency --algo zbuffer --scene cycle --width 64 --height 36 --frames 2 --duration 0.5 --json " +
                               (dir / "m.json").string());
  REQUIRE(r.exit_code == 0);
  auto j = read_json(dir / "m.json");
  CHECK(j["settings"]["render_ms_source"].get<std::string>().rfind("measured: zbuffer on cycle at 64x36", 0) == 0);
  CHECK(j["settings"]["render_ms"].get<double>() > 0);
  CHECK(j["frames"][0]["stages_ms"]["render"].get<double>() == doctest::Approx(j["settings"]["render_ms"].get<double>()));
}

TEST_CASE("latency: a broken CSV trace or a bad flag is one line on stderr, and nothing is written") {
  auto dir = test::temp_dir("latency_bad");
  const fs::path csv = dir / "head.csv";
  std::ofstream(csv) << "t,w,x,y,z\n0,1,0,0,0\n0.01,1,0,0,x\n0.02,1,0,0,0\n";
  auto r = test::run_renderlab("latency --trace " + csv.string() + " --json " + (dir / "out.json").string());
  CHECK(r.exit_code == 1);
  CHECK(r.err == "renderlab: error: " + csv.string() + ": line 3: column 5 'x' is not a number\n");
  CHECK(!fs::exists(dir / "out.json"));

  std::ofstream(csv) << "0,1,0,0,0\n0.01,1,0,0,0\n0.005,1,0,0,0\n";
  r = test::run_renderlab("latency --trace " + csv.string());
  CHECK(r.exit_code == 1);
  CHECK(r.err == "renderlab: error: " + csv.string() + ": line 3: time 0.005 s is not after the previous sample's 0.01 s\n");

  for (const char* args : {"--display-hz abc", "--vwg-hz fast", "--predict kalman", "--horizon soon", "--trace spin",
                           "--render-ms 5 --algo zbuffer", "--photon-point 2", "--bogus 1"}) {
    CAPTURE(args);
    r = test::run_renderlab(std::string("latency ") + args + " --json " + (dir / "out.json").string());
    CHECK(r.exit_code == 2);
    CHECK(test::line_count(r.err) == 1);
    CHECK(r.err.rfind("renderlab: error: ", 0) == 0);
    CHECK(!fs::exists(dir / "out.json"));
  }
}

TEST_CASE("latency --warp: the last-moment warp's latency and error in the JSON, its cost measured by the display warp") {
  auto dir = test::temp_dir("latency_warp");
  const std::string base = "latency --trace fast-yaw --render-ms 5 --display-hz 90 --duration 2 ";
  auto plain = test::run_renderlab(base + "--json " + (dir / "plain.json").string());
  auto warped = test::run_renderlab(base + "--warp rotation --warp-ms 1 --json " + (dir / "warp.json").string());
  REQUIRE_MESSAGE(plain.exit_code == 0, plain.err);
  REQUIRE_MESSAGE(warped.exit_code == 0, warped.err);
  CHECK(warped.out.find("warp rotation, 1.000 ms before each vsync (set (--warp-ms))") != std::string::npos);
  auto p = read_json(dir / "plain.json"), w = read_json(dir / "warp.json");
  CHECK(p["settings"]["warp"]["kind"] == "none");
  CHECK(w["settings"]["warp"]["kind"] == "rotation");
  CHECK(w["settings"]["warp"]["warp_ms"] == 1.0);
  const auto& frames = w["frames"];
  REQUIRE(frames.size() == p["frames"].size());
  // The hand-computed first frame (tests/test_latency.cpp): refresh 2, warped 1 ms before
  // its vsync to the 19 ms sample: 27.778 - 19 = 8.778 ms; the render's own age 18.778 ms.
  CHECK(frames[0]["latency_ms"].get<double>() == doctest::Approx(8.7778).epsilon(1e-5));
  CHECK(frames[0]["warp"]["render_latency_ms"].get<double>() == doctest::Approx(18.7778).epsilon(1e-5));
  for (const auto& f : frames) {
    const auto& st = f["stages_ms"];
    const double sum = st["tracker_delay"].get<double>() + st["vwg_wait"].get<double>() + st["render"].get<double>() +
                       st["warp"].get<double>() + st["vsync_wait"].get<double>() + st["scanout"].get<double>();
    CHECK(sum == doctest::Approx(f["latency_ms"].get<double>()).epsilon(1e-9));
  }
  CHECK(w["summary"]["error_deg"]["mean"].get<double>() < 0.6 * p["summary"]["error_deg"]["mean"].get<double>());

  // Measured: the display rotation warp (8-bit eye buffer) of the measured render's overscan
  // frame, the eye buffer's conversion reported beside it and not counted.
  auto m = test::run_renderlab("latency --trace fast-yaw --duration 1 --algo zbuffer --width 160 --height 90 --frames 2 "
                               "--warp rotation --json " + (dir / "m.json").string());
  // (Wall time, as the render's: on a loaded machine it may exceed a refresh, which the model
  // refuses in one line naming it.)
  INFO(m.err);
  CHECK(m.err.find("(measured: warp_rotation_display of zbuffer's 208x118 overscan frame to 160x90, median of 2 (8-bit "
                   "sRGB eye buffer in and out; its conversion from the float frame, ") != std::string::npos);
  if (m.exit_code == 0) {
    auto mj = read_json(dir / "m.json");
    CHECK(mj["settings"]["warp"]["warp_ms_source"].get<std::string>().find("measured: warp_rotation_display") == 0);
    CHECK(mj["settings"]["warp"]["warp_ms_method"] == "warp_rotation_display");
    CHECK(mj["settings"]["warp"]["source_conversion_ms"].get<double>() > 0.0);
    CHECK(mj["settings"]["warp"]["warp_ms"].get<double>() > 0.0);
  } else {
    CHECK(m.exit_code == 1);
    CHECK(m.err.find("renderlab: error: warp time: ") != std::string::npos);
    CHECK(m.err.find("is not in (0, one refresh: 11.1111 ms)") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "m.json"));
  }

  // Bad input: one line, exit 2, nothing written.
  auto novsync = test::run_renderlab(base + "--warp rotation --no-vsync --json " + (dir / "bad.json").string());
  CHECK(novsync.exit_code == 2);
  CHECK(novsync.err == "renderlab: error: warp: needs vsync (it runs warp_ms before each vsync)\n");
  auto kind = test::run_renderlab(base + "--warp sideways");
  CHECK(kind.exit_code == 2);
  CHECK(kind.err == "renderlab: error: --warp: unknown kind 'sideways' (expected none|rotation|depth)\n");
  auto alone = test::run_renderlab(base + "--warp-ms 2");
  CHECK(alone.exit_code == 2);
  CHECK(alone.err == "renderlab: error: --warp-ms: needs --warp rotation|depth\n");
  CHECK_FALSE(fs::exists(dir / "bad.json"));
}
