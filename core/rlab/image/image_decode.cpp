// The checks of image_decode.h: stb_image's header parse, then the sides and the pixel count
// against the input's size. Sources: see the header.
#include <rlab/image/image_decode.h>

#include <stb_image.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>

namespace rlab {

namespace {

// ITU-T T.81 (JPEG), B.2.4.2: a DHT segment holds Huffman tables, each a class/id byte, the
// counts L1..L16 of the codes of each length, then their values; sum Li <= 256. stb_image
// (Debian 12's, git 2022-09) writes one byte per code into a 257-byte array without this
// check: a table declaring more codes writes past it (found by fuzz_image). The markers are
// followed the way stb_image follows them: stray bytes between segments skipped, 0xFF fill
// bytes skipped, entropy-coded data after SOS until a 0xFF that is not stuffing (FF 00) or a
// restart marker; a DHT's tables may run past the segment, as stb_image reads them.
// A scan must use only tables a DHT defined before it (T.81 B.2.3: the table selectors
// name tables already installed): stb_image does not check, and decodes with the
// uninitialised table of its freshly malloc'd decoder, which indexes its 257-byte size
// table anywhere (UBSan, found by fuzz_image, input-dependent on the heap's contents).
// The tables a scan decodes with, as stb_image reads them: baseline, both of each scan
// component; progressive (SOF2), the DC table in a first DC scan (Ss = 0, Ah = 0), the AC
// table in an AC scan (Ss > 0); a DC refinement reads raw bits.
Status check_jpeg_huffman_tables(const unsigned char* b, size_t n) {
  size_t i = 0;
  bool entropy = false;
  bool defined[2][4] = {};  // [class: 0 DC, 1 AC][id]
  int frame = -1;           // the first SOF marker (stb_image reads only that one)
  while (i < n) {
    if (b[i] != 0xFF) {  // entropy-coded data, or a stray byte stb_image skips
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j < n && b[j] == 0xFF) ++j;
    if (j >= n) break;
    const unsigned marker = b[j];
    i = j + 1;
    if (entropy && (marker == 0x00 || (marker >= 0xD0 && marker <= 0xD7))) continue;
    entropy = false;
    if (marker == 0x00 || marker == 0x01 || marker == 0xD8 || marker == 0xD9 ||
        (marker >= 0xD0 && marker <= 0xD7))
      continue;  // no length follows
    if (i + 2 > n) break;
    const size_t length = (size_t(b[i]) << 8) | b[i + 1];
    if (length < 2) break;  // stb_image stops here
    if (marker == 0xC4) {
      for (size_t k = i + 2; k < i + length && k < n;) {
        unsigned codes = 0;
        for (size_t c = k + 1; c < k + 17; ++c) codes += c < n ? b[c] : 0;
        if (codes > 256)
          return make_error("corrupt JPEG: a Huffman table declares " + std::to_string(codes) +
                            " codes (at most 256)");
        const unsigned tc = b[k] >> 4, th = b[k] & 15;
        if (tc <= 1 && th <= 3) defined[tc][th] = true;
        k += 17 + codes;
      }
    }
    if (frame < 0 && (marker == 0xC0 || marker == 0xC1 || marker == 0xC2)) frame = int(marker);
    if (marker == 0xDA && i + 3 <= n) {
      const size_t components = b[i + 2];
      const size_t tail = i + 3 + 2 * components;  // Ss, Se, Ah/Al follow the components
      if (components <= 4 && tail + 3 <= n) {
        const bool progressive = frame == 0xC2;
        const unsigned ss = b[tail], ah = b[tail + 2] >> 4;
        const bool uses_dc = !progressive || (ss == 0 && ah == 0), uses_ac = !progressive || ss > 0;
        for (size_t c = 0; c < components; ++c) {
          const unsigned td = b[i + 4 + 2 * c] >> 4, ta = b[i + 4 + 2 * c] & 15;
          if (td > 3 || ta > 3) continue;  // stb_image refuses these itself
          if ((uses_dc && !defined[0][td]) || (uses_ac && !defined[1][ta]))
            return make_error(std::string("corrupt JPEG: a scan uses the ") +
                              (uses_dc && !defined[0][td] ? "DC" : "AC") + " Huffman table " +
                              std::to_string(uses_dc && !defined[0][td] ? td : ta) + ", which no DHT defined");
        }
      }
    }
    i += length;
    if (marker == 0xDA) entropy = true;  // start of scan: entropy-coded data follows
  }
  return ok_status();
}

// Radiance HDR (Ward, "Real Pixels", Graphics Gems II; the RLE scanline of the Radiance file
// format): stb_image's reader loops forever on a run-length scanline whose count byte is 0,
// which is also what it reads past the end of a truncated file (found by fuzz_image). The
// header and the scanlines are walked the way stb_image reads them (stbi__hdr_load), and a
// zero count is refused; every other inconsistency is left to stb_image, which reports it.
Status check_hdr_runs(const unsigned char* b, size_t n) {
  size_t at = 0;
  auto get8 = [&]() -> int { return at < n ? b[at++] : 0; };
  auto eof = [&]() { return at >= n; };
  auto token = [&]() {  // stbi__hdr_gettoken: a line, at most 1023 bytes kept
    std::string t;
    int c = get8();
    while (!eof() && c != '\n') {
      t += char(c);
      if (t.size() == 1023) {
        while (!eof() && get8() != '\n') {
        }
        break;
      }
      c = get8();
    }
    // stb_image keeps the line in a C string: a NUL ends it there (a line starting with NUL
    // is the blank line ending the header: fuzz_image's timeout walked past it).
    t.resize(std::strlen(t.c_str()));
    return t;
  };
  const std::string magic = token();
  if (magic != "#?RADIANCE" && magic != "#?RGBE") return ok_status();
  while (!token().empty()) {
  }
  const std::string size_line = token();
  if (size_line.compare(0, 3, "-Y ") != 0) return ok_status();
  char* rest = nullptr;
  long height = std::strtol(size_line.c_str() + 3, &rest, 10);
  while (*rest == ' ') ++rest;
  if (std::strncmp(rest, "+X ", 3) != 0) return ok_status();
  long width = std::strtol(rest + 3, nullptr, 10);
  if (width < 8 || width >= 32768 || height < 1) return ok_status();  // flat data: no runs
  for (long row = 0; row < height; ++row) {
    int c1 = get8(), c2 = get8(), len = get8();
    if (c1 != 2 || c2 != 2 || (len & 0x80)) return ok_status();  // flat from here on
    if (((len << 8) | get8()) != width) return ok_status();
    for (int k = 0; k < 4; ++k) {
      for (long i = 0; i < width;) {
        int count = get8();
        if (count > 128) {
          get8();
          count -= 128;
        } else if (count == 0) {
          return make_error("corrupt HDR: scanline " + std::to_string(row) +
                            " has a run-length count of 0 (truncated file?)");
        } else {
          at += size_t(count);
        }
        if (count > width - i) return ok_status();  // stb_image: "bad RLE data in HDR"
        i += count;
      }
    }
  }
  return ok_status();
}

// PNG (ISO/IEC 15948, sec. 5.3 chunk layout), two things Debian's stb_image does not check:
//  - an empty first IDAT chunk is copied into its not yet allocated buffer,
//    memcpy(NULL, ..., 0): undefined behaviour (UBSan, found by fuzz_panorama);
//  - an IDAT chunk's declared length is reserved (realloc, doubling) before it is read: a
//    118-byte file asked for 2 GiB (found by fuzz_image).
// Both refused: an IDAT that runs past the end of the file, an empty first IDAT.
Status check_png_chunks(const unsigned char* b, size_t n) {
  bool first_idat = true;
  for (size_t at = 8; at + 8 <= n;) {
    const uint64_t length = (uint64_t(b[at]) << 24) | (uint64_t(b[at + 1]) << 16) | (uint64_t(b[at + 2]) << 8) | b[at + 3];
    if (std::memcmp(b + at + 4, "IEND", 4) == 0) break;
    if (std::memcmp(b + at + 4, "IDAT", 4) == 0) {
      if (first_idat && length == 0) return make_error("corrupt PNG: the first IDAT chunk is empty");
      if (at + 8 + length > n)
        return make_error("corrupt PNG: an IDAT chunk of " + std::to_string(length) + " bytes runs past the end of the " +
                          std::to_string(n) + "-byte file (truncated?)");
      first_idat = false;
    }
    at += 12 + size_t(length);
  }
  return ok_status();
}

// PNM (netpbm P5/P6): stb_image parses the header's width, height and maxval into an int
// without an overflow check (signed overflow past 10 digits: UBSan, found by
// fuzz_panorama). The header is read as stbi__pnm_info reads it (blanks, # comments);
// a number of more than 9 digits is refused.
Status check_pnm_header(const unsigned char* b, size_t n) {
  size_t at = 2;
  auto eof = [&]() { return at >= n; };
  int c = eof() ? 0 : b[at++];
  auto get8 = [&]() { return eof() ? 0 : int(b[at++]); };
  for (int number = 0; number < 3; ++number) {
    for (;;) {  // stbi__pnm_skip_whitespace
      while (!eof() && std::strchr(" \t\n\v\f\r", c) && c != 0) c = get8();
      if (eof() || c != '#') break;
      while (!eof() && c != '\n' && c != '\r') c = get8();
    }
    int digits = 0;
    while (!eof() && c >= '0' && c <= '9') {
      if (++digits > 9) return make_error("corrupt PNM: a header number has more than 9 digits");
      c = get8();
    }
  }
  return ok_status();
}

}  // namespace

Expected<EncodedImageInfo> inspect_encoded_image(const unsigned char* bytes, size_t size) {
  if (!bytes || size == 0) return make_error("no image data");
  if (size > size_t(std::numeric_limits<int>::max()))
    return make_error(std::to_string(size) + " bytes is too large for an image (limit 2 GiB)");
  if (size >= 8 && std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0) {
    if (Status s = check_png_chunks(bytes, size); !s) return Error{s.error()};
  }
  if (size >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '6')) {
    if (Status s = check_pnm_header(bytes, size); !s) return Error{s.error()};
  }
  if (bytes[0] == 0xFF) {  // stb_image takes any FF..FF D8 start for a JPEG
    if (Status s = check_jpeg_huffman_tables(bytes, size); !s) return Error{s.error()};
  }
  EncodedImageInfo info;
  if (!stbi_info_from_memory(bytes, int(size), &info.width, &info.height, &info.channels)) {
    return make_error("not an image stb_image can read (" + decoder_failure_reason() + ")");
  }
  const std::string dims = std::to_string(info.width) + "x" + std::to_string(info.height);
  if (info.width < 1 || info.height < 1 || info.width > kMaxImageSide || info.height > kMaxImageSide)
    return make_error(dims + " image exceeds " + std::to_string(kMaxImageSide) + " pixels per side");
  info.hdr = stbi_is_hdr_from_memory(bytes, int(size)) != 0;
  uint64_t pixels = uint64_t(info.width) * uint64_t(info.height);
  // The format by its magic, as stb_image tells them apart (it tries JPEG, PNG, BMP, GIF,
  // PSD, PIC, PNM, HDR, then TGA, which has none); a file whose magic names one format but
  // which another decoder reads gets a bound at least as loose as that decoder's.
  auto starts = [&](const char* magic, size_t n) { return size >= n && std::memcmp(bytes, magic, n) == 0; };
  uint64_t per_byte = kMaxRawPixelsPerByte;  // BMP, TGA, PSD, PNM
  if (info.hdr)
    per_byte = kMaxHdrPixelsPerByte;
  else if (starts("\x89PNG\r\n\x1a\n", 8) || starts("\x53\x80\xF6\x34", 4))
    per_byte = kMaxPixelsPerByte;  // PNG, PIC
  else if (bytes[0] == 0xFF)
    per_byte = kMaxJpegPixelsPerByte;
  else if (starts("GIF8", 4))
    per_byte = kMaxGifPixelsPerByte;
  if (pixels > per_byte * uint64_t(size))
    return make_error("header declares " + dims + " pixels, more than " + std::to_string(size) +
                      " bytes can hold (truncated or corrupt file?)");
  if (info.hdr) {
    if (Status s = check_hdr_runs(bytes, size); !s) return Error{s.error()};
  }
  info.jpeg = bytes[0] == 0xFF;  // stb_image tries JPEG first, and no other format starts so
  info.sixteen_bit = stbi_is_16_bit_from_memory(bytes, int(size)) != 0;
  // A 16-bit PNM (maxval over 255): Debian's stb_image converts its channels with the 8-bit
  // routine, so the buffer it returns holds half the bytes its 16-bit result claims; both
  // stbi_load and stbi_load_16 then read past it (ASan, found by fuzz_image).
  if (info.sixteen_bit && size >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '6'))
    return make_error("16-bit PNM images (maxval over 255) are not supported");
  return info;
}

