# app/: the `inbetween` command-line tool (no window system) and, later, the studio.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(NOT TARGET inbetween::render_offscreen)
  list(FILTER CLI_SOURCES EXCLUDE REGEX "cmd_render\\.cpp$")
endif()
add_executable(inbetween ${CLI_SOURCES})
target_link_libraries(inbetween PRIVATE inbetween::core)
if(TARGET inbetween::render_offscreen)
  target_link_libraries(inbetween PRIVATE inbetween::render_offscreen)
  target_compile_definitions(inbetween PRIVATE INBETWEEN_HAVE_RENDER=1)
endif()
target_compile_definitions(inbetween PRIVATE INBETWEEN_DEFAULT_DATA_DIR="${INBETWEEN_DATA_DIR}"
                                             INBETWEEN_MODELS_DIR="${PROJECT_SOURCE_DIR}/assets/models")
inbetween_target_defaults(inbetween)

if(TARGET inbetween::render)
  add_subdirectory(studio)
endif()
