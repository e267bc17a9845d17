// The shading pass over a run of pixels that see the same triangle (a span of a row), with
// the per-pixel arithmetic laid out as arrays, one pixel a SIMD lane (the SPMD-on-SIMD
// model of Pharr and Mark 2012, "ispc: A SPMD compiler for high-performance CPU
// programming"): plain loops that GCC vectorises, 8 pixels an instruction with AVX2 and 4
// with the baseline SSE2 (simd_dispatch.h). It evaluates exactly the operations of
// ShadeContext::surface_point and shading.h shade(), in the same order and without fused
// multiply-adds (core is built with -ffp-contract=off), so a span's colours equal the
// per-pixel path's bit for bit (tested).
//
// Handled here: flat and per-pixel normals, colour textures (any filter), every shading
// model, point and directional lights, no shadow mask. Gouraud shading, normal and bump
// maps and shadow masks take the per-pixel path (shade_span returns false).
#include <rlab/base/simd_dispatch.h>
#include <rlab/shading/shade_cache.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rlab {

namespace {

constexpr int kBatch = 64;

struct Batch {
  float px[kBatch], py[kBatch], pz[kBatch];  // world position
  float nx[kBatch], ny[kBatch], nz[kBatch];  // shading normal, facing the viewer
  float vx[kBatch], vy[kBatch], vz[kBatch];  // unit direction to the eye
  float dr[kBatch], dg[kBatch], db[kBatch];  // d after texture
  float cr[kBatch], cg[kBatch], cb[kBatch];  // colour
  float ndb[kBatch];                         // n . b for the current light
  float du_dx[kBatch], dv_dx[kBatch], du_dy[kBatch], dv_dy[kBatch];  // texture footprint
  float rho[kBatch];  // the footprint in level-0 texels (mip_lambda's rho)
  float u[kBatch], v[kBatch];  // texture coordinates
  Vec3 texel[kBatch];          // the colour texture's sample
  float lx[kBatch], ly[kBatch], lz[kBatch];  // unit direction to the current light
};

struct GeometryIn {
  float p0[3], p1[3], p2[3], n0[3], n1[3], n2[3], ng[3], eye[3];
  bool pixel_normals, back;
};

// Positions and normals: surface_point's first lines.
void batch_geometry(const GeometryIn& g, const float* b1, const float* b2, int count,
                                     Batch& o) {
  for (int i = 0; i < count; ++i) {
    const float w1 = b1[i], w2 = b2[i], w0 = 1.0f - w1 - w2;
    const float px = w0 * g.p0[0] + w1 * g.p1[0] + w2 * g.p2[0];
    const float py = w0 * g.p0[1] + w1 * g.p1[1] + w2 * g.p2[1];
    const float pz = w0 * g.p0[2] + w1 * g.p1[2] + w2 * g.p2[2];
    o.px[i] = px, o.py[i] = py, o.pz[i] = pz;
    // Every value computed and then selected (no branch), so the loop vectorises.
    const float mx = w0 * g.n0[0] + w1 * g.n1[0] + w2 * g.n2[0];
    const float my = w0 * g.n0[1] + w1 * g.n1[1] + w2 * g.n2[1];
    const float mz = w0 * g.n0[2] + w1 * g.n1[2] + w2 * g.n2[2];
    const float len = std::sqrt(mx * mx + my * my + mz * mz);
    const float qx = mx / len, qy = my / len, qz = mz / len;
    const bool interpolated = g.pixel_normals && len > 0.0f;
    const float nx = interpolated ? qx : g.ng[0], ny = interpolated ? qy : g.ng[1],
                nz = interpolated ? qz : g.ng[2];
    const float sign = g.back ? -1.0f : 1.0f;  // exact: a sign flip
    o.nx[i] = sign * nx, o.ny[i] = sign * ny, o.nz[i] = sign * nz;
  }
}

// TriangleCache's footprint terms and the eye (ShadeContext::footprint, uv_step).
struct FootprintIn {
  float eye[3], forward[3], n[3], g1[3], g2[3];
  float ns[2], sg1[2], sg2[2];
  float e1[2], e2[2];  // uv1 - uv0, uv2 - uv0
  float size[2];       // the colour texture's level-0 width and height
};

inline bool finite(float x) { return std::abs(x) <= std::numeric_limits<float>::max(); }

// uv change to the next pixel centres right and down: ShadeContext::footprint.
void batch_footprint(const FootprintIn f, int count, Batch& o) {
  const float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < count; ++i) {
    const float dx = o.px[i] - f.eye[0], dy = o.py[i] - f.eye[1], dz = o.pz[i] - f.eye[2];
    const float depth = dx * f.forward[0] + dy * f.forward[1] + dz * f.forward[2];
    const float x = dx / depth, y = dy / depth, z = dz / depth;
    const float nd0 = f.n[0] * x + f.n[1] * y + f.n[2] * z;
    const float dg1 = x * f.g1[0] + y * f.g1[1] + z * f.g1[2];
    const float dg2 = x * f.g2[0] + y * f.g2[1] + z * f.g2[2];
    float du[2], dv[2];
    for (int k = 0; k < 2; ++k) {
      const float ns = f.ns[k], nd1 = nd0 + ns, scale = depth / nd1;
      const float b1 = scale * (nd0 * f.sg1[k] - ns * dg1), b2 = scale * (nd0 * f.sg2[k] - ns * dg2);
      const float u = b1 * f.e1[0] + b2 * f.e2[0], v = b1 * f.e1[1] + b2 * f.e2[1];
      const bool ok = depth > 0.0f && nd0 * nd1 > 0.0f && finite(u) && finite(v);
      du[k] = ok ? u : inf, dv[k] = ok ? v : inf;
    }
    o.du_dx[i] = du[0], o.dv_dx[i] = dv[0], o.du_dy[i] = du[1], o.dv_dy[i] = dv[1];
    // mip_lambda's rho = max(|duv_dx size|, |duv_dy size|), the same operations.
    const float ax = du[0] * f.size[0], ay = dv[0] * f.size[1];
    const float bx = du[1] * f.size[0], by = dv[1] * f.size[1];
    const float la = std::sqrt(ax * ax + ay * ay), lb = std::sqrt(bx * bx + by * by);
    o.rho[i] = la < lb ? lb : la;
  }
}

