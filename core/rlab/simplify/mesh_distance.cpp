// Sampled Hausdorff and mean distance between two meshes (Metro, Cignoni et al. 1998): see
// mesh_distance.h.
#include <rlab/simplify/mesh_distance.h>

#include <rlab/base/parallel.h>

#include <algorithm>
#include <cmath>

namespace rlab::simp {

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 ab = b - a, ac = c - a, ap = p - a;
  float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;  // vertex region A
  Vec3 bp = p - b;
  float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;  // vertex region B
  float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));  // edge AB
  Vec3 cp = p - c;
  float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;  // vertex region C
  float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));  // edge AC
  float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));  // BC
  float denom = 1.0f / (va + vb + vc);
  if (!std::isfinite(denom)) return a;  // degenerate triangle whose regions all failed
  return a + ab * (vb * denom) + ac * (vc * denom);  // inside the face
}

namespace {

// A uniform grid over one mesh's triangles for nearest-triangle queries.
struct TriangleGrid {
  const Mesh& mesh;
  Vec3 lo;
  float cell = 1;
  glm::ivec3 dims{1};
  std::vector<uint32_t> start, items;  // CSR: cell -> triangles overlapping its box

  glm::ivec3 cell_of(const Vec3& p) const {
    glm::ivec3 c = glm::ivec3(glm::floor((p - lo) / cell));
    return glm::clamp(c, glm::ivec3(0), dims - 1);
  }
  int flat(glm::ivec3 c) const { return (c.z * dims.y + c.y) * dims.x + c.x; }

  explicit TriangleGrid(const Mesh& m) : mesh(m) {
    Aabb box;
    for (const Vec3& v : m.positions) box.extend(v);
    size_t n = m.indices.size() / 3;
    Vec3 size = glm::max(box.hi - box.lo, Vec3(1e-6f));
    // Cells about the size of a triangle (1.5 x the square root of the mean area), so a query
    // near the surface tests a few cells; coarser when that would make over 4 cells per triangle.
    double area = 0;
    for (size_t t = 0; t < n; ++t) {
      const Vec3 &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]], &c = m.positions[m.indices[3 * t + 2]];
      area += 0.5 * glm::length(glm::cross(glm::dvec3(b - a), glm::dvec3(c - a)));
    }
    cell = float(1.5 * std::sqrt(area / double(std::max<size_t>(1, n))));
    if (!(cell > 0)) cell = std::max({size.x, size.y, size.z});
    double cells = double(std::ceil(size.x / cell)) * std::ceil(size.y / cell) * std::ceil(size.z / cell);
    if (cells > 4.0 * double(n) + 64) cell *= float(std::cbrt(cells / (4.0 * double(n) + 64)));
    lo = box.lo;
    dims = glm::max(glm::ivec3(1), glm::ivec3(glm::ceil(size / cell)));
    std::vector<uint32_t> count(size_t(dims.x) * dims.y * dims.z + 1, 0);
    auto cells_of = [&](size_t t, auto&& f) {
      Aabb tb;
      for (int i = 0; i < 3; ++i) tb.extend(m.positions[m.indices[3 * t + i]]);
      glm::ivec3 a = cell_of(tb.lo), b = cell_of(tb.hi);
      for (int z = a.z; z <= b.z; ++z)
        for (int y = a.y; y <= b.y; ++y)
          for (int x = a.x; x <= b.x; ++x) f(flat({x, y, z}));
    };
    for (size_t t = 0; t < n; ++t) cells_of(t, [&](int c) { ++count[c + 1]; });
    for (size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    start = count;
    items.resize(count.back());
    for (size_t t = 0; t < n; ++t) cells_of(t, [&](int c) { items[count[c]++] = uint32_t(t); });
  }

