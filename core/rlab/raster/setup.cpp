// Vertex stage and triangle setup: model/world -> clip (camera.h), back-face culling,
// clipping against the near plane and the guard band, perspective divide, viewport and
// snapping to the 24.8 sub-pixel grid (pipeline.h gives the numeric contract).
#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>
#include <rlab/raster/clip.h>
#include <rlab/raster/pipeline.h>

#include <algorithm>
#include <cmath>

namespace rlab::raster {

namespace {

int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int64_t ceil_div(int64_t a, int64_t b) { return -floor_div(-a, b); }

// The view-volume planes as dot(normal, clip) + offset >= 0. The five clipping planes are
// near (w >= n) and the guard band (|x| <= guard_x w, |y| <= guard_y w); left, right,
// bottom, top, near and far only reject triangles entirely outside them (the screen
// bounding box and the per-pixel depth range do the rest).
struct Plane {
  Vec4 normal;
  float offset;
};
constexpr int kRejectPlanes = 6, kClipPlanes = 5;
constexpr uint32_t kRejectMask = (1u << kRejectPlanes) - 1u;
constexpr uint32_t kClipMask = ((1u << kClipPlanes) - 1u) << kRejectPlanes;

// A vertex after the vertex stage: one outcode bit per plane it is outside of, and (when it
// needs no clipping) its snapped window position, depth and 1/w, computed once per vertex
// rather than once per triangle corner. 20 bytes, so that a mesh's vertices stay in cache
// when the painter sets its triangles up in depth order; the clip-space position, needed
// only to clip, is kept apart.
struct ProjectedVertex {
  uint32_t outcode;
  int32_t x, y;  // 24.8 fixed point
  float z, inv_w;
};

struct SetupContext {
  int width, height;
  float near_plane;
  DepthConvention depth;
  bool cull;
  float guard_x, guard_y;  // guard band half-extent in NDC units
  Vec2 sample_offset;      // supersampling: sample at pixel centre + offset
  Plane reject[kRejectPlanes];
  Plane clip[kClipPlanes];
};

ProjectedVertex project_vertex(const SetupContext& ctx, Vec4 clip) {
  ProjectedVertex v{0u, 0, 0, 0.0f, 0.0f};
  for (int i = 0; i < kRejectPlanes; ++i)
    if (glm::dot(ctx.reject[i].normal, clip) + ctx.reject[i].offset < 0) v.outcode |= 1u << i;
  for (int i = 0; i < kClipPlanes; ++i)
    if (glm::dot(ctx.clip[i].normal, clip) + ctx.clip[i].offset < 0) v.outcode |= 1u << (kRejectPlanes + i);
  if (!(v.outcode & kClipMask)) {
    v.inv_w = 1.0f / clip.w;
    Vec2 win = ndc_to_window({clip.x * v.inv_w, clip.y * v.inv_w}, ctx.width, ctx.height) - ctx.sample_offset;
    v.x = int32_t(std::lrint(win.x * float(kSubpixelScale)));  // nearest, ties to even
    v.y = int32_t(std::lrint(win.y * float(kSubpixelScale)));
    v.z = window_depth(clip.z, clip.w, ctx.depth);
  }
  return v;
}

struct Chunk {
  std::vector<ScreenTriangle> triangles;
  Counters counters;
};

// Keeps a set-up triangle (set_up: its snapped area is non-zero), or counts why it is dropped.
void submit(const SetupContext& ctx, const ScreenTriangle& t, bool set_up, Chunk& out) {
  if (!set_up) {
    out.counters.triangles_degenerate++;
    return;
  }
  if (ctx.cull && !t.front_facing) {
    out.counters.triangles_culled++;
    return;
  }
  out.counters.triangles_rasterized++;
  if (t.min_x <= t.max_x && t.min_y <= t.max_y) out.triangles.push_back(t);  // else covers no pixel centre
}

// Emits the screen triangle (a, b, c) of scene triangle id, or counts why it was dropped.
void emit(const SetupContext& ctx, const ClipVertex& a, const ClipVertex& b,
          const ClipVertex& c, uint32_t id, Chunk& out) {
  const ClipVertex* v[3] = {&a, &b, &c};
  Vec2 window[3];
  float z[3], inv_w[3];
  Vec3 bary[3];
  for (int i = 0; i < 3; ++i) {
    const Vec4& p = v[i]->clip;
    inv_w[i] = 1.0f / p.w;
    window[i] = ndc_to_window({p.x * inv_w[i], p.y * inv_w[i]}, ctx.width, ctx.height) - ctx.sample_offset;
    z[i] = window_depth(p.z, p.w, ctx.depth);
    bary[i] = v[i]->bary;
  }
  ScreenTriangle t;
  submit(ctx, t, setup_screen_triangle(window, z, inv_w, bary, id, ctx.width, ctx.height, t), out);
}

bool setup_snapped(ScreenTriangle& t, uint32_t id, int width, int height);

void setup_triangle(const SetupContext& ctx, const ProjectedVertex* vertices, const Vec4* clip,
                    glm::uvec3 tri, uint32_t id, Chunk& out) {
  const ProjectedVertex& a = vertices[tri.x];
  const ProjectedVertex& b = vertices[tri.y];
  const ProjectedVertex& c = vertices[tri.z];
  if (a.outcode & b.outcode & c.outcode & kRejectMask) {  // all outside one plane
    out.counters.triangles_outside++;
    return;
  }
  if (!((a.outcode | b.outcode | c.outcode) & kClipMask)) {  // the common case: no clipping
    const ProjectedVertex* v[3] = {&a, &b, &c};
    ScreenTriangle t;
    for (int i = 0; i < 3; ++i) {
      t.x[i] = v[i]->x;
      t.y[i] = v[i]->y;
      t.z[i] = v[i]->z;
      t.inv_w[i] = v[i]->inv_w;
    }
    t.bary[0] = {1, 0, 0};
    t.bary[1] = {0, 1, 0};
    t.bary[2] = {0, 0, 1};
    submit(ctx, t, setup_snapped(t, id, ctx.width, ctx.height), out);
    return;
  }
  out.counters.triangles_clipped++;
  ClipVertex poly[kMaxClipVertices] = {{clip[tri.x], {1, 0, 0}}, {clip[tri.y], {0, 1, 0}}, {clip[tri.z], {0, 0, 1}}};
  ClipVertex tmp[kMaxClipVertices];
  int n = 3;
  for (int i = 0; i < kClipPlanes && n > 0; ++i) {
    n = clip_polygon(poly, n, ctx.clip[i].normal, ctx.clip[i].offset, tmp);
    std::copy(tmp, tmp + n, poly);
  }
  if (n < 3) {
    out.counters.triangles_outside++;
    return;
  }
  for (int i = 1; i + 1 < n; ++i) emit(ctx, poly[0], poly[i], poly[i + 1], id, out);
}

}  // namespace

namespace {

// Orientation, area and bounding box of a triangle whose x, y are already snapped.
bool setup_snapped(ScreenTriangle& t, uint32_t id, int width, int height) {
  int64_t area2 = int64_t(t.x[1] - t.x[0]) * int64_t(t.y[2] - t.y[0]) -
                  int64_t(t.x[2] - t.x[0]) * int64_t(t.y[1] - t.y[0]);
  if (area2 == 0) return false;
  // Window y points down, so a triangle counter-clockwise in NDC (front) has negative area2.
  t.front_facing = area2 < 0;
  if (area2 < 0) {  // make every triangle positive so one inside test serves both faces
    std::swap(t.x[1], t.x[2]);
    std::swap(t.y[1], t.y[2]);
    std::swap(t.z[1], t.z[2]);
    std::swap(t.inv_w[1], t.inv_w[2]);
    std::swap(t.bary[1], t.bary[2]);
    area2 = -area2;
  }
  t.area2 = area2;
  t.id = id;
  // Pixel x is covered only if its centre x * 256 + 128 lies within [min, max].
  int32_t lo_x = std::min({t.x[0], t.x[1], t.x[2]}), hi_x = std::max({t.x[0], t.x[1], t.x[2]});
  int32_t lo_y = std::min({t.y[0], t.y[1], t.y[2]}), hi_y = std::max({t.y[0], t.y[1], t.y[2]});
  const int64_t half = kSubpixelScale / 2;
  t.min_x = int32_t(std::max<int64_t>(0, ceil_div(lo_x - half, kSubpixelScale)));
  t.max_x = int32_t(std::min<int64_t>(width - 1, floor_div(hi_x - half, kSubpixelScale)));
  t.min_y = int32_t(std::max<int64_t>(0, ceil_div(lo_y - half, kSubpixelScale)));
  t.max_y = int32_t(std::min<int64_t>(height - 1, floor_div(hi_y - half, kSubpixelScale)));
  return true;
}

// The set-up's constants: the frustum planes of the outcodes (x, y, near, far) and the
// clipping planes (near and the guard band, in clip space).
SetupContext setup_context(const Camera& camera, const RenderSettings& settings,
                           DepthConvention convention) {
  const float guard_x = 2.0f * kGuardBandPixels / float(settings.width) - 1.0f;
  const float guard_y = 2.0f * kGuardBandPixels / float(settings.height) - 1.0f;
  return SetupContext{
      settings.width,
      settings.height,
      camera.near_plane,
      convention,
      settings.cull_backfaces,
      guard_x,
      guard_y,
      settings.subpixel_offset,
      {{{1, 0, 0, 1}, 0},
       {{-1, 0, 0, 1}, 0},
       {{0, 1, 0, 1}, 0},
       {{0, -1, 0, 1}, 0},
       {{0, 0, 0, 1}, -camera.near_plane},
       convention == DepthConvention::standard ? Plane{{0, 0, -1, 1}, 0}   // far: z <= w
                                               : Plane{{0, 0, 1, 0}, 0}},  // far: z >= 0
      {{{0, 0, 0, 1}, -camera.near_plane},
       {{-1, 0, 0, guard_x}, 0},
       {{1, 0, 0, guard_x}, 0},
       {{0, -1, 0, guard_y}, 0},
       {{0, 1, 0, guard_y}, 0}}};
}

// The chunks' triangles concatenated in chunk order (each chunk copied to its offset, in
// parallel) and their counters summed into the geometry's.
void concatenate(const std::vector<Chunk>& chunks, int threads, ScreenGeometry& geometry) {
  const int64_t chunk_count = int64_t(chunks.size());
  std::vector<size_t> offset(chunks.size() + 1, 0);
  for (size_t c = 0; c < chunks.size(); ++c) offset[c + 1] = offset[c] + chunks[c].triangles.size();
  geometry.triangles.resize(offset.back());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t c = 0; c < chunk_count; ++c)
    std::copy(chunks[size_t(c)].triangles.begin(), chunks[size_t(c)].triangles.end(),
              geometry.triangles.begin() + ptrdiff_t(offset[size_t(c)]));
  Counters& k = geometry.counters;
  for (const Chunk& c : chunks) {
    k.triangles_culled += c.counters.triangles_culled;
    k.triangles_degenerate += c.counters.triangles_degenerate;
    k.triangles_outside += c.counters.triangles_outside;
    k.triangles_clipped += c.counters.triangles_clipped;
    k.triangles_rasterized += c.counters.triangles_rasterized;
  }
}

}  // namespace