// Texture coordinates: surface_point's uv = w0 uv0 + w1 uv1 + w2 uv2.
void batch_uv(const float uv0[2], const float uv1[2], const float uv2[2], const float* b1,
              const float* b2, int count, Batch& o) {
  for (int i = 0; i < count; ++i) {
    const float w1 = b1[i], w2 = b2[i], w0 = 1.0f - w1 - w2;
    o.u[i] = w0 * uv0[0] + w1 * uv1[0] + w2 * uv2[0];
    o.v[i] = w0 * uv0[1] + w1 * uv1[1] + w2 * uv2[1];
  }
}

// Unit directions to the eye (only the specular term needs them).
void batch_view(const float eye[3], int count, Batch& o) {
  const float x = eye[0], y = eye[1], z = eye[2];
  for (int i = 0; i < count; ++i) {
    const float ex = x - o.px[i], ey = y - o.py[i], ez = z - o.pz[i];
    const float inv = 1.0f / std::sqrt(ex * ex + ey * ey + ez * ez);
    o.vx[i] = ex * inv, o.vy[i] = ey * inv, o.vz[i] = ez * inv;
  }
}

struct LightIn {
  bool point;
  float pos[3];  // point light position, or the unit direction to a directional light
  float intensity[3];
};

// The unit direction to one light at every sample (direction_to_light). Point is a template
// argument, not a branch, so that the loop vectorises.
template <bool Point>
void batch_light(const LightIn& light, int count, Batch& o) {
  for (int i = 0; i < count; ++i) {
    if (!Point) {
      o.lx[i] = light.pos[0], o.ly[i] = light.pos[1], o.lz[i] = light.pos[2];
      continue;
    }
    const float tx = light.pos[0] - o.px[i], ty = light.pos[1] - o.py[i], tz = light.pos[2] - o.pz[i];
    const float len2 = tx * tx + ty * ty + tz * tz;
    const float len = std::sqrt(len2);
    const float qx = tx / len, qy = ty / len, qz = tz / len;
    const bool ok = len2 > 0.0f;
    o.lx[i] = ok ? qx : 0.0f;
    o.ly[i] = ok ? qy : 0.0f;
    o.lz[i] = ok ? qz : 0.0f;
  }
}

