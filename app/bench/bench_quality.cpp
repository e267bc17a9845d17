// Speed against accuracy (lecture 8, "Aliasing", "Super Sampling", "Texture Mapping"): for
// each algorithm and anti-aliasing pattern on the `checker` and `shading` scenes, the median
// time per frame and the error against a reference, as a table (CSV and JSON) for the
// speed-accuracy frontier charts (bench_charts.h: DIR/quality_frontier_SCENE.png,
// DIR/quality_samples_SCENE.png).
//
// Reference: the z-buffer with the 16 x 16 ordered grid (256 samples per pixel) and
// bilinear texture filtering, i.e. the pixel-area average of the scene, up to the box
// filter. Error: RMSE and PSNR (core/rlab/image/metrics.h) of linear colour clamped to [0, 1] over
// the whole image and over edge pixels only (3 x 3 neighbourhoods of the reference's first-sample
// ids with more than one id).
//
// Rows: every CPU algorithm x pattern (none, grid 4/16/64, rotated 4, jittered 4/16, msaa
// 4/16) with bilinear filtering (supersampling is the anti-aliasing under study, not
// mipmapping); then, with no supersampling, the texture filters nearest, bilinear and
// trilinear (mipmapping as the texture's own anti-aliasing), and trilinear + msaa 4; and
// the GPU (`gl`, Mesa through EGL, headless) when a context can be made: its three filters,
// its multisampling (the counts it supports) and supersampling passes (grid 4/16, rotated 4).
// Time: wall clock of render() (or the GPU's own median), median of --rounds runs.
#include "bench.h"
#include "bench_charts.h"

#include "gl/gpu_renderer.h"
#include "gl/headless_context.h"
#include "gl/multisample.h"

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/image/metrics.h>
#include <rlab/scene/builtin_scenes.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rlab::bench {

namespace {

struct Options {
  std::string out = "bench-out/quality";
  std::vector<std::string> scenes = {"checker", "shading"};
  std::vector<std::string> algorithms = {"zbuffer", "painter-bsp", "raycast-bvh", "gl"};
  int width = 480, height = 270, rounds = 3, threads = 0;
};

struct Pattern {
  AntiAliasing aa;
  int samples;
};
const Pattern kPatterns[] = {{AntiAliasing::none, 1},     {AntiAliasing::grid, 4},     {AntiAliasing::grid, 16},
                             {AntiAliasing::grid, 64},    {AntiAliasing::rotated, 4},  {AntiAliasing::jittered, 4},
                             {AntiAliasing::jittered, 16}, {AntiAliasing::msaa, 4},    {AntiAliasing::msaa, 16}};

struct Row {
  std::string scene, algorithm, pattern, filter;
  int samples = 1;
  double ms = 0;
  ErrorStats all, edge;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, ','))
    if (!part.empty()) out.push_back(part);
  return out;
}

bool parse_options(const std::vector<std::string>& args, Options& o) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&]() -> const std::string* { return i + 1 < args.size() ? &args[++i] : nullptr; };
    const std::string* v = nullptr;
    if (a == "--help") {
      std::printf("renderlab bench quality [--out DIR] [--scenes a,b] [--algos a,b] [--width W] [--height H]\n"
                  "                        [--rounds N] [--threads N]\n"
                  "  writes DIR/quality.csv and DIR/quality.json: time per frame and RMSE/PSNR against\n"
                  "  the 16x16-grid z-buffer reference, per algorithm, AA pattern and texture filter, and\n"
                  "  their charts DIR/quality_frontier_SCENE.png and DIR/quality_samples_SCENE.png\n");
      return false;
    }
    if (!(v = next())) {
      std::fprintf(stderr, "renderlab: error: %s needs a value\n", a.c_str());
      return false;
    }
    try {
      if (a == "--out") o.out = *v;
      else if (a == "--scenes") o.scenes = split(*v);
      else if (a == "--algos") o.algorithms = split(*v);
      else if (a == "--width") o.width = std::stoi(*v);
      else if (a == "--height") o.height = std::stoi(*v);
      else if (a == "--rounds") o.rounds = std::max(1, std::stoi(*v));
      else if (a == "--threads") o.threads = std::stoi(*v);
      else {
        std::fprintf(stderr, "renderlab: error: unknown option %s (see --help)\n", a.c_str());
        return false;
      }
    } catch (...) {
      std::fprintf(stderr, "renderlab: error: %s: '%s' is not a number\n", a.c_str(), v->c_str());
      return false;
    }
  }
  return true;
}

std::string pattern_name(const RenderSettings& s) {
  return s.aa == AntiAliasing::none ? "none" : std::string(to_string(s.aa)) + " " + std::to_string(s.samples);
}

