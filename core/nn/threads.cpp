// set_threads(): the one place that keeps Eigen's and OpenMP's thread counts equal
// (see threads.hpp).
#include "core/nn/threads.hpp"

#include <Eigen/Core>
#include <cassert>
#include <omp.h>

namespace inbetween::nn {

void set_threads(int n) {
  assert(n >= 1);
  Eigen::setNbThreads(n);
  omp_set_num_threads(n);
}

int threads() { return omp_get_max_threads(); }

}  // namespace inbetween::nn
