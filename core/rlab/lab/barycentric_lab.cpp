// LAB09's readable path; see barycentric_lab.h. Lecture 8, "Depth-Buffer Algorithm", "Rendering
// Triangles and Pixels" and "Barycentric Coordinates"; Pineda 1988, "A parallel algorithm for
// polygon rasterization" (edge functions).
#include <rlab/lab/barycentric_lab.h>

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/raster/barycentric.h>
#include <rlab/raster/pipeline.h>
#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <cmath>

namespace rlab::lab {

Vec3 reference_barycentric(Vec2 p, Vec2 p1, Vec2 p2, Vec2 p3) { return barycentric_lecture(p, p1, p2, p3); }

PixelBox reference_bounding_box(Vec2 a, Vec2 b, Vec2 c, int width, int height) {
  // Pixel x is a candidate when its centre x + 0.5 lies in [min, max]: x in
  // [ceil(min - 0.5), floor(max - 0.5)]. Snapped coordinates are multiples of 1/256 below
  // 2^15, so these floats are exact (the set-up's integer ceil_div / floor_div give the same).
  const float lo_x = std::min({a.x, b.x, c.x}), hi_x = std::max({a.x, b.x, c.x});
  const float lo_y = std::min({a.y, b.y, c.y}), hi_y = std::max({a.y, b.y, c.y});
  PixelBox box;
  box.x0 = std::max(0, int(std::ceil(lo_x - 0.5f)));
  box.x1 = std::min(width - 1, int(std::floor(hi_x - 0.5f)));
  box.y0 = std::max(0, int(std::ceil(lo_y - 0.5f)));
  box.y1 = std::min(height - 1, int(std::floor(hi_y - 0.5f)));
  return box;
}

bool reference_covers(const int32_t x[3], const int32_t y[3], int px, int py) {
  const int64_t cx = int64_t(px) * raster::kSubpixelScale + raster::kSubpixelScale / 2;
  const int64_t cy = int64_t(py) * raster::kSubpixelScale + raster::kSubpixelScale / 2;
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const int64_t e = edge_function(x[a], y[a], x[b], y[b], cx, cy);
    if (e < 0 || (e == 0 && !is_top_left_edge(x[a], y[a], x[b], y[b]))) return false;
  }
  return true;
}

namespace {

// (b1, b2) in the scene triangle from the screen weights: perspective-correct (the weights
// over w, renormalised) or affine. The rasterizer's scene_bary, with its shortcut for a
// triangle whose corners are the scene triangle's own (in order or with 1 and 2 swapped).
Vec2 scene_barycentrics(const raster::ScreenTriangle& t, Vec3 lambda, bool perspective) {
  const Vec3 e0(1, 0, 0), e1(0, 1, 0), e2(0, 0, 1);
  const bool own = t.bary[0] == e0, in_order = own && t.bary[1] == e1 && t.bary[2] == e2,
             swapped = own && t.bary[1] == e2 && t.bary[2] == e1;
  Vec3 w = lambda;
  if (perspective) {
    w *= Vec3(t.inv_w[0], t.inv_w[1], t.inv_w[2]);
    const float sum = w.x + w.y + w.z;
    if (in_order) return {w.y / sum, w.z / sum};
    if (swapped) return {w.z / sum, w.y / sum};
    w /= sum;
  } else {
    if (in_order) return {w.y, w.z};
    if (swapped) return {w.z, w.y};
  }
  const Vec3 b = w.x * t.bary[0] + w.y * t.bary[1] + w.z * t.bary[2];
  return {b.y, b.z};
}

}  // namespace

