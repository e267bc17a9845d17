// Images: sRGB encoding and the file formats written by `renderlab render`.
#include "test_support.h"

#include <rlab/image/image.h>
#include <rlab/image/image_decode.h>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace rlab;

TEST_CASE("sRGB: a half-covered pixel of linear value 1 resolves to 0.5 -> 188") {
  CHECK(encode_srgb8(0.5f) == 188);
  CHECK(encode_srgb8(0.0f) == 0);
  CHECK(encode_srgb8(1.0f) == 255);
  CHECK(encode_srgb8(2.0f) == 255);  // clamped
  for (int i = 0; i < 256; ++i) CHECK(encode_srgb8(srgb_to_linear(float(i) / 255.0f)) == i);
}

TEST_CASE("PFM and u32 round trip, row 0 at the top") {
  auto dir = test::temp_dir("image");
  DepthImage depth(3, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) depth.at(x, y) = float(10 * y + x) / 100.0f;
  REQUIRE(write_pfm((dir / "d.pfm").string(), depth));
  auto back = read_pfm((dir / "d.pfm").string());
  REQUIRE(back);
  CHECK(back->pixels == depth.pixels);
  // The file stores the bottom row first (PFM), so its first float is row 1's first pixel.
  std::ifstream in(dir / "d.pfm", std::ios::binary);
  std::string magic, scale;
  int w, h;
  in >> magic >> w >> h >> scale;
  in.get();
  float first;
  in.read(reinterpret_cast<char*>(&first), 4);
  CHECK(magic == "Pf");
  CHECK(scale == "-1.0");
  CHECK(first == depth.at(0, 1));

  IdImage ids(3, 2, 7u);
  ids.at(2, 0) = 0xFFFFFFFFu;
  REQUIRE(write_u32((dir / "ids.u32").string(), ids));
  CHECK(std::filesystem::file_size(dir / "ids.u32") == 3 * 2 * 4);
  auto ids_back = read_u32((dir / "ids.u32").string(), 3, 2);
  REQUIRE(ids_back);
  CHECK(ids_back->pixels == ids.pixels);
}

TEST_CASE("bad image files give one-line errors naming the file") {
  auto dir = test::temp_dir("image_bad");
  std::string path = (dir / "broken.pfm").string();
  std::ofstream(path) << "Pf\n100 100\n-1.0\nshort";
  auto r = read_pfm(path);
  REQUIRE(!r);
  CHECK(r.error().find("broken.pfm") != std::string::npos);
  CHECK(r.error().find("truncated") != std::string::npos);
  auto missing = read_image_linear((dir / "nope.png").string());
  REQUIRE(!missing);
  CHECK(missing.error().find("nope.png") != std::string::npos);
}

TEST_CASE("write_files_atomic writes all files or none") {
  auto dir = test::temp_dir("atomic");
  std::vector<FileContent> files = {{(dir / "a.bin").string(), Bytes{1, 2, 3}},
                                    {(dir / "missing_dir" / "b.bin").string(), Bytes{4}}};
  Status st = write_files_atomic(files);
  CHECK(!st);
  CHECK(!std::filesystem::exists(dir / "a.bin"));
  CHECK(!std::filesystem::exists(dir / "a.bin.tmp"));
  files.pop_back();
  CHECK(write_files_atomic(files));
  CHECK(std::filesystem::file_size(dir / "a.bin") == 3);
}

namespace {
// A PNG signature and IHDR chunk declaring w x h 8-bit RGB, and nothing after it.
Bytes png_header(uint32_t w, uint32_t h) {
  Bytes b = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (uint32_t v : {w, h})
    for (int k = 3; k >= 0; --k) b.push_back(uint8_t(v >> (8 * k)));
  b.insert(b.end(), {8, 2, 0, 0, 0, 0, 0, 0, 0});
  return b;
}
}  // namespace

