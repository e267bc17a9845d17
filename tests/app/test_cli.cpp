// `renderlab render` end to end: the files it writes and their formats, repeating a render
// from its render.json, determinism across --threads, and every kind of bad input.
#include "../test_support.h"
#include "cli_support.h"

#include <rlab/base/render.h>
#include <rlab/image/image.h>
#include <rlab/scene/builtin_scenes.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <fstream>

using namespace rlab;
namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

}  // namespace

TEST_CASE("render writes color.png, depth.pfm, depth.png, ids.u32 and render.json") {
  auto dir = test::temp_dir("cli_outputs");
  auto r = test::run_renderlab("render --scene cycle --width 160 --height 90 --frames 3 --out " + dir.string());
  REQUIRE(r.exit_code == 0);
  CHECK(r.out == (dir / "color.png").string() + "\n");  // prints the PNG's path
  int w = 0, h = 0;
  auto png = read_png_rgb8((dir / "color.png").string(), &w, &h);
  REQUIRE(png);
  CHECK(w == 160);
  CHECK(h == 90);
  auto depth = read_pfm((dir / "depth.pfm").string());
  REQUIRE(depth);
  CHECK(depth->width == 160);
  auto ids = read_u32((dir / "ids.u32").string(), 160, 90);
  REQUIRE(ids);
  CHECK(fs::file_size(dir / "ids.u32") == 160 * 90 * 4);
  // Ids and depth agree: background exactly where depth is the clear value 1.
  int covered = 0;
  for (size_t i = 0; i < ids->pixels.size(); ++i) {
    bool background = ids->pixels[i] == 0xFFFFFFFFu;
    covered += !background;
    CHECK(background == (depth->pixels[i] == 1.0f));
    if (!background) CHECK(ids->pixels[i] < 3);  // the cycle scene has three triangles
  }
  CHECK(covered > 500);
  auto j = read_json(dir / "render.json");
  CHECK(j["width"] == 160);
  CHECK(j["height"] == 90);
  CHECK(j["frames"] == 3);
  CHECK(j["settings"]["algorithm"] == "zbuffer");
  CHECK(j["camera"]["view_matrix"].size() == 16);
  CHECK(j["camera"]["projection_matrix"].size() == 16);
  CHECK(j["median_frame_ms"].get<double>() > 0);
  CHECK(j["counters"]["triangles_in"] == 3);
  CHECK(j["counters"]["depth_passed"].get<uint64_t>() >= uint64_t(covered));
  // Projection matrix column-major: element [2][3] (column 2, row 3) is -1 for OpenGL's.
  CHECK(j["camera"]["projection_matrix"][11].get<double>() == -1.0);
  CHECK(fs::exists(dir / "depth.png"));
}

TEST_CASE("--camera repeats a render exactly from its render.json") {
  auto a = test::temp_dir("cli_camera_a"), b = test::temp_dir("cli_camera_b");
  REQUIRE(test::run_renderlab("render --scene shading --width 200 --height 120 --out " + a.string()).exit_code == 0);
  REQUIRE(test::run_renderlab("render --scene shading --width 200 --height 120 --camera " +
                              (a / "render.json").string() + " --out " + b.string())
              .exit_code == 0);
  CHECK(slurp(a / "ids.u32") == slurp(b / "ids.u32"));
  CHECK(slurp(a / "depth.pfm") == slurp(b / "depth.pfm"));
  CHECK(slurp(a / "color.png") == slurp(b / "color.png"));

  // The above holds even if --camera were ignored (the saved camera is the scene's own): a
  // copy of render.json with the camera moved must give another image, and exactly core's
  // render of the scene from that camera.
  nlohmann::json moved = read_json(a / "render.json");
  nlohmann::json& cj = moved["camera"];
  Camera cam;
  cam.position = Vec3(cj["position"][0].get<float>() + 0.75f, cj["position"][1].get<float>() + 0.25f,
                      cj["position"][2].get<float>());
  cam.orientation = glm::normalize(Quat(cj["orientation_wxyz"][0].get<float>(), cj["orientation_wxyz"][1].get<float>(),
                                        cj["orientation_wxyz"][2].get<float>(), cj["orientation_wxyz"][3].get<float>()));
  cam.fov_y_degrees = cj["fov_y_degrees"].get<float>();
  cam.near_plane = cj["near"].get<float>();
  cam.far_plane = cj["far"].get<float>();
  cj["position"] = {cam.position.x, cam.position.y, cam.position.z};
  auto c = test::temp_dir("cli_camera_c");
  write_text(c / "moved.json", moved.dump(2));
  auto run = test::run_renderlab("render --scene shading --width 200 --height 120 --camera " +
                                 (c / "moved.json").string() + " --out " + c.string());
  REQUIRE_MESSAGE(run.exit_code == 0, run.err);
  auto ids_default = read_u32((a / "ids.u32").string(), 200, 120);
  auto ids_moved = read_u32((c / "ids.u32").string(), 200, 120);
  REQUIRE(ids_default);
  REQUIRE(ids_moved);
  size_t differ = 0;
  for (size_t i = 0; i < ids_default->pixels.size(); ++i) differ += ids_default->pixels[i] != ids_moved->pixels[i];
  CHECK(differ > 200);  // the scene shifts on screen: many pixels see another triangle
  auto saved = read_json(c / "render.json")["camera"]["position"];
  CHECK(saved[0].get<float>() == cam.position.x);
  CHECK(saved[1].get<float>() == cam.position.y);
  CHECK(saved[2].get<float>() == cam.position.z);

  auto scene = make_builtin_scene("shading");
  REQUIRE(scene.ok());
  RenderSettings settings;
  settings.width = 200;
  settings.height = 120;
  auto core = rlab::render(*scene, cam, settings);
  REQUIRE_MESSAGE(core.ok(), (core.ok() ? "" : core.error()));
  size_t covered = 0, mismatched = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 200; ++x) {
      uint32_t id = ids_moved->pixels[size_t(y) * 200 + size_t(x)];
      covered += id != 0xFFFFFFFFu;
      mismatched += id != core->ids.at(x, y);
    }
  CHECK(covered > 1000);
  CHECK(mismatched == 0);
}