struct Gpu {
  std::unique_ptr<gl::HeadlessContext> context;
  std::unique_ptr<gl::GpuRenderer> renderer;
};

// The GPU, when it works headless (else a note, and no gl rows).
Gpu open_gpu() {
  Gpu gpu;
  auto context = gl::HeadlessContext::create();
  if (!context) {
    std::fprintf(stderr, "renderlab: note: no gl rows (%s)\n", context.error().c_str());
    return gpu;
  }
  auto renderer = gl::GpuRenderer::create();
  if (!renderer) {
    std::fprintf(stderr, "renderlab: note: no gl rows (%s)\n", renderer.error().c_str());
    return gpu;
  }
  gpu.context = std::move(*context);
  gpu.renderer = std::move(*renderer);
  return gpu;
}

// The rows of one scene: each setting timed over the rounds and its first frame compared
// with the reference.
struct SceneBench {
  const Options& o;
  Gpu& gpu;
  const std::string& scene_name;
  const Scene& scene;
  const Camera camera;
  const RenderSettings base;
  const Frame& ref;
  const Image<uint8_t> edges;
  std::vector<Row>& rows;

  bool measure(const RenderSettings& s) {
    Row row;
    row.scene = scene_name;
    row.algorithm = s.algorithm;
    row.pattern = pattern_name(s);
    row.samples = s.samples;
    row.filter = to_string(s.texture_filter);
    std::vector<double> times;
    Frame frame;
    for (int r = 0; r < o.rounds; ++r) {
      Expected<Frame> f = make_error("");
      if (s.algorithm == "gl") {
        f = gpu.renderer->render(camera, s, 1);
        if (f) times.push_back(f->times.total_ms);
      } else {
        auto t0 = Clock::now();
        f = render(scene, camera, s);
        times.push_back(ms_since(t0));
      }
      if (!f) {
        std::fprintf(stderr, "renderlab: error: %s %s: %s\n", s.algorithm.c_str(), row.pattern.c_str(),
                     f.error().c_str());
        return false;
      }
      if (r == 0) frame = std::move(*f);
    }
    row.ms = median(times);
    row.all = color_error(frame.color, ref.color);
    row.edge = color_error(frame.color, ref.color, &edges);
    std::printf("  %-12s %-12s %-9s %9.2f ms  rmse %.5f  psnr %6.2f dB  edge rmse %.5f  edge psnr %6.2f dB\n",
                row.algorithm.c_str(), row.pattern.c_str(), row.filter.c_str(), row.ms, row.all.rmse,
                row.all.psnr, row.edge.rmse, row.edge.psnr);
    std::fflush(stdout);
    rows.push_back(row);
    return true;
  }

  // The GPU: the texture filters, then GL multisampling (the counts this GPU supports) and
  // supersampling passes. False: a render failed.
  bool gl_rows() {
    if (!gpu.renderer) return true;
    if (Status st = gpu.renderer->set_scene(scene); !st) {
      std::fprintf(stderr, "renderlab: note: no gl rows for %s (%s)\n", scene_name.c_str(), st.error().c_str());
      return true;
    }
    for (TextureFilter f : {TextureFilter::bilinear, TextureFilter::nearest, TextureFilter::trilinear}) {
      RenderSettings s = base;
      s.algorithm = "gl";
      s.texture_filter = f;
      if (!measure(s)) return false;
    }
    for (const Pattern& p : kPatterns) {
      RenderSettings s = base;
      s.algorithm = "gl";
      s.aa = p.aa;
      s.samples = p.samples;
      if (p.aa == AntiAliasing::none || p.aa == AntiAliasing::jittered) continue;
      if (p.aa == AntiAliasing::msaa && !gl::check_msaa_samples(p.samples, s.depth)) continue;
      if (p.aa == AntiAliasing::grid && p.samples > 16) continue;  // a readback per pass
      if (!measure(s)) return false;
    }
    return true;
  }

  // A core algorithm: every pattern, the texture filters without supersampling, and
  // mipmaps with multisampling. False: a render failed.
  bool core_rows(const std::string& algo) {
    for (const Pattern& p : kPatterns) {
      RenderSettings s = base;
      s.algorithm = algo;
      s.aa = p.aa;
      s.samples = p.samples;
      if (!measure(s)) return false;
    }
    for (TextureFilter f : {TextureFilter::nearest, TextureFilter::trilinear}) {
      RenderSettings s = base;
      s.algorithm = algo;
      s.texture_filter = f;
      if (!measure(s)) return false;
    }
    RenderSettings s = base;
    s.algorithm = algo;
    s.texture_filter = TextureFilter::trilinear;
    s.aa = AntiAliasing::msaa;
    s.samples = 4;
    return measure(s);
  }
};

