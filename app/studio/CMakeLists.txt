# app/studio: the authoring studio.
#   inbetween::studio_state — document, commands, undo, project file, generation worker (core only,
#                             no GLFW/ImGui/GL: unit-tested without a window)
#   inbetween::studio_view  — panes and figures built from the state (render/, no GL provider)
#   inbetween-studio        — the GLFW + Dear ImGui window (links libGL through GLFW)
#   inbetween-studio-offscreen — the same panes into a PNG through OSMesa (the no-display fallback)
find_package(Threads REQUIRED)

set(STUDIO_STATE_SOURCES
    state/config.cpp
    state/error_curves.cpp
    state/export.cpp
    state/generation_worker.cpp
    state/model_summary.cpp
    state/options.cpp
    state/picking.cpp
    state/pose_edit.cpp
    state/project_file.cpp
    state/session.cpp
    state/studio_state.cpp)
add_library(inbetween_studio_state STATIC ${STUDIO_STATE_SOURCES})
add_library(inbetween::studio_state ALIAS inbetween_studio_state)
target_include_directories(inbetween_studio_state PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(inbetween_studio_state PUBLIC inbetween::core inbetween::flags Threads::Threads)
target_compile_features(inbetween_studio_state PUBLIC cxx_std_20)
inbetween_warnings(inbetween_studio_state)
inbetween_optimization(inbetween_studio_state)
inbetween_precompiled_headers(inbetween_studio_state)

set(STUDIO_VIEW_SOURCES
    view/dock_layout.cpp
    view/panes.cpp
    view/rig_view.cpp)
add_library(inbetween_studio_view STATIC ${STUDIO_VIEW_SOURCES})
add_library(inbetween::studio_view ALIAS inbetween_studio_view)
target_link_libraries(inbetween_studio_view PUBLIC inbetween::studio_state inbetween::render)
inbetween_warnings(inbetween_studio_view)
inbetween_optimization(inbetween_studio_view)

set(STUDIO_DEFAULT_MODEL "${PROJECT_SOURCE_DIR}/assets/models/general.safetensors")

# The studio's own tests live in tests/studio. tests/ is configured after app/, so they are added
# at the end of the top-level directory, where inbetween_add_test exists (once, should tests/ add
# them itself one day).
function(inbetween_add_studio_tests)
  if(INBETWEEN_BUILD_TESTS AND COMMAND inbetween_add_test AND NOT TARGET test_studio_first_minute)
    include(${PROJECT_SOURCE_DIR}/tests/studio/studio_tests.cmake)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL inbetween_add_studio_tests)

# The no-display fallback renders through OSMesa in its own executable (one GL provider each).
if(TARGET inbetween::render_offscreen)
  add_executable(inbetween-studio-offscreen ${CMAKE_CURRENT_SOURCE_DIR}/offscreen/offscreen_main.cpp)
  target_link_libraries(inbetween-studio-offscreen PRIVATE inbetween::studio_view inbetween::render_offscreen)
  target_compile_definitions(inbetween-studio-offscreen PRIVATE
    INBETWEEN_STUDIO_DEFAULT_MODEL="${STUDIO_DEFAULT_MODEL}")
  inbetween_warnings(inbetween-studio-offscreen)
  inbetween_optimization(inbetween-studio-offscreen)
endif()

find_package(glfw3 3.3 CONFIG QUIET)
find_package(OpenGL QUIET COMPONENTS OpenGL)
set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE PATH "Dear ImGui backend sources")
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui)
find_library(IMGUI_LIBRARY imgui)
find_library(STB_LIBRARY stb)  # Debian builds libimgui against the system stb
if(NOT (glfw3_FOUND AND OpenGL_FOUND AND IMGUI_INCLUDE_DIR AND IMGUI_LIBRARY AND STB_LIBRARY
        AND EXISTS ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp))
  message(STATUS "GLFW, OpenGL or Dear ImGui not found: inbetween-studio disabled")
  return()
endif()

# The ImGui backends are third-party sources: compiled apart, without our warnings.
add_library(inbetween_imgui_backends STATIC ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
                                            ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
target_include_directories(inbetween_imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDE_DIR}
                                                           ${IMGUI_INCLUDE_DIR}/backends ${IMGUI_BACKENDS_DIR})
target_link_libraries(inbetween_imgui_backends PUBLIC ${IMGUI_LIBRARY} ${STB_LIBRARY} glfw OpenGL::GL ${CMAKE_DL_LIBS})
target_compile_options(inbetween_imgui_backends PRIVATE -w)
# Debian's imgui_impl_opengl3_loader.h (gl3w) fills its 53-entry proc array from a longer name
# list, inside a union big enough for both: UBSan's bounds check reports it. It is the package's
# code, not ours: the ASan build checks these two files for addresses only.
if(INBETWEEN_SANITIZE STREQUAL "address")
  target_compile_options(inbetween_imgui_backends PRIVATE -fno-sanitize=undefined)
endif()

set(STUDIO_WINDOW_SOURCES
    window/app.cpp
    window/bench_harness.cpp
    window/error_panel.cpp
    window/file_browser.cpp
    window/frame.cpp
    window/main.cpp
    window/panel_parts.cpp
    window/panels.cpp
    window/plot_drawlist.cpp
    window/rig_panels.cpp
    window/viewport.cpp)
add_executable(inbetween-studio ${STUDIO_WINDOW_SOURCES})
target_link_libraries(inbetween-studio PRIVATE inbetween::studio_view inbetween_imgui_backends)
target_compile_definitions(inbetween-studio PRIVATE
  INBETWEEN_STUDIO_DEFAULT_MODEL="${STUDIO_DEFAULT_MODEL}"
  INBETWEEN_STUDIO_MODELS_DIR="${PROJECT_SOURCE_DIR}/assets/models"
  INBETWEEN_DEFAULT_DATA_DIR="${INBETWEEN_DATA_DIR}")
inbetween_warnings(inbetween-studio)
inbetween_optimization(inbetween-studio)
inbetween_precompiled_headers(inbetween-studio)
if(TARGET inbetween-studio-offscreen)
  add_dependencies(inbetween-studio inbetween-studio-offscreen)
endif()