TEST_CASE("the same files for any --threads") {
  auto a = test::temp_dir("cli_threads_1"), b = test::temp_dir("cli_threads_2");
  REQUIRE(test::run_renderlab("render --scene showcase --width 320 --height 180 --threads 1 --out " + a.string()).exit_code == 0);
  REQUIRE(test::run_renderlab("render --scene showcase --width 320 --height 180 --threads 2 --out " + b.string()).exit_code == 0);
  for (const char* f : {"color.png", "depth.pfm", "depth.png", "ids.u32"}) {
    CAPTURE(f);
    CHECK(slurp(a / f) == slurp(b / f));
  }
  // --threads reached the renderer's settings (1 and 2), and the frames are not empty.
  CHECK(read_json(a / "render.json")["settings"]["threads"] == 1);
  CHECK(read_json(b / "render.json")["settings"]["threads"] == 2);
  auto ids = read_u32((a / "ids.u32").string(), 320, 180);
  REQUIRE(ids);
  CHECK(std::count_if(ids->pixels.begin(), ids->pixels.end(), [](uint32_t id) { return id != 0xFFFFFFFFu; }) > 1000);
}

TEST_CASE("bad input: one line naming the input, non-zero exit, no output files") {
  auto dir = test::temp_dir("cli_bad");
  write_text(dir / "nan.gltf",  // the third vertex's x is a NaN
             R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAADAfwAAgD8AAAAA"}],)"
             R"("bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
             R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})");
  write_text(dir / "nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  write_text(dir / "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  write_text(dir / "malformed.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ oops");
  write_text(dir / "points.gltf",
             R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],)"
             R"("bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
             R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"mode":0}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})");
  // A .glb header that promises more bytes than the file has.
  std::string glb = "glTF";
  uint32_t header[2] = {2, 4096};
  glb.append(reinterpret_cast<const char*>(header), 8);
  glb += std::string(20, '\0');
  write_text(dir / "truncated.glb", glb);
  // Cameras --camera must refuse (each was accepted before, and rendered nothing useful).
  const std::string cam_ok = R"("position": [0, 0, 3], "fov_y_degrees": 45, "far": 100)";
  write_text(dir / "zero_quat.json", "{" + cam_ok + R"(, "orientation_wxyz": [0, 0, 0, 0], "near": 0.1})");
  write_text(dir / "near_zero.json", "{" + cam_ok + R"(, "orientation_wxyz": [1, 0, 0, 0], "near": 0})");
  write_text(dir / "fov.json", R"({"camera": {"position": [0, 0, 3], "fov_y_degrees": 180, "far": 100, "orientation_wxyz": [1, 0, 0, 0], "near": 0.1}})");
  struct Case {
    std::string args, must_name;
    int exit_code;
  } cases[] = {
      {"--scene " + (dir / "missing.obj").string(), "missing.obj", 1},
      {"--scene " + (dir / "truncated.glb").string(), "truncated.glb", 1},
      {"--scene " + (dir / "malformed.gltf").string(), "malformed.gltf", 1},
      {"--scene " + (dir / "points.gltf").string(), "points.gltf", 1},
      {"--scene " + (dir / "nan.gltf").string(), "nan.gltf", 1},
      {"--scene " + (dir / "range.obj").string(), "range.obj", 1},
      {"--scene " + (dir / "nan.obj").string(), "nan.obj", 1},
      {"--scene nosuchscene", "nosuchscene", 1},
      {"--scene dense:0", "dense:0", 1},
      {"--scene dense:40M", "dense:40M", 1},
      {"--width 0", "--width", 2},
      {"--width -5", "--width", 2},
      {"--height 100000", "--height", 2},
      {"--width abc", "--width", 2},
      {"--frobnicate", "--frobnicate", 2},
      {"--algo nosuchalgo", "nosuchalgo", 2},
      {"--shading glossy", "--shading", 2},
      {"--frames 0", "--frames", 2},
      {"--threads 100000", "--threads", 2},
      {"--ambient 1,2", "--ambient", 2},
      {"--width", "--width", 2},
      {"--camera " + (dir / "nocamera.json").string(), "nocamera.json", 1},
      {"--camera " + (dir / "zero_quat.json").string(), "zero_quat.json: camera orientation_wxyz is the zero quaternion", 1},
      {"--camera " + (dir / "near_zero.json").string(), "near_zero.json: camera needs 0 < near < far", 1},
      {"--camera " + (dir / "fov.json").string(), "fov.json: camera fov_y_degrees 180.000000 is not in (0, 180)", 1},
      {"--lab 99", "--lab", 2},
      {"--lab 01 --impl mutant:nope", "mutant:nope", 1},
      {"--impl student", "--impl", 2},                      // without --lab it would do nothing
      {"--aa rotated --samples 8", "--samples", 2},
      {"--aa grid --samples 8", "--samples", 2},
      {"--samples 4", "--aa", 2},                           // samples need a pattern
      {"--near 10 --far 1", "--near", 2},
      {"--near 1e30", "--near", 2},                         // beyond the camera's far plane
      {"--far 1e-6", "--far", 2},                           // before the camera's near plane
      {"--aa-seed -1", "--aa-seed", 2},
  };
  for (const Case& c : cases) {
    auto out = dir / "out";
    fs::remove_all(out);
    auto r = test::run_renderlab("render " + c.args + " --out " + out.string());
    CAPTURE(c.args);
    CAPTURE(r.err);
    CHECK(r.exit_code == c.exit_code);
    CHECK(test::line_count(r.err) == 1);
    CHECK(r.err.find("renderlab: error: ") == 0);
    CHECK(r.err.find(c.must_name) != std::string::npos);
    CHECK(!fs::exists(out));  // nothing written, not even the folder
  }
}

