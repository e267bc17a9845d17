// The window's Latency section in a real X server (Xvfb through xvfb-run): `renderlab
// --latency TRACE` opens with the head trace playing, view A turned to the pose the pipeline
// shows, view B to the true pose, and the summary line the numbers of the refresh on screen.
// The ground truth is core's simulate() with the section's default settings: the refresh the
// window names must have core's latency and error, and the two views must differ by a turn.
//
// Window layout (1600x900, the grid the section sets: A framebuffer top left, B framebuffer
// top right): A x 374..794, B x 798..1218, both y 4..448.
#include "../test_support.h"

#include <rlab/image/image.h>
#include <rlab/latency/pipeline.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

bool have_tool(const std::string& tool) { return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0; }

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int run_in_xvfb(const fs::path& dir, const std::string& script, std::string* out) {
  fs::path sh = dir / "run.sh", log = dir / "run.log";
  std::ofstream(sh) << "export RL=\"" << std::string(RLAB_BIN_DIR) + "/renderlab" << "\"\ncd \"" << dir.string() << "\"\n"
                    << script;
  const std::string cmd = "xvfb-run -a -s \"-screen 0 1600x900x24\" sh \"" + sh.string() + "\" > \"" + log.string() + "\" 2>&1";
  const int code = std::system(cmd.c_str());
  *out = read_text(log);
  return code;
}

double number_after(const std::string& text, const std::string& line_tag, const std::string& key) {
  const size_t line = text.find(line_tag);
  if (line == std::string::npos) return -1;
  const size_t end = text.find('\n', line), k = text.find(key, line);
  if (k == std::string::npos || k > end) return -1;
  return std::atof(text.c_str() + k + key.size());
}

// Mean absolute difference of two regions of one screenshot (per channel, 0..255).
double region_difference(const std::vector<uint8_t>& rgb, int width, int ax, int bx, int y0, int w, int h) {
  double total = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        total += std::abs(int(rgb[(size_t(y) * size_t(width) + size_t(ax + x)) * 3 + size_t(c)]) -
                          int(rgb[(size_t(y) * size_t(width) + size_t(bx + x)) * 3 + size_t(c)]));
  return total / (double(w) * double(h) * 3.0);
}

}  // namespace

TEST_CASE("app: --latency plays a head trace; the refresh on screen has core's latency and error, A and B differ") {
  RLAB_SKIP_UNLESS(have_tool("xvfb-run"), "xvfb-run is absent (apt-get install xvfb)");
  const fs::path dir = rlab::test::temp_dir("app_latency");
  const std::string common = "timeout 180 \"$RL\" --scene showcase --width 320 --height 180 ";
  std::string out;
  const int code = run_in_xvfb(dir,
                               common + "--latency fast-yaw@0.56 --screenshot fast.png --quit-after-frames 8 > fast.log 2>&1\n" +
                                   common + "--latency mouse --screenshot mouse.png --quit-after-frames 6 > mouse.log 2>&1\n" +
                                   common + "--latency no-such-trace --quit-after-frames 2 > bad.log 2>&1; echo \"bad=$?\"\n" +
                                   common + "--latency fast-yaw@soon --quit-after-frames 2 > at.log 2>&1; echo \"at=$?\"\n",
                               &out);
  const std::string log = read_text(dir / "fast.log");
  INFO("xvfb-run output:\n" << out << "\nfast.log:\n" << log);
  REQUIRE(code == 0);

  // The section's defaults are LatencySettings{} over the trace's first 10 s (its loop).
  const std::string tag = "latency fast-yaw at t ";
  const int refresh = int(number_after(log, tag, "refresh "));
  REQUIRE(refresh >= 0);
  rlab::Expected<rlab::latency::HeadTrace> trace = rlab::latency::builtin_trace("fast-yaw");
  REQUIRE(trace.ok());
  rlab::latency::LatencySettings s;
  s.duration_s = 10;
  rlab::Expected<rlab::latency::LatencyResult> sim = rlab::latency::simulate(*trace, s);
  REQUIRE(sim.ok());
  const rlab::latency::FrameRecord* rec = nullptr;
  for (const auto& r : sim->frames)
    if (r.photon_s <= 0.56) rec = &r;  // paused at 0.56 s: the refresh on screen then
  REQUIRE(rec);
  CHECK(refresh == rec->refresh);
  MESSAGE("refresh " << refresh << ": core's latency " << rec->latency_ms << " ms, error " << rec->error_deg << " deg");
  CHECK(number_after(log, tag, ", latency ") == doctest::Approx(rec->latency_ms).epsilon(1e-6));
  CHECK(number_after(log, tag, "error ") == doctest::Approx(rec->error_deg).epsilon(1e-5));
  CHECK(number_after(log, "latency fast-yaw", " at t ") == doctest::Approx(rec->photon_s).epsilon(1e-6));

  // View A (the shown pose) and view B (the truth) differ wherever the error is not tiny.
  int w = 0, h = 0;
  rlab::Expected<std::vector<uint8_t>> rgb = rlab::read_png_rgb8((dir / "fast.png").string(), &w, &h);
  REQUIRE(rgb.ok());
  REQUIRE(w == 1600);
  const double diff = region_difference(*rgb, w, 380, 804, 40, 410, 400);
  MESSAGE("mean |A - B| over the framebuffers: " << diff << " (error " << rec->error_deg << " deg)");
  CHECK(rec->error_deg > 1.0);  // 0.56 s: the sweep through the middle, about 280 deg/s
  CHECK(diff > 2.0);

  // The mouse as the head runs (the pointer does not move: a still head, no error), and a
  // trace that does not exist is one line naming it.
  const std::string mouse = read_text(dir / "mouse.log");
  INFO("mouse.log:\n" << mouse);
  CHECK(mouse.find("renderlab app: latency mouse") != std::string::npos);
  const std::string bad = read_text(dir / "bad.log");
  INFO("bad.log:\n" << bad);
  CHECK(out.find("bad=1") != std::string::npos);
  CHECK(bad.find("no-such-trace") != std::string::npos);
  const std::string at = read_text(dir / "at.log");
  INFO("at.log:\n" << at);
  CHECK(out.find("at=1") != std::string::npos);
  CHECK(at.find("'soon' after @ is not a time") != std::string::npos);
}

