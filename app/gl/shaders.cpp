#include "shaders.h"

namespace rlab::gl {

namespace {

// GLSL of the GPU reference. Sources: OpenGL 4.6 core specification sec. 8.14 (level of
// detail), 14.3.1 (multisampling, one shader invocation per pixel), GLSL 4.60 sec. 8.13.2
// (interpolateAtSample); the formulas are core's (core/rlab/shading/shading.h,
// core/rlab/texture/texture.h, core/rlab/shading/shade_pass.cpp PixelFootprint / uv_step).
//
// Vertex layout (gpu_renderer.cpp): triangles expanded to 3 vertices each, 84 bytes:
// position (world, 3 floats), vertex normal (unit, 3), uv (2), Ng = normalize((p1 - p0) x
// (p2 - p0)) of the vertex's triangle (3), and the triangle's edges e1 = p1 - p0,
// e2 = p2 - p0 (3 + 3) and uv edges uv1 - uv0, uv2 - uv0 (4), computed on the CPU in float as
// core computes them. The first vertex is the provoking vertex
// (glProvokingVertex(GL_FIRST_VERTEX_CONVENTION)), so flat varyings come from p0; the
// per-triangle attributes are the same at all three vertices anyway.
const char* kCommon = R"GLSL(
uniform vec3 u_eye;                 // camera position, world
uniform int u_model;                // 0 flat colour, 1 Lambert, 2 Blinn-Phong
uniform int u_use_ambient;
uniform vec3 u_ambient;             // L_a
uniform int u_light_count;
uniform vec4 u_light[MAX_LIGHTS];   // xyz: point position, or unit direction to the light; w: 1 directional
uniform vec3 u_light_intensity[MAX_LIGHTS];
uniform float u_shininess;          // x

// shading.h direction_to_light (the directional case is precomputed on the CPU).
vec3 direction_to_light(int k, vec3 p) {
  if (u_light[k].w > 0.5) return u_light[k].xyz;
  vec3 to = u_light[k].xyz - p;
  float len2 = dot(to, to);
  return len2 > 0.0 ? to / sqrt(len2) : vec3(0.0);
}
vec3 halfway_vector(vec3 l, vec3 v) {
  vec3 h = l + v;
  float len2 = dot(h, h);
  return len2 > 0.0 ? h / sqrt(len2) : vec3(0.0);
}
// max(0, n . b)^x, with C's pow(0, 0) = 1 (GLSL leaves pow(0, 0) undefined).
float blinn_phong_factor(vec3 n, vec3 b, float x) {
  float c = max(0.0, dot(n, b));
  return x == 0.0 ? 1.0 : pow(c, x);
}
// The light sums sum_i I_i max(0, n . l_i) and sum_i I_i max(0, n . b_i)^x.
void light_sums(vec3 p, vec3 n, vec3 v, out vec3 diffuse, out vec3 specular) {
  diffuse = vec3(0.0);
  specular = vec3(0.0);
  for (int k = 0; k < u_light_count; ++k) {
    vec3 l = direction_to_light(k, p);
    diffuse += u_light_intensity[k] * max(0.0, dot(n, l));
    if (u_model == 2) specular += u_light_intensity[k] * blinn_phong_factor(n, halfway_vector(l, v), u_shininess);
  }
}
vec3 safe_normalize(vec3 v) { return v / sqrt(dot(v, v)); }
)GLSL";

const char* kVertex = R"GLSL(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_face_normal;
layout(location = 4) in vec3 a_edge1;
layout(location = 5) in vec3 a_edge2;
layout(location = 6) in vec4 a_uv_edges;
uniform mat4 u_view_projection;  // projection_matrix * view_matrix, as core/rlab/raster/setup.cpp

INTERP out vec3 v_position;
INTERP out vec3 v_normal;
INTERP out vec2 v_uv;
INTERP out vec3 v_bary;             // (1,0,0), (0,1,0), (0,0,1) at the triangle's vertices
flat out vec3 v_face_normal;
flat out int v_back;                // dot(Ng, eye - p0) < 0: seen from behind
flat out vec3 v_edge1, v_edge2;     // p1 - p0, p2 - p0
flat out vec4 v_uv_edges;           // uv1 - uv0, uv2 - uv0
#ifdef GOURAUD
INTERP out vec3 v_diffuse[2];       // [0] for n, [1] for -n
INTERP out vec3 v_specular[2];
#endif

void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  int corner = gl_VertexID % 3;
  v_bary = vec3(corner == 0 ? 1.0 : 0.0, corner == 1 ? 1.0 : 0.0, corner == 2 ? 1.0 : 0.0);
  v_position = a_position;
  v_normal = a_normal;
  v_uv = a_uv;
  v_face_normal = a_face_normal;
  v_back = dot(a_face_normal, u_eye - a_position) < 0.0 ? 1 : 0;
  v_edge1 = a_edge1;
  v_edge2 = a_edge2;
  v_uv_edges = a_uv_edges;
#ifdef GOURAUD
  vec3 v = safe_normalize(u_eye - a_position);
  light_sums(a_position, a_normal, v, v_diffuse[0], v_specular[0]);
  light_sums(a_position, -a_normal, v, v_diffuse[1], v_specular[1]);
#endif
}
)GLSL";