TEST_CASE("degenerate triangles are skipped with a warning, not an error") {
  auto dir = test::temp_dir("cli_degenerate");
  write_text(dir / "degenerate.obj",
             "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nv 2 2 0\nv 3 3 0\nv 4 4 0\nf 1 2 3\nf 4 5 6\n");
  auto r = test::run_renderlab("render --scene " + (dir / "degenerate.obj").string() + " --width 64 --height 64 --out " +
                               (dir / "out").string());
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("degenerate") != std::string::npos);
  CHECK(fs::exists(dir / "out" / "color.png"));
  // The warning counts the one zero-area triangle (id 1); it is never drawn, the other is.
  // (render.json's counters.triangles_degenerate is the rasterizer's count of zero *snapped*
  // area: the collinear triangle's snapped vertices need not be collinear, so it is not
  // asserted here.)
  CHECK(r.err.find(": 1 degenerate") != std::string::npos);
  auto j = read_json(dir / "out" / "render.json");
  CHECK(j["counters"]["triangles_in"] == 2);
  auto ids = read_u32((dir / "out" / "ids.u32").string(), 64, 64);
  REQUIRE(ids);
  size_t covered = 0, other = 0;
  for (uint32_t id : ids->pixels) {
    covered += id == 0u;
    other += id != 0u && id != 0xFFFFFFFFu;
  }
  CHECK(covered > 50);  // 86 px at 64 x 64 with the framing camera
  CHECK(other == 0);
}

