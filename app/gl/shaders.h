// GLSL sources of the GPU reference renderer. The fragment shader implements the same
// formulas as core/rlab/shading/shading.h and the same conventions as
// core/rlab/shading/shade_pass.cpp (two-sided lighting by the sign of dot(Ng, eye - p0), flat /
// Gouraud / per-pixel normals, bilinear repeat texture sampling as core/rlab/texture/texture.h), so
// the GPU frame is a reference for the CPU algorithms and the other way round.
#pragma once

#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>

#include <string>

namespace rlab::gl {

inline constexpr int kMaxLights = int(rlab::kMaxLights);  // uniform arrays (core/rlab/scene/scene.h); set_scene() errors above this

// Shader variants: how normals are formed (flat, per-vertex Gouraud sums, per-pixel) and
// whether varyings are interpolated perspective-correctly or affinely (noperspective).
enum class NormalVariant { flat, gouraud, pixel };

// multisample: the variant for multisample targets (GLSL 4.00): the barycentrics output is
// interpolated at sample 0 (interpolateAtSample), the colour still at the pixel centre.
std::string vertex_shader_source(NormalVariant normals, Interpolation interpolation, bool multisample = false);
std::string fragment_shader_source(NormalVariant normals, Interpolation interpolation, bool multisample = false);

}  // namespace rlab::gl
