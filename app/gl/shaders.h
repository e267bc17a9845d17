// GLSL sources of the GPU reference renderer. The fragment shader implements the same
// formulas as core/shading.h and the same conventions as core/shade_pass.cpp (two-sided
// lighting by the sign of dot(Ng, eye - p0), flat / Gouraud / per-pixel normals, bilinear
// repeat texture sampling as core/texture.h), so the GPU frame is a reference for the CPU
// algorithms and the other way round.
#pragma once

#include "scene.h"
#include "settings.h"

#include <string>

namespace rlab::gl {

inline constexpr int kMaxLights = int(rlab::kMaxLights);  // uniform arrays (core/scene.h); set_scene() errors above this

// Shader variants: how normals are formed (flat, per-vertex Gouraud sums, per-pixel) and
// whether varyings are interpolated perspective-correctly or affinely (noperspective).
enum class NormalVariant { flat, gouraud, pixel };

std::string vertex_shader_source(NormalVariant normals, Interpolation interpolation);
std::string fragment_shader_source(NormalVariant normals, Interpolation interpolation);

}  // namespace rlab::gl
