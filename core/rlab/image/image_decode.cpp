// The checks of image_decode.h: stb_image's header parse, then the sides and the pixel count
// against the input's size. Sources: see the header.
#include <rlab/image/image_decode.h>

#include <stb_image.h>

#include <fstream>
#include <limits>

namespace rlab {

Expected<EncodedImageInfo> inspect_encoded_image(const unsigned char* bytes, size_t size) {
  if (!bytes || size == 0) return make_error("no image data");
  if (size > size_t(std::numeric_limits<int>::max()))
    return make_error(std::to_string(size) + " bytes is too large for an image (limit 2 GiB)");
  EncodedImageInfo info;
  if (!stbi_info_from_memory(bytes, int(size), &info.width, &info.height, &info.channels)) {
    const char* why = stbi_failure_reason();
    return make_error(std::string("not an image stb_image can read (") + (why ? why : "unknown format") + ")");
  }
  const std::string dims = std::to_string(info.width) + "x" + std::to_string(info.height);
  if (info.width < 1 || info.height < 1 || info.width > kMaxImageSide || info.height > kMaxImageSide)
    return make_error(dims + " image exceeds " + std::to_string(kMaxImageSide) + " pixels per side");
  uint64_t pixels = uint64_t(info.width) * uint64_t(info.height);
  if (pixels > kMaxPixelsPerByte * uint64_t(size))
    return make_error("header declares " + dims + " pixels, more than " + std::to_string(size) +
                      " bytes can hold (truncated or corrupt file?)");
  info.hdr = stbi_is_hdr_from_memory(bytes, int(size)) != 0;
  info.sixteen_bit = stbi_is_16_bit_from_memory(bytes, int(size)) != 0;
  return info;
}

Expected<Bytes> read_file_bytes_limited(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return make_error(path + ": cannot open");
  std::streamoff size = in.tellg();
  if (size < 0) return make_error(path + ": cannot read");
  if (uint64_t(size) > uint64_t(std::numeric_limits<int>::max()))
    return make_error(path + ": " + std::to_string(size) + " bytes is too large for an image (limit 2 GiB)");
  Bytes bytes(static_cast<size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) return make_error(path + ": read error");
  return bytes;
}

}  // namespace rlab
