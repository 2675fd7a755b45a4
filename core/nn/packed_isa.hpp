// Library-internal: whether THIS translation unit is compiled with the AVX-512 packed kernels,
// for compile-time dispatch inside core/nn/*.cpp (all built with the library's flags). Never
// include it from a public header or from code outside the library: callers ask
// packed::available() (packed_gemm.hpp), which answers for the library as built.
#pragma once

namespace inbetween::nn::packed::detail {

// Namespace-scope constexpr: internal linkage, one copy per translation unit (no ODR clash
// between units built with different flags).
#if defined(__AVX512F__)
constexpr bool kCompiledWithKernels = true;
#else
constexpr bool kCompiledWithKernels = false;
#endif

}  // namespace inbetween::nn::packed::detail