const char* kFragment = R"GLSL(
INTERP in vec3 v_position;
INTERP in vec3 v_normal;
INTERP in vec2 v_uv;
INTERP in vec3 v_bary;
flat in vec3 v_face_normal;
flat in int v_back;
flat in vec3 v_edge1, v_edge2;
flat in vec4 v_uv_edges;
#ifdef GOURAUD
INTERP in vec3 v_diffuse[2];
INTERP in vec3 v_specular[2];
#endif

uniform vec3 u_diffuse;             // d after overrides
uniform vec3 u_specular;            // s after overrides
uniform int u_has_texture;
uniform sampler2D u_texture;        // RGB32F, linear, row 0 = image row 0 (uv (0,0) = top-left);
                                    // levels 0..u_levels-1: core's mip chain (texture.h)
uniform int u_levels;
uniform int u_wrap;                 // 0 repeat, 1 clamp (core Wrap)
uniform int u_filter;               // 0 nearest, 1 bilinear, 2 trilinear (core TextureFilter)
// core/rlab/shading/shade_pass.h PixelFootprint of the frame: the ray through pixel (x, y) has
// direction forward + (x + 0.5 - W / 2) step_x + (y + 0.5 - H / 2) step_y (row 0 at the top).
uniform vec3 u_fp_eye, u_fp_forward, u_fp_step_x, u_fp_step_y;
uniform uint u_id_base;             // scene triangle id of this draw's first triangle

layout(location = 0) out vec4 o_color;  // linear RGB
layout(location = 1) out uint o_id;
layout(location = 2) out vec2 o_bary;   // (b1, b2)

