#include <rlab/base/render.h>

#include <rlab/painter/bsp.h>
#include <rlab/painter/newell.h>
#include <rlab/painter/painter.h>
#include <rlab/raster/zbuffer.h>
#include <rlab/raycast/raycast.h>
#include <rlab/sampling/sampling.h>

namespace rlab {

const std::vector<AlgorithmInfo>& algorithms() {
  // Later algorithms register here: one line each, in display order.
  static const std::vector<AlgorithmInfo> kAlgorithms = {
      {"zbuffer", "object order: rasterize every triangle, keep the nearest per pixel (depth buffer)",
       render_zbuffer},
      {"painter", "object order: sort by depth (--sort far|near|centroid), paint back to front, no depth buffer", render_painter},
      {"painter-newell", "object order: Newell-Newell-Sancha depth sort with overlap tests, splitting where no order exists", render_painter_newell},
      {"painter-bsp", "object order: BSP tree (Fuchs-Kedem-Naylor 1980) walked back to front from the eye, spanning triangles split", render_painter_bsp},
      {"raycast", "image order: a ray per pixel tested against every triangle (brute force)", render_raycast},
      {"raycast-bvh", "image order: rays through a bounding volume hierarchy (binned SAH)", render_raycast_bvh,
       render_raycast_bvh_cached},
      {"raycast-bvh4", "image order: the same rays through a 4-wide BVH (collapsed SAH tree, SSE box and triangle tests)",
       render_raycast_bvh4, render_raycast_bvh4_cached},
      {"raycast-kd", "image order: rays through a kd-tree (axis-aligned BSP, SAH)", render_raycast_kd,
       render_raycast_kd_cached},
  };
  return kAlgorithms;
}

const AlgorithmInfo* find_algorithm(const std::string& name) {
  for (const AlgorithmInfo& a : algorithms())
    if (name == a.name) return &a;
  return nullptr;
}

Camera effective_camera(const Camera& camera, const RenderSettings& settings) {
  Camera c = camera;
  if (settings.near_plane) c.near_plane = *settings.near_plane;
  if (settings.far_plane) c.far_plane = *settings.far_plane;
  return c;
}

namespace {
Expected<Frame> render_with(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                            rc::AccelCache* cache) {
  if (Status st = validate(settings); !st) return make_error(st.error());
  if (Status st = validate(scene); !st) return make_error(st.error());
  Camera c = effective_camera(camera, settings);
  if (Status st = validate(c); !st) return make_error(st.error());
  const AlgorithmInfo* algo = find_algorithm(settings.algorithm);
  if (!algo) {
    std::string names;
    for (const AlgorithmInfo& a : algorithms()) {
      if (!names.empty()) names += '|';
      names += a.name;
    }
    return make_error("--algo: unknown algorithm '" + settings.algorithm + "' (expected " + names + ")");
  }
  if (cache && algo->render_cached) {
    const CachedRenderFunction cached = algo->render_cached;
    auto one = [cached, cache](const Scene& s, const Camera& cam, const RenderSettings& r) {
      return cached(s, cam, r, *cache);
    };
    if (settings.aa != AntiAliasing::none) return render_supersampled(one, scene, c, settings);
    return one(scene, c, settings);
  }
  if (settings.aa != AntiAliasing::none) return render_supersampled(algo->render, scene, c, settings);
  return algo->render(scene, c, settings);
}
}  // namespace

Expected<Frame> render(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  return render_with(scene, camera, settings, nullptr);
}

Expected<Frame> render(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                       rc::AccelCache& cache) {
  return render_with(scene, camera, settings, &cache);
}

}  // namespace rlab
