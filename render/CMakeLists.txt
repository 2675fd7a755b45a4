# inbetween::render — skeleton drawing into the current OpenGL 3.3 core context (window or
# offscreen). Links no GL library: each executable links exactly one GL provider.
# inbetween::render_offscreen — an OSMesa core-profile context; the GL provider for the CLI,
# tests and benches.
find_package(glm REQUIRED CONFIG)

# Shaders (shaders/*.vert|*.frag) become string literals at build time.
set(INBETWEEN_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(SHADER_FILES
    ${INBETWEEN_SHADER_DIR}/capsule.frag
    ${INBETWEEN_SHADER_DIR}/capsule.vert
    ${INBETWEEN_SHADER_DIR}/floor.frag
    ${INBETWEEN_SHADER_DIR}/floor.vert
    ${INBETWEEN_SHADER_DIR}/floor_shadow.frag
    ${INBETWEEN_SHADER_DIR}/ghost.frag
    ${INBETWEEN_SHADER_DIR}/ghost.vert
    ${INBETWEEN_SHADER_DIR}/ghost_layer.frag
    ${INBETWEEN_SHADER_DIR}/ghost_layer.vert
    ${INBETWEEN_SHADER_DIR}/overlay.frag
    ${INBETWEEN_SHADER_DIR}/overlay.vert
    ${INBETWEEN_SHADER_DIR}/shadow.frag
    ${INBETWEEN_SHADER_DIR}/shadow.vert
    ${INBETWEEN_SHADER_DIR}/sky.frag
    ${INBETWEEN_SHADER_DIR}/sky.vert)
set(EMBEDDED_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${INBETWEEN_SHADER_DIR} -DOUT=${EMBEDDED_SHADERS_CPP}
          -P ${INBETWEEN_SHADER_DIR}/embed.cmake
  DEPENDS ${SHADER_FILES} ${INBETWEEN_SHADER_DIR}/embed.cmake
  COMMENT "Embedding shaders/*.vert|*.frag"
  VERBATIM)

set(RENDER_SOURCES
    camera.cpp
    figures.cpp
    font.cpp
    frame_plan.cpp
    ghost_cover.cpp
    ghost_merge.cpp
    image.cpp
    onion_skin.cpp
    overlay_geometry.cpp
    pane_cache.cpp
    pane_instances.cpp
    plot.cpp
    renderer.cpp
    shader.cpp)
add_library(inbetween_render STATIC ${RENDER_SOURCES} ${EMBEDDED_SHADERS_CPP})
add_library(inbetween::render ALIAS inbetween_render)
target_include_directories(inbetween_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(inbetween_render PUBLIC GL_GLEXT_PROTOTYPES=1 GLM_FORCE_RADIANS=1)
target_link_libraries(inbetween_render PUBLIC inbetween::core glm::glm)
target_compile_features(inbetween_render PUBLIC cxx_std_20)
inbetween_warnings(inbetween_render)
inbetween_optimization(inbetween_render)
inbetween_precompiled_headers(inbetween_render)

find_library(OSMESA_LIBRARY NAMES OSMesa)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
if(OSMESA_LIBRARY AND OSMESA_INCLUDE_DIR)
  add_library(inbetween_render_offscreen STATIC ${CMAKE_CURRENT_SOURCE_DIR}/offscreen/osmesa_context.cpp)
  add_library(inbetween::render_offscreen ALIAS inbetween_render_offscreen)
  target_include_directories(inbetween_render_offscreen SYSTEM PUBLIC ${OSMESA_INCLUDE_DIR})
  target_link_libraries(inbetween_render_offscreen PUBLIC inbetween::render ${OSMESA_LIBRARY})
  inbetween_warnings(inbetween_render_offscreen)
  inbetween_optimization(inbetween_render_offscreen)
else()
  message(STATUS "OSMesa not found: inbetween::render_offscreen (and `inbetween render`) disabled")
endif()
