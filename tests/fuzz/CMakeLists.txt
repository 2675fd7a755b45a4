# libFuzzer harnesses for the BVH reader, the safetensors container and model reader, the JSON
# reader and the studio's project file, built in the `asan` tree beside the test suite (clang,
# ASan + UBSan, every file compiled with -fsanitize=fuzzer-no-link: cmake/InbetweenSanitizers.cmake;
# only these link libFuzzer), and make_seeds, which writes their seed corpora at run time from
# ../shared/data and the fixtures the tests build. tests/fuzz/run_fuzzers runs them.
add_executable(make_seeds ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE inbetween::studio_state)
target_compile_definitions(make_seeds PRIVATE INBETWEEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
inbetween_warnings(make_seeds)
inbetween_optimization(make_seeds)

foreach(name bvh safetensors json project)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  if(name STREQUAL "project")
    target_link_libraries(fuzz_${name} PRIVATE inbetween::studio_state)
  else()
    target_link_libraries(fuzz_${name} PRIVATE inbetween::core)
  endif()
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  inbetween_warnings(fuzz_${name})
  inbetween_optimization(fuzz_${name})
  add_dependencies(fuzz_${name} make_seeds)
endforeach()
