# Per-target warnings and optimisation flags (never global flags).
function(inbetween_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports false "may be used uninitialized" inside its own AVX-512 intrinsics headers
  # when Eigen is compiled with -march=native (GCC bug 105593).
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  if(INBETWEEN_NATIVE)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-march=native>)
  endif()
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O3>)
endfunction()
