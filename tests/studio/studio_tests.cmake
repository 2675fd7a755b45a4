# tests/studio: the studio's first minute. test_studio_first_minute checks state, layout and
# settings without a window; test_studio_gui runs the real inbetween-studio in its own Xvfb and
# drives it with xdotool and an XDND drop (Xlib), writing its screenshots to
# <build>/tests/studio/gui/. Included by app/studio/CMakeLists.txt at the end of the top-level
# directory, once tests/ has defined inbetween_add_test (tests/ is configured after app/, and a
# deferred call may not add a subdirectory); the executables go to <build>/tests/studio.
if(NOT TARGET inbetween::studio_view OR NOT TARGET inbetween::render_offscreen OR NOT COMMAND inbetween_add_test)
  return()
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/studio)
find_package(GTest REQUIRED)  # imported targets are per directory: tests/ found its own
include(GoogleTest)

# GL symbols come from OSMesa; nothing here makes a GL call.
inbetween_add_test(${CMAKE_CURRENT_LIST_DIR}/test_studio_first_minute.cpp inbetween::studio_view inbetween::render_offscreen)

if(TARGET inbetween-studio)
  find_package(X11)
  if(NOT X11_FOUND)
    if("$ENV{CI}" STREQUAL "true")
      message(FATAL_ERROR "CI=true but Xlib (libx11-dev) is missing: the studio GUI test cannot be built")
    endif()
    message(STATUS "Xlib not found: the studio GUI test is not built")
    return()
  endif()
  inbetween_add_test(${CMAKE_CURRENT_LIST_DIR}/test_studio_gui.cpp inbetween::studio_state X11::X11)
  target_sources(test_studio_gui PRIVATE ${CMAKE_CURRENT_LIST_DIR}/xdnd_drop.cpp)
  target_include_directories(test_studio_gui PRIVATE ${PROJECT_SOURCE_DIR}/tests /usr/include/stb)
  target_compile_definitions(test_studio_gui PRIVATE INBETWEEN_STUDIO_EXE="$<TARGET_FILE:inbetween-studio>")
  add_dependencies(test_studio_gui inbetween-studio)
endif()
