// `renderlab render --warp-from A.json --camera B.json --warp rotation|depth`: the warped
// frame written as every render is, its render.json's warp record, the warp equal to core's
// (rlab/warp) on the same frames, and the bad input of the warp flags.
#include "../test_support.h"
#include "cli_support.h"

#include <rlab/base/render.h>
#include <rlab/image/image.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/warp/rotation_warp.h>
#include <rlab/warp/rotation_warp_fast.h>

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

// camera B: A turned by `degrees` about the world's up axis, and moved by `shift` along x.
Camera write_camera_b(const fs::path& a_json, const fs::path& b_json, float degrees, float shift) {
  nlohmann::json j = read_json(a_json);
  nlohmann::json& c = j["camera"];
  Quat q(c["orientation_wxyz"][0].get<float>(), c["orientation_wxyz"][1].get<float>(),
         c["orientation_wxyz"][2].get<float>(), c["orientation_wxyz"][3].get<float>());
  q = glm::normalize(glm::angleAxis(glm::radians(degrees), Vec3(0, 1, 0)) * q);
  c["orientation_wxyz"] = {q.w, q.x, q.y, q.z};
  c["position"][0] = c["position"][0].get<float>() + shift;
  std::ofstream(b_json) << j.dump(2);
  Camera cam;
  cam.position = Vec3(c["position"][0].get<float>(), c["position"][1].get<float>(), c["position"][2].get<float>());
  cam.orientation = q;
  cam.fov_y_degrees = c["fov_y_degrees"].get<float>();
  cam.near_plane = c["near"].get<float>();
  cam.far_plane = c["far"].get<float>();
  return cam;
}

}  // namespace

TEST_CASE("render --warp-from: a turned head warped by rotation, a moved one by depth") {
  auto dir = test::temp_dir("cli_warp");
  const std::string size = " --scene showcase --width 240 --height 135";
  REQUIRE(test::run_renderlab("render" + size + " --out " + (dir / "a").string()).exit_code == 0);
  write_camera_b(dir / "a" / "render.json", dir / "b_rot.json", 3.0f, 0.0f);

  auto run = test::run_renderlab("render" + size + " --warp-from " + (dir / "a" / "render.json").string() + " --camera " +
                                 (dir / "b_rot.json").string() + " --warp rotation --overscan 0.1 --compare --out " +
                                 (dir / "r").string());
  REQUIRE_MESSAGE(run.exit_code == 0, run.err);
  for (const char* f : {"color.png", "depth.pfm", "depth.png", "ids.u32", "render.json"}) CHECK(fs::exists(dir / "r" / f));
  nlohmann::json j = read_json(dir / "r" / "render.json");
  CHECK(j["warp"]["method"] == "rotation");
  CHECK(j["warp"]["margin_px"][0] == 24);  // round(0.1 * 240)
  CHECK(j["warp"]["margin_px"][1] == 14);  // round(0.1 * 135) = round(13.5)
  CHECK(j["warp"]["source"]["width"] == 288);
  CHECK(j["warp"]["source"]["height"] == 163);
  CHECK(j["holes"] == 0);
  CHECK(j["warp_ms"].get<double>() > 0.0);
  CHECK(j["source_render_ms"].get<double>() > 0.0);
  const double rmse = j["warp"]["compare"]["rmse"].get<double>(), unwarped = j["warp"]["compare"]["unwarped_rmse"].get<double>();
  CHECK(rmse <= unwarped / 5.0);  // issue 16's target, through the CLI
  CHECK(j["width"] == 240);
  CHECK(j["command"].get<std::string>().find("--warp-from") != std::string::npos);

  // The written ids are core's fast warp (what --warp rotation runs) of core's render at the
  // overscan view (the fast warp against the readable one: tests/test_warp_fast.cpp).
  auto scene = make_builtin_scene("showcase");
  REQUIRE(scene);
  const warp::View a{*scene->camera, 240, 135};
  auto over = warp::overscan_view(a, 0.1f);
  REQUIRE(over);
  RenderSettings s;
  s.width = over->view.width;
  s.height = over->view.height;
  auto src = render(*scene, over->view.camera, s);
  REQUIRE(src);
  nlohmann::json bj = read_json(dir / "b_rot.json")["camera"];
  warp::View b = a;
  b.camera.orientation = glm::normalize(Quat(bj["orientation_wxyz"][0].get<float>(), bj["orientation_wxyz"][1].get<float>(),
                                             bj["orientation_wxyz"][2].get<float>(), bj["orientation_wxyz"][3].get<float>()));
  auto core = warp::warp_rotation_fast(*src, over->view, DepthConvention::standard, b);
  REQUIRE(core);
  auto ids = read_u32((dir / "r" / "ids.u32").string(), 240, 135);
  REQUIRE(ids);
  CHECK(ids->pixels == core->ids.pixels);

  // A step sideways: the depth warp beats the rotation warp and shows holes.
  write_camera_b(dir / "a" / "render.json", dir / "b_tr.json", 0.0f, 0.4f);
  double rmse_of[2];
  int k = 0;
  for (const char* method : {"rotation", "depth"}) {
    auto r = test::run_renderlab("render" + size + " --warp-from " + (dir / "a" / "render.json").string() + " --camera " +
                                 (dir / "b_tr.json").string() + " --warp " + method + " --compare --out " +
                                 (dir / method).string());
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    nlohmann::json m = read_json(dir / method / "render.json");
    rmse_of[k++] = m["warp"]["compare"]["rmse"].get<double>();
    if (std::string(method) == "depth") CHECK(m["holes"].get<uint64_t>() > 0);
  }
  CHECK(rmse_of[1] < rmse_of[0]);
}

