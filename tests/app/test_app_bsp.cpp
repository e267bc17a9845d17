// The painter-bsp step-through in a real X server (xvfb-run): the splitting planes'
// outlines in the window screenshot lie where core's geometry puts them. The expected
// outlines come from core (plan_bsp_traced, plane_box_polygon, clip_to_near, to_window),
// the picture from the app; they must meet pixel for pixel (within 3 screen pixels).
//
// Layout relied on (as tests/app/test_app.cpp): 1600x900 window, the 2x2 grid, the A
// framebuffer panel inside x 380..790, y 40..444; the image is found there as the box of
// the scene's background colour, sRGB (39, 44, 53) (linear 0.02, 0.025, 0.035).
#include "../test_support.h"
#include "cli_support.h"

#include <rlab/base/render.h>
#include <rlab/image/image.h>
#include <rlab/painter/bsp.h>
#include <rlab/painter/plane_outline.h>
#include <rlab/scene/builtin_scenes.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace rlab;

namespace {

namespace fs = std::filesystem;

struct Shot {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* at(int x, int y) const { return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
};

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The outline colours of depths 1 and 2 (app/ui/bsp_overlay.cpp depth_color), as ImGui
// writes them: c * 255, no sRGB encoding (the app never enables GL_FRAMEBUFFER_SRGB).
constexpr int kDepthRgb[2][3] = {{51, 217, 255}, {255, 140, 26}};
constexpr int kCurrentTriangleRgb[3] = {255, 230, 0};  // the yellow outline, drawn over the planes

// Some pixel within `radius` of (x, y) has colour `rgb` (each channel within 40).
bool colour_near(const Shot& s, float x, float y, const int rgb[3], int radius) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = int(std::floor(x)) + dx, py = int(std::floor(y)) + dy;
      if (px < 0 || py < 0 || px >= s.width || py >= s.height) continue;
      const uint8_t* p = s.at(px, py);
      if (std::abs(p[0] - rgb[0]) < 40 && std::abs(p[1] - rgb[1]) < 40 && std::abs(p[2] - rgb[2]) < 40) return true;
    }
  return false;
}

}  // namespace

