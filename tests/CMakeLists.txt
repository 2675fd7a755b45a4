# One GoogleTest executable per tests/<layer>/test_*.cpp (listed below; a new file is added here), registered with gtest_discover_tests.
find_package(GTest REQUIRED)
include(GoogleTest)

# The settings every test translation unit is compiled with. They are also those of
# inbetween_test_pch below, whose precompiled header every test reuses: REUSE_FROM needs the
# same flags and definitions, so a test may add definitions (the render tests' GL ones,
# test_studio_gui's) but never change or drop one of these.
function(inbetween_test_settings target)
  target_link_libraries(${target} PRIVATE inbetween::core GTest::gtest)
  target_compile_definitions(${target} PRIVATE
    INBETWEEN_TEST_DATA_DIR="${INBETWEEN_DATA_DIR}"
    INBETWEEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INBETWEEN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  inbetween_warnings(${target})
  inbetween_optimization(${target})
endfunction()

# Each test executable is a single translation unit, and GoogleTest, Eigen and the standard
# library are most of what it parses (about 4 of a test's CPU seconds in every build). They are
# precompiled once, here, and reused by every test. Eigen comes in through core/eigen.hpp, so
# the precompiled Eigen is configured by the core's ABI rule (README "ABI"), as in every test.
add_library(inbetween_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/precompiled.cpp)
inbetween_test_settings(inbetween_test_pch)
target_precompile_headers(inbetween_test_pch PRIVATE
  ${PROJECT_SOURCE_DIR}/core/eigen.hpp <gtest/gtest.h>
  <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional> <optional> <string> <vector>)

# inbetween_add_test(<source> <libs...>): the only way a test executable is added.
function(inbetween_add_test source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  inbetween_test_settings(${name})
  target_precompile_headers(${name} REUSE_FROM inbetween_test_pch)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

set(CORE_TESTS
  core/test_bvh.cpp
  core/test_clip_keys.cpp
  core/test_dataset.cpp
  core/test_euler_continuity.cpp
  core/test_export.cpp
  core/test_features.cpp
  core/test_field_metrics.cpp
  core/test_foot_cleanup.cpp
  core/test_fuzz_regressions.cpp
  core/test_general_model.cpp
  core/test_hermite.cpp
  core/test_json.cpp
  core/test_kinematics.cpp
  core/test_metrics.cpp
  core/test_motion_quality.cpp
  core/test_nn_artn.cpp
  core/test_nn_gradcheck.cpp
  core/test_nn_kernels.cpp
  core/test_nn_layers.cpp
  core/test_nn_optimizer.cpp
  core/test_nn_overfit.cpp
  core/test_nn_params.cpp
  core/test_profile.cpp
  core/test_random.cpp
  core/test_recipe.cpp
  core/test_rig.cpp
  core/test_safetensors.cpp
  core/test_sides.cpp
  core/test_slerp.cpp
  core/test_text_file.cpp
  core/test_train.cpp
  core/test_train_export.cpp
  core/test_train_kill.cpp
  core/test_transition.cpp)
foreach(src ${CORE_TESTS})
  inbetween_add_test(${src} inbetween::core)
endforeach()

if(TARGET inbetween::render_offscreen)
  set(RENDER_TESTS
    render/test_frame_plan.cpp
    render/test_ghost_cover.cpp
    render/test_ghost_merge.cpp
    render/test_pane_instances.cpp
    render/test_plot.cpp
    render/test_render_cache.cpp
    render/test_render_golden.cpp
    render/test_render_pixels.cpp
    render/test_render_shader_errors.cpp
    render/test_render_units.cpp)
  foreach(src ${RENDER_TESTS})
    inbetween_add_test(${src} inbetween::render inbetween::render_offscreen inbetween::core)
  endforeach()
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
  add_subdirectory(blender)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
