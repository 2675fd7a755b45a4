# inbetween_optimization(<target>): -O3 in Release, and -march=native in Release and
# RelWithDebInfo when INBETWEEN_NATIVE is on (PRIVATE: what crosses the core's ABI is pinned in
# core/CMakeLists.txt, whatever each target is compiled for).
function(inbetween_optimization target)
  if(INBETWEEN_NATIVE)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-march=native>)
  endif()
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O3>)
endfunction()
