# inbetween_warnings(<target>): the project's warning set, for every target it builds.
function(inbetween_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports false "may be used uninitialized" inside its own AVX-512 intrinsics headers
  # (GCC bug 105593): in core/nn/kernels/avx512.cpp, and in Eigen under -march=native.
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endfunction()
