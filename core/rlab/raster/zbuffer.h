// The lecture's depth-buffer algorithm (Catmull 1974; lecture 8, "Depth-Buffer Algorithm"):
// depth initialised to 1 (far), a fragment is written when z < depth(x, y).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>

namespace rlab {

Expected<Frame> render_zbuffer(const Scene& scene, const Camera& camera,
                               const RenderSettings& settings);

}  // namespace rlab
