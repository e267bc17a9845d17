// Screen-space overlap and the "behind" relation between two triangles (depth_order.h).
// Sources: Newell, Newell and Sancha 1972, "A solution to the hidden surface problem";
// Sutherland and Hodgman 1974, "Reentrant polygon clipping".
#include <rlab/painter/depth_order.h>

#include <rlab/base/parallel.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rlab::painter {

ProjectedTriangle projected(const raster::ScreenTriangle& t) {
  ProjectedTriangle p;
  for (int i = 0; i < 3; ++i) {
    p.x[i] = double(t.x[i]) / raster::kSubpixelScale;
    p.y[i] = double(t.y[i]) / raster::kSubpixelScale;
    p.inv_w[i] = double(t.inv_w[i]);
  }
  p.min_x = std::min({p.x[0], p.x[1], p.x[2]});
  p.max_x = std::max({p.x[0], p.x[1], p.x[2]});
  p.min_y = std::min({p.y[0], p.y[1], p.y[2]});
  p.max_y = std::max({p.y[0], p.y[1], p.y[2]});
  return p;
}

namespace {

struct P2 {
  double x, y;
};

// Nearness of the triangle's plane at (x, y): solve the affine interpolation.
struct AffinePlane {
  double a = 0, b = 0, c = 0;
  bool ok = false;
  double at(P2 p) const { return a * p.x + b * p.y + c; }
};

AffinePlane nearness_plane(const ProjectedTriangle& t) {
  double x1 = t.x[1] - t.x[0], y1 = t.y[1] - t.y[0], z1 = t.inv_w[1] - t.inv_w[0];
  double x2 = t.x[2] - t.x[0], y2 = t.y[2] - t.y[0], z2 = t.inv_w[2] - t.inv_w[0];
  double det = x1 * y2 - x2 * y1;
  AffinePlane p;
  if (det == 0.0) return p;
  p.a = (z1 * y2 - z2 * y1) / det;
  p.b = (x1 * z2 - x2 * z1) / det;
  p.c = t.inv_w[0] - p.a * t.x[0] - p.b * t.y[0];
  p.ok = true;
  return p;
}

double signed_area2(const P2* poly, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) {
    const P2& a = poly[i];
    const P2& b = poly[(i + 1) % n];
    s += a.x * b.y - b.x * a.y;
  }
  return s;
}

// Clips poly by the half-plane on the side of edge (a, b) where `sign` * edge >= 0.
int clip_edge(const P2* in, int n, P2 a, P2 b, double sign, P2* out) {
  int m = 0;
  auto e = [&](P2 p) { return sign * ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)); };
  for (int i = 0; i < n; ++i) {
    P2 p = in[i], q = in[(i + 1) % n];
    double ep = e(p), eq = e(q);
    if (ep >= 0) out[m++] = p;
    if ((ep > 0 && eq < 0) || (ep < 0 && eq > 0)) {
      double t = ep / (ep - eq);
      out[m++] = {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
    }
  }
  return m;
}

}  // namespace

Overlap compare_overlap(const ProjectedTriangle& a, const ProjectedTriangle& b) {
  if (a.max_x <= b.min_x || b.max_x <= a.min_x || a.max_y <= b.min_y || b.max_y <= a.min_y)
    return Overlap::none;
  // Overlap polygon: A clipped by the three edges of B (at most 3 + 3 corners).
  P2 poly[8], tmp[8];
  int n = 3;
  for (int i = 0; i < 3; ++i) poly[i] = {a.x[i], a.y[i]};
  P2 bv[3] = {{b.x[0], b.y[0]}, {b.x[1], b.y[1]}, {b.x[2], b.y[2]}};
  double b_orient = signed_area2(bv, 3) >= 0 ? 1.0 : -1.0;
  for (int i = 0; i < 3 && n > 0; ++i) {
    n = clip_edge(poly, n, bv[i], bv[(i + 1) % 3], b_orient, tmp);
    std::copy(tmp, tmp + n, poly);
  }
  if (n < 3 || std::abs(0.5 * signed_area2(poly, n)) <= kMinOverlapArea) return Overlap::none;
  AffinePlane pa = nearness_plane(a), pb = nearness_plane(b);
  if (!pa.ok || !pb.ok) return Overlap::none;
  double scale = 0;
  for (int i = 0; i < 3; ++i) scale = std::max({scale, std::abs(a.inv_w[i]), std::abs(b.inv_w[i])});
  const double grad = std::hypot(pb.a - pa.a, pb.b - pa.b);
  const double tol = kNearnessTolerance * scale + grad * kSnapTolerancePixels;
  bool b_nearer = false, a_nearer = false;
  for (int i = 0; i < n; ++i) {
    double f = pb.at(poly[i]) - pa.at(poly[i]);
    b_nearer |= f > tol;
    a_nearer |= f < -tol;
  }
  if (b_nearer && a_nearer) return Overlap::crossing;
  if (b_nearer) return Overlap::a_behind_b;
  if (a_nearer) return Overlap::b_behind_a;
  return Overlap::touching;
}

