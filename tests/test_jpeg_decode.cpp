// JPEG through libjpeg-turbo (core/rlab/image/jpeg_decode.h): against stb_image's decoder
// on the same files, against the pixels a file was encoded from, and on the files that
// made stb_image misbehave (a scan cut by a marker inside a block: fuzz_image).
#include "test_support.h"

#include <rlab/image/image.h>
#include <rlab/image/image_decode.h>
#include <rlab/image/jpeg_decode.h>

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdio>
#include <cstdlib>
#include <jpeglib.h>

using namespace rlab;

namespace {

Bytes file_bytes(const std::string& relative) {
  Expected<Bytes> bytes = read_file_bytes_limited(std::string(RLAB_SOURCE_DIR) + "/" + relative);
  REQUIRE_MESSAGE(bytes.ok(), bytes.error());
  return *bytes;
}

// A smooth analytic image with a hard edge: what a photo and a texture both hold.
std::vector<uint8_t> test_pattern(int w, int h) {
  std::vector<uint8_t> rgb(size_t(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &rgb[(size_t(y) * w + x) * 3];
      p[0] = uint8_t(255 * x / (w - 1));
      p[1] = uint8_t(255 * y / (h - 1));
      p[2] = x < w / 2 ? 40 : 220;
    }
  return rgb;
}

Bytes encode_jpeg(int w, int h, const std::vector<uint8_t>& rgb, int quality) {
  Bytes out;
  auto append = [](void* context, void* data, int size) {
    auto* bytes = static_cast<Bytes*>(context);
    bytes->insert(bytes->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  REQUIRE(stbi_write_jpg_to_func(append, &out, w, h, 3, rgb.data(), quality));
  return out;
}

Rgb8Image decode_ok(const Bytes& bytes) {
  Expected<EncodedImageInfo> info = inspect_encoded_image(bytes.data(), bytes.size());
  REQUIRE_MESSAGE(info.ok(), info.error());
  CHECK(info->jpeg);
  Expected<Rgb8Image> image = decode_rgb8(bytes.data(), bytes.size(), *info);
  REQUIRE_MESSAGE(image.ok(), image.error());
  return *image;
}

struct Difference {
  double mean = 0;
  int max = 0;
};
Difference difference(const uint8_t* a, const uint8_t* b, size_t n) {
  Difference d;
  for (size_t i = 0; i < n; ++i) {
    int e = std::abs(int(a[i]) - int(b[i]));
    d.mean += e;
    d.max = std::max(d.max, e);
  }
  d.mean /= double(n);
  return d;
}

// Where the entropy-coded data of the last scan begins and ends (T.81 B.1.1.5: within it a
// 0xFF byte is followed by 0x00, a stuffed byte, or by a restart marker).
struct Scan {
  size_t data_begin = 0, data_end = 0;  // data_end: the 0xFF of the marker after the scan
  size_t sos = 0;                       // the 0xFF of the scan's SOS marker
};
Scan last_scan(const Bytes& b) {
  Scan scan;
  size_t i = 2;
  while (i + 4 <= b.size()) {
    REQUIRE(b[i] == 0xFF);
    const uint8_t marker = b[i + 1];
    if (marker == 0xD9) break;
    const size_t length = size_t(b[i + 2]) << 8 | b[i + 3];
    if (marker != 0xDA) {
      i += 2 + length;
      continue;
    }
    scan.sos = i;
    size_t j = scan.data_begin = i + 2 + length;
    while (j + 1 < b.size() && !(b[j] == 0xFF && b[j + 1] != 0 && (b[j + 1] < 0xD0 || b[j + 1] > 0xD7))) ++j;
    scan.data_end = i = j;
  }
  REQUIRE(scan.data_end > scan.data_begin);
  return scan;
}

}  // namespace

TEST_CASE("libjpeg-turbo decodes JPEGs as stb_image does, within 2 codes a channel") {
  std::vector<std::pair<std::string, Bytes>> files;
  for (const char* name : {"rgb.jpg", "progressive.jpg", "sub420.jpg", "grey.jpg"})
    files.push_back({name, file_bytes(std::string("fuzz/corpus/image/") + name)});
  const int w = 257, h = 131;  // odd sides: partial blocks on the right and at the bottom
  files.push_back({"stb q95 (4:4:4)", encode_jpeg(w, h, test_pattern(w, h), 95)});
  files.push_back({"stb q75 (4:2:0)", encode_jpeg(w, h, test_pattern(w, h), 75)});
  for (const auto& [name, bytes] : files) {
    INFO(name);
    Rgb8Image ours = decode_ok(bytes);
    int sw = 0, sh = 0, channels = 0;
    unsigned char* theirs = stbi_load_from_memory(bytes.data(), int(bytes.size()), &sw, &sh, &channels, 3);
    REQUIRE(theirs);
    CHECK(ours.width == sw);
    CHECK(ours.height == sh);
    REQUIRE(ours.rgb.size() == size_t(sw) * sh * 3);
    // The two decoders' inverse DCTs and chroma upsampling round differently.
    Difference d = difference(ours.rgb.data(), theirs, ours.rgb.size());
    INFO("mean " << d.mean << ", max " << d.max);
    CHECK(d.max <= 2);
    CHECK(d.mean < 0.3);
    stbi_image_free(theirs);
  }
}

TEST_CASE("a JPEG decodes to the pixels it was encoded from, within its quantisation") {
  const int w = 96, h = 64;
  const std::vector<uint8_t> pattern = test_pattern(w, h);
  Rgb8Image image = decode_ok(encode_jpeg(w, h, pattern, 100));
  REQUIRE(image.width == w);
  REQUIRE(image.height == h);
  Difference d = difference(image.rgb.data(), pattern.data(), pattern.size());
  INFO("mean " << d.mean << ", max " << d.max);
  CHECK(d.mean < 1.0);
  CHECK(d.max <= 12);  // ringing at the hard edge
  // Far from the edge, the gradients come back within a few codes.
  for (int x : {5, 90})
    for (int c = 0; c < 3; ++c) CHECK(std::abs(int(image.rgb[(32 * w + x) * 3 + c]) - int(pattern[(32 * w + x) * 3 + c])) <= 3);
}

TEST_CASE("a scan cut by a marker inside a block decodes, the rows before the cut unchanged (fuzz_image finding)") {
  // stb_image 2.27 shifted a 32-bit value by 34 bits on such a scan (UBSan in fuzz_image);
  // libjpeg fills the rest of the image, as the standard's decoders show a cut file.
  const int w = 64, h = 64;
  const Bytes whole = encode_jpeg(w, h, test_pattern(w, h), 95);  // 4:4:4, one scan
  const Rgb8Image full = decode_ok(whole);
  const Scan scan = last_scan(whole);
  Bytes cut(whole.begin(), whole.begin() + long(scan.data_begin + (scan.data_end - scan.data_begin) * 6 / 10));
  if (cut.back() == 0xFF) cut.pop_back();  // not inside a stuffed 0xFF 0x00
  for (uint8_t b : {0xFF, 0xE1, 0x00, 0x04, 0x41, 0x42, 0xFF, 0xD9}) cut.push_back(b);  // an APP1 segment, then EOI
  const Rgb8Image image = decode_ok(cut);
  REQUIRE(image.width == w);
  REQUIRE(image.height == h);
  const size_t row = size_t(w) * 3;
  // The first 8-row band of blocks is decoded from the bytes before the cut, the last is not.
  CHECK(difference(image.rgb.data(), full.rgb.data(), 8 * row).max == 0);
  CHECK(difference(image.rgb.data() + 56 * row, full.rgb.data() + 56 * row, 8 * row).max > 20);

  // The input fuzz_image found: it starts 0xFF 0xFF 0xD8, which stb_image reads as a JPEG
  // and libjpeg, as T.81 B.1.1.2 says, does not.
  const std::string found = "tests/data/fuzz/image/jpeg_scan_cut_by_marker_shift34.jpg";
  const Bytes bytes = file_bytes(found);
  Expected<ColorImage> read = read_image_linear(std::string(RLAB_SOURCE_DIR) + "/" + found);
  REQUIRE(!read);
  CHECK(read.error() == std::string(RLAB_SOURCE_DIR) + "/" + found +
                            ": cannot read image (corrupt JPEG: Not a JPEG file: starts with 0xff 0xff)");
}

TEST_CASE("CMYK JPEGs convert as stb_image converts them: R = C K / 255") {
  // Encoded here with libjpeg's compressor: four 8x8 quadrants of one CMYK value each.
  const int side = 16;
  const uint8_t values[4][4] = {{255, 255, 255, 255}, {200, 100, 50, 255}, {255, 0, 128, 128}, {30, 60, 90, 200}};
  std::vector<uint8_t> cmyk(size_t(side) * side * 4);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      for (int c = 0; c < 4; ++c) cmyk[(size_t(y) * side + x) * 4 + c] = values[(y / 8) * 2 + x / 8][c];
  jpeg_compress_struct cinfo;
  jpeg_error_mgr err;
  cinfo.err = jpeg_std_error(&err);
  jpeg_create_compress(&cinfo);
  unsigned char* out = nullptr;
  unsigned long out_size = 0;
  jpeg_mem_dest(&cinfo, &out, &out_size);
  cinfo.image_width = side;
  cinfo.image_height = side;
  cinfo.input_components = 4;
  cinfo.in_color_space = JCS_CMYK;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, 100, TRUE);
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = &cmyk[size_t(cinfo.next_scanline) * side * 4];
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  const Bytes bytes(out, out + out_size);
  std::free(out);

  const Rgb8Image image = decode_ok(bytes);
  REQUIRE(image.width == side);
  for (int q = 0; q < 4; ++q) {
    const int x = (q % 2) * 8 + 4, y = (q / 2) * 8 + 4;  // a quadrant's centre
    for (int c = 0; c < 3; ++c) {
      const int expected = (values[q][c] * values[q][3] + 127) / 255;
      INFO("quadrant " << q << " channel " << c);
      CHECK(std::abs(int(image.rgb[(size_t(y) * side + x) * 3 + c]) - expected) <= 2);
    }
  }
}

TEST_CASE("a progressive JPEG of more than 500 scans is refused, one of 10 decodes") {
  const Bytes progressive = file_bytes("fuzz/corpus/image/progressive.jpg");
  const Scan scan = last_scan(progressive);
  // The last scan repeated: libjpeg warns of a bogus progression and reads each one again.
  auto repeated = [&](int times) {
    Bytes b(progressive.begin(), progressive.begin() + long(scan.data_end));
    for (int i = 0; i < times; ++i) b.insert(b.end(), progressive.begin() + long(scan.sos), progressive.begin() + long(scan.data_end));
    b.push_back(0xFF);
    b.push_back(0xD9);
    return b;
  };
  const Bytes few = repeated(10);
  CHECK(decode_ok(few).width == 16);
  const Bytes many = repeated(kMaxJpegScans);
  Expected<Rgb8Image> refused = decode_jpeg_rgb8(many.data(), many.size());
  REQUIRE(!refused);
  CHECK(refused.error() == "corrupt JPEG: more than 500 scans");
}

TEST_CASE("a broken JPEG gets libjpeg's reason in one line") {
  const Bytes rgb = file_bytes("fuzz/corpus/image/rgb.jpg");
  // SOI, then an 8x8 one-component frame header whose length says 5 bytes (it needs 11).
  Bytes broken(rgb.begin(), rgb.begin() + 2);
  for (uint8_t b : {0xFF, 0xC0, 0x00, 0x05, 0x08, 0x00, 0x08, 0x00, 0x08, 0x01}) broken.push_back(b);
  broken.resize(64, 0);
  Expected<Rgb8Image> image = decode_jpeg_rgb8(broken.data(), broken.size());
  REQUIRE(!image);
  CHECK(image.error() == "corrupt JPEG: Bogus marker length");
  CHECK(!decode_jpeg_rgb8(nullptr, 0));
}
