#include <rlab/panorama/panorama_io.h>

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

Expected<ColorImage> read_linear_image(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return make_error(path + ": cannot open the file");
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_file(file, &w, &h, &channels)) {
    std::fclose(file);
    const char* why = stbi_failure_reason();
    return make_error(path + ": not an image stb_image can read (" + (why ? why : "unknown format") + ")");
  }
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
    std::fclose(file);
    return make_error(path + ": " + std::to_string(w) + "x" + std::to_string(h) + " exceeds " +
                      std::to_string(kMaxImageSide) + " pixels per side");
  }
  std::fseek(file, 0, SEEK_SET);
  ColorImage image(w, h);
  if (stbi_is_hdr_from_file(file)) {
    std::fseek(file, 0, SEEK_SET);
    float* data = stbi_loadf_from_file(file, &w, &h, &channels, 3);
    std::fclose(file);
    if (!data) return make_error(path + ": cannot decode the HDR image (" + std::string(stbi_failure_reason()) + ")");
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = {data[3 * i], data[3 * i + 1], data[3 * i + 2]};
    stbi_image_free(data);
    return image;
  }
  std::fseek(file, 0, SEEK_SET);
  stbi_us* data = stbi_load_from_file_16(file, &w, &h, &channels, 3);  // 8-bit files widen exactly (x 257)
  std::fclose(file);
  if (!data) return make_error(path + ": cannot decode the image (" + std::string(stbi_failure_reason()) + ")");
  for (size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = {srgb_to_linear(float(data[3 * i]) / 65535.0f), srgb_to_linear(float(data[3 * i + 1]) / 65535.0f),
                       srgb_to_linear(float(data[3 * i + 2]) / 65535.0f)};
  stbi_image_free(data);
  return image;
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