// color += (d I) max(0, n . l) for the current light.
void batch_diffuse(const LightIn& light, int count, Batch& o) {
  for (int i = 0; i < count; ++i) {
    const float ndl = o.nx[i] * o.lx[i] + o.ny[i] * o.ly[i] + o.nz[i] * o.lz[i];
    const float f = 0.0f < ndl ? ndl : 0.0f;  // std::max(0.0f, ndl)
    o.cr[i] += o.dr[i] * light.intensity[0] * f;
    o.cg[i] += o.dg[i] * light.intensity[1] * f;
    o.cb[i] += o.db[i] * light.intensity[2] * f;
  }
}

// ndb = n . b, b = the halfway vector (halfway_vector) of the current light.
void batch_halfway(int count, Batch& o) {
  for (int i = 0; i < count; ++i) {
    const float hx = o.lx[i] + o.vx[i], hy = o.ly[i] + o.vy[i], hz = o.lz[i] + o.vz[i];
    const float h2 = hx * hx + hy * hy + hz * hz;
    const float h = std::sqrt(h2);
    const float bx = hx / h, by = hy / h, bz = hz / h;
    const float ndb = o.nx[i] * bx + o.ny[i] * by + o.nz[i] * bz;
    o.ndb[i] = h2 > 0.0f ? ndb : 0.0f;
  }
}

}  // namespace