// core/rlab/texture/texture.h wrap_index with Wrap::repeat, without GLSL's undefined negative %.
int wrap_repeat(int i, int n) {
  int m = i - n * int(floor(float(i) / float(n)));
  if (m < 0) m += n;
  if (m >= n) m -= n;
  return m;
}
int wrap_index(int i, int n) { return u_wrap == 1 ? clamp(i, 0, n - 1) : wrap_repeat(i, n); }
vec3 lerp(vec3 a, vec3 b, float t) { return a * (1.0 - t) + b * t; }  // glm::mix
// core/rlab/texture/texture.h sample_nearest in level 0.
vec3 sample_nearest(vec2 uv) {
  ivec2 size = textureSize(u_texture, 0);
  int i = int(floor(uv.x * float(size.x))), j = int(floor(uv.y * float(size.y)));
  return texelFetch(u_texture, ivec2(wrap_index(i, size.x), wrap_index(j, size.y)), 0).rgb;
}
// The size of mip level k: core's chain halves with floor(size / 2), at least 1 (texture.h),
// i.e. max(size0 >> k, 1). Not textureSize(u_texture, k): llvmpipe (Mesa 22.3) answers a size
// query for the level of one pixel of its SIMD block only, so where neighbouring pixels read
// different levels some got another level's size and fetched outside it (black texels near
// the horizon, mostly on the second row of each quad).
ivec2 level_size(int level) { return max(textureSize(u_texture, 0) >> level, ivec2(1)); }
// core/rlab/texture/texture.h sample_bilinear: texel (i, j) centred at
// ((i + 0.5) / W, (j + 0.5) / H).
vec3 sample_bilinear(vec2 uv, int level) {
  ivec2 size = level_size(level);
  float x = uv.x * float(size.x) - 0.5, y = uv.y * float(size.y) - 0.5;
  float fx = floor(x), fy = floor(y);
  float ax = x - fx, ay = y - fy;
  int x0 = int(fx), y0 = int(fy);
  int i0 = wrap_index(x0, size.x), i1 = wrap_index(x0 + 1, size.x);
  int j0 = wrap_index(y0, size.y), j1 = wrap_index(y0 + 1, size.y);
  vec3 top = lerp(texelFetch(u_texture, ivec2(i0, j0), level).rgb, texelFetch(u_texture, ivec2(i1, j0), level).rgb, ax);
  vec3 bottom = lerp(texelFetch(u_texture, ivec2(i0, j1), level).rgb, texelFetch(u_texture, ivec2(i1, j1), level).rgb, ax);
  return lerp(top, bottom, ay);
}
// core/rlab/texture/texture.h sample_trilinear.
vec3 sample_texture(vec2 uv, float lambda) {
  if (u_filter == 0) return sample_nearest(uv);
  if (u_filter == 1 || !(lambda > 0.0)) return sample_bilinear(uv, 0);
  int last = u_levels - 1;
  if (lambda >= float(last)) return sample_bilinear(uv, last);
  int d = int(floor(lambda));
  return lerp(sample_bilinear(uv, d), sample_bilinear(uv, d + 1), lambda - float(d));
}

// core/rlab/shading/shade_pass.cpp uv_step: the uv change from the shaded point p = eye + w d0
// (dot(d0, forward) = 1) to where the ray eye + t (d0 + step) meets the triangle's plane
// (normal n): w (dot(n, d0) step - dot(n, step) d0) / dot(n, d0 + step), taken to
// barycentrics with the gradients g1, g2 and then to uv with the uv edges; no large
// coordinates cancel. false when the ray meets the plane behind the eye or not at all, or
// the result is not finite.
bool uv_step(vec3 step, float w, float nd0, float dg1, float dg2, vec3 n, vec3 g1, vec3 g2, out vec2 duv) {
  float ns = dot(n, step), nd1 = nd0 + ns;
  duv = vec2(0.0);
  if (!(nd0 * nd1 > 0.0)) return false;
  float scale = w / nd1;
  float b1 = scale * (nd0 * dot(step, g1) - ns * dg1), b2 = scale * (nd0 * dot(step, g2) - ns * dg2);
  duv = b1 * v_uv_edges.xy + b2 * v_uv_edges.zw;
  return all(lessThan(abs(duv), vec2(3.0e38)));  // finite (false for inf and NaN)
}

