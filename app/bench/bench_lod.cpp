// Levels of detail (lecture "Simplify the Virtual World", "Mesh Simplification"): our
// quadric-error simplification (core/rlab/simplify, Garland & Heckbert 1997) against
// meshoptimizer's meshopt_simplify (Kapoulkine; built in with -DRLAB_WITH_MESHOPTIMIZER=ON) at
// the same triangle counts on the course's meshes.
//
// Per mesh, ratio and method:
//  - time: median over --runs of the wall clock and of the thread's CPU time
//    (CLOCK_THREAD_CPUTIME_ID: both simplifiers are single-threaded; on a shared machine the
//    CPU time is the steadier figure);
//  - geometry: the sampled symmetric Hausdorff and mean distance to the full mesh
//    (core/rlab/simplify/mesh_distance.h, the same sampler for both), / bounding-box diagonal;
//  - image: the z-buffer (480x270 by default) from a ring of --views cameras around the mesh
//    (every 45 degrees at 20 degrees elevation, framing its bounding sphere), against the full
//    mesh from the same camera: colour RMSE (linear, clamped, over every pixel of every view)
//    and silhouette pixels (background in one image and not in the other), per view.
// meshopt_simplify is called with target_error = 1 (no error stop), options 0, on the same
// index and position arrays; it keeps the wedges' attributes (it only removes vertices). Its
// level gets the same normals policy as ours: recomputed area-weighted when ours were
// (simplify.h NormalMode::automatic: the mesh's normals were the loader's area-weighted
// ones), so the image error compares the geometry the two chose.
#include "bench.h"

#include "cli/assets.h"

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/image/metrics.h>
#include <rlab/scene/scene_io.h>
#include <rlab/simplify/mesh_distance.h>
#include <rlab/simplify/simplify.h>

#ifdef RLAB_HAVE_MESHOPTIMIZER
#include <meshoptimizer.h>
#endif

#include <time.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rlab::bench {

namespace {

struct Options {
  std::string out = "bench-out/lod";
  std::vector<std::string> meshes = {"stanford-bunny", "spot", "teapot", "suzanne", "cow", "fandisk"};
  std::vector<double> ratios = {0.5, 0.25, 0.1};
  int runs = 5, views = 8, width = 480, height = 270, samples = 50000;
  simp::CollapseOrder order = simp::CollapseOrder::passes;  // ours: --order passes|heap
};

struct Row {
  std::string mesh, method;
  double ratio = 0;
  size_t triangles_in = 0, triangles_out = 0;
  double wall_ms = 0, cpu_ms = 0, hausdorff = 0, mean = 0, rmse = 0, silhouette = 0;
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
    if (a == "--help") {
      std::printf("renderlab bench lod [--out DIR] [--meshes a,b] [--ratios 0.5,0.25,0.1] [--runs N] [--views N]\n"
                  "                    [--width W] [--height H] [--samples N] [--order passes|heap]\n"
                  "  ours vs meshopt_simplify (when built with -DRLAB_WITH_MESHOPTIMIZER=ON) at the same triangle\n"
                  "  counts: time, sampled Hausdorff/mean distance, image RMSE and silhouette pixels against the\n"
                  "  full mesh over a ring of views; writes DIR/lod.csv. --order: our collapse order (simplify.h\n"
                  "  CollapseOrder: passes, the default and fast one, or heap, the readable one)\n");
      return false;
    }
    if (i + 1 >= args.size()) {
      std::fprintf(stderr, "renderlab: error: %s needs a value\n", a.c_str());
      return false;
    }
    const std::string& v = args[++i];
    try {
      if (a == "--out") o.out = v;
      else if (a == "--meshes") o.meshes = split(v);
      else if (a == "--ratios") {
        o.ratios.clear();
        for (const std::string& r : split(v)) {
          double x = std::stod(r);
          if (!(x > 0 && x <= 1)) {
            std::fprintf(stderr, "renderlab: error: --ratios: %s is not in (0, 1]\n", r.c_str());
            return false;
          }
          o.ratios.push_back(x);
        }
      } else if (a == "--runs") o.runs = std::max(1, std::stoi(v));
      else if (a == "--views") o.views = std::max(1, std::stoi(v));
      else if (a == "--width") o.width = std::clamp(std::stoi(v), 16, 4096);
      else if (a == "--height") o.height = std::clamp(std::stoi(v), 16, 4096);
      else if (a == "--samples") o.samples = std::max(1, std::stoi(v));
      else if (a == "--order") {
        if (v != "passes" && v != "heap") {
          std::fprintf(stderr, "renderlab: error: --order: '%s' is neither passes nor heap\n", v.c_str());
          return false;
        }
        o.order = v == "heap" ? simp::CollapseOrder::heap : simp::CollapseOrder::passes;
      } else {
        std::fprintf(stderr, "renderlab: error: unknown option %s (see --help)\n", a.c_str());
        return false;
      }
    } catch (...) {
      std::fprintf(stderr, "renderlab: error: %s: '%s' is not a number\n", a.c_str(), v.c_str());
      return false;
    }
  }
  return true;
}

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

