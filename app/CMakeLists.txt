# app/: the `inbetween` command-line tool (no window system) and the studio (app/studio/).
set(CLI_SOURCES
    cli/args.cpp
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
target_link_libraries(inbetween PRIVATE inbetween::core)
if(TARGET inbetween::render_offscreen)
  target_link_libraries(inbetween PRIVATE inbetween::render_offscreen)
  target_compile_definitions(inbetween PRIVATE INBETWEEN_HAVE_RENDER=1)
endif()
target_compile_definitions(inbetween PRIVATE INBETWEEN_DEFAULT_DATA_DIR="${INBETWEEN_DATA_DIR}"
                                             INBETWEEN_MODELS_DIR="${PROJECT_SOURCE_DIR}/assets/models")
inbetween_warnings(inbetween)
inbetween_optimization(inbetween)
inbetween_precompiled_headers(inbetween)

if(TARGET inbetween::render)
  add_subdirectory(studio)
endif()