TEST_CASE("render --warp flags: bad input is one line, exit 2 or 1, no files") {
  auto dir = test::temp_dir("cli_warp_bad");
  const std::string out = " --out " + (dir / "out").string();
  auto r = test::run_renderlab("render --warp depth" + out);
  CHECK(r.exit_code == 2);
  CHECK(r.err == "renderlab: error: --warp: needs --warp-from FILE (the camera the frame is rendered at)\n");
  r = test::run_renderlab("render --warp-from x.json --warp sideways" + out);
  CHECK(r.exit_code == 2);
  CHECK(r.err == "renderlab: error: --warp: unknown method 'sideways' (expected rotation|depth)\n");
  r = test::run_renderlab("render --warp-from x.json --overscan 3" + out);
  CHECK(r.exit_code == 2);
  CHECK(r.err == "renderlab: error: --overscan: 3 is out of range [0, 2]\n");
  r = test::run_renderlab("render --warp-from x.json --warp rotation --warp-fill" + out);
  CHECK(r.exit_code == 2);
  r = test::run_renderlab("render --width 64 --height 36 --warp-from " + (dir / "missing.json").string() + out);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("--warp-from: ") != std::string::npos);
  CHECK(r.err.find("cannot open camera file") != std::string::npos);
  std::ofstream(dir / "nan.json") << R"({"camera": {"position": [0, 1, 5], "orientation_wxyz": [1, 0, 0, 0],
      "fov_y_degrees": 45, "near": 0.1, "far": 100}})";
  {
    nlohmann::json j = read_json(dir / "nan.json");
    j["camera"]["near"] = 200;  // near beyond far
    std::ofstream(dir / "bad.json") << j.dump();
  }
  r = test::run_renderlab("render --width 64 --height 36 --warp-from " + (dir / "bad.json").string() + out);
  CHECK(r.exit_code == 1);
  CHECK(test::line_count(r.err) == 1);
  CHECK(r.err.find("camera needs 0 < near < far (near 200") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out" / "render.json"));
}

TEST_CASE("render --aa foveated: the rates recorded in render.json, and their bad input") {
  auto dir = test::temp_dir("cli_foveated");
  auto r = test::run_renderlab("render --scene showcase --width 96 --height 54 --aa foveated --gaze 30,20 --fovea 4 "
                               "--fovea-ring 9 --out " + dir.string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  nlohmann::json j = read_json(dir / "render.json");
  CHECK(j["settings"]["aa"] == "foveated");
  CHECK(j["settings"]["samples"] == 16);
  CHECK(j["settings"]["gaze"][0] == 30.0);
  const double f = j["extra"]["pixels_fovea"].get<double>(), g = j["extra"]["pixels_ring"].get<double>(),
               o = j["extra"]["pixels_outside"].get<double>();
  CHECK(f + g + o == 96.0 * 54.0);
  CHECK(f > 0.0);
  CHECK(j["extra"]["samples_shaded"].get<double>() == 16.0 * f + 4.0 * g + o);
  CHECK(j["command"].get<std::string>().find("--aa foveated --samples 16 --gaze 30,20 --fovea 4 --fovea-ring 9") !=
        std::string::npos);
  r = test::run_renderlab("render --aa foveated --samples 4 --out " + (dir / "x").string());
  CHECK(r.exit_code == 2);
  CHECK(r.err == "renderlab: error: --samples: foveated supersampling takes 16 (the fovea's 4 x 4 grid; 4 in the ring, 1 outside)\n");
  r = test::run_renderlab("render --aa foveated --fovea 20 --fovea-ring 10 --out " + (dir / "x").string());
  CHECK(r.exit_code == 2);
  CHECK(r.err == "renderlab: error: --fovea-ring: must be a finite number of degrees in [--fovea, 180]\n");
  CHECK_FALSE(fs::exists(dir / "x"));
}

TEST_CASE("bench warp --cost-only: the display warp and the eye buffer's conversion beside the others, in one run") {
  auto dir = test::temp_dir("cli_warp_bench");
  auto r = test::run_renderlab("bench warp --cost-only --scene showcase --width 96 --height 54 --rounds 1 --threads 1 --out " +
                               dir.string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(r.out.find("display warp (sRGB8 in and out)") != std::string::npos);
  CHECK(r.out.find("sRGB8 source (once a render)") != std::string::npos);
  CHECK(r.out.find("the z-buffer frame / it = ") != std::string::npos);  // the target's line, whatever the figure
  std::ifstream csv(dir / "warp_cost.csv");
  std::string line, names;
  std::getline(csv, line);
  CHECK(line == "what,wall_ms,zbuffer_over_it_wall,cpu_ms,zbuffer_over_it_cpu");
  while (std::getline(csv, line)) names += line.substr(0, line.find(',')) + " ";
  CHECK(names == "zbuffer zbuffer_overscan rotation_warp rotation_warp_color_only rotation_warp_fast "
                 "rotation_warp_fast_new_frame depth_warp rotation_warp_display srgb8_source_conversion ");
}