// The scene to render: the loaded one's materials, textures and lights, with `meshes`.
Scene with_meshes(const Scene& base, std::vector<Mesh> meshes) {
  Scene s;
  s.name = base.name;
  s.materials = base.materials;
  s.textures = base.textures;
  s.lights = base.lights;
  s.ambient = base.ambient;
  s.background = base.background;
  s.meshes = std::move(meshes);
  return s;
}

// The ring of cameras around the mesh's bounding sphere.
std::vector<Camera> ring(const Mesh& m, int views) {
  Aabb box;
  for (const Vec3& p : m.positions) box.extend(p);
  Vec3 centre = 0.5f * (box.lo + box.hi);
  float radius = 0.5f * glm::length(box.hi - box.lo);
  float fov = 40.0f;
  float distance = radius / std::sin(glm::radians(fov) * 0.5f) * 1.05f;
  std::vector<Camera> cams;
  for (int i = 0; i < views; ++i) {
    float yaw = 2.0f * kPi * float(i) / float(views), pitch = glm::radians(20.0f);
    Vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    cams.push_back(look_at(centre + distance * dir, centre, {0, 1, 0}, fov, 0.05f * distance, distance + 2 * radius));
  }
  return cams;
}

struct Reference {
  std::vector<Frame> frames;
};

// Image error of `scene` against the references: RMSE over every pixel of every view, and
// silhouette pixels per view.
bool image_error(const Scene& scene, const std::vector<Camera>& cams, const RenderSettings& s, const Reference& ref,
                 double& rmse, double& silhouette) {
  double se = 0;
  uint64_t pixels = 0, sil = 0;
  for (size_t v = 0; v < cams.size(); ++v) {
    auto f = render(scene, cams[v], s);
    if (!f) {
      std::fprintf(stderr, "renderlab: error: %s: %s\n", scene.name.c_str(), f.error().c_str());
      return false;
    }
    ErrorStats e = color_error(f->color, ref.frames[v].color);
    se += e.rmse * e.rmse * double(e.pixels);
    pixels += e.pixels;
    for (size_t i = 0; i < f->ids.pixels.size(); ++i)
      sil += (f->ids.pixels[i] == kBackgroundId) != (ref.frames[v].ids.pixels[i] == kBackgroundId);
  }
  rmse = std::sqrt(se / double(std::max<uint64_t>(1, pixels)));
  silhouette = double(sil) / double(cams.size());
  return true;
}

}  // namespace

