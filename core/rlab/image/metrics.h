// Image error metrics against a reference frame: RMSE and PSNR over linear colour clamped to
// [0, 1], over the whole image or over edge pixels only; mismatch counts of triangle ids.
#pragma once

#include <rlab/base/frame.h>
#include <rlab/image/image.h>

#include <cstdint>

namespace rlab {

struct ErrorStats {
  double rmse = 0;      // sqrt(mean over pixels and channels of (a - b)^2)
  double psnr = 0;      // 10 log10(1 / mse) in dB; +infinity when identical
  uint64_t pixels = 0;  // pixels measured
};

// mask (optional): measure only where mask is non-zero.
ErrorStats color_error(const ColorImage& a, const ColorImage& reference, const Image<uint8_t>* mask = nullptr);

// Pixels whose 3x3 neighbourhood holds more than one triangle id (or id and background):
// where aliasing lives.
Image<uint8_t> edge_mask(const IdImage& ids);

// Pixels covered in both frames whose ids differ, and pixels covered in one frame only.
struct IdMismatch {
  uint64_t covered_both = 0, differing = 0, coverage_differs = 0;
};
IdMismatch compare_ids(const IdImage& a, const IdImage& b);

}  // namespace rlab
