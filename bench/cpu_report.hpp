// What every bench prints first: the CPU it ran on (model, cores, L2 per core), the ISA features
// the kernels care about as the CPU reports them (cpuid), what the library was built for, and
// which product kernel core/nn runs. Speed figures mean nothing without it: this project's machines
// come with an AMD EPYC or an Intel Xeon. Bench-only (x86-64 Linux).
#pragma once

#include <cpuid.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "core/nn/packed_gemm.hpp"

namespace inbetween::bench {

inline std::string cpu_model_name() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

// ISA features from cpuid leaf 7 (AVX2, AVX-512 F/BW/VNNI/BF16/FP16, AMX), space-separated.
inline std::string cpu_features() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  std::string out;
  auto add = [&](bool on, const char* name) {
    if (on) out += (out.empty() ? "" : " ") + std::string(name);
  };
  if (__get_cpuid_count(1, 0, &a, &b, &c, &d)) add(c & (1u << 12), "fma");
  if (__get_cpuid_count(7, 0, &a, &b, &c, &d)) {
    add(b & (1u << 5), "avx2");
    add(b & (1u << 16), "avx512f");
    add(b & (1u << 30), "avx512bw");
    add(c & (1u << 11), "avx512vnni");
    add(d & (1u << 23), "avx512fp16");
    add(d & (1u << 22), "amx-bf16");
    add(d & (1u << 24), "amx-tile");
    add(d & (1u << 25), "amx-int8");
    unsigned a1 = 0, b1 = 0, c1 = 0, d1 = 0;
    if (__get_cpuid_count(7, 1, &a1, &b1, &c1, &d1)) add(a1 & (1u << 5), "avx512bf16");
  }
  return out.empty() ? "(none of interest)" : out;
}

inline void print_cpu_report(std::FILE* to = stdout) {
  const long l2 = sysconf(_SC_LEVEL2_CACHE_SIZE);
  std::fprintf(to, "cpu: %s, %u logical cores, L2 %ld KiB per core\n", cpu_model_name().c_str(),
               std::thread::hardware_concurrency(), l2 > 0 ? l2 / 1024 : -1);
  std::fprintf(to, "cpu features: %s\n", cpu_features().c_str());
#if defined(__AVX512F__)
  const char* built = "AVX-512 (-march=native)";
#elif defined(__AVX2__)
  const char* built = "AVX2 (-march=native)";
#else
  const char* built = "x86-64 baseline (SSE2)";
#endif
  std::fprintf(to, "built for: %s; product kernel: %s\n", built,
               nn::packed::available() ? "core/nn packed AVX-512 panels" : "Eigen's GEMM (no AVX-512 build)");
}

}  // namespace inbetween::bench
