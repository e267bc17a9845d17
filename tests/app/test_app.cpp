// The lab window in a real X server (Xvfb through xvfb-run), driven by real input events
// (xdotool, XTEST). Every check reads the pixels of the window screenshot that
// `renderlab --screenshot FILE` writes once every view shows the current settings.
//
// Window layout the checks rely on (app/ui: 1600x900 window, controls column 370 px on
// the left, inspector/stats column 380 px on the right, the 2x2 view grid in between):
//   A framebuffer  x 374..794,  y 4..448      A depth buffer  x 798..1218, y 4..448
//   B framebuffer  x 374..794,  y 452..896    B depth buffer  x 798..1218, y 452..896
// With an --aa pattern the `error vs reference` checkbox is at (16, 519); the inspector's
// sample view (the magnified pixel) at x 1228..1378, y 82..232.
#include "../test_support.h"

#include <rlab/base/render.h>
#include <rlab/image/image.h>
#include <rlab/image/metrics.h>
#include <rlab/sampling/sampling.h>
#include <rlab/scene/builtin_scenes.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

bool have_tool(const std::string& tool) {
  return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0;
}

std::string renderlab() { return std::string(RLAB_BIN_DIR) + "/renderlab"; }

struct Shot {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* at(int x, int y) const { return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
};

Shot load_shot(const fs::path& path) {
  Shot s;
  auto rgb = rlab::read_png_rgb8(path.string(), &s.width, &s.height);
  REQUIRE_MESSAGE(rgb.ok(), (rgb.ok() ? "" : rgb.error()));
  s.rgb = std::move(rgb).value();
  return s;
}

struct Rect {
  int x0, y0, x1, y1;
};
// Inside the panel frames, below each panel's header row.
constexpr Rect kAColor{380, 40, 790, 444};
constexpr Rect kADepth{804, 40, 1214, 444};
constexpr Rect kControls{0, 0, 368, 900};

struct RegionStats {
  uint64_t pixels = 0;
  uint64_t not_panel_bg = 0;  // differs from the view background (18, 18, 20)
  uint64_t colourful = 0;     // max - min channel > 40
  size_t distinct = 0;        // distinct colours (quantised to 5 bits per channel)
  double luma_stddev = 0;
};

RegionStats region_stats(const Shot& s, Rect r) {
  RegionStats st;
  std::set<uint32_t> colours;
  double sum = 0, sum2 = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const uint8_t* p = s.at(x, y);
      ++st.pixels;
      if (std::abs(p[0] - 18) + std::abs(p[1] - 18) + std::abs(p[2] - 20) > 6) ++st.not_panel_bg;
      int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      if (hi - lo > 40) ++st.colourful;
      colours.insert(uint32_t(p[0] >> 3) << 10 | uint32_t(p[1] >> 3) << 5 | uint32_t(p[2] >> 3));
      double l = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
      sum += l;
      sum2 += l * l;
    }
  st.distinct = colours.size();
  double n = double(st.pixels), mean = sum / n;
  st.luma_stddev = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  return st;
}

double mean_abs_diff(const Shot& a, const Shot& b, Rect r) {
  double total = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x)
      for (int c = 0; c < 3; ++c) total += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
  return total / (double(r.x1 - r.x0) * double(r.y1 - r.y0) * 3.0);
}

// Pixels of the UI's error red (ImVec4(1, 0.35, 0.35)) text.
uint64_t error_red_pixels(const Shot& s, Rect r) {
  uint64_t n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const uint8_t* p = s.at(x, y);
      if (p[0] > 190 && p[1] < 140 && p[2] < 140 && p[0] - p[1] > 90) ++n;
    }
  return n;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs `script` (sh) inside one Xvfb server; returns its exit code, output in out.
int run_in_xvfb(const fs::path& dir, const std::string& script, std::string* out) {
  fs::path sh = dir / "run.sh", log = dir / "run.log";
  std::ofstream(sh) << "set -e\nexport RL=\"" << renderlab() << "\"\ncd \"" << dir.string() << "\"\n" << script;
  std::string cmd = "xvfb-run -a -s \"-screen 0 1600x900x24\" sh \"" + sh.string() + "\" > \"" +
                    log.string() + "\" 2>&1";
  int code = std::system(cmd.c_str());
  *out = read_text(log);
  return code;
}