// core/rlab/texture/texture.h mip_lambda of core's per-pixel footprint (shade_pass.cpp
// ShadeContext::footprint, with its per-triangle set-up: n = e1 x e2 and the barycentric
// gradients g1 = (e2 x n) / n.n, g2 = (n x e1) / n.n): the forward differences of uv to the
// next pixel centres right and down, exact on the triangle's plane for every pixel (not
// the 2 x 2 quad differences of dFdx / dFdy, which are backward differences on a quad's
// second row and column). lambda = log2 of the longer one in level-0 texels; 1e30 (the
// coarsest level, core's +infinity) when a neighbour ray misses the plane or the point is
// behind the eye.
float texture_lambda(vec2 texels) {
  const float kInfinite = 1e30;
  vec3 d = v_position - u_fp_eye;
  float depth = dot(d, u_fp_forward);
  if (!(depth > 0.0)) return kInfinite;
  vec3 d0 = d / depth;
  vec3 n = cross(v_edge1, v_edge2);
  float nn = dot(n, n);
  vec3 g1 = cross(v_edge2, n) / nn, g2 = cross(n, v_edge1) / nn;
  float nd0 = dot(n, d0), dg1 = dot(d0, g1), dg2 = dot(d0, g2);
  vec2 ux, uy;
  if (!uv_step(u_fp_step_x, depth, nd0, dg1, dg2, n, g1, g2, ux) ||
      !uv_step(u_fp_step_y, depth, nd0, dg1, dg2, n, g1, g2, uy))
    return kInfinite;
  return log2(max(length(ux * texels), length(uy * texels)));
}

void main() {
  vec3 d = u_diffuse;
  if (u_has_texture != 0) {
    float lambda = u_filter == 2 ? texture_lambda(vec2(textureSize(u_texture, 0))) : 0.0;
    d *= sample_texture(v_uv, lambda);
  }
  vec3 color = u_use_ambient != 0 ? u_ambient : vec3(0.0);
  if (u_model == 0) {
    color += d;
  } else {
#ifdef GOURAUD
    int side = v_back;
    color += d * v_diffuse[side] + u_specular * v_specular[side];
#else
#ifdef FLAT_NORMALS
    vec3 n = v_face_normal;
#else
    float nl = length(v_normal);
    vec3 n = nl > 0.0 ? v_normal / nl : v_face_normal;
#endif
    if (v_back != 0) n = -n;
    vec3 v = safe_normalize(u_eye - v_position);
    // shading.h shade(): per light, d I max(0, n.l) + s I max(0, n.b)^x, in core's order.
    for (int k = 0; k < u_light_count; ++k) {
      vec3 l = direction_to_light(k, v_position);
      color += d * u_light_intensity[k] * max(0.0, dot(n, l));
      if (u_model == 2)
        color += u_specular * u_light_intensity[k] * blinn_phong_factor(n, halfway_vector(l, v), u_shininess);
    }
#endif
  }
  o_color = vec4(color, 1.0);
  o_id = u_id_base + uint(gl_PrimitiveID);
#ifdef SAMPLE0_BARY
  o_bary = interpolateAtSample(v_bary, 0).yz;  // sample 0's point, as core's first msaa pass
#else
  o_bary = v_bary.yz;
#endif
}
)GLSL";

std::string header(NormalVariant normals, Interpolation interpolation, bool multisample) {
  std::string h = multisample ? "#version 400 core\n#define SAMPLE0_BARY 1\n" : "#version 330 core\n";
  h += "#define MAX_LIGHTS " + std::to_string(kMaxLights) + "\n";
  h += interpolation == Interpolation::affine ? "#define INTERP noperspective\n#define AFFINE_UV 1\n" : "#define INTERP smooth\n";
  if (normals == NormalVariant::gouraud) h += "#define GOURAUD 1\n";
  if (normals == NormalVariant::flat) h += "#define FLAT_NORMALS 1\n";
  return h;
}

}  // namespace

std::string vertex_shader_source(NormalVariant normals, Interpolation interpolation, bool multisample) {
  return header(normals, interpolation, multisample) + kCommon + kVertex;
}

std::string fragment_shader_source(NormalVariant normals, Interpolation interpolation, bool multisample) {
  return header(normals, interpolation, multisample) + kCommon + kFragment;
}

}  // namespace rlab::gl