double nearness_gap(const ProjectedTriangle& a, const ProjectedTriangle& b, double x, double y) {
  AffinePlane pa = nearness_plane(a), pb = nearness_plane(b);
  if (!pa.ok || !pb.ok) return 0.0;
  return pb.at({x, y}) - pa.at({x, y});
}

double crossing_distance(const ProjectedTriangle& a, const ProjectedTriangle& b, double x, double y) {
  AffinePlane pa = nearness_plane(a), pb = nearness_plane(b);
  const double grad = std::hypot(pb.a - pa.a, pb.b - pa.b);
  if (!pa.ok || !pb.ok || grad == 0.0) return std::numeric_limits<double>::infinity();
  return std::abs(pb.at({x, y}) - pa.at({x, y})) / grad;
}

std::vector<OverlapPair> overlapping_pairs(const std::vector<ProjectedTriangle>& triangles,
                                           int width, int height, int threads) {
  constexpr int kCell = 32;
  const int cw = std::max(1, (width + kCell - 1) / kCell), ch = std::max(1, (height + kCell - 1) / kCell);
  auto cell_range = [&](const ProjectedTriangle& t, int& x0, int& x1, int& y0, int& y1) {
    auto cx = [&](double v) { return std::clamp(int(std::floor(v / kCell)), 0, cw - 1); };
    auto cy = [&](double v) { return std::clamp(int(std::floor(v / kCell)), 0, ch - 1); };
    x0 = cx(t.min_x);
    x1 = cx(t.max_x);
    y0 = cy(t.min_y);
    y1 = cy(t.max_y);
  };
  // Bin every triangle whose box touches the screen.
  std::vector<std::vector<uint32_t>> cells(size_t(cw) * size_t(ch));
  for (uint32_t i = 0; i < uint32_t(triangles.size()); ++i) {
    const ProjectedTriangle& t = triangles[i];
    if (t.max_x < 0 || t.max_y < 0 || t.min_x > width || t.min_y > height) continue;
    int x0, x1, y0, y1;
    cell_range(t, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cells[size_t(y) * size_t(cw) + size_t(x)].push_back(i);
  }
  threads = thread_count(threads);
  std::vector<std::vector<OverlapPair>> found(cells.size());
  const int64_t cell_count = int64_t(cells.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
  for (int64_t c = 0; c < cell_count; ++c) {
    const std::vector<uint32_t>& list = cells[size_t(c)];
    const int cx = int(c % cw), cy = int(c / cw);
    for (size_t i = 0; i < list.size(); ++i) {
      const ProjectedTriangle& a = triangles[list[i]];
      int ax0, ax1, ay0, ay1;
      cell_range(a, ax0, ax1, ay0, ay1);
      for (size_t j = i + 1; j < list.size(); ++j) {
        const ProjectedTriangle& b = triangles[list[j]];
        int bx0, bx1, by0, by1;
        cell_range(b, bx0, bx1, by0, by1);
        // Test the pair only in the first cell both boxes share.
        if (std::max(ax0, bx0) != cx || std::max(ay0, by0) != cy) continue;
        Overlap r = compare_overlap(a, b);
        if (r == Overlap::none || r == Overlap::touching) continue;
        uint32_t ia = list[i], ib = list[j];
        if (ia > ib) {
          std::swap(ia, ib);
          if (r == Overlap::a_behind_b) r = Overlap::b_behind_a;
          else if (r == Overlap::b_behind_a) r = Overlap::a_behind_b;
        }
        found[size_t(c)].push_back({ia, ib, r});
      }
    }
  }
  std::vector<OverlapPair> pairs;
  for (auto& f : found) pairs.insert(pairs.end(), f.begin(), f.end());
  std::sort(pairs.begin(), pairs.end(),
            [](const OverlapPair& p, const OverlapPair& q) { return p.a != q.a ? p.a < q.a : p.b < q.b; });
  return pairs;
}

uint64_t order_violations(const std::vector<OverlapPair>& pairs,
                          const std::vector<uint32_t>& position) {
  uint64_t bad = 0;
  for (const OverlapPair& p : pairs) {
    if (p.relation == Overlap::crossing) bad++;
    else if (p.relation == Overlap::a_behind_b && position[p.a] > position[p.b]) bad++;
    else if (p.relation == Overlap::b_behind_a && position[p.b] > position[p.a]) bad++;
  }
  return bad;
}

}  // namespace rlab::painter
