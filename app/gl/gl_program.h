// Compiling and linking GLSL programs, with the driver's log in the error.
#pragma once

#include <string>
#include <vector>

#include <rlab/base/expected.h>
#include "gl_api.h"

namespace rlab::gl {

// `what` names the shader in the error ("fragment", "resolve vertex", ...).
Expected<GLuint> compile_shader(GLenum type, const std::string& source, const char* what);

// Links a vertex and a fragment shader; fragment output k of `outputs` goes to colour
// number k (glBindFragDataLocation); an empty name skips that number.
Expected<GLuint> link_program(const std::string& vertex_source, const std::string& fragment_source,
                              const std::vector<std::string>& outputs, const char* what);

}  // namespace rlab::gl