TEST_CASE("image headers: sides over 16384 and more pixels than the bytes can hold are refused before decoding") {
  auto dir = test::temp_dir("image_bounded");
  // 17000 x 17000: over the side limit (stb_image alone would reserve 867 MB for it).
  Bytes wide = png_header(17000, 17000);
  Expected<EncodedImageInfo> info = inspect_encoded_image(wide.data(), wide.size());
  REQUIRE(!info);
  CHECK(info.error() == "17000x17000 image exceeds 16384 pixels per side");
  // 16384 x 16384 in 33 bytes: 2^28 pixels, more than 33 * 16384 = 540672.
  Bytes dense = png_header(16384, 16384);
  info = inspect_encoded_image(dense.data(), dense.size());
  REQUIRE(!info);
  CHECK(info.error() == "header declares 16384x16384 pixels, more than 33 bytes can hold (truncated or corrupt file?)");
  // The bound is exact: 33 bytes may declare 540672 pixels (the stream then fails to decode).
  Bytes edge = png_header(540672 / 64, 64);
  info = inspect_encoded_image(edge.data(), edge.size());
  REQUIRE_MESSAGE(info.ok(), info.error());
  CHECK(info->width == 8448);
  Bytes over = png_header(540672 / 64 + 1, 64);
  CHECK(!inspect_encoded_image(over.data(), over.size()).ok());
  // Through the file reader (OBJ's map_Kd): the path, then the problem.
  for (auto& [name, bytes] : {std::pair{"wide.png", wide}, std::pair{"dense.png", dense}}) {
    std::ofstream((dir / name).string(), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    Expected<ColorImage> image = read_image_linear((dir / name).string());
    REQUIRE(!image);
    CHECK(image.error().rfind((dir / name).string() + ": ", 0) == 0);
    CHECK(image.error().find('\n') == std::string::npos);
  }
  // An honest dense file passes: a 1024 x 1024 black PNG from our own encoder.
  std::vector<uint8_t> black(size_t(1024) * 1024 * 3, 0);
  REQUIRE(write_png_rgb8((dir / "black.png").string(), 1024, 1024, black).ok());
  Expected<ColorImage> image = read_image_linear((dir / "black.png").string());
  REQUIRE_MESSAGE(image.ok(), image.error());
  CHECK(image->width == 1024);
  CHECK(image->at(1023, 1023) == Vec3(0.0f));
}

TEST_CASE("JPEG Huffman tables of more than 256 codes are refused before stb_image builds them (fuzz_image finding)") {
  // stb_image (Debian 12) writes one byte per declared code into a 257-byte table: 255 + 2
  // codes wrote past it (UBSan: index 257 out of bounds in stbi__build_huffman).
  Bytes jpeg = {0xFF, 0xD8, 0xFF, 0xC4, 0x00, 0x13, 0x00, 255, 2};
  jpeg.resize(jpeg.size() + 14, 0);  // L3..L16
  Expected<EncodedImageInfo> info = inspect_encoded_image(jpeg.data(), jpeg.size());
  REQUIRE(!info);
  CHECK(info.error() == "corrupt JPEG: a Huffman table declares 257 codes (at most 256)");
  // 256 codes is the limit T.81 allows: not refused by this check (stb_image then fails on the
  // missing frame).
  jpeg[8] = 1;
  info = inspect_encoded_image(jpeg.data(), jpeg.size());
  REQUIRE(!info);
  CHECK(info.error().rfind("not an image stb_image can read", 0) == 0);
  // The fuzzer's input, as committed; it reached the table through a JFIF header.
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/image/jpeg_huffman_257.jpg";
  Expected<ColorImage> image = read_image_linear(found);
  REQUIRE(!image);
  CHECK(image.error() == found + ": corrupt JPEG: a Huffman table declares 605 codes (at most 256)");
  // Real JPEGs (baseline, progressive, 4:2:0, greyscale; the fuzz seeds) still decode.
  for (const char* name : {"rgb.jpg", "progressive.jpg", "sub420.jpg", "grey.jpg"}) {
    Expected<ColorImage> ok = read_image_linear(std::string(RLAB_SOURCE_DIR) + "/fuzz/corpus/image/" + name);
    REQUIRE_MESSAGE(ok.ok(), ok.error());
    CHECK(ok->width == 16);
    CHECK(ok->height == 8);
  }
}

TEST_CASE("a JPEG scan using a Huffman table no DHT defined is refused (fuzz_image finding)") {
  // stb_image decodes such a scan with the uninitialised tables of its malloc'd decoder:
  // UBSan, index 16736517 out of bounds for stbi_uc[257] in stbi__jpeg_huff_decode (only
  // when the heap held the right garbage: the fuzzer's input does not crash on its own).
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/image/jpeg_undefined_huffman_table.jpg";
  Expected<ColorImage> image = read_image_linear(found);
  REQUIRE(!image);
  CHECK(image.error() == found + ": corrupt JPEG: a scan uses the AC Huffman table 0, which no DHT defined");
  // Built by hand (T.81 B.2): SOF (16 x 8, one component), a DHT, a scan of that component
  // with DC table 0 and AC table 0 (selector byte 0x00), then Ss, Se, Ah/Al.
  auto jpeg = [](uint8_t sof, std::vector<uint8_t> table_classes, uint8_t ss, uint8_t se, uint8_t ah_al) {
    Bytes b = {0xFF, 0xD8, 0xFF, sof, 0x00, 0x0B, 8, 0x00, 0x08, 0x00, 0x10, 1, 1, 0x11, 0};
    for (uint8_t tc : table_classes) {  // one code of length 1, symbol 0
      b.insert(b.end(), {0xFF, 0xC4, 0x00, 0x14, tc, 1});
      b.insert(b.end(), 15, 0);
      b.push_back(0);
    }
    b.insert(b.end(), {0xFF, 0xDA, 0x00, 0x08, 1, 1, 0x00, ss, se, ah_al, 0x00, 0x00, 0xFF, 0xD9});
    return b;
  };
  auto check = [](const Bytes& b) {
    Expected<EncodedImageInfo> info = inspect_encoded_image(b.data(), b.size());
    return info ? std::string("ok") : info.error();
  };
  // Baseline: the scan decodes with both tables.
  CHECK(check(jpeg(0xC0, {0x00}, 0, 63, 0)) == "corrupt JPEG: a scan uses the AC Huffman table 0, which no DHT defined");
  CHECK(check(jpeg(0xC0, {0x10}, 0, 63, 0)) == "corrupt JPEG: a scan uses the DC Huffman table 0, which no DHT defined");
  CHECK(check(jpeg(0xC0, {0x00, 0x10}, 0, 63, 0)) == "ok");
  // Progressive: a first DC scan needs only the DC table, an AC scan only the AC table, a
  // DC refinement (Ah = 1) reads raw bits and needs none.
  CHECK(check(jpeg(0xC2, {0x00}, 0, 0, 0x00)) == "ok");
  CHECK(check(jpeg(0xC2, {}, 0, 0, 0x00)) == "corrupt JPEG: a scan uses the DC Huffman table 0, which no DHT defined");
  CHECK(check(jpeg(0xC2, {}, 0, 0, 0x10)) == "ok");
  CHECK(check(jpeg(0xC2, {0x10}, 1, 63, 0x00)) == "ok");
  CHECK(check(jpeg(0xC2, {0x00}, 1, 63, 0x00)) == "corrupt JPEG: a scan uses the AC Huffman table 0, which no DHT defined");
  // A table defined after the scan does not count.
  Bytes late = jpeg(0xC0, {0x00}, 0, 63, 0);
  late.insert(late.end() - 2, {0xFF, 0xC4, 0x00, 0x14, 0x10, 1});
  CHECK(check(late) == "corrupt JPEG: a scan uses the AC Huffman table 0, which no DHT defined");
  // Real JPEGs (the fuzz seeds: baseline, progressive, 4:2:0, greyscale) still decode.
  for (const char* name : {"rgb.jpg", "progressive.jpg", "sub420.jpg", "grey.jpg"}) {
    Expected<ColorImage> ok = read_image_linear(std::string(RLAB_SOURCE_DIR) + "/fuzz/corpus/image/" + name);
    CHECK_MESSAGE(ok.ok(), name);
  }
}

TEST_CASE("a cut GIF, JPEG or BMP is held to its format's densest honest file (fuzz_image, speed)") {
  // The fuzzer's 567-byte GIF declares 4277 x 2048 (15450 pixels a byte, under the PNG bound
  // of 16384): stb_image "decoded" it to 8.8 million background pixels, 1.3 s under ASan.
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/image/gif_cut_4277x2048.gif";
  Expected<ColorImage> image = read_image_linear(found);
  REQUIRE(!image);
  CHECK(image.error() == found + ": header declares 4277x2048 pixels, more than 567 bytes can hold (truncated or corrupt file?)");
  // A BMP header (54 bytes, 24-bit, no pixel data): 128 pixels a byte at most, so 82 x 84 =
  // 6888 <= 128 * 54 = 6912 passes the header check, 84 x 84 = 7056 does not.
  auto bmp = [](int w, int h) {
    Bytes b(54, 0);
    b[0] = 'B', b[1] = 'M', b[10] = 54, b[14] = 40, b[26] = 1, b[28] = 24;
    b[18] = uint8_t(w), b[22] = uint8_t(h);
    return b;
  };
  Bytes ok = bmp(82, 84), big = bmp(84, 84);
  CHECK(inspect_encoded_image(ok.data(), ok.size()).ok());
  Expected<EncodedImageInfo> info = inspect_encoded_image(big.data(), big.size());
  REQUIRE(!info);
  CHECK(info.error() == "header declares 84x84 pixels, more than 54 bytes can hold (truncated or corrupt file?)");
  // The seeds, including the 1-bit and palette PNGs, still decode.
  for (const char* name : {"bilevel.png", "palette.png", "rgb.gif", "rgb.bmp", "rle.tga", "rgb.ppm", "progressive.jpg"}) {
    Expected<ColorImage> seed = read_image_linear(std::string(RLAB_SOURCE_DIR) + "/fuzz/corpus/image/" + name);
    CHECK_MESSAGE(seed.ok(), name);
  }
}

TEST_CASE("stb_image's failure reasons are printed as one line (fuzz_image finding)") {
  // An unknown critical PNG chunk: stb_image's reason quotes the chunk's type bytes, here a
  // newline and control bytes, which broke the one-line error.
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/image/png_chunk_type_newline.png";
  Expected<ColorImage> image = read_image_linear(found);
  REQUIRE(!image);
  CHECK(image.error().find('\n') == std::string::npos);
  CHECK(image.error().rfind(found + ": cannot read image (", 0) == 0);
  for (char c : image.error()) CHECK(static_cast<unsigned char>(c) >= 0x20);
}

TEST_CASE("HDR run-length scanlines with a count of 0 are refused: stb_image looped forever on them (fuzz_image finding)") {
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/image/hdr_rle_zero_count.hdr";
  std::ifstream in(found, std::ios::binary);
  Bytes bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  REQUIRE(bytes.size() == 182);
  Expected<EncodedImageInfo> info = inspect_encoded_image(bytes.data(), bytes.size());
  REQUIRE(!info);
  CHECK(info.error().rfind("corrupt HDR: scanline 0 has a run-length count of 0", 0) == 0);
}

TEST_CASE("an HDR header line holding a NUL is read as stb_image reads it (fuzz_image finding: a timeout)") {
  // stb_image keeps header lines in C strings: a line starting with NUL ends the header.
  // The scanline walk took it for a header line, skipped the check, and stb_image looped
  // on a zero run-length count (libFuzzer: timeout after 10 s).
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/image/hdr_nul_header_line.hdr";
  Expected<ColorImage> image = read_image_linear(found);
  REQUIRE(!image);
  CHECK(image.error() == found + ": corrupt HDR: scanline 0 has a run-length count of 0 (truncated file?)");
  // By hand: the header "ends" at a NUL line, then a run-length scanline of width 8 whose
  // first count is 0.
  std::string hdr = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n";
  hdr += std::string("\0junk\n", 6);
  hdr += "-Y 1 +X 8\n";
  hdr += std::string("\x02\x02\x00\x08\x00", 5);
  hdr += std::string(40, '\x01');
  Bytes bytes(hdr.begin(), hdr.end());
  Expected<EncodedImageInfo> info = inspect_encoded_image(bytes.data(), bytes.size());
  REQUIRE(!info);
  CHECK(info.error() == "corrupt HDR: scanline 0 has a run-length count of 0 (truncated file?)");
}

TEST_CASE("HDR headers: at most 16 pixels a byte (2-byte runs of 127 values, 4 channels a pixel)") {
  // A cut HDR decodes its missing pixels as zeros in stb_image: 40 bytes declaring 64 x 64
  // would have "decoded" to 4096 black pixels.
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 64 +X 64\n";
  Bytes bytes(header.begin(), header.end());
  Expected<EncodedImageInfo> info = inspect_encoded_image(bytes.data(), bytes.size());
  REQUIRE(!info);
  CHECK(info.error() == "header declares 64x64 pixels, more than " + std::to_string(bytes.size()) +
                            " bytes can hold (truncated or corrupt file?)");
  // 64 x 2 flat pixels in 512 bytes + header: accepted and decoded.
  const std::string small = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 64\n";
  Bytes flat(small.begin(), small.end());
  for (int i = 0; i < 128; ++i) flat.insert(flat.end(), {128, 64, 32, 129});  // (1, 0.5, 0.25) x 2
  info = inspect_encoded_image(flat.data(), flat.size());
  REQUIRE_MESSAGE(info.ok(), info.error());
  CHECK(info->hdr);
}

TEST_CASE("16-bit PNM images are refused: stb_image returns a buffer half their size (fuzz_image finding)") {
  // "P5 16 8 256": maxval 256 makes it 16-bit; decode_srgb_image read 768 bytes from stb's
  // 384-byte result (ASan heap-buffer-overflow).
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/image/pnm16_undersized.pgm";
  Expected<ColorImage> image = read_image_linear(found);
  REQUIRE(!image);
  CHECK(image.error() == found + ": 16-bit PNM images (maxval over 255) are not supported");
  // 8-bit PNM still decodes (the seed written by PIL: 16 x 8 grey).
  Expected<ColorImage> grey = read_image_linear(std::string(RLAB_SOURCE_DIR) + "/fuzz/corpus/image/grey.pgm");
  REQUIRE_MESSAGE(grey.ok(), grey.error());
  CHECK(grey->width == 16);
}

TEST_CASE("a PNG IDAT chunk longer than the file is refused before stb_image reserves it (fuzz_image finding)") {
  // The fuzzer's 118-byte file declares an IDAT of over 2^30 bytes: stb_image asked for
  // 2 GiB (libFuzzer: out-of-memory, malloc(2147483648)).
  const std::string found = std::string(RLAB_SOURCE_DIR) + "/tests/data/fuzz/image/png_idat_length_2gb.png";
  Expected<ColorImage> image = read_image_linear(found);
  REQUIRE(!image);
  CHECK(image.error().rfind(found + ": corrupt PNG: an IDAT chunk of ", 0) == 0);
  CHECK(image.error().find("runs past the end of the") != std::string::npos);
  // A PNG of our own encoder cut short: the same message, not a decode of garbage.
  auto dir = test::temp_dir("image_png_cut");
  std::vector<uint8_t> rgb(size_t(64) * 64 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = uint8_t(i * 7919 % 251);
  REQUIRE(write_png_rgb8((dir / "full.png").string(), 64, 64, rgb).ok());
  std::ifstream in((dir / "full.png").string(), std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  REQUIRE(read_image_linear((dir / "full.png").string()).ok());
  { std::ofstream((dir / "cut.png").string(), std::ios::binary) << bytes.substr(0, bytes.size() / 2); }
  Expected<ColorImage> cut = read_image_linear((dir / "cut.png").string());
  REQUIRE(!cut);
  CHECK_MESSAGE(cut.error().find("corrupt PNG: an IDAT chunk of ") != std::string::npos, cut.error());
}