// Starts the app in the background, waits for its window, points at the A view (X has no
// window manager here: keys go to the window under the pointer), sends `keys`
// (xdotool commands), then Ctrl+Q: the app waits for the views to catch up and writes FILE.
std::string interactive_run(const std::string& file, const std::string& keys) {
  return "timeout 180 \"$RL\" --scene showcase --screenshot " + file + " > " + file + ".log 2>&1 &\n" +
         "PID=$!\n"
         "timeout 60 xdotool search --sync --onlyvisible --name '^renderlab$' > /dev/null\n"
         "sleep 1\n"
         "xdotool mousemove 585 240\n" +
         keys +
         "sleep 0.5\n"
         "xdotool key ctrl+q\n"
         "wait $PID\n";
}

}  // namespace

TEST_CASE("app: the window shows the scene, reacts to a key, and keeps the scene on a bad file") {
  RLAB_SKIP_UNLESS(have_tool("xvfb-run"), "xvfb-run is absent (apt-get install xvfb xdotool)");
  const bool input = have_tool("xdotool");
  if (!input) MESSAGE("xdotool is absent (apt-get install xdotool): only the screenshot is checked");
  fs::path dir = rlab::test::temp_dir("app_window");
  {
    std::ofstream bad(dir / "bad.obj");
    bad << "v 0 0 0\nv 1 0 0\nf 1 2 99\n";  // index 99 of 2 vertices
  }

  std::string script =
      "timeout 180 \"$RL\" --scene showcase --screenshot start.png --quit-after-frames 5 > start.log 2>&1\n";
  if (input) {
    // 's' cycles the shading model: blinn-phong -> flat.
    script += interactive_run("key.png", "xdotool key s\n");
    // Shift+Up twice walks the eye forward by 20 % of the scene's size.
    script += interactive_run("walk.png", "xdotool key shift+Up\nsleep 0.3\nxdotool key shift+Up\n");
    // Ctrl+O focuses the path box; type the bad file and press Enter. (The pauses let a
    // slow frame loop, e.g. llvmpipe on a busy machine, focus the box before the typing.)
    script += interactive_run("bad.png", "xdotool key ctrl+o\nsleep 2\nxdotool type --delay 40 \"" +
                                             (dir / "bad.obj").string() + "\"\nsleep 1\nxdotool key Return\n");
  }
  std::string out;
  int code = run_in_xvfb(dir, script, &out);
  INFO("xvfb-run output:\n" << out << "\nstart.log:\n" << read_text(dir / "start.log"));
  REQUIRE(code == 0);

  // 1. The start screenshot: the framebuffer view shows a shaded, colourful scene, the
  //    depth view a depth map (many levels, not uniform).
  REQUIRE(fs::exists(dir / "start.png"));
  Shot start = load_shot(dir / "start.png");
  REQUIRE(start.width == 1600);
  REQUIRE(start.height == 900);
  RegionStats colour = region_stats(start, kAColor);
  RegionStats depth = region_stats(start, kADepth);
  MESSAGE("A framebuffer: " << colour.not_panel_bg << "/" << colour.pixels << " image pixels, "
                            << colour.colourful << " colourful, " << colour.distinct << " colours");
  MESSAGE("A depth: " << depth.distinct << " colours, luma stddev " << depth.luma_stddev);
  // A 960x540 image fitted to a 410-px-wide panel covers about 56% of the region.
  CHECK(colour.not_panel_bg > colour.pixels * 45 / 100);
  CHECK(colour.colourful > 2000);  // the coloured lights on the spheres
  CHECK(colour.distinct > 200);
  CHECK(depth.not_panel_bg > depth.pixels * 45 / 100);
  CHECK(depth.distinct > 100);
  CHECK(depth.luma_stddev > 20.0);
  CHECK(error_red_pixels(start, kControls) == 0);
  std::string start_log = read_text(dir / "start.log");
  CHECK(start_log.find("scene 'showcase'") != std::string::npos);
  // View B is the GPU reference (gl), rendered in its own headless context on a worker
  // thread: the same picture as A's, 448 rows lower (llvmpipe against core: a few levels
  // of difference at most on average). Where no GL context can be made (test_gpu skips
  // there too) the slot reports it in the summary instead.
  if (start_log.find("GPU reference unavailable") != std::string::npos) {
    MESSAGE("B (gl) not checked: " << start_log);
  } else {
    const Rect kBColor{kAColor.x0, kAColor.y0 + 448, kAColor.x1, kAColor.y1 + 448};
    RegionStats gpu = region_stats(start, kBColor);
    MESSAGE("B framebuffer (gl): " << gpu.colourful << " colourful, " << gpu.distinct << " colours");
    CHECK(gpu.colourful > 2000);
    CHECK(gpu.distinct > 200);
    double a_vs_b = 0;
    for (int y = kAColor.y0; y < kAColor.y1; ++y)
      for (int x = kAColor.x0; x < kAColor.x1; ++x)
        for (int c = 0; c < 3; ++c) a_vs_b += std::abs(int(start.at(x, y)[c]) - int(start.at(x, y + 448)[c]));
    a_vs_b /= double(kAColor.x1 - kAColor.x0) * double(kAColor.y1 - kAColor.y0) * 3.0;
    MESSAGE("mean |A - B| over the framebuffer views: " << a_vs_b << " levels");
    CHECK(a_vs_b < 3.0);
    CHECK(start_log.find("slot B gl: 1 frames finished") != std::string::npos);
  }

  if (!input) return;

  // 2. After the key: the framebuffer changed (flat colour), the depth buffer did not.
  REQUIRE(fs::exists(dir / "key.png"));
  Shot key = load_shot(dir / "key.png");
  double colour_change = mean_abs_diff(start, key, kAColor);
  double depth_change = mean_abs_diff(start, key, kADepth);
  MESSAGE("after 's': framebuffer mean |diff| " << colour_change << ", depth " << depth_change);
  CHECK(colour_change > 3.0);
  CHECK(depth_change < 0.5);
  CHECK(region_stats(key, kAColor).colourful < colour.colourful / 2);  // flat: no coloured highlights

  // 3. After walking forward: the depth buffer changed (everything is nearer), the shading
  //    model did not (still colourful).
  REQUIRE(fs::exists(dir / "walk.png"));
  Shot walk = load_shot(dir / "walk.png");
  const double walk_depth = mean_abs_diff(start, walk, kADepth);
  MESSAGE("after walking forward: depth mean |diff| " << walk_depth);
  CHECK(walk_depth > 3.0);
  CHECK(region_stats(walk, kAColor).colourful > 2000);

  // 4. The bad file: the error is shown in the controls, the scene is still the showcase.
  REQUIRE(fs::exists(dir / "bad.png"));
  Shot bad = load_shot(dir / "bad.png");
  uint64_t red = error_red_pixels(bad, kControls);
  MESSAGE("bad file: " << red << " error-red pixels in the controls");
  CHECK(red > 100);
  CHECK(mean_abs_diff(start, bad, kAColor) < 1.0);
  CHECK(mean_abs_diff(start, bad, kADepth) < 0.5);
  std::string bad_log = read_text(dir / "bad.png.log");
  INFO("bad.png.log:\n" << bad_log);
  CHECK(bad_log.find("bad.obj: face 1") != std::string::npos);
  CHECK(bad_log.find("scene 'showcase'") != std::string::npos);
}

