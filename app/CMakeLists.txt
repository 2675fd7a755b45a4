# app/: the `inbetween` command-line tool (no window system) and the studio (app/studio/).

# inbetween::flags — command-line flags declared once each (CLI11, header-only; Debian libcli11-dev),
# shared by the CLI and the studio.
find_package(CLI11 2.1 CONFIG REQUIRED)
add_library(inbetween_flags STATIC flags/flag_set.cpp)
add_library(inbetween::flags ALIAS inbetween_flags)
target_include_directories(inbetween_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(inbetween_flags PUBLIC CLI11::CLI11 inbetween::core)
target_compile_features(inbetween_flags PUBLIC cxx_std_20)
inbetween_warnings(inbetween_flags)
inbetween_optimization(inbetween_flags)

set(CLI_SOURCES
    cli/cmd_baseline.cpp
    cli/cmd_convert.cpp
    cli/cmd_dataset.cpp
    cli/cmd_demo.cpp
    cli/cmd_eval.cpp
    cli/cmd_export.cpp
    cli/cmd_generate.cpp
    cli/cmd_info.cpp
    cli/cmd_render.cpp
    cli/cmd_select.cpp
    cli/cmd_train.cpp
    cli/common.cpp
    cli/eval_figures.cpp
    cli/eval_figures_none.cpp
    cli/eval_report.cpp
    cli/main.cpp
    cli/rig_input.cpp)
if(NOT TARGET inbetween::render_offscreen)
  list(FILTER CLI_SOURCES EXCLUDE REGEX "cmd_render\\.cpp$")
endif()
add_executable(inbetween ${CLI_SOURCES})
target_link_libraries(inbetween PRIVATE inbetween::core inbetween::flags)
if(TARGET inbetween::render_offscreen)
  target_link_libraries(inbetween PRIVATE inbetween::render_offscreen)
  target_compile_definitions(inbetween PRIVATE INBETWEEN_HAVE_RENDER=1)
endif()
target_compile_definitions(inbetween PRIVATE INBETWEEN_DEFAULT_DATA_DIR="${INBETWEEN_DATA_DIR}"
                                             INBETWEEN_MODELS_DIR="${PROJECT_SOURCE_DIR}/assets/models")
inbetween_warnings(inbetween)
inbetween_optimization(inbetween)
inbetween_precompiled_headers(inbetween)
target_precompile_headers(inbetween PRIVATE <CLI/CLI.hpp>)  # every command declares its flags

if(TARGET inbetween::render)
  add_subdirectory(studio)
endif()
