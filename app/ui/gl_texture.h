// A GL texture holding one view's picture (8-bit display codes, see view_image.h).
// Magnification is GL_NEAREST so zoomed-in pixels stay exact squares; minification is
// GL_LINEAR so a fitted, shrunken view does not alias.
#pragma once

#include "view_image.h"

#include "gl/gl_api.h"

namespace rlab::ui {

class GlTexture {
 public:
  GlTexture() = default;
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;

  void upload(const Rgb8Image& image);  // (re)allocates when the size changes
  GLuint id() const { return id_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool valid() const { return id_ != 0 && width_ > 0; }

 private:
  GLuint id_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace rlab::ui
