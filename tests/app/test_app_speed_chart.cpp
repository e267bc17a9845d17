// The window's "Speed vs accuracy" chart in a real X server (Xvfb through xvfb-run):
// `renderlab --speed-chart` opens the chart and sweeps view A's alternatives at start; the
// summary lines give each point's figures. The ground truth is core's sweep itself run here
// on the same scene, camera and settings: every point the window printed must have core's
// RMSE (the error does not depend on the machine's load; the times do, and are only checked
// to be positive), the current settings must be the point marked current, and the chart
// must be on screen (its coloured markers over the views).
#include "../test_support.h"

#include <rlab/image/image.h>
#include <rlab/sampling/speed_sweep.h>
#include <rlab/scene/builtin_scenes.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

bool have_tool(const std::string& tool) { return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0; }

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("app: --speed-chart sweeps view A's alternatives; every point printed has core's RMSE") {
  RLAB_SKIP_UNLESS(have_tool("xvfb-run"), "xvfb-run is absent (apt-get install xvfb)");
  const fs::path dir = rlab::test::temp_dir("app_speed_chart");
  {
    std::ofstream sh(dir / "run.sh");
    sh << "cd \"" << dir.string() << "\"\ntimeout 300 \"" << RLAB_BIN_DIR << "/renderlab\" --scene cycle --width 96 "
       << "--height 54 --aa rotated --speed-chart --screenshot chart.png --quit-after-frames 5 > run.log 2>&1\n";
  }
  const std::string cmd = "xvfb-run -a -s \"-screen 0 1600x900x24\" sh \"" + (dir / "run.sh").string() + "\" > \"" +
                          (dir / "xvfb.log").string() + "\" 2>&1";
  const int code = std::system(cmd.c_str());
  const std::string log = read_text(dir / "run.log");
  INFO("run.log:\n" << log << "\nxvfb.log:\n" << read_text(dir / "xvfb.log"));
  REQUIRE(code == 0);

  // label -> RMSE as printed ("renderlab app: speed chart: LABEL[ (current)]: MS ms, RMSE E, ...").
  std::map<std::string, double> printed;
  std::string current;
  const std::string tag = "renderlab app: speed chart: ";
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(tag, 0) != 0) continue;
    const size_t colon = line.find(": ", tag.size()), rmse = line.find(" ms, RMSE ");
    if (colon == std::string::npos || rmse == std::string::npos) continue;
    std::string label = line.substr(tag.size(), colon - tag.size());
    if (const size_t c = label.find(" (current)"); c != std::string::npos) current = label = label.substr(0, c);
    CHECK(std::atof(line.c_str() + colon + 2) > 0);  // its time
    printed[label] = std::atof(line.c_str() + rmse + 10);
  }

  auto scene = rlab::make_builtin_scene("cycle");
  REQUIRE(scene);
  rlab::RenderSettings s;
  s.width = 96;
  s.height = 54;
  s.aa = rlab::AntiAliasing::rotated;
  s.samples = 4;
  rlab::SweepOptions o;
  o.rounds = 1;
  auto sweep = rlab::run_speed_sweep(*scene, *scene->camera, s, 0, o);
  REQUIRE(sweep);
  CHECK(printed.size() == sweep->points.size());
  for (const rlab::SweepPoint& p : sweep->points) {
    CAPTURE(p.candidate.label());
    REQUIRE(printed.count(p.candidate.label()) == 1);
    CHECK(printed[p.candidate.label()] == doctest::Approx(p.error.rmse).epsilon(1e-4));  // printed with 5 decimals
  }
  CHECK(current == "zbuffer rotated 4");
  CHECK(printed["zbuffer grid 256 (reference)"] == 0.0);

  // The chart window over the views: the family colours (Okabe-Ito blue and vermillion, the
  // z-buffer's and the painter's) appear as markers.
  int w = 0, h = 0;
  auto rgb = rlab::read_png_rgb8((dir / "chart.png").string(), &w, &h);
  REQUIRE(rgb.ok());
  size_t blue = 0, vermillion = 0;
  for (size_t i = 0; i + 2 < rgb->size(); i += 3) {
    const int r = (*rgb)[i], g = (*rgb)[i + 1], b = (*rgb)[i + 2];
    blue += std::abs(r - 0) + std::abs(g - 114) + std::abs(b - 178) < 40;
    vermillion += std::abs(r - 213) + std::abs(g - 94) + std::abs(b - 0) < 40;
  }
  MESSAGE("marker pixels: blue " << blue << ", vermillion " << vermillion);
  CHECK(blue > 100);
  CHECK(vermillion > 100);
}