bool setup_screen_triangle(const Vec2 window[3], const float z[3], const float inv_w[3],
                           const Vec3 bary[3], uint32_t id, int width, int height,
                           ScreenTriangle& t) {
  for (int i = 0; i < 3; ++i) {
    t.x[i] = int32_t(std::lrint(window[i].x * float(kSubpixelScale)));  // nearest, ties to even
    t.y[i] = int32_t(std::lrint(window[i].y * float(kSubpixelScale)));
    t.z[i] = z[i];
    t.inv_w[i] = inv_w[i];
    t.bary[i] = bary[i];
  }
  return setup_snapped(t, id, width, height);
}

ScreenGeometry project_triangles(const WorldGeometry& world, const Camera& camera,
                                 const RenderSettings& settings, const std::vector<uint32_t>* order) {
  ScreenGeometry geometry;
  geometry.width = settings.width;
  geometry.height = settings.height;
  const int threads = thread_count(settings.threads);
  DepthConvention convention =
      depth_is_reversed(settings.depth) ? DepthConvention::reversed : DepthConvention::standard;
  float aspect = float(settings.width) / float(settings.height);
  Mat4 view_projection = projection_matrix(camera, aspect, convention) * view_matrix(camera);

  const SetupContext ctx = setup_context(camera, settings, convention);

  // Vertex stage: clip position, outcodes, and the window position of unclipped vertices.
  auto t0 = Clock::now();
  std::vector<ProjectedVertex> vertices(world.positions.size());
  std::vector<Vec4> clip(world.positions.size());
  const int64_t vertex_count = int64_t(world.positions.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t i = 0; i < vertex_count; ++i) {
    clip[size_t(i)] = view_projection * Vec4(world.positions[size_t(i)], 1.0f);
    vertices[size_t(i)] = project_vertex(ctx, clip[size_t(i)]);
  }
  geometry.vertex_ms = ms_since(t0);

  // Triangle setup in fixed chunks, concatenated in order (deterministic for any thread count).
  t0 = Clock::now();
  const int64_t triangle_count = int64_t(order ? order->size() : world.triangles.size());
  constexpr int64_t kChunkSize = 4096;
  const int64_t chunk_count = (triangle_count + kChunkSize - 1) / kChunkSize;
  std::vector<Chunk> chunks(static_cast<size_t>(chunk_count));
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int64_t c = 0; c < chunk_count; ++c) {
    Chunk& chunk = chunks[size_t(c)];
    int64_t end = std::min(triangle_count, (c + 1) * kChunkSize);
    chunk.triangles.reserve(size_t(end - c * kChunkSize));
    for (int64_t k = c * kChunkSize; k < end; ++k) {
      if (order && k + 16 < end) {  // in depth order the triangles and their vertices are
        // scattered: fetch the triangle 16 ahead, and the vertices of the one 8 ahead
        __builtin_prefetch(&world.triangles[(*order)[size_t(k + 16)]]);
        const glm::uvec3& ahead = world.triangles[(*order)[size_t(k + 8)]];
        __builtin_prefetch(&vertices[ahead.x]);
        __builtin_prefetch(&vertices[ahead.y]);
        __builtin_prefetch(&vertices[ahead.z]);
      }
      const uint32_t t = order ? (*order)[size_t(k)] : uint32_t(k);
      setup_triangle(ctx, vertices.data(), clip.data(), world.triangles[t], t, chunk);
    }
  }
  // Concatenated in parallel, each chunk copied to its offset.
  geometry.counters.triangles_in = uint64_t(triangle_count);
  concatenate(chunks, threads, geometry);
  geometry.setup_ms = ms_since(t0);
  return geometry;
}

}  // namespace rlab::raster