// Pixels tinted toward the first cycle's overlay colour (about (255, 0, 77) mixed 60%):
// strongly red with little green, which none of the `cycle` scene's own colours are.
uint64_t cycle_tinted_pixels(const Shot& s, Rect r) {
  uint64_t n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const uint8_t* p = s.at(x, y);
      if (p[0] > 150 && p[1] < 105) ++n;
    }
  return n;
}

TEST_CASE("app: the painter on `cycle` lists the cycle and tints it on the colour view") {
  RLAB_SKIP_UNLESS(have_tool("xvfb-run"), "xvfb-run is absent (apt-get install xvfb xdotool)");
  fs::path dir = rlab::test::temp_dir("app_painter_cycle");
  std::string out;
  int code = run_in_xvfb(dir,
                         "timeout 180 \"$RL\" --scene cycle --algo painter --screenshot cycle.png "
                         "--quit-after-frames 30 > cycle.log 2>&1\n",
                         &out);
  INFO("xvfb-run output:\n" << out << "\ncycle.log:\n" << read_text(dir / "cycle.log"));
  REQUIRE(code == 0);
  REQUIRE(fs::exists(dir / "cycle.png"));
  Shot shot = load_shot(dir / "cycle.png");
  REQUIRE(shot.width == 1600);
  constexpr Rect kBColor{380, 488, 790, 892};  // B = gl: no overlay
  uint64_t a = cycle_tinted_pixels(shot, kAColor), b = cycle_tinted_pixels(shot, kBColor);
  MESSAGE("cycle overlay: " << a << " tinted pixels in A (painter), " << b << " in B (gl)");
  CHECK(a > 2000);
  CHECK(b < a / 20);
}