TEST_CASE("--scene NAME finds the course's meshes in assets/ from any working directory") {
  auto dir = test::temp_dir("cli_assets");
  const std::string cmd = "cd " + dir.string() + " && " + test::renderlab_binary() +
                          " render --scene spot --width 64 --height 36 --out out > /dev/null 2> err.txt";
  REQUIRE(std::system(cmd.c_str()) == 0);
  // The same mesh as the file in assets/models: the same ids as rendering that file.
  auto direct = test::run_renderlab("render --scene " + std::string(RLAB_SOURCE_DIR) +
                                    "/assets/models/spot.glb --width 64 --height 36 --out " + (dir / "direct").string());
  REQUIRE(direct.exit_code == 0);
  const std::string by_name = slurp(dir / "out" / "ids.u32"), by_path = slurp(dir / "direct" / "ids.u32");
  CHECK(!by_name.empty());
  CHECK(by_name == by_path);
  size_t covered = 0;
  for (size_t i = 0; i + 4 <= by_name.size(); i += 4) covered += by_name.compare(i, 4, std::string(4, '\xff')) != 0;
  CHECK(covered > 100);
}

TEST_CASE("help and scenes list every flag and scene") {
  auto help = test::run_renderlab("render --help");
  CHECK(help.exit_code == 0);
  for (const char* flag : {"--scene", "--algo", "--shading", "--shininess", "--ambient", "--width", "--height",
                           "--camera", "--frames", "--threads", "--out", "--depth", "--inside", "--normals", "--interp"})
    CHECK(help.out.find(flag) != std::string::npos);
  auto scenes = test::run_renderlab("scenes");
  CHECK(scenes.exit_code == 0);
  for (const char* s : {"shading", "cycle", "intersect", "zfight", "checker", "dense", "showcase", "stanford-bunny",
                        "spot", "teapot", "suzanne", "cow", "fandisk"})
    CHECK(scenes.out.find(s) != std::string::npos);
  auto top = test::run_renderlab("--help");
  CHECK(top.out.find("zbuffer") != std::string::npos);
  CHECK(test::run_renderlab("frobnicate").exit_code == 2);
}

