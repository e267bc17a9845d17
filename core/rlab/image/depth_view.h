// Depth-buffer visualisation: stored window depth is non-linear in eye distance (most of
// [0,1] is spent near the camera); the linear view converts back to eye distance first.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/frame.h>
#include <rlab/scene/scene.h>

namespace rlab {

enum class DepthColormap { grey, turbo };

struct DepthViewOptions {
  bool linear = true;        // eye-space distance (true) or the stored value (false)
  DepthColormap colormap = DepthColormap::grey;
  // Range mapped to [near colour, far colour]; lo >= hi means the covered pixels' min..max.
  float lo = 0.0f, hi = 0.0f;
};

// Background (depth == clear value) is black; near is bright, far is dark (grey map).
ColorImage visualize_depth(const Frame& frame, const Camera& camera, const DepthViewOptions& options);

Vec3 turbo_colormap(float t);  // Mikhailov 2019 "Turbo" polynomial approximation, t in [0,1]

}  // namespace rlab
