// JPEG files decoded by libjpeg-turbo (Debian's libjpeg62-turbo), not by stb_image.
//
// Why a second decoder: Debian 12's stb_image 2.27 shifts a 32-bit value by 34 bits when a
// scan is cut by a marker inside a block (stbi__extend_receive asks for bits the marker
// withholds; the bit count goes negative; upstream fixed it in 2.28). fuzz_image found it
// (tests/data/fuzz/image/jpeg_scan_cut_by_marker_shift34.jpg). libjpeg-turbo is the JPEG
// decoder most software uses, is fuzzed continuously upstream, fills a cut scan as
// the standard's decoders do, and is faster (SIMD): a 4096x2048 quality-85 file in 86 ms
// against stb_image's 145 (medians of 5, the loaded 2-core machine, 2026-12-21).
//
// Sources: ITU-T T.81 (JPEG); libjpeg's libjpeg.txt (the decompression API, the error
// manager and its longjmp recovery, the progress monitor); IJG djpeg's -maxscans.
//
// The numeric contract:
//  - the caller has passed the bytes through inspect_encoded_image (sides, pixels per byte,
//    Huffman tables), which bounds every allocation below by the declared size;
//  - the result is 8-bit sRGB RGB, row-major, top row first, width * height * 3 bytes;
//    greyscale repeats its value in R, G and B; CMYK (Adobe's inverted form, the only one
//    in use) is converted as stb_image converts it: R = C * K / 255, rounded, and so on;
//  - a scan cut short (by the file's end or by a marker) decodes with the rest of the image
//    filled as libjpeg fills it, with no error: as stb_image and browsers show such files;
//  - at most kMaxJpegScans scans (a progressive file can declare thousands, each a pass over
//    the whole image: a hostile file's time, not its memory).
#pragma once

#include <rlab/base/expected.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rlab {

inline constexpr int kMaxJpegScans = 500;

struct Rgb8Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3
};

// Errors (no file name; the caller prefixes its own): libjpeg's own message, e.g.
// "corrupt JPEG: Bogus marker length", "corrupt JPEG: more than 500 scans".
Expected<Rgb8Image> decode_jpeg_rgb8(const unsigned char* bytes, size_t size);

}  // namespace rlab
