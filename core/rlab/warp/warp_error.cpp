// Error of a warped frame against a fresh render (contract in warp_error.h).
#include <rlab/warp/warp_error.h>

#include <rlab/image/metrics.h>

#include <string>

namespace rlab::warp {

Expected<WarpError> warp_error(const Frame& warped, const Frame& fresh) {
  if (warped.width != fresh.width || warped.height != fresh.height || warped.color.pixels.size() != fresh.color.pixels.size() ||
      warped.ids.pixels.size() != fresh.ids.pixels.size())
    return make_error("warp error: the warped frame is " + std::to_string(warped.width) + "x" +
                      std::to_string(warped.height) + ", the fresh render " + std::to_string(fresh.width) + "x" +
                      std::to_string(fresh.height));
  WarpError e;
  e.rmse = color_error(warped.color, fresh.color).rmse;
  e.pixels = warped.ids.pixels.size();
  for (size_t i = 0; i < warped.ids.pixels.size(); ++i) e.pixels_off += warped.ids.pixels[i] != fresh.ids.pixels[i];
  auto it = warped.extra.find("holes");
  if (it != warped.extra.end()) e.holes = uint64_t(it->second);
  return e;
}

}  // namespace rlab::warp
