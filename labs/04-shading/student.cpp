// LAB04 shading: write the five functions below. README.md explains the task, how to see
// your picture in the app and how to grade it.
//
// The lecture's model (slides "Lambertian Shading", "Blinn-Phong Shading", "Ambient Shading"),
// per RGB channel, for a point with unit normal n, unit direction v to the eye, diffuse
// reflectance d, specular reflectance s and shininess x, under lights i of intensity I_i:
//
//   L = L_a + sum_i  d I_i max(0, n . l_i)  +  s I_i max(0, n . b_i)^x,   b_i = (l_i + v) / |l_i + v|
//
// Vec3 is glm::vec3: +, -, * (per component, and by a float), glm::dot, glm::length,
// glm::normalize.
#include "lab04.h"

namespace rlab::labs::lab04 {
namespace {

// LAB04.1 lambert: Lambert's cosine factor max(0, n . l), for unit n and unit l (the
// direction from the surface TO the light). A light behind the surface adds nothing.
float lambert(Vec3 n, Vec3 l) {
  // TODO(LAB04.1)
  (void)n;
  (void)l;
  return 0.0f;
}

// LAB04.2 halfway: the unit vector b = (l + v) / |l + v| halfway between the unit direction
// l to the light and the unit direction v to the eye. When l = -v, l + v is the zero vector
// and b is undefined: return the zero vector (the specular term then vanishes), not a NaN.
Vec3 halfway(Vec3 l, Vec3 v) {
  // TODO(LAB04.2)
  (void)l;
  (void)v;
  return Vec3(0.0f);
}

// LAB04.3 blinn_phong: the Blinn-Phong factor max(0, n . b)^x for the unit normal n, the
// halfway vector b and the shininess x (std::pow). Clamp before taking the power.
float blinn_phong(Vec3 n, Vec3 b, float x) {
  // TODO(LAB04.3)
  (void)n;
  (void)b;
  (void)x;
  return 0.0f;
}

// LAB04.4 to_light: the unit direction from the point p TO the light.
//   - a point light (light.type == LightType::point) sits at light.position: normalise
//     light.position - p; return the zero vector when p is the light's position;
//   - a directional light (LightType::directional) has no position: light.direction is the
//     way its light travels, so the direction to it is -normalize(light.direction).
// No distance falloff: renderlab's lights are as bright near as far.
Vec3 to_light(const Light& light, Vec3 p) {
  // TODO(LAB04.4)
  (void)light;
  (void)p;
  return Vec3(0.0f);
}

// LAB04.5 shade: the colour L of the point q (q.p position, q.n unit normal facing the eye,
// q.v unit direction to the eye, q.d, q.s, q.x the material) with the ambient term L_a =
// `ambient` and every light of `lights` (light.intensity is I_i, per RGB channel).
//   - start from L_a, added as is (it is not multiplied by d);
//   - for every light: l = f.to_light(light, q.p), then add d I max(0, n . l) with
//     f.lambert and s I max(0, n . b)^x with b = f.halfway(l, q.v) and f.blinn_phong;
//   - take each product left to right, q.d * light.intensity * factor, and add the diffuse
//     term before the specular one, light after light: then your picture equals the
//     reference's exactly.
// Use the functions in `f`, not your own above: the tests of shade() give it the reference's,
// so a mistake in LAB04.1-4 costs points only in their own tests.
Vec3 shade(const lab::ShadePoint& q, Vec3 ambient, const std::vector<Light>& lights,
           const lab::ShadingTerms& f) {
  // TODO(LAB04.5)
  (void)q;
  (void)ambient;
  (void)lights;
  (void)f;
  return Vec3(0.0f);  // black
}

Table make() { return Table{lambert, halfway, blinn_phong, to_light, shade}; }

}  // namespace
}  // namespace rlab::labs::lab04

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab04::Table, "student", "", rlab::labs::lab04::make);
