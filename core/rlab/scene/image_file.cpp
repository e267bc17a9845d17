// Texture images of scene files: encoded bytes (PNG, ... through stb_image, JPEG through
// libjpeg-turbo: image_decode.h) to
// the linear ColorImage a Texture holds, and the texture with its mipmaps added to a scene.
//
// Sources: IEC 61966-2-1 (sRGB transfer function, through srgb_to_linear in image.h);
// glTF 2.0 specification sec. 3.9.2 (baseColorTexture is sRGB-encoded, normalTexture is
// linear data).
//
// Robustness contract: the bytes are untrusted; the header is checked (image_decode.h: the
// sides, the pixel count against the bytes) before anything is decoded.
#include <rlab/image/image_decode.h>
#include <rlab/scene/scene_io_internal.h>

#include <stb_image.h>


namespace rlab::scene_io_detail {

Expected<ColorImage> decode_srgb_image(const unsigned char* bytes, size_t size, bool srgb) {
  auto decode = [srgb](float c) { return srgb ? srgb_to_linear(c) : c; };
  Expected<EncodedImageInfo> info = inspect_encoded_image(bytes, size);
  if (!info) return Error{info.error()};
  // The texels are allocated once stb_image has decoded the pixels: a header that passed
  // the checks can still belong to a file cut short, which fails below without a 12-byte
  // per pixel image reserved for it.
  int w = 0, h = 0, channels = 0;
  if (info->sixteen_bit) {
    stbi_us* data = stbi_load_16_from_memory(bytes, int(size), &w, &h, &channels, 3);
    if (!data) return make_error("cannot decode 16-bit image");
    ColorImage image = ColorImage::uninitialized(w, h);
    for (size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = {decode(float(data[3 * i]) / 65535.0f),
                         decode(float(data[3 * i + 1]) / 65535.0f),
                         decode(float(data[3 * i + 2]) / 65535.0f)};
    stbi_image_free(data);
    return image;
  }
  Expected<Rgb8Image> rgb8 = decode_rgb8(bytes, size, *info);
  if (!rgb8) return make_error("cannot decode image (" + rgb8.error() + ")");
  return linear_from_rgb8(*rgb8, srgb);
}
int add_texture(Scene& scene, std::string name, ColorImage texels) {
  Texture tex;
  tex.name = std::move(name);
  tex.texels = std::move(texels);
  build_mipmaps(tex);
  scene.textures.push_back(std::move(tex));
  return int(scene.textures.size()) - 1;
}

}  // namespace rlab::scene_io_detail
