#include "gl_program.h"

#include <algorithm>

namespace rlab::gl {

Expected<GLuint> compile_shader(GLenum type, const std::string& source, const char* what) {
  GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    return make_error(std::string("GPU renderer: ") + what +
                      " shader does not compile: " + log.c_str());
  }
  return shader;
}

Expected<GLuint> link_program(const std::string& vertex_source, const std::string& fragment_source,
                              const std::vector<std::string>& outputs, const char* what) {
  auto vs =
      compile_shader(GL_VERTEX_SHADER, vertex_source, (std::string(what) + " vertex").c_str());
  if (!vs) return make_error(vs.error());
  auto fs = compile_shader(GL_FRAGMENT_SHADER, fragment_source,
                           (std::string(what) + " fragment").c_str());
  if (!fs) {
    glDeleteShader(*vs);
    return make_error(fs.error());
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  for (size_t k = 0; k < outputs.size(); ++k)
    if (!outputs[k].empty()) glBindFragDataLocation(program, GLuint(k), outputs[k].c_str());
  glLinkProgram(program);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    return make_error(std::string("GPU renderer: ") + what +
                      " program does not link: " + log.c_str());
  }
  return program;
}

}  // namespace rlab::gl