TEST_CASE("app: --latency-warp rotation: view A rendered at the render's pose and warped; core's warped latency and error; "
          "A closer to B than unwarped") {
  RLAB_SKIP_UNLESS(have_tool("xvfb-run"), "xvfb-run is absent (apt-get install xvfb)");
  const fs::path dir = rlab::test::temp_dir("app_latency_warp");
  const std::string common = "timeout 180 \"$RL\" --scene showcase --width 320 --height 180 --latency fast-yaw@0.56 ";
  std::string out;
  const int code = run_in_xvfb(dir,
                               common + "--latency-warp none --screenshot none.png --quit-after-frames 8 > none.log 2>&1\n" +
                                   common + "--latency-warp rotation --screenshot warp.png --quit-after-frames 8 > warp.log 2>&1\n" +
                                   common + "--latency-warp sideways --quit-after-frames 2 > bad.log 2>&1; echo \"bad=$?\"\n" +
                                   "timeout 60 \"$RL\" --latency-warp depth --quit-after-frames 2 > alone.log 2>&1; echo \"alone=$?\"\n",
                               &out);
  const std::string log = read_text(dir / "warp.log");
  INFO("xvfb-run output:\n" << out << "\nwarp.log:\n" << log);
  REQUIRE(code == 0);

  // Core's model with the section's defaults and a rotation warp of the default 1 ms.
  rlab::Expected<rlab::latency::HeadTrace> trace = rlab::latency::builtin_trace("fast-yaw");
  REQUIRE(trace.ok());
  rlab::latency::LatencySettings s;
  s.duration_s = 10;
  s.warp.kind = rlab::latency::WarpKind::rotation;
  rlab::Expected<rlab::latency::LatencyResult> sim = rlab::latency::simulate(*trace, s);
  REQUIRE(sim.ok());
  const rlab::latency::FrameRecord* rec = nullptr;
  for (const auto& r : sim->frames)
    if (r.photon_s <= 0.56) rec = &r;
  REQUIRE(rec);
  const std::string tag = "latency fast-yaw at t ";
  CHECK(int(number_after(log, tag, "refresh ")) == rec->refresh);
  CHECK(number_after(log, tag, ", latency ") == doctest::Approx(rec->latency_ms).epsilon(1e-6));
  CHECK(number_after(log, tag, "error ") == doctest::Approx(rec->error_deg).epsilon(1e-5));
  CHECK(number_after(log, tag, "unwarped error ") == doctest::Approx(rec->render_error_deg).epsilon(1e-5));
  CHECK(log.find("warp rotation 1 ms") != std::string::npos);
  CHECK(rec->error_deg < 0.7 * rec->render_error_deg);  // the warp's newer sample
  MESSAGE("refresh " << rec->refresh << ": warped error " << rec->error_deg << " deg, unwarped " << rec->render_error_deg
                     << " deg; app's warp " << number_after(log, tag, "app's warp ") << " ms");
  CHECK(number_after(log, tag, "app's warp ") > 0.0);  // the panel warped view A itself

  // View A against view B (the truth): the warped frame is closer than the unwarped one.
  auto diff_of = [&](const char* png) {
    int w = 0, h = 0;
    rlab::Expected<std::vector<uint8_t>> rgb = rlab::read_png_rgb8((dir / png).string(), &w, &h);
    REQUIRE(rgb.ok());
    REQUIRE(w == 1600);
    return region_difference(*rgb, w, 380, 804, 40, 410, 400);
  };
  const double unwarped = diff_of("none.png"), warped = diff_of("warp.png");
  MESSAGE("mean |A - B| over the framebuffers: unwarped " << unwarped << ", warped " << warped);
  CHECK(warped < 0.8 * unwarped);

  // Bad values are one line naming the flag.
  const std::string bad = read_text(dir / "bad.log");
  INFO("bad.log:\n" << bad);
  CHECK(out.find("bad=2") != std::string::npos);
  CHECK(bad.find("--latency-warp: unknown kind 'sideways' (expected none|rotation|depth)") != std::string::npos);
  const std::string alone = read_text(dir / "alone.log");
  INFO("alone.log:\n" << alone);
  CHECK(out.find("alone=2") != std::string::npos);
  CHECK(alone.find("--latency-warp: needs --latency TRACE") != std::string::npos);
}