Expected<Rgb8Image> decode_rgb8(const unsigned char* bytes, size_t size, const EncodedImageInfo& info) {
  if (info.jpeg) {
    Expected<Rgb8Image> image = decode_jpeg_rgb8(bytes, size);
    // The sides were checked as stb_image read them; a file the two read differently is
    // refused rather than decoded at sides no check has seen.
    if (image && (image->width != info.width || image->height != info.height))
      return make_error("corrupt JPEG: libjpeg reads " + std::to_string(image->width) + "x" +
                        std::to_string(image->height) + " pixels, the header check " +
                        std::to_string(info.width) + "x" + std::to_string(info.height));
    return image;
  }
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load_from_memory(bytes, int(size), &w, &h, &channels, 3);
  if (!data) return make_error(decoder_failure_reason());
  Rgb8Image image;
  image.width = w;
  image.height = h;
  image.rgb.assign(data, data + size_t(w) * size_t(h) * 3);
  stbi_image_free(data);
  return image;
}

ColorImage linear_from_rgb8(const Rgb8Image& image, bool srgb) {
  float table[256];
  for (int i = 0; i < 256; ++i) table[i] = srgb ? srgb_to_linear(float(i) / 255.0f) : float(i) / 255.0f;
  const uint8_t* data = image.rgb.data();
  ColorImage out = ColorImage::uninitialized(image.width, image.height);
  for (size_t i = 0; i < out.pixels.size(); ++i)
    out.pixels[i] = {table[data[3 * i]], table[data[3 * i + 1]], table[data[3 * i + 2]]};
  return out;
}

std::string decoder_failure_reason() {
  const char* why = stbi_failure_reason();
  std::string text = why ? why : "unknown";
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return text;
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
