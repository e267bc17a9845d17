// `renderlab simplify MESH (--ratio R | --target N | --error E) --out FILE.obj|FILE.glb [--json FILE]`:
// quadric-error simplification (core/rlab/simplify, docs/simplify.md) of a course mesh or a
// mesh file, written as OBJ + MTL or as binary glTF (core/rlab/scene/gltf_writer.h), with its figures (triangles, time, quadric error, measured
// Hausdorff and mean distance) on stdout and in the JSON.
#include "commands.h"
#include "options.h"
#include "scene_source.h"

#include <rlab/base/timing.h>
#include <rlab/image/image.h>
#include <rlab/scene/gltf_writer.h>
#include <rlab/scene/obj_writer.h>
#include <rlab/simplify/mesh_distance.h>
#include <rlab/simplify/simplify.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

namespace rlab::cli {

namespace {

const char* kSimplifyHelp =
    "usage: renderlab simplify MESH (--ratio R | --target N | --error E) --out FILE.obj|FILE.glb\n"
    "                          [--json FILE]"
    " [--samples N]\n\n"
    "Simplifies MESH (a mesh in assets/models by name, e.g. stanford-bunny, spot; a built-in scene;\n"
    "or a .gltf/.glb/.obj file) by quadric-error edge collapse (Garland & Heckbert 1997), keeping\n"
    "boundaries, uv/normal/material seams and the corners where they meet, and writes FILE.obj with\n"
    "FILE.mtl beside it, or a binary glTF FILE.glb (world space, one group / one mesh per material;\n"
    "textures are not written).\n"
    "  --ratio R    keep R of the triangles, 0 < R <= 1\n"
    "  --target N   keep N triangles (N >= 1)\n"
    "  --error E    collapse while the error stays within E of the bounding-box diagonal\n"
    "               (the stops combine: the first reached ends it)\n"
    "  --json FILE  triangles_in, triangles_out, simplify_ms, error (quadric-derived: the largest\n"
    "               sqrt of a collapse's mean squared distance to its planes, / diagonal),\n"
    "               hausdorff and mean_distance (sampled, measured, / diagonal)\n"
    "  --samples N  surface samples per mesh for the measured distances (default 100000)\n";

int fail(const std::string& message, int code) {
  print_error(message);
  return code;
}

}  // namespace

int run_simplify(const std::vector<std::string>& args) {
  std::string mesh_name, out, json_path;
  simp::SimplifyOptions options;
  int samples = 100000;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") return std::printf("%s", kSimplifyHelp), 0;
    if (a.rfind("--", 0) != 0) {
      if (!mesh_name.empty()) return fail("simplify: two meshes given ('" + mesh_name + "', '" + a + "')", 2);
      mesh_name = a;
      continue;
    }
    if (i + 1 >= args.size()) return fail(a + ": needs a value", 2);
    const std::string& v = args[++i];
    if (a == "--ratio" || a == "--error") {
      auto f = parse_float(a, v);
      if (!f) return fail(f.error(), 2);
      if (a == "--ratio") {
        if (!(*f > 0.0f && *f <= 1.0f)) return fail("--ratio: " + v + " is not in (0, 1]", 2);
        options.ratio = *f;
      } else {
        if (!(*f >= 0.0f)) return fail("--error: " + v + " is not a number >= 0", 2);
        options.max_error = *f;
      }
    } else if (a == "--target" || a == "--samples") {
      auto n = parse_int(a, v);
      if (!n) return fail(n.error(), 2);
      if (*n < 1) return fail(a + ": " + v + " must be at least 1", 2);
      if (a == "--target") options.target_triangles = size_t(*n);
      else samples = *n;
    } else if (a == "--out") {
      out = v;
    } else if (a == "--json") {
      json_path = v;
    } else {
      return fail("simplify: unknown option '" + a + "' (simplify --help lists them)", 2);
    }
  }
  if (mesh_name.empty()) return fail("simplify: no MESH given (simplify --help)", 2);
  if (!options.ratio && !options.target_triangles && !options.max_error)
    return fail("simplify: give --ratio R, --target N or --error E", 2);
  if (out.empty()) return fail("simplify: no --out FILE.obj or FILE.glb given", 2);
  std::string ext = std::filesystem::path(out).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".obj" && ext != ".glb")
    return fail("--out: '" + out + "': only .obj (with its .mtl) and .glb are written", 2);

  std::vector<std::string> warnings;
  auto scene = load_scene(mesh_name, &warnings);
  if (!scene) return fail(scene.error(), 1);
  for (const std::string& w : warnings) std::fprintf(stderr, "renderlab: warning: %s\n", w.c_str());
  std::vector<int> material;
  Mesh merged = simp::merge_meshes(*scene, material);
  merged.name = mesh_name;
  auto t0 = Clock::now();
  auto result = simp::simplify(merged, options, &material);
  double ms = ms_since(t0);
  if (!result) return fail(mesh_name + ": " + result.error(), 1);
  auto distance = simp::mesh_distance(merged, result->mesh, size_t(samples));
  if (!distance) return fail(distance.error(), 1);

  std::vector<Mesh> parts = simp::split_by_material(*result);
  std::vector<FileContent> files;
  if (ext == ".glb") {
    auto glb = encode_glb(parts, scene->materials);
    if (!glb) return fail(out + ": " + glb.error(), 1);
    files.push_back({out, std::move(*glb)});
  } else {
    std::string mtl_path = std::filesystem::path(out).replace_extension(".mtl").string();
    ObjText text = encode_obj(parts, scene->materials, std::filesystem::path(mtl_path).filename().string());
    files = {{out, Bytes(text.obj.begin(), text.obj.end())}, {mtl_path, Bytes(text.mtl.begin(), text.mtl.end())}};
  }
  double diagonal = result->diagonal > 0 ? result->diagonal : 1.0;
  nlohmann::json j = {{"mesh", mesh_name},
                      {"out", out},
                      {"triangles_in", result->triangles_in},
                      {"triangles_out", result->mesh.indices.size() / 3},
                      {"simplify_ms", ms},
                      {"error", result->error},
                      {"error_kind", "quadric: the largest sqrt(mean squared distance to the planes) of a collapse, / diagonal"},
                      {"hausdorff", distance->hausdorff / diagonal},
                      {"mean_distance", distance->mean / diagonal},
                      {"distance_kind", "sampled symmetric Hausdorff and mean distance, / diagonal"},
                      {"distance_samples", distance->samples},
                      {"diagonal", result->diagonal},
                      {"collapses", result->collapses},
                      {"locked_positions", result->locked_positions},
                      {"nonmanifold_edges", result->nonmanifold_edges},
                      {"dropped_degenerate", result->dropped_degenerate},
                      {"normals_recomputed", result->normals_recomputed}};
  if (!json_path.empty()) {
    std::string text_json = j.dump(2) + "\n";
    files.push_back({json_path, Bytes(text_json.begin(), text_json.end())});
  }
  if (Status st = write_files_atomic(files); !st) return fail(st.error(), 1);
  std::printf("%s: %zu -> %zu triangles in %.1f ms; error %.5f (quadric), Hausdorff %.5f, mean %.6f (of the diagonal)\n%s\n",
              mesh_name.c_str(), result->triangles_in, result->mesh.indices.size() / 3, ms, result->error,
              distance->hausdorff / diagonal, distance->mean / diagonal, out.c_str());
  return 0;
}

}  // namespace rlab::cli
