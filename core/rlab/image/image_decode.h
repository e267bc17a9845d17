// Encoded image bytes from an untrusted source (PNG, JPEG, Radiance HDR, ... as stb_image
// reads them): the header is read and checked before any pixel buffer is allocated.
//
// Sources: stb_image 2.x (stbi_info_from_memory parses the header alone); RFC 1951 (deflate
// expands at most 1032:1, which bounds how many pixels a PNG's bytes can describe); ITU-T
// T.81 (JPEG) B.2.4.2 (the DHT segment); G. Ward, "Real Pixels", Graphics Gems II (1991)
// (Radiance RGBE and its run-length scanlines).
//
// The numeric contract (checked by inspect_encoded_image, no pixel decoded yet):
//  - both sides in 1..kMaxImageSide;
//  - at most kMaxPixelsPerByte pixels per byte of input. The densest file stb_image reads
//    is a 1-bit PNG of one colour: 8 pixels a byte behind deflate's 1032:1, about 8256
//    pixels a byte (Softimage PIC runs: at most about 13100). A header that declares more
//    (a 100-byte PNG claiming 16384 x 16384) cannot be honest and is refused, so a short
//    hostile file never makes the decoder reserve gigabytes (Radiance HDR: at most
//    kMaxHdrPixelsPerByte).
//  - JPEG Huffman tables of at most 256 codes (T.81 B.2.4.2), which Debian's stb_image
//    does not check before writing them into a 257-byte table; a JPEG scan may use only
//    Huffman tables defined before it (stb_image decodes with uninitialised memory otherwise);
//  - Radiance HDR run-length scanlines without a count of 0, on which stb_image loops
//    forever (a truncated file reads as zeros);
//  - no 16-bit PNM, whose buffer Debian's stb_image sizes for 8 bits; no PNG whose first
//    IDAT chunk is empty (stb_image copies it to a null pointer) or whose IDAT chunk runs
//    past the end of the file (stb_image reserves the declared length first); no PNM
//    header number of more than 9 digits (stb_image overflows an int on it).
// Messages carry no file name: the caller prefixes its own ("path: ..." or the texture's).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/image/image.h>
#include <rlab/image/jpeg_decode.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace rlab {

inline constexpr uint64_t kMaxPixelsPerByte = 16384;
// Radiance HDR holds at most 127 values of one channel in a 2-byte run, 4 channels a pixel:
// under 16 pixels a byte (flat scanlines: 1 pixel per 4 bytes). stb_image reads a cut file's
// missing pixels as zeros, so without this bound 1 KB could "decode" to 16 million pixels.
inline constexpr uint64_t kMaxHdrPixelsPerByte = 16;
// stb_image decodes a cut JPEG, GIF, BMP, TGA, PSD or PNM to its full declared size too
// (zeros, or the GIF background, past the end): fuzz_image spent 1.3 s on a 567-byte GIF
// "holding" 4277 x 2048 pixels. Each format's densest honest file bounds it, with a margin:
//  - JPEG: every 8x8 block of a component costs at least one Huffman code (1 bit) in its
//    first DC scan (T.81 G.1.1.1.1; baseline: a DC and an AC code): at most 512 pixels a
//    byte (one component); bound 1024.
//  - GIF: an LZW code of at most 12 bits stands for at most 4096 pixels: under 2731 a
//    byte; bound 4096 (a small frame on a much larger canvas is refused with it).
//  - the others stb_image reads without deflate (BMP: at most 8 pixels a byte at 1 bit;
//    TGA and PSD run-lengths: 128 pixels in 2 bytes; PNM: 1): bound 128.
// PNG (deflate) and Softimage PIC keep kMaxPixelsPerByte.
inline constexpr uint64_t kMaxJpegPixelsPerByte = 1024;
inline constexpr uint64_t kMaxGifPixelsPerByte = 4096;
inline constexpr uint64_t kMaxRawPixelsPerByte = 128;

struct EncodedImageInfo {
  int width = 0;
  int height = 0;
  int channels = 0;        // as stored in the file (1..4)
  bool hdr = false;        // Radiance HDR: linear floats
  bool sixteen_bit = false;
  bool jpeg = false;       // decoded by libjpeg-turbo (jpeg_decode.h), the rest by stb_image
};

// Errors: "not an image stb_image can read (reason)", "WxH image exceeds 16384 pixels per side",
// "header declares WxH pixels, more than N bytes can hold (truncated or corrupt file?)",
// "corrupt JPEG: a Huffman table declares N codes (at most 256)",
// "corrupt JPEG: a scan uses the AC Huffman table 1, which no DHT defined",
// "corrupt HDR: scanline R has a run-length count of 0 (truncated file?)".
Expected<EncodedImageInfo> inspect_encoded_image(const unsigned char* bytes, size_t size);

// The 8-bit sRGB RGB pixels of bytes inspect_encoded_image accepted as `info` (neither HDR
// nor 16-bit): JPEG by libjpeg-turbo, the rest by stb_image. Errors (no file name): stb's
// reason ("bad zlib header"), or "corrupt JPEG: ..." (jpeg_decode.h).
Expected<Rgb8Image> decode_rgb8(const unsigned char* bytes, size_t size, const EncodedImageInfo& info);

// Linear colour of 8-bit pixels: each code c as srgb_to_linear(c / 255) (srgb), or c / 255
// (data: normal maps), through a 256-entry table.
ColorImage linear_from_rgb8(const Rgb8Image& image, bool srgb);

// stb_image's last failure reason as printable text ("unknown" when it has none). Some
// reasons quote bytes of the file (an unknown PNG chunk's type: fuzz_image found one with a
// newline in it); those are shown as '?', so a message stays one line.
std::string decoder_failure_reason();

// The whole file, for the decoders above: "path: cannot open", "path: N bytes is too large
// for an image (limit 2 GiB)", "path: read error".
Expected<Bytes> read_file_bytes_limited(const std::string& path);

}  // namespace rlab
