// Depth-based forward warp: mesh with tears plus point splats (sources in depth_warp.h).
#include <rlab/warp/depth_warp.h>

#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>
#include <rlab/warp/rotation_warp.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rlab::warp {

namespace {

enum Kind : uint8_t { kInvalid = 0, kGeometry = 1, kSky = 2 };

struct Projected {
  double u = 0, v = 0;   // B pixel position, snapped to 1/256
  double inv_w = 0;      // 1 / w_B; 0 for the background
  float w_a = 0;         // eye depth in A (discontinuity test)
  uint8_t kind = kInvalid;
};

double snap(double x) { return std::round(x * 256.0) / 256.0; }

struct Target {
  int w, h;
  std::vector<double> inv_w;  // -1: empty
  ColorImage color;
  IdImage ids;
};

// One triangle of the mesh into rows [y0, y1) of the target.
void draw_triangle(const Projected* v[3], const Vec3* c[3], const uint32_t* id[3], Target& t, int y0, int y1) {
  const double min_u = std::min({v[0]->u, v[1]->u, v[2]->u}), max_u = std::max({v[0]->u, v[1]->u, v[2]->u});
  const double min_v = std::min({v[0]->v, v[1]->v, v[2]->v}), max_v = std::max({v[0]->v, v[1]->v, v[2]->v});
  if (max_u - min_u > 64.0 || max_v - min_v > 64.0) return;  // a stretched sliver: no surface
  const int xa = std::max(0, int(std::ceil(min_u - 0.5))), xb = std::min(t.w - 1, int(std::floor(max_u - 0.5)));
  const int ya = std::max(y0, int(std::ceil(min_v - 0.5))), yb = std::min(y1 - 1, int(std::floor(max_v - 0.5)));
  if (xa > xb || ya > yb) return;
  const double area = (v[1]->u - v[0]->u) * (v[2]->v - v[0]->v) - (v[1]->v - v[0]->v) * (v[2]->u - v[0]->u);
  if (area == 0.0) return;
  for (int y = ya; y <= yb; ++y)
    for (int x = xa; x <= xb; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      double b[3];
      for (int k = 0; k < 3; ++k) {
        const Projected& p = *v[(k + 1) % 3];
        const Projected& q = *v[(k + 2) % 3];
        b[k] = ((q.u - p.u) * (py - p.v) - (q.v - p.v) * (px - p.u)) / area;
      }
      if (b[0] < 0.0 || b[1] < 0.0 || b[2] < 0.0) continue;
      const double inv_w = b[0] * v[0]->inv_w + b[1] * v[1]->inv_w + b[2] * v[2]->inv_w;
      const size_t o = size_t(y) * size_t(t.w) + size_t(x);
      if (!(inv_w > t.inv_w[o])) continue;
      t.inv_w[o] = inv_w;
      const int k = b[0] >= b[1] && b[0] >= b[2] ? 0 : (b[1] >= b[2] ? 1 : 2);
      t.ids.pixels[o] = *id[k];
      if (b[k] == 1.0) {
        t.color.pixels[o] = *c[k];
      } else {
        t.color.pixels[o] = *c[0] * float(b[0]) + *c[1] * float(b[1]) + *c[2] * float(b[2]);
      }
    }
}

}  // namespace