TEST_CASE("pano and capture: a captured panorama, looked around in, and their bad input") {
  const fs::path dir = test::temp_dir("cli_pano");
  const std::string pano = (dir / "showcase.png").string();
  test::RunResult r = test::run_renderlab("capture --height 128 --eye 0,1,2.5 --out " + pano + " --json " + (dir / "cap.json").string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  int w = 0, h = 0;
  REQUIRE(read_png_rgb8(pano, &w, &h).ok());
  CHECK(w == 256);
  CHECK(h == 128);
  CHECK(read_json(dir / "cap.json")["raycast_ms"].get<double>() > 0);
  // A cube rig stitched against the ray cast: close, and no holes.
  r = test::run_renderlab("capture --height 128 --eye 0,1,2.5 --rig cube --fov 100 --out " + (dir / "cube.png").string() +
                          " --json " + (dir / "cube.json").string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json cube = read_json(dir / "cube.json");
  CHECK(cube["holes"] == 0);
  CHECK(cube["rmse_vs_raycast"].get<double>() < 0.02);
  // Looking around: yaw 180 faces +Z, the seam.
  r = test::run_renderlab("pano --image " + pano + " --yaw 180 --width 64 --height 48 --out " + (dir / "view").string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(fs::exists(dir / "view" / "color.png"));
  const nlohmann::json j = read_json(dir / "view" / "render.json");
  CHECK(j["panorama_width"] == 256);
  CHECK(j["width"] == 64);
  // The camera block reads back like a render's.
  r = test::run_renderlab("pano --image " + pano + " --camera " + (dir / "view" / "render.json").string() +
                          " --width 64 --height 48 --out " + (dir / "again").string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(slurp(dir / "again" / "color.png") == slurp(dir / "view" / "color.png"));
  // Conversion to a cube map and back.
  r = test::run_renderlab("pano-convert --image " + pano + " --to-cube " + (dir / "cube").string() + " --face-size 32");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  std::string faces;
  for (const char* f : {"px", "nx", "py", "ny", "pz", "nz"}) faces += (faces.empty() ? "" : ",") + (dir / "cube" / (std::string(f) + ".png")).string();
  r = test::run_renderlab("pano --cube " + faces + " --width 32 --height 32 --out " + (dir / "from_cube").string());
  CHECK_MESSAGE(r.exit_code == 0, r.err);

  // A moviesphere: the rig against one camera turned over time (a quarter second a view).
  r = test::run_renderlab("capture --rig cube --frames 2 --fps 2 --height 64 --out " + (dir / "movie_rig").string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  r = test::run_renderlab("capture --rig cube --turned --dwell 250 --frames 2 --fps 2 --height 64 --out " + (dir / "movie_turned").string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json rig = read_json(dir / "movie_rig" / "movie.json"), turned = read_json(dir / "movie_turned" / "movie.json");
  CHECK(rig["frames"] == 2);
  CHECK(turned["dwell_ms"].get<double>() == doctest::Approx(250.0));
  CHECK(turned["times"][1].get<double>() == doctest::Approx(0.5));
  CHECK(read_png_rgb8((dir / "movie_turned" / "frame_0001.png").string(), &w, &h).ok());
  CHECK(w == 128);
  INFO("rig RMSE " << rig["mean_rmse_vs_raycast"] << ", turned " << turned["mean_rmse_vs_raycast"]);
  CHECK(turned["mean_rmse_vs_raycast"].get<double>() > 1.5 * rig["mean_rmse_vs_raycast"].get<double>());

  // Bad input: one line, the input named, nothing written.
  REQUIRE(write_png_srgb((dir / "square.png").string(), ColorImage(16, 16)).ok());
  write_text(dir / "broken.png", "not a png");
  struct Bad {
    std::string args, message;
    int code;
  };
  for (const Bad& b : {Bad{"pano --image " + (dir / "square.png").string(), "is 2:1", 1},
                       Bad{"pano --image " + (dir / "broken.png").string(), "broken.png: not an image", 1},
                       Bad{"pano --image " + (dir / "missing.png").string(), "missing.png: cannot open the file", 1},
                       Bad{"pano --image " + pano + " --fov 500", "--fov: 500 is out of range", 2},
                       Bad{"pano --image " + pano + " --yaw", "--yaw: needs a value", 2},
                       Bad{"pano --cube a.png,b.png", "--cube: needs six files", 1},
                       Bad{"pano --image " + pano + " --frobnicate 1", "unknown option '--frobnicate'", 2},
                       Bad{"capture --rig ring --views 3 --fov 100", "leaves holes", 2},
                       Bad{"capture --rig sphere", "--rig: 'sphere' is not raycast, cube or ring", 2},
                       Bad{"capture --frames 2 --scene teapot", "--frames: no animated scene 'teapot' (showcase)", 2},
                       Bad{"capture --frames 2 --turned", "give --rig cube or ring", 2},
                       Bad{"capture --frames 0", "--frames: 0 is out of range", 2},
                       Bad{"capture --dwell 5", "add --frames N", 2}}) {
    const fs::path out = dir / "bad";
    fs::remove_all(out);
    r = test::run_renderlab(b.args + " --out " + out.string());
    INFO(b.args << " -> " << r.err);
    CHECK(r.exit_code == b.code);
    CHECK(test::line_count(r.err) == 1);
    CHECK(r.err.find(b.message) != std::string::npos);
    CHECK(!fs::exists(out / "color.png"));
    CHECK(!fs::exists(out));
  }
  r = test::run_renderlab("pano-convert --image " + pano);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("give --to-cube DIR or --to-equirect FILE") != std::string::npos);
}

TEST_CASE("render --frames N: the ray casters build their BVH or kd-tree once, reported as build_ms") {
  const fs::path one = test::temp_dir("cli_build_one"), three = test::temp_dir("cli_build_three");
  for (const char* algo : {"raycast-bvh", "raycast-bvh4", "raycast-kd"}) {
    CAPTURE(algo);
    const std::string args = std::string("render --scene showcase --algo ") + algo + " --width 96 --height 54 --shadows";
    auto r1 = test::run_renderlab(args + " --frames 1 --out " + one.string());
    auto r3 = test::run_renderlab(args + " --frames 3 --out " + three.string());
    REQUIRE(r1.exit_code == 0);
    REQUIRE(r3.exit_code == 0);
    CHECK(r3.err.find("ms once") != std::string::npos);
    const auto j1 = read_json(one / "render.json"), j3 = read_json(three / "render.json");
    // One build in both runs; the frames after the first reuse it (the last frame's extra).
    CHECK(j1["builds"] == 1);
    CHECK(j3["builds"] == 1);
    CHECK(j3["build_ms"].get<double>() > 0.0);
    CHECK(j3["extra"]["accel_reused"] == 1.0);
    CHECK(j3["extra"]["build_ms"] == 0.0);
    CHECK(j1["extra"]["accel_reused"] == 0.0);
    CHECK(j1["extra"]["build_ms"].get<double>() == j1["build_ms"].get<double>());
    CHECK(j3["median_frame_ms"].get<double>() > 0.0);
    for (const char* stage : {"vertex", "setup", "raster", "shade", "total"}) CHECK(j3["times_ms"].contains(stage));
    // The reused structure draws the fresh one's frame, bit for bit.
    CHECK(slurp(one / "ids.u32") == slurp(three / "ids.u32"));
    CHECK(slurp(one / "depth.pfm") == slurp(three / "depth.pfm"));
    CHECK(slurp(one / "color.png") == slurp(three / "color.png"));
  }
  // Algorithms without an acceleration structure report no build.
  auto z = test::run_renderlab("render --scene cycle --width 32 --height 18 --frames 2 --out " + one.string());
  REQUIRE(z.exit_code == 0);
  CHECK_FALSE(read_json(one / "render.json").contains("build_ms"));
}

TEST_CASE("--aa PATTERN alone takes the pattern's natural 4 samples; --samples overrides it") {
  const fs::path dir = test::temp_dir("cli_aa_defaults");
  for (const char* pattern : {"grid", "rotated", "jittered", "msaa"}) {
    CAPTURE(pattern);
    auto r = test::run_renderlab(std::string("render --scene cycle --width 32 --height 18 --aa ") + pattern +
                                 " --out " + dir.string());
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("warning") == std::string::npos);
    const auto j = read_json(dir / "render.json");
    CHECK(j["settings"]["samples"] == 4);
    CHECK(j["extra"]["samples"] == 4.0);
    // The command render.json records renders the same thing again.
    CHECK(j["command"].get<std::string>().find(std::string("--aa ") + pattern + " --samples 4") != std::string::npos);
  }
  auto nine = test::run_renderlab("render --scene cycle --width 32 --height 18 --aa grid --samples 9 --out " + dir.string());
  REQUIRE(nine.exit_code == 0);
  CHECK(read_json(dir / "render.json")["settings"]["samples"] == 9);
  auto none = test::run_renderlab("render --scene cycle --width 32 --height 18 --aa none --out " + dir.string());
  REQUIRE(none.exit_code == 0);
  CHECK(read_json(dir / "render.json")["settings"]["samples"] == 1);
  CHECK(test::run_renderlab("render --help").out.find("default 4") != std::string::npos);
}

TEST_CASE("a flag the chosen algorithm does not use is a one-line warning, not a silent no-op") {
  const fs::path dir = test::temp_dir("cli_unused_flags");
  struct Case {
    std::string args, flag;
  } cases[] = {
      {"--algo zbuffer --shadows", "--shadows"},
      {"--algo painter-bsp --intersect moller", "--intersect"},
      {"--algo raycast-bvh --sort near", "--sort"},
      {"--algo raycast --cull", "--cull"},
      {"--algo raycast-kd --inside barycentric", "--inside"},
      {"--algo raycast-bvh --interp affine", "--interp"},
      {"--aa grid --aa-seed 7", "--aa-seed"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    auto r = test::run_renderlab("render --scene cycle --width 32 --height 18 " + c.args + " --out " + dir.string());
    CHECK(r.exit_code == 0);
    CHECK(r.err.find("renderlab: warning: " + c.flag + ": ignored") != std::string::npos);
  }
  // Used flags warn about nothing.
  for (const char* used : {"--algo raycast-bvh --shadows --intersect moller", "--algo painter --sort near --cull",
                           "--algo zbuffer --inside barycentric --interp affine", "--aa jittered --aa-seed 7"}) {
    CAPTURE(used);
    auto r = test::run_renderlab(std::string("render --scene cycle --width 32 --height 18 ") + used + " --out " + dir.string());
    CHECK(r.exit_code == 0);
    CHECK(r.err.find("warning") == std::string::npos);
  }
}

TEST_CASE("--scene dense:N renders the dense terrain with about N triangles") {
  auto dir = test::temp_dir("cli_dense_n");
  auto r = test::run_renderlab("render --scene dense:2k --width 64 --height 36 --out " + dir.string());
  REQUIRE(r.exit_code == 0);
  nlohmann::json j = read_json(dir / "render.json");
  CHECK(j["scene"] == "dense:2k");  // as given; 2 * round(sqrt(2000 / 2))^2 = 2 * 32^2 triangles
  CHECK(j["counters"]["triangles_in"].get<uint64_t>() == 2048);
}
