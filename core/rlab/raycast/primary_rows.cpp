// Primary rays a chunk of a row at a time (contract in primary_rows.h; the readable
// per-pixel version is rc::primary_ray in raycast.cpp and make_ray_data in ray.h).
#include <rlab/raycast/primary_rows.h>

#include <rlab/base/simd_dispatch.h>

#include <cmath>

namespace rlab::rc {

namespace {

// primary_ray's window -> NDC step, on the same float pixel position.
double ndc_x(const PrimaryRays& p, float px) { return 2.0 * double(px) / double(p.width) - 1.0; }
double ndc_y(const PrimaryRays& p, float py) { return 1.0 - 2.0 * double(py) / double(p.height); }

// The vectorised part of a chunk, structure of arrays.
struct Lanes {
  alignas(32) float d[3][kPrimaryChunk];
  alignas(32) float inv[3][kPrimaryChunk];
  alignas(32) float s[3][kPrimaryChunk];  // sx, sy, sz
  alignas(32) int32_t kz[kPrimaryChunk];
  alignas(32) int32_t swap[kPrimaryChunk];     // d_kz < 0: kx and ky swapped
  alignas(32) int32_t parallel[kPrimaryChunk];
  alignas(32) float tmin[kPrimaryChunk], tmax[kPrimaryChunk];
};

// Branch-free so that GCC vectorises both loops (selects instead of the ternaries' jumps).
RLAB_VECTORISED void chunk_lanes(const PrimaryRowTables& t_in, int y, int x0, int n, Lanes& L) {
  const PrimaryRowTables& t = t_in;
  const double ny = ndc_y(t.rays, float(y) + 0.5f + t.offset.y);
  double b[4];
  for (int c = 0; c < 4; ++c) b[c] = t.m1[c] * ny;  // Mul1 of glm's mat4 * vec4
  const double c0 = t.c[0], c1 = t.c[1], c2 = t.c[2], c3 = t.c[3];
  const double b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
  const double ex = t.eye[0], ey = t.eye[1], ez = t.eye[2];
  const double fx = t.forward[0], fy = t.forward[1], fz = t.forward[2];
  const double near_plane = double(t.rays.near_plane), far_plane = double(t.rays.far_plane);
  const double* m0x = t.m0x.data() + 4 * size_t(x0);
  for (int i = 0; i < n; ++i) {
    // q = (m0 nx + m1 ny) + (m2 0 + m3 1)
    const double qx = (m0x[4 * i + 0] + b0) + c0;
    const double qy = (m0x[4 * i + 1] + b1) + c1;
    const double qz = (m0x[4 * i + 2] + b2) + c2;
    const double qw = (m0x[4 * i + 3] + b3) + c3;
    const double px = qx / qw - ex, py = qy / qw - ey, pz = qz / qw - ez;
    const double inv_len = 1.0 / std::sqrt((px * px + py * py) + pz * pz);
    const double dx = px * inv_len, dy = py * inv_len, dz = pz * inv_len;
    const double cos_theta = (dx * fx + dy * fy) + dz * fz;
    L.tmin[i] = float(near_plane / cos_theta);
    L.tmax[i] = float(far_plane / cos_theta);
    L.d[0][i] = float(dx);
    L.d[1][i] = float(dy);
    L.d[2][i] = float(dz);
  }
  for (int i = 0; i < n; ++i) {
    const float d0 = L.d[0][i], d1 = L.d[1][i], d2 = L.d[2][i];
    const float a0 = std::fabs(d0), a1 = std::fabs(d1), a2 = std::fabs(d2);
    const bool p0 = a0 < 1e-30f, p1 = a1 < 1e-30f, p2 = a2 < 1e-30f;
    L.inv[0][i] = p0 ? 0.0f : 1.0f / d0;
    L.inv[1][i] = p1 ? 0.0f : 1.0f / d1;
    L.inv[2][i] = p2 ? 0.0f : 1.0f / d2;
    L.parallel[i] = (p0 || p1 || p2) ? 1 : 0;
    // make_ray_data's dominant axis and winding-preserving permutation.
    const int kz = a0 > a1 ? (a0 > a2 ? 0 : 2) : (a1 > a2 ? 1 : 2);
    const float dkz = kz == 0 ? d0 : kz == 1 ? d1 : d2;
    const bool swap = dkz < 0.0f;
    // kx = kz + 1, ky = kz + 2 (mod 3), exchanged when swap.
    const float dnext = kz == 0 ? d1 : kz == 1 ? d2 : d0;
    const float dnext2 = kz == 0 ? d2 : kz == 1 ? d0 : d1;
    const float dkx = swap ? dnext2 : dnext, dky = swap ? dnext : dnext2;
    L.s[0][i] = dkx / dkz;
    L.s[1][i] = dky / dkz;
    L.s[2][i] = 1.0f / dkz;
    L.kz[i] = kz;
    L.swap[i] = swap ? 1 : 0;
  }
}

}  // namespace

PrimaryRowTables primary_row_tables(const PrimaryRays& rays, Vec2 offset) {
  PrimaryRowTables t;
  t.rays = rays;
  t.offset = offset;
  const glm::dmat4& m = rays.inverse_view_projection;
  t.m0x.resize(4 * size_t(std::max(rays.width, 0)));
  for (int x = 0; x < rays.width; ++x) {
    const double nx = ndc_x(rays, float(x) + 0.5f + offset.x);
    for (int c = 0; c < 4; ++c) t.m0x[4 * size_t(x) + size_t(c)] = m[0][c] * nx;  // Mul0
  }
  for (int c = 0; c < 4; ++c) {
    t.m1[c] = m[1][c];
    t.c[c] = m[2][c] * 0.0 + m[3][c] * 1.0;  // Add1 = Mul2 + Mul3, z = 0, w = 1
  }
  for (int a = 0; a < 3; ++a) {
    t.eye[a] = double(rays.eye[a]);
    t.forward[a] = double(rays.forward[a]);
  }
  return t;
}

void primary_ray_chunk(const PrimaryRowTables& t, int y, int x0, int n, RayData* out) {
  Lanes L;
  chunk_lanes(t, y, x0, n, L);
  for (int i = 0; i < n; ++i) {
    RayData& r = out[i];
    r.origin = t.rays.eye;
    r.direction = Vec3(L.d[0][i], L.d[1][i], L.d[2][i]);
    r.inv_dir = Vec3(L.inv[0][i], L.inv[1][i], L.inv[2][i]);
    r.parallel = L.parallel[i] != 0;
    r.kz = L.kz[i];
    const int next = r.kz == 2 ? 0 : r.kz + 1, next2 = next == 2 ? 0 : next + 1;
    r.kx = L.swap[i] ? next2 : next;
    r.ky = L.swap[i] ? next : next2;
    r.sx = L.s[0][i];
    r.sy = L.s[1][i];
    r.sz = L.s[2][i];
    r.tmin = L.tmin[i];
    r.tmax = L.tmax[i];
  }
}

}  // namespace rlab::rc