TEST_CASE("app: painter-bsp step-through outlines the current piece's splitting planes where they are") {
  RLAB_SKIP_UNLESS(std::system("command -v xvfb-run >/dev/null 2>&1") == 0, "xvfb-run is absent (apt-get install xvfb)");
  fs::path dir = rlab::test::temp_dir("app_bsp_step");
  const std::string cmd = "cd \"" + dir.string() + "\" && xvfb-run -a -s \"-screen 0 1600x900x24\" timeout 180 \"" +
                          std::string(RLAB_BIN_DIR) + "/renderlab\" --scene intersect --algo painter-bsp --step 1 " +
                          "--screenshot bsp.png --quit-after-frames 30 > run.log 2>&1";
  const int code = std::system(cmd.c_str());
  INFO("run.log:\n" << read_text(dir / "run.log"));
  REQUIRE(code == 0);
  Shot shot;
  auto rgb = read_png_rgb8((dir / "bsp.png").string(), &shot.width, &shot.height);
  REQUIRE(rgb.ok());
  shot.rgb = std::move(rgb).value();
  REQUIRE(shot.width == 1600);

  // The image in the A framebuffer panel: the box of the scene's background colour.
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  for (int y = 40; y < 444; ++y)
    for (int x = 380; x < 790; ++x) {
      const uint8_t* p = shot.at(x, y);
      if (p[0] == 39 && p[1] == 44 && p[2] == 53) {
        x0 = std::min(x0, x), y0 = std::min(y0, y);
        x1 = std::max(x1, x), y1 = std::max(y1, y);
      }
    }
  REQUIRE(x1 > x0);
  const float zoom = float(x1 + 1 - x0) / 960.0f;  // screen pixels per image pixel
  CHECK(float(y1 + 1 - y0) / 540.0f == doctest::Approx(zoom).epsilon(0.01));

  // What the app plans for step 1: the first screen triangle's node and its path.
  Expected<Scene> scene = make_builtin_scene("intersect");
  REQUIRE(scene.ok());
  RenderSettings settings;  // the window's default: 960x540
  settings.algorithm = "painter-bsp";
  const Camera cam = effective_camera(*scene->camera, settings);
  Expected<painter::BspPlan> plan = painter::plan_bsp_traced(flatten(*scene), cam, settings);
  REQUIRE(plan.ok());
  const painter::BspLayout layout = painter::bsp_layout(plan->tree);
  const uint32_t piece = plan->piece_of_triangle[plan->plan.order[0]];
  const std::vector<int32_t> path = painter::bsp_path(layout, layout.node_of_piece[piece]);
  REQUIRE(path.size() == 2);  // the root (the leaning triangle's plane) and z = 0

  for (size_t i = 0; i < path.size(); ++i) {
    CAPTURE(i);
    const std::vector<Vec2> outline = painter::to_window(
        painter::clip_to_near(painter::plane_box_polygon(plan->tree.nodes[size_t(path[i])].plane, plan->bounds), cam,
                              settings, 4.0),
        settings);
    REQUIRE(outline.size() >= 3);
    // Sample the perimeter every ~2 screen pixels, inside the image (4 px margin), leaving
    // out samples where what is drawn later covers the line (the deeper outline, the
    // current triangle's); count the samples with the depth's colour within 3 px, and the
    // same for the outline shifted by (14, 10) px: a picture drawn elsewhere fails the
    // first, a colour spread everywhere the second.
    int samples = 0, hits = 0, shifted_hits = 0;
    for (size_t k = 0; k < outline.size(); ++k) {
      const Vec2 a = outline[k], b = outline[(k + 1) % outline.size()];
      const int steps = std::max(1, int(glm::length(b - a) * zoom / 2.0f));
      for (int j = 0; j < steps; ++j) {
        const Vec2 w = a + (b - a) * (float(j) + 0.5f) / float(steps);
        const float sx = float(x0) + w.x * zoom, sy = float(y0) + w.y * zoom;
        if (sx < float(x0 + 4) || sx > float(x1 - 4) || sy < float(y0 + 4) || sy > float(y1 - 4)) continue;
        if (colour_near(shot, sx, sy, kCurrentTriangleRgb, 3)) continue;
        if (i + 1 < path.size() && colour_near(shot, sx, sy, kDepthRgb[i + 1], 3)) continue;
        ++samples;
        hits += colour_near(shot, sx, sy, kDepthRgb[i], 3);
        shifted_hits += colour_near(shot, sx + 14.0f, sy + 10.0f, kDepthRgb[i], 3);
      }
    }
    MESSAGE("depth " << i + 1 << " outline: " << hits << " / " << samples << " samples on its colour, "
                     << shifted_hits << " when shifted");
    REQUIRE(samples > 100);
    CHECK(hits >= samples * 9 / 10);
    CHECK(shifted_hits <= samples / 5);
  }
}

TEST_CASE("window flag --step: listed in --help, checked, window only") {
  auto help = test::run_renderlab("--help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("--step K") != std::string::npos);
  CHECK(help.out.find("--screenshot FILE") != std::string::npos);
  auto negative = test::run_renderlab("--step -1");
  CHECK(negative.exit_code == 2);
  CHECK(negative.err.find("--step: must be >= 0") != std::string::npos);
  auto not_int = test::run_renderlab("--step two");
  CHECK(not_int.exit_code == 2);
  CHECK(not_int.err.find("--step") != std::string::npos);
  auto render = test::run_renderlab("render --step 3");
  CHECK(render.exit_code == 2);
  CHECK(render.err.find("--step: unknown option") != std::string::npos);
}
