// LAB04 shading: the lecture's shading model (slides "Lambertian Shading", "Blinn-Phong
// Shading", "Ambient Shading"; LaValle, Virtual Reality, sec. 7.1), written to be read,
// serial, with the lab's functions called through a table so that a student's shading
// renders the picture the student sees in the app:
//
//   L = L_a + sum_i  d I_i max(0, n . l_i)  +  s I_i max(0, n . b_i)^x,   b_i = (l_i + v) / |l_i + v|
//
//   visibility (which triangle, where on it)       render_zbuffer, settings.shade = false
//   for (each pixel in image) {                    render_shading_readable
//     p, n, v, d, s, x of the visible point          ShadeContext::surface_point (the shade pass's)
//     l_i = the unit direction from p TO light i     table.to_light      (LAB04.4)
//     max(0, n . l_i)                                table.lambert       (LAB04.1)
//     b_i                                            table.halfway       (LAB04.2)
//     max(0, n . b_i)^x                              table.blinn_phong   (LAB04.3)
//     imageAtPixel(x, y) = L                         table.shade         (LAB04.5)
//   }
//
// Conventions (shading.h, shade_pass.cpp): L_a is added as is (not multiplied by d); the
// specular term is not gated by n . l > 0; normals are two-sided (already flipped toward the
// eye in n); point lights have no distance falloff; a directional light's `direction` is the
// way its light travels, so the direction to it is -direction.
//
// Contract: with the reference table, the frame equals render_zbuffer's (settings.shade =
// true) bit for bit, colour included (tests/test_lab_paths.cpp). The fast pass shades spans
// in SIMD (shade_span.cpp) with the same operations in the same order and no fused
// multiply-adds (core is built with -ffp-contract=off), and the reference table performs
// exactly shading.h's shade(), so no tolerance is needed. Covered: flat and per-pixel
// normals, Gouraud (the student's shade() evaluated at the vertices, as the fast pass sums
// its lights there), textures, every shading model; one sample per pixel (settings.aa is
// ignored), no shadow rays.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/math.h>
#include <rlab/scene/scene.h>

#include <vector>

namespace rlab::lab {

// LAB04.1 Lambert's cosine factor max(0, n . l) for unit n and l.
using LambertFunction = float (*)(Vec3 n, Vec3 l);
// LAB04.2 the halfway vector b = (l + v) / |l + v| of unit l and v; the zero vector when
// l + v = 0 (l = -v: b is undefined, and the specular term then vanishes).
using HalfwayFunction = Vec3 (*)(Vec3 l, Vec3 v);
// LAB04.3 the Blinn-Phong factor max(0, n . b)^x.
using BlinnPhongFunction = float (*)(Vec3 n, Vec3 b, float x);
// LAB04.4 the unit direction from the point p TO the light: for a point light
// normalize(position - p) (the zero vector at the light's own position); for a directional
// light -normalize(direction).
using ToLightFunction = Vec3 (*)(const Light& light, Vec3 p);

// The four pieces LAB04.5 assembles. The readable path passes the table's own; the tests of
// shade() pass the reference's, so that a bug in a piece costs points only in its own tests.
struct ShadingTerms {
  LambertFunction lambert = nullptr;
  HalfwayFunction halfway = nullptr;
  BlinnPhongFunction blinn_phong = nullptr;
  ToLightFunction to_light = nullptr;
};

// One visible point, as the shade pass gets it: p world position; n unit normal, already
// facing the viewer; v unit direction from p to the eye; d diffuse and s specular
// reflectance (RGB); x the shininess.
struct ShadePoint {
  Vec3 p{0.0f}, n{0.0f, 0.0f, 1.0f}, v{0.0f, 0.0f, 1.0f};
  Vec3 d{0.0f}, s{0.0f};
  float x = 1.0f;
};

// LAB04.5 L = ambient + sum over every light i of  d I_i lambert(n, l_i) + s I_i
// blinn_phong(n, halfway(l_i, v), x)  with l_i = to_light(light i, p). Each product is taken
// left to right, d * I * factor (per RGB channel), and the terms are added to the running
// sum in that order, light after light: the fast pass's order, so that the reference's
// picture is the fast pass's bit for bit.
using ShadeFunction = Vec3 (*)(const ShadePoint& point, Vec3 ambient, const std::vector<Light>& lights,
                               const ShadingTerms& terms);

struct ShadingLab {
  LambertFunction lambert = nullptr;          // LAB04.1
  HalfwayFunction halfway = nullptr;          // LAB04.2
  BlinnPhongFunction blinn_phong = nullptr;   // LAB04.3
  ToLightFunction to_light = nullptr;         // LAB04.4
  ShadeFunction shade = nullptr;              // LAB04.5
  ShadingTerms terms() const { return {lambert, halfway, blinn_phong, to_light}; }
};

// The reference pieces: shading.h's formulas.
ShadingTerms reference_terms();

// Visibility with the z-buffer (settings.algorithm is ignored), then the lecture's loop over
// pixels with the table's functions. settings.shading: blinn_phong as is; lambert passes s =
// 0; flat_color is L_a + d without the table. settings.ambient false passes L_a = 0.
Expected<Frame> render_shading_readable(const Scene& scene, const Camera& camera,
                                        const RenderSettings& settings, const ShadingLab& table);

}  // namespace rlab::lab
