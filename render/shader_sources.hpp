// The GLSL sources of shaders/*.vert|*.frag, embedded at build time (shaders/embed.cmake), and
// the lookup by file name. Not for compiling them (shader.hpp).
#pragma once

#include <span>
#include <string_view>

namespace inbetween::render {

struct EmbeddedShader {
  const char* file;    // "capsule.vert"
  const char* source;  // GLSL text
};

// Every embedded shader, sorted by file name (defined in the generated embedded_shaders.cpp).
std::span<const EmbeddedShader> embedded_shaders();

// The source of `file`, or an empty view when no shader has that name.
inline std::string_view embedded_shader(std::string_view file) {
  for (const auto& s : embedded_shaders())
    if (file == s.file) return s.source;
  return {};
}

}  // namespace inbetween::render
