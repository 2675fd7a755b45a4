# Build-time step: turns every shaders/*.vert and *.frag into one C++ source of string
# literals, so binaries run from any folder. Run as: cmake -DSHADER_DIR=.. -DOUT=.. -P embed.cmake
# Not for: compiling GLSL (render/shader.cpp does that at run time, with the file name in errors).
if(NOT SHADER_DIR OR NOT OUT)
  message(FATAL_ERROR "embed.cmake needs -DSHADER_DIR=<folder> -DOUT=<file.cpp>")
endif()
file(GLOB shader_files RELATIVE ${SHADER_DIR} ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag)
list(SORT shader_files)
set(body "")
foreach(name ${shader_files})
  file(READ ${SHADER_DIR}/${name} text)
  string(FIND "${text}" ")GLSL\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${name} contains the raw-string delimiter )GLSL\"")
  endif()
  string(APPEND body "    {\"${name}\", R\"GLSL(${text})GLSL\"},\n")
endforeach()
string(CONCAT content "// Generated at build time by shaders/embed.cmake from shaders/*.vert|*.frag. Do not edit.\n"
            "#include \"render/shader_sources.hpp\"\n\n"
            "namespace inbetween::render {\n\n"
            "namespace {\n"
            "constexpr EmbeddedShader kShaders[] = {\n${body}};\n"
            "}  // namespace\n\n"
            "std::span<const EmbeddedShader> embedded_shaders() { return kShaders; }\n\n"
            "}  // namespace inbetween::render\n")
# Write to a temporary name, then rename, so a failed run never leaves a half-written source.
file(WRITE ${OUT}.tmp "${content}")
file(RENAME ${OUT}.tmp ${OUT})