  // Squared distance from p to the nearest triangle.
  float nearest_sq(const Vec3& p) const {
    glm::ivec3 c0 = cell_of(p);
    float best = INFINITY;
    int max_ring = std::max({dims.x, dims.y, dims.z});
    for (int r = 0; r <= max_ring; ++r) {
      for (int z = c0.z - r; z <= c0.z + r; ++z) {
        if (z < 0 || z >= dims.z) continue;
        for (int y = c0.y - r; y <= c0.y + r; ++y) {
          if (y < 0 || y >= dims.y) continue;
          bool shell_yz = std::abs(z - c0.z) == r || std::abs(y - c0.y) == r;
          for (int x = c0.x - r; x <= c0.x + r; x += (shell_yz || r == 0) ? 1 : 2 * r) {
            if (x < 0 || x >= dims.x) continue;
            int f = flat({x, y, z});
            for (uint32_t i = start[f]; i < start[f + 1]; ++i) {
              uint32_t t = items[i];
              const Vec3& a = mesh.positions[mesh.indices[3 * t]];
              const Vec3& b = mesh.positions[mesh.indices[3 * t + 1]];
              const Vec3& cc = mesh.positions[mesh.indices[3 * t + 2]];
              Vec3 q = closest_point_on_triangle(p, a, b, cc);
              best = std::min(best, glm::dot(q - p, q - p));
            }
          }
        }
      }
      // Cells beyond ring r are at least r cells away from p along some axis.
      float reach = float(r) * cell;
      if (best <= reach * reach) break;
    }
    return best;
  }
};

uint64_t splitmix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
float unit(uint64_t x) { return float(splitmix(x) >> 40) * 0x1p-24f; }

// The points sampled on m (see the header).
std::vector<Vec3> surface_samples(const Mesh& m, size_t samples) {
  std::vector<Vec3> out(m.positions.begin(), m.positions.end());
  size_t n = m.indices.size() / 3;
  std::vector<double> cumulative(n);
  double total = 0;
  for (size_t t = 0; t < n; ++t) {
    const Vec3 &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]], &c = m.positions[m.indices[3 * t + 2]];
    total += 0.5 * glm::length(glm::cross(glm::dvec3(b - a), glm::dvec3(c - a)));
    cumulative[t] = total;
  }
  if (!(total > 0)) return out;
  for (size_t i = 0; i < samples; ++i) {
    double u = (double(i) + unit(3 * i)) / double(samples) * total;
    size_t t = std::min(n - 1, size_t(std::lower_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin()));
    float r1 = std::sqrt(unit(3 * i + 1)), r2 = unit(3 * i + 2);
    const Vec3 &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]], &c = m.positions[m.indices[3 * t + 2]];
    out.push_back((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c);
  }
  return out;
}

Status check(const Mesh& m) {
  if (m.indices.size() < 3) return make_error("mesh '" + m.name + "': no triangles to measure");
  for (const Vec3& v : m.positions)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      return make_error("mesh '" + m.name + "': a non-finite position");
  for (uint32_t i : m.indices)
    if (i >= m.positions.size()) return make_error("mesh '" + m.name + "': an index out of range");
  return ok_status();
}

// max and sum of d(x, to) over the samples of from.
void one_side(const Mesh& from, const TriangleGrid& to, size_t samples, int threads, double& max_d, double& sum_d, size_t& count) {
  std::vector<Vec3> points = surface_samples(from, samples);
  double mx = 0, sum = 0;
#pragma omp parallel for num_threads(thread_count(threads)) reduction(max : mx) reduction(+ : sum) schedule(dynamic, 1024)
  for (size_t i = 0; i < points.size(); ++i) {
    double d = std::sqrt(double(to.nearest_sq(points[i])));
    mx = std::max(mx, d);
    sum += d;
  }
  max_d = mx, sum_d = sum, count = points.size();
}

}  // namespace

Expected<MeshDistance> mesh_distance(const Mesh& a, const Mesh& b, size_t samples_per_mesh, int threads) {
  if (Status st = check(a); !st) return make_error(st.error());
  if (Status st = check(b); !st) return make_error(st.error());
  TriangleGrid grid_a(a), grid_b(b);
  MeshDistance d;
  double sum_ab = 0, sum_ba = 0;
  size_t n_ab = 0, n_ba = 0;
  one_side(a, grid_b, samples_per_mesh, threads, d.a_to_b, sum_ab, n_ab);
  one_side(b, grid_a, samples_per_mesh, threads, d.b_to_a, sum_ba, n_ba);
  d.hausdorff = std::max(d.a_to_b, d.b_to_a);
  d.samples = n_ab + n_ba;
  d.mean = (sum_ab + sum_ba) / double(std::max<size_t>(1, d.samples));
  Aabb box;
  for (const Vec3& v : a.positions) box.extend(v);
  d.diagonal = glm::length(box.hi - box.lo);
  return d;
}

}  // namespace rlab::simp
