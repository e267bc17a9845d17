// EGL surfaceless context: EGL 1.5 (eglGetPlatformDisplay), EGL_MESA_platform_surfaceless,
// EGL_KHR_surfaceless_context, EGL_KHR_no_config_context; EGL_KHR_create_context for the
// core-profile attributes.
#include "headless_context.h"

#include "gl_api.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>

namespace rlab::gl {

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
  }
}

std::string take_gl_errors(const char* what) {
  std::string message;
  for (int i = 0; i < 16; ++i) {  // bounded: a lost context may report errors forever
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    message += (message.empty() ? std::string(what) + ": " : std::string(", ")) + gl_error_name(e);
  }
  return message;
}

int gl_version() {
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetError();  // GL_MAJOR_VERSION needs 3.0+
  return major * 10 + minor;
}

namespace {

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(e);
  }
}

Error egl_failure(const std::string& step) {
  return make_error("EGL headless context: " + step + " failed (" + egl_error_name(eglGetError()) + ")");
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

}  // namespace

Expected<std::unique_ptr<HeadlessContext>> HeadlessContext::create() {
  // Find the surfaceless platform: client extensions are queried with EGL_NO_DISPLAY.
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless"))
    return make_error("EGL headless context: EGL_MESA_platform_surfaceless is not available "
                      "(needs Mesa's libEGL)");
  EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) return egl_failure("eglGetPlatformDisplay(surfaceless)");
  EGLint egl_major = 0, egl_minor = 0;
  if (!eglInitialize(display, &egl_major, &egl_minor)) return egl_failure("eglInitialize");
  const char* display_ext = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(display_ext, "EGL_KHR_surfaceless_context"))
    return make_error("EGL headless context: EGL_KHR_surfaceless_context is not available");
  if (!eglBindAPI(EGL_OPENGL_API)) return egl_failure("eglBindAPI(EGL_OPENGL_API)");

  // Choose a config (any OpenGL-renderable one; rendering goes to FBOs), or none at all.
  EGLConfig config = EGL_NO_CONFIG_KHR;
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLint config_count = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &config_count) || config_count < 1) {
    if (!has_extension(display_ext, "EGL_KHR_no_config_context"))
      return egl_failure("eglChooseConfig(EGL_OPENGL_BIT)");
    config = EGL_NO_CONFIG_KHR;
  }

  // Prefer 4.5 core (glClipControl for reversed-Z), fall back to 3.3 core.
  EGLContext context = EGL_NO_CONTEXT;
  for (EGLint minor_major : {45, 33}) {
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, minor_major / 10,
                                      EGL_CONTEXT_MINOR_VERSION, minor_major % 10,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
    if (context != EGL_NO_CONTEXT) break;
  }
  if (context == EGL_NO_CONTEXT) return egl_failure("eglCreateContext(OpenGL 4.5 or 3.3 core)");
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    Error e = egl_failure("eglMakeCurrent(surfaceless)");
    eglDestroyContext(display, context);
    return e;
  }
  std::unique_ptr<HeadlessContext> result(new HeadlessContext());
  result->display_ = display;
  result->context_ = context;
  result->version_ = gl_version();
  return result;
}

HeadlessContext::~HeadlessContext() {
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  // No eglTerminate: the EGLDisplay is one per process and other contexts may still use it.
}

Status HeadlessContext::make_current() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    return egl_failure("eglMakeCurrent");
  return ok_status();
}

std::string HeadlessContext::renderer_string() const {
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "";
}

std::string HeadlessContext::version_string() const {
  const GLubyte* s = glGetString(GL_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace rlab::gl
