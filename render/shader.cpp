// GLSL compile/link with info logs (see shader.hpp).
#include "render/shader.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "render/shader_sources.hpp"

namespace inbetween::render {

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = o.id_;
    o.id_ = 0;
  }
  return *this;
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

namespace {

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(length > 1 ? length : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(length > 1 ? length : 1), '\0');
  glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

Result<GLuint> compile_stage(GLenum stage, const ShaderFile& file) {
  GLuint shader = glCreateShader(stage);
  if (!shader) return Error{file.name + ": glCreateShader failed (is a GL 3.3 context current?)"};
  const char* text = file.source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = shader_log(shader);
    glDeleteShader(shader);
    return Error{file.name + ": compile error:\n" + (log.empty() ? "(empty info log)" : log)};
  }
  return shader;
}

}  // namespace

Result<ShaderProgram> compile_program(const ShaderFile& vertex, const ShaderFile& fragment) {
  auto vs = compile_stage(GL_VERTEX_SHADER, vertex);
  if (!vs) return vs.error();
  auto fs = compile_stage(GL_FRAGMENT_SHADER, fragment);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDeleteShader(*vs);  // flagged for deletion; freed with the program
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = program_log(program);
    glDeleteProgram(program);
    return Error{vertex.name + " + " + fragment.name + ": link error:\n" +
                 (log.empty() ? "(empty info log)" : log)};
  }
  return ShaderProgram(program);
}

Result<ShaderFile> load_shader(std::string_view name, const std::string& folder) {
  ShaderFile file{std::string(name), {}};
  if (!folder.empty()) {
    const auto path = std::filesystem::path(folder) / name;
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{path.string() + ": cannot open shader file"};
    std::ostringstream text;
    text << in.rdbuf();
    file.name = path.string();
    file.source = text.str();
    return file;
  }
  const std::string_view source = embedded_shader(name);
  if (source.empty()) return Error{std::string(name) + ": no such embedded shader (see shaders/)"};
  file.source = std::string(source);
  return file;
}

}  // namespace inbetween::render
