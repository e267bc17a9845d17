// The OpenGL API for app/gl: entry points straight from libOpenGL (glvnd exports the 4.5
// core API), declared by <GL/gl.h> + <GL/glext.h> with GL_GLEXT_PROTOTYPES (set by the
// rlab_gl target). No loader library. <GL/gl.h> rather than <GL/glcorearb.h> so that this
// header can be included next to GLFW, which includes <GL/gl.h> itself.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace rlab::gl {

// "GL_INVALID_OPERATION" etc. for glGetError codes.
const char* gl_error_name(GLenum error);

// Drains the GL error queue; returns "" when there was none, else "what: GL_... (, ...)".
std::string take_gl_errors(const char* what);

// The current context's version as major * 10 + minor (45 for 4.5), 0 without a context.
int gl_version();

}  // namespace rlab::gl
