// LAB08's readable path; see zbuffer_lab.h. Lecture 8, "Depth-Buffer Algorithm" and
// "Object-Order Rendering Pseudo-Code".
#include <rlab/lab/zbuffer_lab.h>

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/raster/barycentric.h>
#include <rlab/raster/pipeline.h>
#include <rlab/shading/shade_pass.h>

namespace rlab::lab {

namespace {

// Barycentrics (b1, b2) in the scene triangle from the screen weights lambda:
// perspective-correct (lambda_i / w_i, renormalised) or affine.
Vec2 scene_bary(const raster::ScreenTriangle& t, Vec3 lambda, bool perspective) {
  Vec3 w = lambda;
  if (perspective) {
    w *= Vec3(t.inv_w[0], t.inv_w[1], t.inv_w[2]);
    const float sum = w.x + w.y + w.z;
    w /= sum;
  }
  const Vec3 b = w.x * t.bary[0] + w.y * t.bary[1] + w.z * t.bary[2];
  return {b.y, b.z};
}

}  // namespace

Expected<Frame> render_zbuffer_readable(const Scene& scene, const Camera& camera_in,
                                        const RenderSettings& settings, const ZbufferLab& table) {
  const auto start = Clock::now();
  if (!table.clear_depth || !table.depth_passes || !table.store_depth)
    return make_error("lab 08: the implementation lacks one of clear_depth, depth_passes, store_depth");
  const Camera camera = effective_camera(camera_in, settings);
  // The scene on screen: vertex stage, clipping, snapping (the fast path's own setup).
  const WorldGeometry world = flatten(scene);
  const raster::ScreenGeometry geometry = raster::project_triangles(world, camera, settings);
  const DepthFormat format = settings.depth;
  const bool perspective = settings.interpolation == Interpolation::perspective;
  const int w = geometry.width, h = geometry.height;

  // depthBuff(x, y) = the clear value; no triangle seen yet.
  Frame frame;
  frame.width = w;
  frame.height = h;
  frame.depth_clear = depth_is_reversed(format) ? 0.0f : 1.0f;
  frame.depth = DepthImage(w, h, table.clear_depth(format));
  frame.ids = IdImage(w, h, kBackgroundId);
  frame.bary = Image<Vec2>(w, h, Vec2(0.0f));
  Counters& k = frame.counters;
  k = geometry.counters;

  const auto raster_start = Clock::now();
  for (const raster::ScreenTriangle& t : geometry.triangles) {  // for (each triangle)
    // Its corners in pixels, and which of its edges own the pixel centres exactly on them.
    const Vec2 p[3] = {{float(t.x[0]) / raster::kSubpixelScale, float(t.y[0]) / raster::kSubpixelScale},
                       {float(t.x[1]) / raster::kSubpixelScale, float(t.y[1]) / raster::kSubpixelScale},
                       {float(t.x[2]) / raster::kSubpixelScale, float(t.y[2]) / raster::kSubpixelScale}};
    bool top_left[3];
    for (int i = 0; i < 3; ++i)  // edge i runs from corner i + 1 to corner i + 2
      top_left[i] = is_top_left_edge(t.x[(i + 1) % 3], t.y[(i + 1) % 3], t.x[(i + 2) % 3], t.y[(i + 2) % 3]);
    const float inv_area = 1.0f / float(t.area2);
    for (int y = t.min_y; y <= t.max_y; ++y) {  // for (each pixel of its bounding box)
      for (int x = t.min_x; x <= t.max_x; ++x) {
        ++k.pixels_tested;
        // Inside? The screen-space weights lambda of the corners at the pixel centre.
        Vec3 lambda;
        if (settings.inside == InsideTest::edge_function) {
          // E_i in 24.8 units, exact in int64; on an edge (E_i = 0) only a top or left edge owns it.
          const int64_t px = int64_t(x) * raster::kSubpixelScale + raster::kSubpixelScale / 2;
          const int64_t py = int64_t(y) * raster::kSubpixelScale + raster::kSubpixelScale / 2;
          int64_t e[3];
          bool inside = true;
          for (int i = 0; i < 3; ++i) {
            const int a = (i + 1) % 3, b = (i + 2) % 3;
            e[i] = edge_function(t.x[a], t.y[a], t.x[b], t.y[b], px, py);
            inside = inside && (e[i] > 0 || (e[i] == 0 && top_left[i]));
          }
          if (!inside) continue;
          lambda = Vec3(float(e[0]), float(e[1]), float(e[2])) * inv_area;
        } else {
          lambda = barycentric_lecture({float(x) + 0.5f, float(y) + 0.5f}, p[0], p[1], p[2]);
          if (!(lambda.x >= 0.0f && lambda.y >= 0.0f && lambda.z >= 0.0f)) continue;
        }
        ++k.pixels_inside;
        // z: window depth, affine in screen space; outside [0, 1] is beyond near or far.
        const float d = lambda.x * t.z[0] + lambda.y * t.z[1] + lambda.z * t.z[2];
        if (!(d >= 0.0f && d <= 1.0f)) continue;
        const float z = table.store_depth(d, format);
        // if (z < depthBuff(x, y)): the student's depth test, then the write.
        float& stored = frame.depth.at(x, y);
        if (!table.depth_passes(z, stored, format)) {
          ++k.depth_failed;
          continue;
        }
        ++k.depth_passed;
        stored = z;
        frame.ids.at(x, y) = t.id;
        frame.bary.at(x, y) = scene_bary(t, lambda, perspective);
      }
    }
  }
  // The depth buffer as window depth in [0, 1], as every algorithm's Frame holds it.
  const float scale = depth_scale(format);
  if (scale != 1.0f)
    for (float& v : frame.depth.pixels) v /= scale;
  frame.times.vertex_ms = geometry.vertex_ms;
  frame.times.setup_ms = geometry.setup_ms;
  frame.times.raster_ms = ms_since(raster_start);
  // frameBuff(x, y) = surfCol(x, y): the shared shading pass, once per pixel.
  const auto shade_start = Clock::now();
  if (settings.shade) shade_frame(scene, world, camera, settings, frame);
  frame.times.shade_ms = ms_since(shade_start);
  frame.times.total_ms = ms_since(start);
  return frame;
}

}  // namespace rlab::lab
