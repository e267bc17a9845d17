// Image error metrics (RMSE, PSNR, edge masks, id mismatches) for comparing frames.
#include <rlab/image/metrics.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace rlab {

ErrorStats color_error(const ColorImage& a, const ColorImage& b, const Image<uint8_t>* mask) {
  assert(a.width == b.width && a.height == b.height);
  double sum = 0;
  uint64_t n = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    if (mask && !mask->pixels[i]) continue;
    Vec3 d = glm::clamp(a.pixels[i], 0.0f, 1.0f) - glm::clamp(b.pixels[i], 0.0f, 1.0f);
    sum += double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z;
    ++n;
  }
  ErrorStats e;
  e.pixels = n;
  double mse = n ? sum / double(3 * n) : 0.0;
  e.rmse = std::sqrt(mse);
  e.psnr = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  return e;
}

Image<uint8_t> edge_mask(const IdImage& ids) {
  Image<uint8_t> mask(ids.width, ids.height, 0);
  for (int y = 0; y < ids.height; ++y)
    for (int x = 0; x < ids.width; ++x) {
      uint32_t id = ids.at(x, y);
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy)
        for (int dx = -1; dx <= 1 && !edge; ++dx) {
          int nx = std::clamp(x + dx, 0, ids.width - 1), ny = std::clamp(y + dy, 0, ids.height - 1);
          edge = ids.at(nx, ny) != id;
        }
      mask.at(x, y) = edge;
    }
  return mask;
}

IdMismatch compare_ids(const IdImage& a, const IdImage& b) {
  assert(a.width == b.width && a.height == b.height);
  IdMismatch m;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    bool ca = a.pixels[i] != kBackgroundId, cb = b.pixels[i] != kBackgroundId;
    if (ca && cb) {
      m.covered_both++;
      m.differing += a.pixels[i] != b.pixels[i];
    } else if (ca != cb) {
      m.coverage_differs++;
    }
  }
  return m;
}

}  // namespace rlab
