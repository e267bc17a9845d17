#include <rlab/panorama/panorama_io.h>

#include <rlab/image/image_decode.h>

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdio>

namespace rlab::pano {

namespace {
bool ends_with(const std::string& s, const char* suffix) {
  const std::string t(suffix);
  if (s.size() < t.size()) return false;
  for (size_t i = 0; i < t.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - t.size() + i])) != t[i]) return false;
  return true;
}
}  // namespace

Expected<ColorImage> decode_linear_image(const unsigned char* bytes, size_t size, const std::string& name) {
  Expected<EncodedImageInfo> info = inspect_encoded_image(bytes, size);
  if (!info) return make_error(name + ": " + info.error());
  // The linear image is allocated once stb_image has decoded the pixels (a header that
  // passed the checks may still belong to a file cut short).
  int w = 0, h = 0, channels = 0;
  if (info->hdr) {
    float* data = stbi_loadf_from_memory(bytes, int(size), &w, &h, &channels, 3);
    if (!data) return make_error(name + ": cannot decode the HDR image (" + decoder_failure_reason() + ")");
    ColorImage image = ColorImage::uninitialized(w, h);
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = {data[3 * i], data[3 * i + 1], data[3 * i + 2]};
    stbi_image_free(data);
    return image;
  }
  if (info->sixteen_bit) {
    stbi_us* data = stbi_load_16_from_memory(bytes, int(size), &w, &h, &channels, 3);
    if (!data) return make_error(name + ": cannot decode the image (" + decoder_failure_reason() + ")");
    ColorImage image = ColorImage::uninitialized(w, h);
    for (size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = {srgb_to_linear(float(data[3 * i]) / 65535.0f), srgb_to_linear(float(data[3 * i + 1]) / 65535.0f),
                         srgb_to_linear(float(data[3 * i + 2]) / 65535.0f)};
    stbi_image_free(data);
    return image;
  }
  // 8-bit: v / 255 is the same float as (257 v) / 65535, the 16-bit path's value for it.
  Expected<Rgb8Image> rgb8 = decode_rgb8(bytes, size, *info);
  if (!rgb8) return make_error(name + ": cannot decode the image (" + rgb8.error() + ")");
  return linear_from_rgb8(*rgb8, true);
}

Expected<ColorImage> read_linear_image(const std::string& path) {
  Expected<Bytes> bytes = read_file_bytes_limited(path);
  if (!bytes) return make_error(bytes.error() == path + ": cannot open" ? path + ": cannot open the file" : bytes.error());
  return decode_linear_image(bytes->data(), bytes->size(), path);
}

Expected<Panorama> load_panorama(const std::string& path) {
  Expected<ColorImage> image = read_linear_image(path);
  if (!image.ok()) return make_error(image.error());
  return make_panorama(std::move(*image), path);
}

Expected<CubeMap> load_cube_map(const std::array<std::string, 6>& paths) {
  std::array<ColorImage, 6> faces;
  for (size_t f = 0; f < 6; ++f) {
    Expected<ColorImage> face = read_linear_image(paths[f]);
    if (!face.ok()) return make_error(face.error());
    faces[f] = std::move(*face);
  }
  return make_cube_map(std::move(faces), paths);
}

Status write_panorama_image(const std::string& path, const ColorImage& image) {
  if (!ends_with(path, ".hdr")) return write_png_srgb(path, image);
  std::vector<float> rgb(image.pixels.size() * 3);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    rgb[3 * i] = image.pixels[i].x, rgb[3 * i + 1] = image.pixels[i].y, rgb[3 * i + 2] = image.pixels[i].z;
  Bytes bytes;
  auto append = [](void* context, void* data, int size) {
    Bytes& out = *static_cast<Bytes*>(context);
    out.insert(out.end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  if (!stbi_write_hdr_to_func(append, &bytes, image.width, image.height, 3, rgb.data()))
    return make_error(path + ": cannot encode the HDR image");
  return write_file_atomic(path, bytes.data(), bytes.size());
}

}  // namespace rlab::pano
