// Panorama files: equirectangular images (PNG, JPEG: sRGB-decoded to linear; Radiance HDR:
// linear already) and cube maps as six face files, through stb_image.
//
// Robustness contract: a missing or undecodable file, an image larger than kMaxImageSide, a
// panorama that is not 2:1, cube faces that are not square or not of one size: a one-line
// error naming the file and the problem, checked before the pixels are decoded where the
// header tells (image_decode.h: the sides, and no more pixels than the bytes can hold).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/panorama/cubemap.h>
#include <rlab/panorama/equirect.h>

#include <array>
#include <string>

namespace rlab::pano {

// Any image stb_image reads, as linear RGB (HDR as it is, others sRGB-decoded).
Expected<ColorImage> read_linear_image(const std::string& path);
// The same from the file's bytes; `name` starts every error message.
Expected<ColorImage> decode_linear_image(const unsigned char* bytes, size_t size, const std::string& name);

Expected<Panorama> load_panorama(const std::string& path);

// The six faces in the order +X, -X, +Y, -Y, +Z, -Z.
Expected<CubeMap> load_cube_map(const std::array<std::string, 6>& paths);

// Writes an equirectangular or a face image: PNG (8-bit sRGB) or, for ".hdr", Radiance RGBE
// (linear, unclamped), through a temporary file renamed into place.
Status write_panorama_image(const std::string& path, const ColorImage& image);

}  // namespace rlab::pano