Expected<Frame> render_barycentric_readable(const Scene& scene, const Camera& camera_in,
                                        const RenderSettings& settings, const BarycentricLab& table) {
  const auto start = Clock::now();
  if (!table.barycentric || !table.bounding_box || !table.covers)
    return make_error("lab 09: the implementation has no barycentric, bounding_box or covers function");
  // The projected, clipped and snapped triangles (the rasterizer's set-up).
  const Camera camera = effective_camera(camera_in, settings);
  const WorldGeometry world = flatten(scene);
  const raster::ScreenGeometry geometry = raster::project_triangles(world, camera, settings);
  const int w = geometry.width, h = geometry.height;
  const bool reversed = depth_is_reversed(settings.depth);
  const bool perspective = settings.interpolation == Interpolation::perspective;
  const bool edges = settings.inside == InsideTest::edge_function;
  const float scale = depth_scale(settings.depth);

  // depthBuff(x, y) = far, frameBuff(x, y) = background.
  Frame frame;
  frame.width = w;
  frame.height = h;
  frame.depth_clear = reversed ? 0.0f : 1.0f;
  frame.depth = DepthImage(w, h, reversed ? 0.0f : scale);
  frame.ids = IdImage(w, h, kBackgroundId);
  frame.bary = Image<Vec2>(w, h, Vec2(0.0f));
  uint64_t tested = 0, inside = 0, passed = 0, failed = 0;
  // maps["coverage"]: how many triangles each pixel centre is inside, before the depth test
  // (the top-left rule gives a centre on a shared edge to one of the two triangles only).
  DepthImage coverage;
  if (settings.diagnostic_maps) coverage = DepthImage(w, h, 0.0f);

  const auto raster_start = Clock::now();
  for (const raster::ScreenTriangle& t : geometry.triangles) {  // process each triangle
    constexpr float kUnit = 1.0f / float(raster::kSubpixelScale);
    const Vec2 p1(float(t.x[0]) * kUnit, float(t.y[0]) * kUnit), p2(float(t.x[1]) * kUnit, float(t.y[1]) * kUnit),
        p3(float(t.x[2]) * kUnit, float(t.y[2]) * kUnit);
    // The pixels of its bounding box (the student's LAB09.2), never beyond the image.
    PixelBox box = table.bounding_box(p1, p2, p3, w, h);
    box.x0 = std::max(box.x0, 0);
    box.y0 = std::max(box.y0, 0);
    box.x1 = std::min(box.x1, w - 1);
    box.y1 = std::min(box.y1, h - 1);
    const float inv_area = 1.0f / float(t.area2);
    for (int y = box.y0; y <= box.y1; ++y) {
      for (int x = box.x0; x <= box.x1; ++x) {
        ++tested;
        // Is the pixel centre inside, and with which screen-space weights?
        Vec3 lambda;
        if (edges) {
          if (!table.covers(t.x, t.y, x, y)) continue;  // LAB09.3
          const int64_t cx = int64_t(x) * raster::kSubpixelScale + raster::kSubpixelScale / 2;
          const int64_t cy = int64_t(y) * raster::kSubpixelScale + raster::kSubpixelScale / 2;
          int64_t e[3];
          for (int i = 0; i < 3; ++i)
            e[i] = edge_function(t.x[(i + 1) % 3], t.y[(i + 1) % 3], t.x[(i + 2) % 3], t.y[(i + 2) % 3], cx, cy);
          lambda = Vec3(float(e[0]), float(e[1]), float(e[2])) * inv_area;
        } else {
          lambda = table.barycentric({float(x) + 0.5f, float(y) + 0.5f}, p1, p2, p3);  // LAB09.1
          if (!(lambda.x >= 0.0f && lambda.y >= 0.0f && lambda.z >= 0.0f)) continue;
        }
        ++inside;
        if (settings.diagnostic_maps) coverage.at(x, y) += 1.0f;
        // z at the pixel centre; outside [0, 1] is the far-plane clip.
        const float z = lambda.x * t.z[0] + lambda.y * t.z[1] + lambda.z * t.z[2];
        if (!(z >= 0.0f && z <= 1.0f)) continue;
        const float q = scale == 1.0f ? z : std::nearbyint(z * scale);
        // if z < depthBuff(x, y) (reversed-Z: >): write depth, triangle and barycentrics.
        float& stored = frame.depth.at(x, y);
        if (!(reversed ? q > stored : q < stored)) {
          ++failed;
          continue;
        }
        ++passed;
        stored = q;
        frame.ids.at(x, y) = t.id;
        frame.bary.at(x, y) = scene_barycentrics(t, lambda, perspective);
      }
    }
  }
  if (scale != 1.0f)
    for (float& d : frame.depth.pixels) d /= scale;
  if (settings.diagnostic_maps) frame.maps["coverage"] = std::move(coverage);
  frame.times.raster_ms = ms_since(raster_start);
  // frameBuff(x, y) = surfCol(x, y): the shared shading pass.
  const auto shade_start = Clock::now();
  if (settings.shade) shade_frame(scene, world, camera, settings, frame);
  frame.times.shade_ms = ms_since(shade_start);
  frame.counters = geometry.counters;
  frame.counters.pixels_tested = tested;
  frame.counters.pixels_inside = inside;
  frame.counters.depth_passed = passed;
  frame.counters.depth_failed = failed;
  frame.times.vertex_ms = geometry.vertex_ms;
  frame.times.setup_ms = geometry.setup_ms;
  frame.times.total_ms = ms_since(start);
  return frame;
}

}  // namespace rlab::lab