TEST_CASE("app: without a display it says so in one line and names the headless command") {
  fs::path dir = rlab::test::temp_dir("app_nodisplay");
  std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY \"" + renderlab() + "\" > /dev/null 2> \"" +
                    (dir / "err.txt").string() + "\"";
  int code = std::system(cmd.c_str());
  std::string err = read_text(dir / "err.txt");
  INFO("stderr: " << err);
  CHECK(code != 0);
  CHECK(err.find("no display") != std::string::npos);
  CHECK(err.find("renderlab render") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
}

// Pixels in r whose colour is bright and dominated by `channel` (0 red, 1 green, 2 blue) by
// more than 50 codes: the sample dots of the `cycle` sticks (stick k's colour is dominated
// by channel k), not the dim id tints of the sample view or its grey frame.
uint64_t dominant_pixels(const Shot& s, Rect r, int channel) {
  uint64_t n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const uint8_t* p = s.at(x, y);
      const int c = p[channel], o1 = p[(channel + 1) % 3], o2 = p[(channel + 2) % 3];
      if (c > 190 && c - o1 > 50 && c - o2 > 50) ++n;
    }
  return n;
}

// The value after `key` on the first line of `text` holding `line_tag`, or -1.
double number_after(const std::string& text, const std::string& line_tag, const std::string& key) {
  size_t line = text.find(line_tag);
  if (line == std::string::npos) return -1;
  size_t end = text.find('\n', line);
  size_t k = text.find(key, line);
  if (k == std::string::npos || k > end) return -1;
  return std::atof(text.c_str() + k + key.size());
}

