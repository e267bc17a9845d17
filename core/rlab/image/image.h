// Image<T>: a row-major pixel grid, row 0 at the top (as on disk). Colour images hold
// linear RGB floats; sRGB encoding happens only in write_png_srgb / at display time.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/math.h>

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace rlab {

inline constexpr int kMaxImageSide = 16384;  // largest width or height read or rendered

// An allocator that leaves trivially constructible elements uninitialised when a vector is
// sized, so a frame buffer can be allocated without a serial memset and then cleared in
// parallel, band by band, by the stage that writes it.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T, DefaultInitAllocator<T>> pixels;

  Image() = default;
  Image(int w, int h, T fill = T{}) : width(w), height(h), pixels(size_t(w) * size_t(h), fill) {}
  // Every pixel must be written before it is read.
  static Image uninitialized(int w, int h) {
    Image image;
    image.width = w;
    image.height = h;
    image.pixels.resize(size_t(w) * size_t(h));
    return image;
  }

  T& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  const T& at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  bool empty() const { return pixels.empty(); }
};

using ColorImage = Image<Vec3>;
using DepthImage = Image<float>;
using IdImage = Image<uint32_t>;

// IEC 61966-2-1 sRGB transfer function (piecewise: linear toe below 0.0031308).
float linear_to_srgb(float linear);
float srgb_to_linear(float encoded);
// Round-to-nearest 8-bit sRGB code of a linear value clamped to [0,1]:
// encode_srgb8(0.5f) == 188, encode_srgb8(1) == 255.
uint8_t encode_srgb8(float linear);

// Writers go through a temporary file renamed into place: a failed write leaves no
// partial file behind.
Status write_png_srgb(const std::string& path, const ColorImage& image);
Status write_png_rgb8(const std::string& path, int width, int height,
                      const std::vector<uint8_t>& rgb);
// PFM: "Pf" greyscale, little-endian (scale -1), rows stored bottom-to-top per the format.
Status write_pfm(const std::string& path, const DepthImage& image);
Expected<DepthImage> read_pfm(const std::string& path);
// Raw little-endian uint32, row 0 at the top, no header.
Status write_u32(const std::string& path, const IdImage& image);
Expected<IdImage> read_u32(const std::string& path, int width, int height);
// PNG or JPEG (stb_image) decoded to linear RGB (sRGB decode applied).
Expected<ColorImage> read_image_linear(const std::string& path);
// 8-bit sRGB PNG read back, for tests: rgb bytes, row 0 at the top.
Expected<std::vector<uint8_t>> read_png_rgb8(const std::string& path, int* width, int* height);

// Writes bytes to path through path + ".tmp" and a rename.
Status write_file_atomic(const std::string& path, const void* data, size_t size);

// In-memory encodings, so a caller can write several files all-or-nothing.
using Bytes = std::vector<uint8_t>;
Expected<Bytes> encode_png_rgb8(int width, int height, const std::vector<uint8_t>& rgb);
Expected<Bytes> encode_png_srgb(const ColorImage& image);
Bytes encode_pfm(const DepthImage& image);
Bytes encode_u32(const IdImage& image);

struct FileContent {
  std::string path;
  Bytes bytes;
};
// Writes every file to a temporary name first, then renames them all into place; on any
// failure removes what it wrote, so either all files appear or none is changed.
Status write_files_atomic(const std::vector<FileContent>& files);

}  // namespace rlab
