// GLSL program compilation with errors that carry the file name and the driver's info log.
// Sources come from the embedded shaders/ or, for live editing and tests, from a folder.
// Not for: which programs the renderer uses (renderer.cpp).
#pragma once

#include <string>
#include <string_view>

#include "core/result.hpp"
#include "render/gl.hpp"

namespace inbetween::render {

// A linked program; owns the GL name (move-only). Needs a current context to create/destroy.
class ShaderProgram {
 public:
  ShaderProgram() = default;
  explicit ShaderProgram(GLuint id) : id_(id) {}
  ShaderProgram(ShaderProgram&& o) noexcept : id_(o.id_) { o.id_ = 0; }
  ShaderProgram& operator=(ShaderProgram&& o) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  ~ShaderProgram();

  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

struct ShaderFile {
  std::string name;    // "capsule.frag", used in every message
  std::string source;  // GLSL text
};

// Compiles both stages and links them. Errors: "capsule.frag: compile error:\n<info log>" or
// "capsule.vert + capsule.frag: link error:\n<info log>".
Result<ShaderProgram> compile_program(const ShaderFile& vertex, const ShaderFile& fragment);

// The text of shader `name`: from `folder` when it is not empty (errors name the file), else
// the embedded copy (error if there is none).
Result<ShaderFile> load_shader(std::string_view name, const std::string& folder);

}  // namespace inbetween::render
