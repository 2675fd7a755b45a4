// What the CPU this process runs on can execute, from cpuid (and xgetbv: whether the operating
// system saves the wider registers). The kernel dispatcher (packed_gemm.hpp) and the benches'
// CPU line (bench/cpu_report.hpp) read it. All false off x86-64.
#pragma once

#include <string>

namespace inbetween::nn {

struct CpuFeatures {
  bool fma = false, f16c = false, avx2 = false;
  bool avx512f = false, avx512bw = false, avx512dq = false, avx512vl = false;
  bool avx512vnni = false, avx512bf16 = false, avx512fp16 = false;
  bool amx_tile = false, amx_bf16 = false, amx_int8 = false;
  bool os_saves_avx = false, os_saves_avx512 = false;  // XCR0: YMM state; opmask + ZMM state
};

// Read once per process.
const CpuFeatures& cpu_features();

// The features above that are present, space-separated ("fma f16c avx2"), or "(none of interest)".
std::string describe(const CpuFeatures& f);

// "model name" of /proc/cpuinfo (e.g. "AMD EPYC"), or "unknown CPU".
std::string cpu_model_name();

}  // namespace inbetween::nn
