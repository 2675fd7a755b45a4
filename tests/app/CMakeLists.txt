# tests/app: the flag parser shared by the CLI and the studio; the studio's state and commands without a window (unit tests), and the smoke test
# that runs the real inbetween-studio under Xvfb and checks its screenshot.
if(TARGET inbetween::flags)
  inbetween_add_test(${CMAKE_CURRENT_SOURCE_DIR}/test_flag_set.cpp inbetween::flags)
endif()
if(NOT TARGET inbetween::studio_state)
  return()
endif()
inbetween_add_test(${CMAKE_CURRENT_SOURCE_DIR}/test_studio_state.cpp inbetween::studio_state)
inbetween_add_test(${CMAKE_CURRENT_SOURCE_DIR}/test_project_file.cpp inbetween::studio_state)
inbetween_add_test(${CMAKE_CURRENT_SOURCE_DIR}/test_studio_random.cpp inbetween::studio_state)
if(TARGET inbetween::studio_view AND TARGET inbetween::render_offscreen)
  # GL symbols come from OSMesa; build_panes itself makes no GL call.
  inbetween_add_test(${CMAKE_CURRENT_SOURCE_DIR}/test_studio_panes.cpp inbetween::studio_view inbetween::render_offscreen)
  inbetween_add_test(${CMAKE_CURRENT_SOURCE_DIR}/test_studio_rig.cpp inbetween::studio_view inbetween::render_offscreen)
endif()

if(TARGET inbetween-studio)
  find_program(XVFB_RUN xvfb-run)
  add_executable(studio_screenshot_check ${CMAKE_CURRENT_SOURCE_DIR}/studio_screenshot_check.cpp)
  target_link_libraries(studio_screenshot_check PRIVATE inbetween::core glm::glm)
  target_include_directories(studio_screenshot_check PRIVATE ${PROJECT_SOURCE_DIR} /usr/include/stb)
  inbetween_warnings(studio_screenshot_check)
  inbetween_optimization(studio_screenshot_check)
  if(XVFB_RUN)
    add_test(NAME studio_smoke_xvfb
             COMMAND ${CMAKE_COMMAND}
                     -DXVFB_RUN=${XVFB_RUN}
                     -DSTUDIO=$<TARGET_FILE:inbetween-studio>
                     -DCHECK=$<TARGET_FILE:studio_screenshot_check>
                     -DCLIP=${INBETWEEN_DATA_DIR}/martial/03.bvh
                     -DMODEL=${PROJECT_SOURCE_DIR}/assets/models/martial-30.safetensors
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/smoke
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/studio_smoke.cmake)
    set_tests_properties(studio_smoke_xvfb PROPERTIES LABELS "studio_smoke;xvfb" TIMEOUT 180
                         SKIP_REGULAR_EXPRESSION "SKIPPED: ")
  else()
    message(STATUS "xvfb-run not found: the studio smoke test is not registered")
  endif()
endif()
