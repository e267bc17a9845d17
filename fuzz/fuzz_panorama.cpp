// Fuzz target: panorama files as load_panorama and load_cube_map read them
// (core/rlab/panorama/panorama_io.cpp): the bytes decoded to linear RGB (HDR as it is,
// 8/16-bit sRGB-decoded), then made an equirectangular panorama (2:1, with its mip levels)
// and, when square, six equal cube faces. A one-line error naming the file otherwise.
#include <rlab/panorama/panorama_io.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string name = "input.hdr";
  rlab::Expected<rlab::ColorImage> image = rlab::pano::decode_linear_image(data, size, name);
  if (!image) {
    if (image.error().rfind(name + ": ", 0) != 0) std::abort();
    for (char c : image.error())
      if (static_cast<unsigned char>(c) < 0x20) std::abort();  // one printable line
    return 0;
  }
  if (image->pixels.size() != size_t(image->width) * size_t(image->height)) std::abort();
  rlab::Expected<rlab::pano::Panorama> panorama = rlab::pano::make_panorama(*image, name);
  if (panorama.ok() && image->width != 2 * image->height) std::abort();  // only 2:1 is a panorama
  std::array<rlab::ColorImage, 6> faces;
  for (rlab::ColorImage& f : faces) f = *image;
  rlab::Expected<rlab::pano::CubeMap> cube = rlab::pano::make_cube_map(
      std::move(faces), {"px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"});
  if (cube.ok() && image->width != image->height) std::abort();
  return 0;
}
