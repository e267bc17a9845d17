// The lecture's shading models (LaValle, Virtual Reality, sec. 7.1; lecture 8 slides
// "Lambertian Shading", "Blinn-Phong Shading", "Ambient Shading"), per RGB channel:
//
//   L = L_a + sum_i  d I_i max(0, n . l_i)  +  s I_i max(0, n . b_i)^x,
//   b_i = (l_i + v) / |l_i + v|
//
// n, l_i, v are unit vectors: surface normal, direction to light i, direction to the eye.
// As on the slides, L_a is added as is (not multiplied by d) and the specular term is not
// gated by n . l > 0. Point lights have no distance falloff. The GPU reference
// (app/gl/shaders) implements the same formulas in GLSL.
#pragma once

#include <rlab/base/math.h>
#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rlab {

// LAB04.1 Lambert: max(0, n . l) for unit n and l.
inline float lambert_factor(Vec3 n, Vec3 l) { return std::max(0.0f, glm::dot(n, l)); }

// LAB04.2 halfway vector b = (l + v) / |l + v|; when l = -v (undefined) returns n-free
// zero vector so the specular term vanishes.
inline Vec3 halfway_vector(Vec3 l, Vec3 v) {
  Vec3 h = l + v;
  float len2 = glm::dot(h, h);
  return len2 > 0.0f ? h / std::sqrt(len2) : Vec3(0.0f);
}

// LAB04.3 Blinn-Phong specular: max(0, n . b)^x.
inline float blinn_phong_factor(Vec3 n, Vec3 b, float shininess) {
  return std::pow(std::max(0.0f, glm::dot(n, b)), shininess);
}

// LAB04.4 unit direction from point p toward the light.
inline Vec3 direction_to_light(const Light& light, Vec3 p) {
  if (light.type == LightType::directional) return -glm::normalize(light.direction);
  Vec3 to = light.position - p;
  float len2 = glm::dot(to, to);
  return len2 > 0.0f ? to / std::sqrt(len2) : Vec3(0.0f);
}

// The shading parameters of one frame, resolved from the scene and the settings.
struct ShadingSetup {
  ShadingModel model = ShadingModel::blinn_phong;
  bool use_ambient = true;
  Vec3 ambient{0.0f};
  const Light* lights = nullptr;
  int light_count = 0;
};

// Per-light terms, for the pixel inspector and the lab tests.
struct LightTerms {
  Vec3 diffuse{0.0f};   // d I max(0, n . l)
  Vec3 specular{0.0f};  // s I max(0, n . b)^x
};

// LAB04.5 the full model at one point: p (world), n (unit normal facing the viewer),
// v (unit direction to the eye), material d, s, x. Bit i of light_mask clear: light i is
// occluded (a shadow ray found something) and adds nothing.
inline Vec3 shade(const ShadingSetup& setup, Vec3 p, Vec3 n, Vec3 v, Vec3 d, Vec3 s, float x,
                  uint32_t light_mask = ~0u) {
  Vec3 color = setup.use_ambient ? setup.ambient : Vec3(0.0f);
  if (setup.model == ShadingModel::flat_color) return color + d;
  // The specular term is exactly 0 when s = 0 or n.b <= 0 (for x > 0): skip its pow().
  const bool specular = setup.model == ShadingModel::blinn_phong && (s.x > 0 || s.y > 0 || s.z > 0);
  for (int i = 0; i < setup.light_count; ++i) {
    if (!((light_mask >> i) & 1u)) continue;
    const Light& light = setup.lights[i];
    Vec3 l = direction_to_light(light, p);
    color += d * light.intensity * lambert_factor(n, l);
    if (!specular) continue;
    Vec3 b = halfway_vector(l, v);
    if (x > 0.0f && glm::dot(n, b) <= 0.0f) continue;
    color += s * light.intensity * blinn_phong_factor(n, b, x);
  }
  return color;
}

// The same sum, term by term.
inline std::vector<LightTerms> shade_terms(const ShadingSetup& setup, Vec3 p, Vec3 n, Vec3 v,
                                           Vec3 d, Vec3 s, float x) {
  std::vector<LightTerms> terms(size_t(setup.light_count));
  if (setup.model == ShadingModel::flat_color) return terms;
  for (int i = 0; i < setup.light_count; ++i) {
    const Light& light = setup.lights[i];
    Vec3 l = direction_to_light(light, p);
    terms[size_t(i)].diffuse = d * light.intensity * lambert_factor(n, l);
    if (setup.model == ShadingModel::blinn_phong)
      terms[size_t(i)].specular =
          s * light.intensity * blinn_phong_factor(n, halfway_vector(l, v), x);
  }
  return terms;
}

}  // namespace rlab