// Writes DIR/quality.csv and DIR/quality.json. False: a file could not be written.
bool write_tables(const Options& o, const std::vector<Row>& rows) {
  const std::filesystem::path csv_path = std::filesystem::path(o.out) / "quality.csv";
  const std::filesystem::path json_path = std::filesystem::path(o.out) / "quality.json";
  std::ofstream csv(csv_path), js(json_path);
  csv << "scene,algorithm,pattern,samples,filter,median_ms,rmse,psnr_db,edge_rmse,edge_psnr_db,edge_pixels\n";
  js << "{\n  \"width\": " << o.width << ",\n  \"height\": " << o.height << ",\n  \"rounds\": " << o.rounds
     << ",\n  \"reference\": \"zbuffer, grid 256, bilinear\",\n  \"rows\": [\n";
  auto num = [](double v) {
    if (!std::isfinite(v)) return std::string("null");
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", v);
    return std::string(b);
  };
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    csv << r.scene << ',' << r.algorithm << ',' << r.pattern << ',' << r.samples << ',' << r.filter << ','
        << num(r.ms) << ',' << num(r.all.rmse) << ',' << num(r.all.psnr) << ',' << num(r.edge.rmse) << ','
        << num(r.edge.psnr) << ',' << r.edge.pixels << '\n';
    js << "    {\"scene\": \"" << r.scene << "\", \"algorithm\": \"" << r.algorithm << "\", \"pattern\": \""
       << r.pattern << "\", \"samples\": " << r.samples << ", \"filter\": \"" << r.filter
       << "\", \"median_ms\": " << num(r.ms) << ", \"rmse\": " << num(r.all.rmse) << ", \"psnr_db\": "
       << num(r.all.psnr) << ", \"edge_rmse\": " << num(r.edge.rmse) << ", \"edge_psnr_db\": " << num(r.edge.psnr)
       << ", \"edge_pixels\": " << r.edge.pixels << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  js << "  ]\n}\n";
  if (!csv || !js) {
    std::fprintf(stderr, "renderlab: error: cannot write %s\n", o.out.c_str());
    return false;
  }
  std::printf("wrote %s and %s\n", csv_path.string().c_str(), json_path.string().c_str());
  return true;
}

}  // namespace

int bench_quality(const std::vector<std::string>& args) {
  Options o;
  if (!parse_options(args, o)) return args.empty() || args[0] != "--help" ? 2 : 0;
  std::filesystem::create_directories(o.out);
  const bool want_gl = std::find(o.algorithms.begin(), o.algorithms.end(), "gl") != o.algorithms.end();
  Gpu gpu = want_gl ? open_gpu() : Gpu{};

  std::vector<Row> rows;
  for (const std::string& scene_name : o.scenes) {
    // The scene and its settings.
    auto scene = make_builtin_scene(scene_name);
    if (!scene) {
      std::fprintf(stderr, "renderlab: error: %s\n", scene.error().c_str());
      return 1;
    }
    const Camera camera = scene->camera ? *scene->camera : framing_camera(*scene);
    RenderSettings base;
    base.width = o.width;
    base.height = o.height;
    base.threads = o.threads;
    base.texture_filter = TextureFilter::bilinear;

    // The reference: the z-buffer with the 16 x 16 grid.
    RenderSettings ref_settings = base;
    ref_settings.algorithm = "zbuffer";
    ref_settings.aa = AntiAliasing::grid;
    ref_settings.samples = kMaxSamples;
    auto t_ref = Clock::now();
    auto ref = render(*scene, camera, ref_settings);
    if (!ref) {
      std::fprintf(stderr, "renderlab: error: %s\n", ref.error().c_str());
      return 1;
    }
    Image<uint8_t> edges = edge_mask(ref->ids);
    std::printf("%s %dx%d: reference (zbuffer, grid 256, bilinear) %.0f ms\n", scene_name.c_str(), o.width,
                o.height, ms_since(t_ref));

    // The rows, algorithm by algorithm.
    SceneBench bench{o, gpu, scene_name, *scene, camera, base, *ref, std::move(edges), rows};
    for (const std::string& algo : o.algorithms) {
      if (algo == "gl") {
        if (!bench.gl_rows()) return 1;
        continue;
      }
      if (!find_algorithm(algo)) {
        std::fprintf(stderr, "renderlab: error: unknown algorithm '%s'\n", algo.c_str());
        return 2;
      }
      if (!bench.core_rows(algo)) return 1;
    }
  }
  if (!write_tables(o, rows)) return 1;
  return report_charts(write_quality_charts(o.out + "/quality.csv", o.out));
}

}  // namespace rlab::bench
