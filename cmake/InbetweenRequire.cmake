# A build that never drops a feature silently. With INBETWEEN_REQUIRE_ALL (on by default under
# CI=true) every optional part (offscreen renderer, studio window, its tests' tools) must be
# found, else configure stops naming the Debian package and the file it looked for. Without it,
# a missing part is a WARNING listing what is dropped. The Dear ImGui backends are compiled from
# the Debian package's sources, never copied into this repository.
set(_require_default OFF)
if("$ENV{CI}" STREQUAL "true")
  set(_require_default ON)
endif()
option(INBETWEEN_REQUIRE_ALL "Fail the configure step when any optional part (renderer, studio, test tools) is missing"
       ${_require_default})

set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE PATH "Dear ImGui backend sources")

# inbetween_require_file(<what> <package> <path>): <path> must exist.
set(INBETWEEN_MISSING "")
function(inbetween_require_file what package path)
  if(NOT EXISTS "${path}")
    set(msg "${what}: ${path} not found (Debian package ${package})")
    if(package STREQUAL "libimgui-dev" AND path MATCHES "^/usr/share/doc/")
      string(APPEND msg ". If libimgui-dev is installed, this image drops /usr/share/doc (a dpkg "
                        "path-exclude in /etc/dpkg/dpkg.cfg.d/): tools/quickstart adds "
                        "'path-include=/usr/share/doc/libimgui-dev/*' there and reinstalls the package "
                        "(apt-get install --reinstall libimgui-dev); or pass "
                        "-DIMGUI_BACKENDS_DIR=<folder holding imgui_impl_glfw.cpp>")
    endif()
    set(INBETWEEN_MISSING "${INBETWEEN_MISSING};${msg}" PARENT_SCOPE)
  endif()
endfunction()

# inbetween_require_found(<what> <package> <looked for> <found>): a find_* result must be true.
function(inbetween_require_found what package looked_for found)
  if(NOT found)
    set(INBETWEEN_MISSING "${INBETWEEN_MISSING};${what}: ${looked_for} not found (Debian package ${package})"
        PARENT_SCOPE)
  endif()
endfunction()

if(INBETWEEN_BUILD_RENDER)
find_library(_req_osmesa_lib NAMES OSMesa)
find_path(_req_osmesa_h GL/osmesa.h)
inbetween_require_found("offscreen renderer (inbetween::render_offscreen, inbetween render)" libosmesa6-dev
                        "libOSMesa.so" "${_req_osmesa_lib}")
inbetween_require_found("offscreen renderer" libosmesa6-dev "GL/osmesa.h" "${_req_osmesa_h}")
find_package(glm CONFIG QUIET)
inbetween_require_found("renderer (render/)" libglm-dev "glmConfig.cmake" "${glm_FOUND}")
find_package(glfw3 3.3 CONFIG QUIET)
inbetween_require_found("studio window (inbetween-studio)" libglfw3-dev "glfw3Config.cmake" "${glfw3_FOUND}")
find_package(OpenGL QUIET COMPONENTS OpenGL)
inbetween_require_found("studio window" libgl-dev "libOpenGL.so / GL/gl.h" "${OpenGL_FOUND}")
find_path(_req_imgui_h imgui.h PATH_SUFFIXES imgui)
find_library(_req_imgui_lib imgui)
find_library(_req_stb_lib stb)
inbetween_require_found("studio window" libimgui-dev "imgui/imgui.h" "${_req_imgui_h}")
inbetween_require_found("studio window" libimgui-dev "libimgui.a" "${_req_imgui_lib}")
inbetween_require_found("studio window" libstb-dev "libstb.so" "${_req_stb_lib}")
inbetween_require_file("studio window (Dear ImGui GLFW backend)" libimgui-dev "${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp")
inbetween_require_file("studio window (Dear ImGui OpenGL3 backend)" libimgui-dev "${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp")
inbetween_require_file("studio screenshots" libstb-dev "/usr/include/stb/stb_image_write.h")
if(INBETWEEN_BUILD_TESTS)
  find_program(_req_xvfb_run xvfb-run)
  inbetween_require_found("studio smoke and GUI tests" xvfb "xvfb-run" "${_req_xvfb_run}")
  find_package(X11 QUIET)
  inbetween_require_found("studio GUI test" libx11-dev "X11/Xlib.h" "${X11_FOUND}")
  find_program(_req_xdotool xdotool)
  inbetween_require_found("studio GUI test" xdotool "xdotool" "${_req_xdotool}")
endif()

endif()

list(REMOVE_ITEM INBETWEEN_MISSING "")
if(INBETWEEN_MISSING)
  list(JOIN INBETWEEN_MISSING "\n  " _missing_text)
  if(INBETWEEN_REQUIRE_ALL)
    message(FATAL_ERROR "INBETWEEN_REQUIRE_ALL (on under CI=true): missing parts:\n  ${_missing_text}\n"
                        "tools/quickstart installs every package; or configure with -DINBETWEEN_REQUIRE_ALL=OFF "
                        "to build without them.")
  endif()
  message(WARNING "These parts are dropped from this build (-DINBETWEEN_REQUIRE_ALL=ON makes this an error):\n  "
                  "${_missing_text}")
endif()
