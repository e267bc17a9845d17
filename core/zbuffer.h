// The lecture's depth-buffer algorithm (Catmull 1974; lecture 8, "Depth-Buffer Algorithm"):
// depth initialised to 1 (far), a fragment is written when z < depth(x, y).
#pragma once

#include "expected.h"
#include "frame.h"
#include "scene.h"
#include "settings.h"

namespace rlab {

Expected<Frame> render_zbuffer(const Scene& scene, const Camera& camera,
                               const RenderSettings& settings);

}  // namespace rlab
