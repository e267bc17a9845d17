// A headless OpenGL core-profile context: EGL on Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless + EGL_KHR_surfaceless_context), no window, no pbuffer;
// rendering goes into framebuffer objects. Used by `renderlab render --algo gl`, the GPU
// tests and benchmarks. Without a GPU, Mesa's llvmpipe provides GL 4.5 core.
#pragma once

#include <rlab/base/expected.h>

#include <memory>
#include <string>

namespace rlab::gl {

class HeadlessContext {
 public:
  // Creates a 4.5 core context (needed for glClipControl, reversed-Z), else 3.3 core, and
  // makes it current on the calling thread. The error says which EGL step failed.
  static Expected<std::unique_ptr<HeadlessContext>> create();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // Makes the context current on the calling thread again.
  Status make_current();
  std::string renderer_string() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version_string() const;   // GL_VERSION
  int version() const { return version_; }  // major * 10 + minor

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  int version_ = 0;
};

}  // namespace rlab::gl