int bench_lod(const std::vector<std::string>& args) {
  Options o;
  if (!parse_options(args, o)) return args.empty() || args[0] != "--help" ? 2 : 0;
#ifndef RLAB_HAVE_MESHOPTIMIZER
  std::printf("note: meshoptimizer is not built in (configure with -DRLAB_WITH_MESHOPTIMIZER=ON): ours alone\n");
#endif
  std::vector<Row> rows;
  RenderSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  settings.algorithm = "zbuffer";
  std::printf("%-15s %5s %-8s %8s %8s %9s %9s %9s %10s %8s %8s\n", "mesh", "ratio", "method", "tris", "wall ms",
              "cpu ms", "hausdorff", "mean", "rmse", "silh px", "");
  for (const std::string& name : o.meshes) {
    std::optional<std::string> path = cli::find_asset_model(name);
    auto scene = load_scene_file(path ? *path : name);
    if (!scene) {
      std::fprintf(stderr, "renderlab: error: %s\n", scene.error().c_str());
      return 1;
    }
    std::vector<int> material;
    Mesh full = simp::merge_meshes(*scene, material);
    full.name = name;
    size_t n = full.indices.size() / 3;
    // The full mesh's own split (the references use the same merged vertices as the levels).
    simp::SimplifiedMesh whole;
    whole.mesh = full;
    whole.triangle_material = material;
    whole.source_triangle.resize(n);
    std::vector<Camera> cams = ring(full, o.views);
    Reference ref;
    Scene full_scene = with_meshes(*scene, simp::split_by_material(whole));
    for (const Camera& c : cams) {
      auto f = render(full_scene, c, settings);
      if (!f) {
        std::fprintf(stderr, "renderlab: error: %s: %s\n", name.c_str(), f.error().c_str());
        return 1;
      }
      ref.frames.push_back(std::move(*f));
    }
    // Which material each vertex has (merge_meshes gives each primitive its own vertices).
    std::vector<int> vertex_material(full.positions.size(), full.material);
    for (size_t t = 0; t < n; ++t)
      for (int i = 0; i < 3; ++i) vertex_material[full.indices[3 * t + size_t(i)]] = material[t];

    for (double ratio : o.ratios) {
      size_t target = std::max<size_t>(1, size_t(std::llround(ratio * double(n))));
      [[maybe_unused]] bool recomputed = false;  // whether our level's normals were recomputed (for meshopt's)
      auto measure = [&](const std::string& method, const simp::SimplifiedMesh& result, std::vector<double>& wall,
                         std::vector<double>& cpu) {
        Row row;
        row.mesh = name, row.method = method, row.ratio = ratio, row.triangles_in = n;
        row.triangles_out = result.mesh.indices.size() / 3;
        row.wall_ms = median(wall), row.cpu_ms = median(cpu);
        auto d = simp::mesh_distance(full, result.mesh, size_t(o.samples));
        if (d) row.hausdorff = d->hausdorff / d->diagonal, row.mean = d->mean / d->diagonal;
        Scene level = with_meshes(*scene, simp::split_by_material(result));
        if (!image_error(level, cams, settings, ref, row.rmse, row.silhouette)) return false;
        std::printf("%-15s %5.2f %-8s %8zu %8.3f %9.3f %9.5f %9.6f %10.5f %8.1f\n", name.c_str(), ratio, method.c_str(),
                    row.triangles_out, row.wall_ms, row.cpu_ms, row.hausdorff, row.mean, row.rmse, row.silhouette);
        std::fflush(stdout);
        rows.push_back(row);
        return true;
      };
      // Ours.
      {
        simp::SimplifyOptions so;
        so.target_triangles = target;
        so.order = o.order;
        std::vector<double> wall, cpu;
        std::optional<simp::SimplifiedMesh> result;
        recomputed = false;
        for (int r = 0; r < o.runs; ++r) {
          double c0 = thread_cpu_ms();
          auto t0 = Clock::now();
          auto s = simp::simplify(full, so, &material);
          wall.push_back(ms_since(t0));
          cpu.push_back(thread_cpu_ms() - c0);
          if (!s) {
            std::fprintf(stderr, "renderlab: error: %s: %s\n", name.c_str(), s.error().c_str());
            return 1;
          }
          result = std::move(*s);
        }
        recomputed = result->normals_recomputed;
        if (!measure("ours", *result, wall, cpu)) return 1;
      }
#ifdef RLAB_HAVE_MESHOPTIMIZER
      {
        std::vector<unsigned int> out(full.indices.size());
        std::vector<double> wall, cpu;
        size_t count = 0;
        for (int r = 0; r < o.runs; ++r) {
          double c0 = thread_cpu_ms();
          auto t0 = Clock::now();
          count = meshopt_simplify(out.data(), full.indices.data(), full.indices.size(), &full.positions[0].x,
                                   full.positions.size(), sizeof(Vec3), 3 * target, 1.0f, 0, nullptr);
          wall.push_back(ms_since(t0));
          cpu.push_back(thread_cpu_ms() - c0);
        }
        simp::SimplifiedMesh mo;
        mo.mesh = full;
        mo.mesh.indices.assign(out.begin(), out.begin() + long(count));
        for (size_t t = 0; t < count / 3; ++t) mo.triangle_material.push_back(vertex_material[out[3 * t]]);
        mo.source_triangle.assign(count / 3, 0);
        if (recomputed) {  // the same normals policy as ours (simplify.h NormalMode::automatic)
          mo.mesh.normals.clear();
          compute_vertex_normals(mo.mesh);
        }
        if (!measure("meshopt", mo, wall, cpu)) return 1;
      }
#endif
    }
  }
  // The CSV, and the targets' verdicts.
  std::filesystem::create_directories(o.out);
  std::string csv_path = o.out + "/lod.csv";
  std::ofstream csv(csv_path);
  csv << "mesh,ratio,method,triangles_in,triangles_out,wall_ms,cpu_ms,hausdorff,mean_distance,rmse,silhouette_px\n";
  for (const Row& r : rows)
    csv << r.mesh << "," << r.ratio << "," << r.method << "," << r.triangles_in << "," << r.triangles_out << ","
        << r.wall_ms << "," << r.cpu_ms << "," << r.hausdorff << "," << r.mean << "," << r.rmse << "," << r.silhouette
        << "\n";
  if (!csv) {
    std::fprintf(stderr, "renderlab: error: %s: could not write\n", csv_path.c_str());
    return 1;
  }
#ifdef RLAB_HAVE_MESHOPTIMIZER
  std::printf("\ntargets (ours / meshopt):   rmse <= 1 at 25 %% and 10 %%, cpu time <= 2\n");
  for (size_t i = 0; i + 1 < rows.size(); i += 2) {
    const Row &a = rows[i], &b = rows[i + 1];
    bool judged = std::abs(a.ratio - 0.25) < 1e-9 || std::abs(a.ratio - 0.1) < 1e-9;
    std::printf("%-15s %5.2f  rmse %.3f%s  silhouette %.3f  hausdorff %.3f  cpu %.2f%s\n", a.mesh.c_str(), a.ratio,
                a.rmse / std::max(1e-12, b.rmse), judged ? (a.rmse <= b.rmse ? " ok" : " MISSED") : "",
                a.silhouette / std::max(1e-12, b.silhouette), a.hausdorff / std::max(1e-12, b.hausdorff),
                a.cpu_ms / std::max(1e-12, b.cpu_ms), a.cpu_ms <= 2 * b.cpu_ms ? " ok" : " MISSED");
  }
#endif
  std::printf("\n%s\n", csv_path.c_str());
  return 0;
}

}  // namespace rlab::bench
