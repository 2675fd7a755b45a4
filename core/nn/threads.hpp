// Thread count for core/nn: Eigen's own GEMM threads and the OpenMP teams of the packed kernels.
// Not a thread pool: OpenMP owns the threads.
#pragma once

namespace inbetween::nn {

// Uses n threads (n >= 1) for Eigen products and core/nn's OpenMP loops.
void set_threads(int n);

// The thread count the next parallel product will use.
int threads();

}  // namespace inbetween::nn
