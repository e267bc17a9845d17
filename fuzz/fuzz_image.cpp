// Fuzz target: image bytes decoded as the scene loaders decode textures (glTF images and
// OBJ maps: decode_srgb_image, sRGB colour and linear data), through stb_image (PNG, JPEG,
// Radiance HDR, BMP, TGA, GIF, PSD, PIC, PNM). An image comes out with the header's size,
// or a one-line error; nothing is allocated beyond what the bytes can describe.
#include <rlab/image/image_decode.h>
#include <rlab/scene/scene_io_internal.h>

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using rlab::scene_io_detail::decode_srgb_image;
  rlab::Expected<rlab::EncodedImageInfo> info = rlab::inspect_encoded_image(data, size);
  for (bool srgb : {true, false}) {
    rlab::Expected<rlab::ColorImage> image = decode_srgb_image(data, size, srgb);
    if (image.ok() && !info.ok()) std::abort();  // decoded what the header check refused
    if (!image) {
      for (char c : image.error())
        if (static_cast<unsigned char>(c) < 0x20) std::abort();  // one printable line
      continue;
    }
    if (image->width != info->width || image->height != info->height) std::abort();
    if (image->pixels.size() != size_t(image->width) * size_t(image->height)) std::abort();
  }
  return 0;
}