Expected<Frame> warp_depth(const Frame& source, const View& a, DepthConvention depth, const View& b,
                           const WarpOptions& options) {
  if (Status st = validate_warp_input(source, a, b); !st) return make_error(st.error());
  if (!(std::isfinite(options.discontinuity) && options.discontinuity >= 0.0f))
    return make_error("depth warp: the discontinuity ratio must be a finite number >= 0");
  const auto t0 = Clock::now();
  const int threads = thread_count(options.threads);
  const int wa = a.width, ha = a.height, w = b.width, h = b.height;
  const DMat3 ka_inv = glm::inverse(intrinsics(a)), kb = intrinsics(b);
  const DMat3 ra = rotation(a.camera), rb_t = glm::transpose(rotation(b.camera));
  const DVec3 eye_a(a.camera.position), eye_b(b.camera.position);
  const double near_b = b.camera.near_plane;
  const float clear = depth == DepthConvention::standard ? 1.0f : 0.0f;

  // 1. Project every source pixel into B.
  std::vector<Projected> proj(size_t(wa) * size_t(ha));
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int y = 0; y < ha; ++y)
    for (int x = 0; x < wa; ++x) {
      const size_t i = size_t(y) * size_t(wa) + size_t(x);
      Projected& p = proj[i];
      const DVec3 dir_a = ka_inv * DVec3(x + 0.5, y + 0.5, 1.0);  // camera A, z = -1
      DVec3 q;  // camera B coordinates (a direction for the background)
      if (source.ids.pixels[i] == kBackgroundId) {
        q = rb_t * (ra * dir_a);
        if (!(q.z < 0.0)) continue;
        p.kind = kSky;
        p.inv_w = 0.0;
      } else {
        const double wa_eye = eye_depth_from_window(source.depth.pixels[i], a.camera, depth);
        q = rb_t * (eye_a + ra * (dir_a * wa_eye) - eye_b);
        if (!(-q.z >= near_b) || !std::isfinite(q.z)) continue;
        p.kind = kGeometry;
        p.inv_w = 1.0 / -q.z;
        p.w_a = float(wa_eye);
      }
      const DVec3 s = kb * q;
      p.u = snap(s.x / s.z);
      p.v = snap(s.y / s.z);
      if (!(std::abs(p.u) < 1e6 && std::abs(p.v) < 1e6)) p.kind = kInvalid;
    }

  // The range of B rows each source row's points reach (rows with none: an empty range),
  // so a band visits only the source rows that can touch it.
  std::vector<double> row_lo(size_t(ha), 1e300), row_hi(size_t(ha), -1e300);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int y = 0; y < ha; ++y)
    for (int x = 0; x < wa; ++x) {
      const Projected& p = proj[size_t(y) * size_t(wa) + size_t(x)];
      if (p.kind == kInvalid) continue;
      row_lo[size_t(y)] = std::min(row_lo[size_t(y)], p.v);
      row_hi[size_t(y)] = std::max(row_hi[size_t(y)], p.v);
    }

  // 2. Reconstruct: the mesh, then the points, band by band of B's rows.
  Target t{w, h, std::vector<double>(size_t(w) * size_t(h), -1.0), ColorImage(w, h), IdImage(w, h, kBackgroundId)};
  const double ratio = 1.0 + double(options.discontinuity);
  const int bands = std::max(1, std::min(threads * 4, h));
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int band = 0; band < bands; ++band) {
    const int y0 = int(int64_t(h) * band / bands), y1 = int(int64_t(h) * (band + 1) / bands);
    const double lo = y0 - 64.0, hi = y1 + 64.0;  // rows of vertices that can reach the band
    for (int y = 0; y + 1 < ha; ++y) {
      if (std::max(row_hi[size_t(y)], row_hi[size_t(y) + 1]) < double(y0) ||
          std::min(row_lo[size_t(y)], row_lo[size_t(y) + 1]) > double(y1))
        continue;  // no triangle of these two rows covers a pixel centre of the band
      for (int x = 0; x + 1 < wa; ++x) {
        const size_t i00 = size_t(y) * size_t(wa) + size_t(x), i10 = i00 + 1, i01 = i00 + size_t(wa), i11 = i01 + 1;
        const Projected& p00 = proj[i00];
        if (p00.kind == kInvalid || p00.v < lo || p00.v > hi) continue;
        const Projected &p10 = proj[i10], &p01 = proj[i01], &p11 = proj[i11];
        if (p10.kind != p00.kind || p01.kind != p00.kind || p11.kind != p00.kind) continue;
        if (p00.kind == kGeometry) {
          const float mn = std::min({p00.w_a, p10.w_a, p01.w_a, p11.w_a});
          const float mx = std::max({p00.w_a, p10.w_a, p01.w_a, p11.w_a});
          if (double(mx) > double(mn) * ratio) continue;  // torn at a depth discontinuity
        }
        const Projected* t0v[3] = {&p00, &p10, &p11};
        const Vec3* t0c[3] = {&source.color.pixels[i00], &source.color.pixels[i10], &source.color.pixels[i11]};
        const uint32_t* t0i[3] = {&source.ids.pixels[i00], &source.ids.pixels[i10], &source.ids.pixels[i11]};
        draw_triangle(t0v, t0c, t0i, t, y0, y1);
        const Projected* t1v[3] = {&p00, &p11, &p01};
        const Vec3* t1c[3] = {&source.color.pixels[i00], &source.color.pixels[i11], &source.color.pixels[i01]};
        const uint32_t* t1i[3] = {&source.ids.pixels[i00], &source.ids.pixels[i11], &source.ids.pixels[i01]};
        draw_triangle(t1v, t1c, t1i, t, y0, y1);
      }
    }
    for (size_t i = 0; i < proj.size(); ++i) {
      if (i % size_t(wa) == 0) {  // skip the source rows whose points all land outside the band
        const size_t row = i / size_t(wa);
        if (row_hi[row] < double(y0) || row_lo[row] >= double(y1)) {
          i += size_t(wa) - 1;
          continue;
        }
      }
      const Projected& p = proj[i];
      if (p.kind == kInvalid) continue;
      const int px = int(std::floor(p.u)), py = int(std::floor(p.v));
      if (px < 0 || px >= w || py < y0 || py >= y1) continue;
      const size_t o = size_t(py) * size_t(w) + size_t(px);
      if (t.inv_w[o] >= 0.0 && !(p.inv_w > t.inv_w[o] * ratio)) continue;
      t.inv_w[o] = p.inv_w;
      t.color.pixels[o] = source.color.pixels[i];
      t.ids.pixels[o] = source.ids.pixels[i];
    }
  }

  // Holes, depth, the optional fill.
  Frame out;
  out.width = w;
  out.height = h;
  out.depth_clear = clear;
  out.bary = Image<Vec2>(w, h, Vec2(0.0f));
  out.depth = DepthImage(w, h, clear);
  DepthImage holes(w, h, 0.0f);
  uint64_t hole_count = 0;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : hole_count)
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t o = size_t(y) * size_t(w) + size_t(x);
      if (t.inv_w[o] < 0.0) {
        holes.pixels[o] = 1.0f;
        t.color.pixels[o] = options.hole_color;
        ++hole_count;
      } else if (t.inv_w[o] > 0.0 && t.ids.pixels[o] != kBackgroundId) {
        out.depth.pixels[o] = window_depth_of(1.0 / t.inv_w[o], b.camera, depth);
      }
    }
    if (options.fill_holes) {
      // Each hole from the farther of the nearest filled pixels left and right on its row.
      for (int x = 0; x < w; ++x) {
        const size_t o = size_t(y) * size_t(w) + size_t(x);
        if (t.inv_w[o] >= 0.0) continue;
        int l = x - 1, r = x + 1;
        while (l >= 0 && t.inv_w[size_t(y) * size_t(w) + size_t(l)] < 0.0) --l;
        while (r < w && t.inv_w[size_t(y) * size_t(w) + size_t(r)] < 0.0) ++r;
        int from = -1;
        if (l >= 0 && r < w)
          from = t.inv_w[size_t(y) * size_t(w) + size_t(l)] <= t.inv_w[size_t(y) * size_t(w) + size_t(r)] ? l : r;
        else if (l >= 0) from = l;
        else if (r < w) from = r;
        if (from < 0) continue;
        const size_t f = size_t(y) * size_t(w) + size_t(from);
        t.color.pixels[o] = t.color.pixels[f];
        t.ids.pixels[o] = t.ids.pixels[f];
        out.depth.pixels[o] = out.depth.pixels[f];
      }
    }
  }
  out.color = std::move(t.color);
  out.ids = std::move(t.ids);
  out.maps["holes"] = std::move(holes);
  out.extra["holes"] = double(hole_count);
  out.extra["warp_ms"] = ms_since(t0);
  out.times.total_ms = out.extra["warp_ms"];
  return out;
}

}  // namespace rlab::warp
