#include <rlab/image/image.h>
#include <rlab/image/image_decode.h>

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rlab {

float linear_to_srgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float srgb_to_linear(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

uint8_t encode_srgb8(float linear) {
  return uint8_t(std::lround(linear_to_srgb(linear) * 255.0f));
}

Status write_file_atomic(const std::string& path, const void* data, size_t size) {
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return make_error(path + ": cannot open for writing");
    out.write(static_cast<const char*>(data), std::streamsize(size));
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      return make_error(path + ": write failed (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    return make_error(path + ": cannot rename into place: " + ec.message());
  }
  return ok_status();
}

static void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<Bytes*>(context);
  auto* bytes = static_cast<uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

Expected<Bytes> encode_png_rgb8(int width, int height, const std::vector<uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != size_t(width) * size_t(height) * 3)
    return make_error("PNG: image is empty or its size does not match");
  Bytes encoded;
  if (!stbi_write_png_to_func(append_bytes, &encoded, width, height, 3, rgb.data(), width * 3))
    return make_error("PNG: encoding failed");
  return encoded;
}

Expected<Bytes> encode_png_srgb(const ColorImage& image) {
  std::vector<uint8_t> rgb(image.pixels.size() * 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    rgb[3 * i + 0] = encode_srgb8(image.pixels[i].x);
    rgb[3 * i + 1] = encode_srgb8(image.pixels[i].y);
    rgb[3 * i + 2] = encode_srgb8(image.pixels[i].z);
  }
  return encode_png_rgb8(image.width, image.height, rgb);
}

Bytes encode_pfm(const DepthImage& image) {
  std::string header = "Pf\n" + std::to_string(image.width) + " " +
                       std::to_string(image.height) + "\n-1.0\n";
  Bytes bytes(header.begin(), header.end());
  size_t row_bytes = size_t(image.width) * sizeof(float);
  size_t offset = bytes.size();
  bytes.resize(offset + row_bytes * size_t(image.height));
  // PFM stores the bottom row first; x86 is little-endian, matching scale -1.
  for (int y = 0; y < image.height; ++y)
    std::memcpy(bytes.data() + offset + size_t(image.height - 1 - y) * row_bytes,
                &image.at(0, y), row_bytes);
  return bytes;
}

Bytes encode_u32(const IdImage& image) {
  Bytes bytes(image.pixels.size() * sizeof(uint32_t));
  std::memcpy(bytes.data(), image.pixels.data(), bytes.size());
  return bytes;
}

Status write_files_atomic(const std::vector<FileContent>& files) {
  std::vector<std::string> written;
  auto undo = [&] {
    for (const std::string& tmp : written) std::remove(tmp.c_str());
  };
  for (const FileContent& f : files) {
    std::string tmp = f.path + ".tmp";
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      undo();
      return make_error(f.path + ": cannot open for writing");
    }
    written.push_back(tmp);
    out.write(reinterpret_cast<const char*>(f.bytes.data()), std::streamsize(f.bytes.size()));
    out.flush();
    if (!out) {
      undo();
      return make_error(f.path + ": write failed (disk full?)");
    }
  }
  for (const FileContent& f : files) {
    std::error_code ec;
    std::filesystem::rename(f.path + ".tmp", f.path, ec);
    if (ec) {
      undo();
      return make_error(f.path + ": cannot rename into place: " + ec.message());
    }
  }
  return ok_status();
}

Status write_png_rgb8(const std::string& path, int width, int height,
                      const std::vector<uint8_t>& rgb) {
  auto bytes = encode_png_rgb8(width, height, rgb);
  if (!bytes) return make_error(path + ": " + bytes.error());
  return write_file_atomic(path, bytes->data(), bytes->size());
}

Status write_png_srgb(const std::string& path, const ColorImage& image) {
  auto bytes = encode_png_srgb(image);
  if (!bytes) return make_error(path + ": " + bytes.error());
  return write_file_atomic(path, bytes->data(), bytes->size());
}

Status write_pfm(const std::string& path, const DepthImage& image) {
  if (image.empty()) return make_error(path + ": depth image is empty");
  Bytes bytes = encode_pfm(image);
  return write_file_atomic(path, bytes.data(), bytes.size());
}

Expected<DepthImage> read_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path + ": cannot open");
  std::string magic;
  int width = 0, height = 0;
  double scale = 0;
  in >> magic >> width >> height >> scale;
  if (!in || magic != "Pf") return make_error(path + ": not a greyscale PFM (expected 'Pf')");
  if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
    return make_error(path + ": bad PFM size " + std::to_string(width) + "x" + std::to_string(height));
  if (scale >= 0) return make_error(path + ": big-endian PFM is not supported");
  in.get();  // the single whitespace after the scale
  DepthImage image(width, height);
  size_t row_bytes = size_t(width) * sizeof(float);
  for (int y = height - 1; y >= 0; --y) {
    in.read(reinterpret_cast<char*>(&image.at(0, y)), std::streamsize(row_bytes));
    if (!in) return make_error(path + ": truncated PFM data");
  }
  return image;
}

Status write_u32(const std::string& path, const IdImage& image) {
  Bytes bytes = encode_u32(image);
  return write_file_atomic(path, bytes.data(), bytes.size());
}

Expected<IdImage> read_u32(const std::string& path, int width, int height) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path + ": cannot open");
  IdImage image(width, height);
  in.read(reinterpret_cast<char*>(image.pixels.data()),
          std::streamsize(image.pixels.size() * sizeof(uint32_t)));
  if (!in) return make_error(path + ": shorter than " + std::to_string(width) + "x" +
                             std::to_string(height) + " uint32 values");
  return image;
}

Expected<ColorImage> read_image_linear(const std::string& path) {
  Expected<Bytes> bytes = read_file_bytes_limited(path);
  if (!bytes) return Error{bytes.error()};
  Expected<EncodedImageInfo> info = inspect_encoded_image(bytes->data(), bytes->size());
  if (!info) return make_error(path + ": " + info.error());
  Expected<Rgb8Image> rgb8 = decode_rgb8(bytes->data(), bytes->size(), *info);
  if (!rgb8) return make_error(path + ": cannot read image (" + rgb8.error() + ")");
  return linear_from_rgb8(*rgb8, true);
}

Expected<std::vector<uint8_t>> read_png_rgb8(const std::string& path, int* width, int* height) {
  Expected<Bytes> bytes = read_file_bytes_limited(path);
  if (!bytes) return make_error(path + ": cannot read PNG");
  Expected<EncodedImageInfo> info = inspect_encoded_image(bytes->data(), bytes->size());
  if (!info) return make_error(path + ": cannot read PNG (" + info.error() + ")");
  Expected<Rgb8Image> rgb8 = decode_rgb8(bytes->data(), bytes->size(), *info);
  if (!rgb8) return make_error(path + ": cannot read PNG");
  *width = rgb8->width;
  *height = rgb8->height;
  return std::move(rgb8->rgb);
}

}  // namespace rlab
