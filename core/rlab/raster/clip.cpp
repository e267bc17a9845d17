// Sutherland-Hodgman polygon clipping in homogeneous clip space (sources in clip.h).
#include <rlab/raster/clip.h>

namespace rlab::raster {

int clip_polygon(const ClipVertex* in, int n, Vec4 plane, float offset, ClipVertex* out) {
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % n];
    float da = glm::dot(plane, a.clip) + offset, db = glm::dot(plane, b.clip) + offset;
    if (da >= 0.0f) out[count++] = a;
    // The edge crosses the plane: add the intersection, interpolated linearly in clip
    // space (attributes are linear there, before the perspective divide).
    if ((da >= 0.0f) != (db >= 0.0f)) {
      float t = da / (da - db);
      out[count++] = {glm::mix(a.clip, b.clip, t), glm::mix(a.bary, b.bary, t)};
    }
    if (count >= kMaxClipVertices) break;
  }
  return count;
}

}  // namespace rlab::raster
