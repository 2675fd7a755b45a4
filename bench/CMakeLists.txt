# bench/: speed programs that print ratios against a peer measured in the same run. Not tests.
set(CORE_BENCHES
  bench_bvh.cpp
  bench_infer.cpp
  bench_render.cpp
  bench_studio.cpp
  bench_train.cpp)
foreach(src ${CORE_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE inbetween::core)
  if(name MATCHES "^bench_render" AND TARGET inbetween::render_offscreen)
    target_link_libraries(${name} PRIVATE inbetween::render inbetween::render_offscreen)
  endif()
  target_compile_definitions(${name} PRIVATE INBETWEEN_TEST_DATA_DIR="${INBETWEEN_DATA_DIR}"
                                             INBETWEEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  inbetween_warnings(${name})
  inbetween_optimization(${name})
endforeach()