TEST_CASE("app: the sample view shows the inspected pixel's samples; the error vs reference matches core's") {
  RLAB_SKIP_UNLESS(have_tool("xvfb-run"), "xvfb-run is absent (apt-get install xvfb xdotool)");
  // Ground truth from core: the frame, its reference (zbuffer, 16 x 16 grid, bilinear) and
  // the error, and a pixel whose rotated-grid samples see stick 0 (red) and stick 2 (blue).
  auto scene = rlab::make_builtin_scene("cycle");
  REQUIRE(scene);
  const rlab::Camera camera = *scene->camera;
  rlab::RenderSettings s;
  s.width = 480;
  s.height = 270;
  s.aa = rlab::AntiAliasing::rotated;
  s.samples = 4;
  auto frame = rlab::render(*scene, camera, s);
  rlab::RenderSettings rs = s;
  rs.aa = rlab::AntiAliasing::grid;
  rs.samples = rlab::kMaxSamples;
  rs.texture_filter = rlab::TextureFilter::bilinear;
  auto ref = rlab::render(*scene, camera, rs);
  REQUIRE(frame);
  REQUIRE(ref);
  const rlab::Image<uint8_t> edges = rlab::edge_mask(ref->ids);
  const double rmse = rlab::color_error(frame->color, ref->color).rmse;
  const double edge_rmse = rlab::color_error(frame->color, ref->color, &edges).rmse;
  std::vector<rlab::Frame> passes;
  for (rlab::Vec2 o : rlab::sample_positions(s.aa, s.samples, s.aa_seed)) {
    rlab::RenderSettings p = s;
    p.algorithm = "raycast-bvh";
    p.aa = rlab::AntiAliasing::none;
    p.samples = 1;
    p.subpixel_offset = o;
    auto f = rlab::render(*scene, camera, p);
    REQUIRE(f);
    passes.push_back(std::move(f).value());
  }
  int px = -1, py = -1;
  for (int y = 0; y < s.height && px < 0; ++y)
    for (int x = 0; x < s.width && px < 0; ++x) {
      std::set<uint32_t> ids;
      for (const rlab::Frame& f : passes) ids.insert(f.ids.at(x, y));
      if (ids == std::set<uint32_t>{0u, 2u}) {
        px = x;
        py = y;
      }
    }
  REQUIRE(px >= 0);

  fs::path dir = rlab::test::temp_dir("app_sample_view");
  // With xdotool: start without the flag and click the `error vs reference` checkbox (the
  // controls column, under `samples per pixel`, at (16, 519) with an --aa pattern).
  const bool input = have_tool("xdotool");
  const std::string click_script =
      !input ? std::string()
             : "timeout 180 \"$RL\" --scene cycle --width 480 --height 270 --aa rotated --samples 4 "
               "--screenshot click.png > click.log 2>&1 &\n"
               "PID=$!\n"
               "timeout 60 xdotool search --sync --onlyvisible --name '^renderlab$' > /dev/null\n"
               "sleep 1\n"
               "xdotool mousemove 16 519 click 1\n"
               "sleep 1\n"
               "xdotool mousemove 585 240\n"
               "xdotool key ctrl+q\n"
               "wait $PID\n";
  const std::string common = "timeout 180 \"$RL\" --scene cycle --width 480 --height 270 --aa rotated --samples 4 ";
  std::string out;
  int code = run_in_xvfb(dir,
                         common + "--inspect " + std::to_string(px) + "," + std::to_string(py) +
                             " --error-vs-reference --screenshot sv.png --quit-after-frames 10 > sv.log 2>&1\n" +
                             common + "--inspect 0,0 --screenshot plain.png --quit-after-frames 10 > plain.log 2>&1\n" +
                             click_script,
                         &out);
  const std::string log = read_text(dir / "sv.log");
  INFO("xvfb-run output:\n" << out << "\nsv.log:\n" << log);
  REQUIRE(code == 0);

  // The window's numbers are core's (printed with 6 decimals).
  const std::string tag = "slot A zbuffer rotated 4 vs reference";
  MESSAGE("core: RMSE " << rmse << ", edges " << edge_rmse << "; pixel (" << px << ", " << py << ")");
  CHECK(number_after(log, tag, "RMSE ") == doctest::Approx(rmse).epsilon(1e-4));
  CHECK(number_after(log, tag, "edges RMSE ") == doctest::Approx(edge_rmse).epsilon(1e-4));
  if (input) {  // the click turned it on: the summary has the same error lines
    const std::string click_log = read_text(dir / "click.log");
    INFO("click.log:\n" << click_log);
    CHECK(number_after(click_log, tag, "RMSE ") == doctest::Approx(rmse).epsilon(1e-4));
  }

  // The sample view (the inspector's magnified pixel, top of the right column): red dots
  // for the samples on stick 0, blue ones for stick 2, no green; none of them for the
  // background pixel (0, 0), whose sample view has the same layout.
  constexpr Rect kSquare{1222, 60, 1385, 260};
  Shot sv = load_shot(dir / "sv.png"), plain = load_shot(dir / "plain.png");
  uint64_t red = dominant_pixels(sv, kSquare, 0), green = dominant_pixels(sv, kSquare, 1),
           blue = dominant_pixels(sv, kSquare, 2);
  MESSAGE("sample view: " << red << " red, " << green << " green, " << blue << " blue dot pixels");
  CHECK(red > 100);
  CHECK(blue > 100);
  CHECK(green < 10);
  CHECK(dominant_pixels(plain, kSquare, 0) + dominant_pixels(plain, kSquare, 1) + dominant_pixels(plain, kSquare, 2) < 10);
}
