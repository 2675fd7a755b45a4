# One GoogleTest executable per tests/<layer>/test_*.cpp, registered with gtest_discover_tests.
find_package(GTest REQUIRED)
include(GoogleTest)

# inbetween_add_test(<source> <libs...>): the only way a test executable is added.
function(inbetween_add_test source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    INBETWEEN_TEST_DATA_DIR="${INBETWEEN_DATA_DIR}"
    INBETWEEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INBETWEEN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  inbetween_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

file(GLOB CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
foreach(src ${CORE_TESTS})
  inbetween_add_test(${src} inbetween::core)
endforeach()

if(TARGET inbetween::render_offscreen)
  file(GLOB RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/test_*.cpp)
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
