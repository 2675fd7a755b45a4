# app/: the `inbetween` command-line tool (no window system) and, later, the studio.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(inbetween ${CLI_SOURCES})
target_link_libraries(inbetween PRIVATE inbetween::core)
if(TARGET inbetween::render_offscreen)
  target_link_libraries(inbetween PRIVATE inbetween::render_offscreen)
  target_compile_definitions(inbetween PRIVATE INBETWEEN_HAVE_RENDER=1)
endif()
inbetween_target_defaults(inbetween)
