// libjpeg-turbo behind one function; the contract is in jpeg_decode.h.
//
// libjpeg reports a fatal error by calling error_exit, which must not return: it jumps
// back to decode() with longjmp (libjpeg.txt, "Error handling"). Everything decode()
// changes after setjmp lives behind the State pointer, so it is in memory when the jump
// lands, and no C++ object with a destructor is created between setjmp and the jump.
#include <rlab/image/jpeg_decode.h>

#include <csetjmp>
#include <memory>
#include <cstdio>  // jpeglib.h needs FILE and size_t declared first
#include <string>

#include <jpeglib.h>

namespace rlab {
namespace {

struct ErrorManager {
  jpeg_error_mgr base;  // first member: libjpeg hands back a pointer to it
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void on_fatal_error(j_common_ptr cinfo) {
  ErrorManager* err = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, err->message);
  std::longjmp(err->jump, 1);
}

// Warnings (a cut scan, extraneous bytes before a marker) are what the standard's
// decoders step over; libjpeg's default prints them to stderr, and core never prints.
void on_message(j_common_ptr, int) {}

// IJG djpeg's -maxscans, as a progress monitor: a fatal error past the limit.
void on_progress(j_common_ptr cinfo) {
  j_decompress_ptr d = reinterpret_cast<j_decompress_ptr>(cinfo);
  if (d->input_scan_number > kMaxJpegScans) {
    ErrorManager* err = reinterpret_cast<ErrorManager*>(cinfo->err);
    std::snprintf(err->message, sizeof err->message, "more than %d scans", kMaxJpegScans);
    std::longjmp(err->jump, 1);
  }
}

struct State {
  jpeg_decompress_struct cinfo;
  ErrorManager err;
  jpeg_progress_mgr progress;
  Rgb8Image image;
  std::vector<uint8_t> row;  // one CMYK scanline
};

// R = C * K / 255 rounded, as stb_image's stbi__blinn_8x8 computes it.
uint8_t blinn(unsigned x, unsigned y) {
  unsigned t = x * y + 128;
  return uint8_t((t + (t >> 8)) >> 8);
}

// Returns false with s->err.message set; s->cinfo is destroyed by the caller either way.
bool decode(State* s, const unsigned char* bytes, size_t size) {
  if (setjmp(s->err.jump)) return false;
  jpeg_create_decompress(&s->cinfo);
  s->cinfo.progress = &s->progress;
  jpeg_mem_src(&s->cinfo, bytes, static_cast<unsigned long>(size));
  jpeg_read_header(&s->cinfo, TRUE);
  const J_COLOR_SPACE in = s->cinfo.jpeg_color_space;
  const bool cmyk = in == JCS_CMYK || in == JCS_YCCK;
  s->cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_RGB;  // greyscale expands to RGB
  jpeg_start_decompress(&s->cinfo);
  const size_t width = s->cinfo.output_width, height = s->cinfo.output_height;
  s->image.width = int(width);
  s->image.height = int(height);
  s->image.rgb.resize(width * height * 3);
  if (cmyk) s->row.resize(width * 4);
  while (s->cinfo.output_scanline < s->cinfo.output_height) {
    const size_t y = s->cinfo.output_scanline;
    uint8_t* out = s->image.rgb.data() + y * width * 3;
    JSAMPROW target = cmyk ? s->row.data() : out;
    jpeg_read_scanlines(&s->cinfo, &target, 1);
    if (cmyk) {
      for (size_t x = 0; x < width; ++x) {
        const uint8_t* p = &s->row[4 * x];
        for (int c = 0; c < 3; ++c) out[3 * x + c] = blinn(p[c], p[3]);
      }
    }
  }
  jpeg_finish_decompress(&s->cinfo);
  return true;
}

}  // namespace

Expected<Rgb8Image> decode_jpeg_rgb8(const unsigned char* bytes, size_t size) {
  if (!bytes || size == 0) return make_error("no image data");
  auto state = std::make_unique<State>();  // large, and the jump must find it in memory
  State* s = state.get();
  s->cinfo.err = jpeg_std_error(&s->err.base);
  s->err.base.error_exit = on_fatal_error;
  s->err.base.emit_message = on_message;
  s->progress.progress_monitor = on_progress;
  const bool ok = decode(s, bytes, size);
  jpeg_destroy_decompress(&s->cinfo);
  if (!ok) return make_error("corrupt JPEG: " + std::string(s->err.message));
  return std::move(s->image);
}

}  // namespace rlab
