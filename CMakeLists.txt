# Inbetween: short-term inbetweening of 3D human motion (Rocha, Freire, Delgado).
# Layers: core/ (Eigen + std only) <- render/ (OpenGL) <- app/ (CLI and studio).
cmake_minimum_required(VERSION 3.25)
project(inbetween VERSION 0.1.0 LANGUAGES C CXX)

option(INBETWEEN_NATIVE "Compile with -march=native (this CPU only; core/nn's kernels are dispatched at run time either way)" OFF)
option(INBETWEEN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(INBETWEEN_BUILD_BENCH "Build the bench/ programs" ON)
option(INBETWEEN_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang, ASan + UBSan; the asan preset)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(InbetweenWarnings)
include(InbetweenOptimization)
include(InbetweenPrecompiled)
include(InbetweenSanitizers)
if(INBETWEEN_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "INBETWEEN_FUZZ needs clang (libFuzzer): configure with the `asan` preset "
                      "or -DCMAKE_CXX_COMPILER=clang++ (Debian package clang)")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# Where the real data lives (never copied into the repository).
set(INBETWEEN_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/cmu-aclstm"
    CACHE PATH "CMU acLSTM BVH folder (martial/, indian/)")

option(INBETWEEN_BUILD_RENDER "Build render/ (OpenGL, OSMesa)" ON)
include(InbetweenRequire)

add_subdirectory(core)
if(INBETWEEN_BUILD_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(app)
if(INBETWEEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/abi)
endif()
if(INBETWEEN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(tools)
if(INBETWEEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