RLAB_VECTORISED
bool ShadeContext::shade_span(const TriangleCache& t, const Vec2* bary, int count, Vec3* out) const {
  if (gouraud_ || t.m.normal.level0 || t.m.bump.level0) return false;
  // Gather the triangle's corners, vertex normals and the eye as plain arrays.
  GeometryIn g;
  for (int k = 0; k < 3; ++k) {
    g.p0[k] = t.p0[k], g.p1[k] = t.p1[k], g.p2[k] = t.p2[k], g.ng[k] = t.ng[k];
    g.n0[k] = world_.normals[t.tri.x][k], g.n1[k] = world_.normals[t.tri.y][k];
    g.n2[k] = world_.normals[t.tri.z][k], g.eye[k] = camera_.position[k];
  }
  g.pixel_normals = settings_.normals != NormalMode::flat;
  g.back = t.back;
  const bool specular = setup_.model == ShadingModel::blinn_phong &&
                        (t.m.s.x > 0 || t.m.s.y > 0 || t.m.s.z > 0);
  const Vec3 ambient = setup_.use_ambient ? setup_.ambient : Vec3(0.0f);
  const TextureFilter filter = settings_.texture_filter;
  // Gather the texture footprint's per-triangle terms and the corners' uvs.
  FootprintIn f{};
  for (int k = 0; k < 3; ++k) {
    f.eye[k] = footprint_.eye[k], f.forward[k] = footprint_.forward[k];
    f.n[k] = t.n[k], f.g1[k] = t.g1[k], f.g2[k] = t.g2[k];
  }
  for (int k = 0; k < 2; ++k) {
    f.ns[k] = t.ns[k], f.sg1[k] = t.sg1[k], f.sg2[k] = t.sg2[k];
    f.e1[k] = t.uv1[k] - t.uv0[k], f.e2[k] = t.uv2[k] - t.uv0[k];
  }
  const bool trilinear = t.m.color.level0 && filter == TextureFilter::trilinear;
  const float uv0[2] = {t.uv0.x, t.uv0.y}, uv1[2] = {t.uv1.x, t.uv1.y}, uv2[2] = {t.uv2.x, t.uv2.y};
  if (trilinear) f.size[0] = float(t.m.color.level0->width), f.size[1] = float(t.m.color.level0->height);
  // Per light, once per span: the light, s I, and where the specular pow() can be skipped:
  // below n.b = 2^(-126 / x), (n.b)^x < 2^-126 and s I (n.b)^x is less than half an ulp of
  // any colour channel c >= s I 2^-100, so adding it would change no bit (the shiny
  // spheres' tails, where powf also takes its slow underflow path).
  LightIn lights[kMaxLights];
  Vec3 si[kMaxLights], floor_c[kMaxLights];
  for (int k = 0; k < setup_.light_count; ++k) {
    const Light& light = setup_.lights[k];
    lights[k].point = light.type != LightType::directional;
    const Vec3 pos = lights[k].point ? light.position : -glm::normalize(light.direction);
    for (int c = 0; c < 3; ++c) lights[k].pos[c] = pos[c], lights[k].intensity[c] = light.intensity[c];
    si[k] = t.m.s * light.intensity;
    floor_c[k] = si[k] * 0x1p-100f;
  }
  const float cutoff = specular && t.m.x > 0.0f ? std::exp2(-126.0f / t.m.x) : 0.0f;
  Batch o;
  float b1[kBatch], b2[kBatch];
  for (int start = 0; start < count; start += kBatch) {
    const int n = std::min(kBatch, count - start);
    // Interpolate the batch's positions and normals (view vectors, footprints as needed).
    for (int i = 0; i < n; ++i) b1[i] = bary[start + i].x, b2[i] = bary[start + i].y;
    batch_geometry(g, b1, b2, n, o);
    if (specular) batch_view(g.eye, n, o);
    if (trilinear) batch_footprint(f, n, o);
    // Diffuse reflectance: d times the texel, or d.
    if (t.m.color.level0) {
      batch_uv(uv0, uv1, uv2, b1, b2, n, o);
      // mip_lambda = log2(rho), taken inside; nearest and bilinear do not read rho.
      sample_texture_batch(t.m.color, o.u, o.v, o.rho, n, filter, o.texel);
      for (int i = 0; i < n; ++i) {
        const Vec3 d = t.m.d * o.texel[i];
        o.dr[i] = d.x, o.dg[i] = d.y, o.db[i] = d.z;
      }
    } else {
      for (int i = 0; i < n; ++i) o.dr[i] = t.m.d.x, o.dg[i] = t.m.d.y, o.db[i] = t.m.d.z;
    }
    // Sum the ambient term and each light's diffuse and specular terms.
    for (int i = 0; i < n; ++i) o.cr[i] = ambient.x, o.cg[i] = ambient.y, o.cb[i] = ambient.z;
    if (setup_.model == ShadingModel::flat_color) {
      for (int i = 0; i < n; ++i) o.cr[i] += o.dr[i], o.cg[i] += o.dg[i], o.cb[i] += o.db[i];
    } else {
      for (int k = 0; k < setup_.light_count; ++k) {
        const LightIn& in = lights[k];
        in.point ? batch_light<true>(in, n, o) : batch_light<false>(in, n, o);
        batch_diffuse(in, n, o);
        if (!specular) continue;
        batch_halfway(n, o);
        const Vec3 s = si[k], lo = floor_c[k];
        for (int i = 0; i < n; ++i) {
          const float ndb = o.ndb[i];
          if (t.m.x > 0.0f && ndb <= 0.0f) continue;
          if (ndb < cutoff && o.cr[i] >= lo.x && o.cg[i] >= lo.y && o.cb[i] >= lo.z) continue;
          const float f = std::pow(std::max(0.0f, ndb), t.m.x);
          o.cr[i] += s.x * f, o.cg[i] += s.y * f, o.cb[i] += s.z * f;
        }
      }
    }
    for (int i = 0; i < n; ++i) out[start + i] = Vec3(o.cr[i], o.cg[i], o.cb[i]);
  }
  return true;
}

}  // namespace rlab
