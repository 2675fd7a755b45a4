// What every bench prints first: the CPU it ran on (model, cores, L2 per core), the ISA features
// the kernels care about as the CPU reports them (cpuid), what the library was built for, and
// which product kernel core/nn runs (chosen at run time, or forced with INBETWEEN_KERNEL). Speed
// figures mean nothing without it: this project's machines come with an AMD EPYC or an Intel Xeon.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <thread>

#include "core/nn/cpu_features.hpp"
#include "core/nn/packed_gemm.hpp"

namespace inbetween::bench {

inline void print_cpu_report(std::FILE* to = stdout) {
  const long l2 = sysconf(_SC_LEVEL2_CACHE_SIZE);
  std::fprintf(to, "cpu: %s, %u logical cores, L2 %ld KiB per core\n", nn::cpu_model_name().c_str(),
               std::thread::hardware_concurrency(), l2 > 0 ? l2 / 1024 : -1);
  std::fprintf(to, "cpu features: %s\n", nn::describe(nn::cpu_features()).c_str());
#if defined(__AVX512F__)
  const char* built = "AVX-512 (-march=native)";
#elif defined(__AVX2__)
  const char* built = "AVX2 (-march=native)";
#else
  const char* built = "x86-64 baseline (kernels dispatched at run time)";
#endif
  const nn::packed::Kernel k = nn::packed::active_kernel();
  std::fprintf(to, "built for: %s; product kernel: %s%s\n", built, nn::packed::kernel_name(k),
               nn::packed::available() ? " (core/nn packed panels)" : " (Eigen's products)");
}

}  // namespace inbetween::bench
