// Helpers shared by the core/nn tests (test_nn_*.cpp): tolerances, row-major views, random
// matrices and batches from the project's own generator, a naive product to check kernels against.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <set>

#include "core/nn/activation.hpp"
#include "core/nn/artn.hpp"
#include "core/nn/init.hpp"
#include "core/nn/linear.hpp"
#include "core/nn/lstm.hpp"
#include "core/nn/optimizer.hpp"
#include "core/nn/packed_gemm.hpp"
#include "core/random.hpp"
#include "core/nn/threads.hpp"
#include "core/nn/weight_operator.hpp"

namespace inbetween::nn::test {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

inline constexpr double kExactTol = 1e-12;     // double arithmetic on hand-computed values
inline constexpr float kKernelTol = 2e-5f;     // float kernels vs a double-accumulated naive loop, relative
inline constexpr float kBackendTol = 1e-4f;    // float backends vs each other, relative to the scale
inline constexpr ArtnShape kOddShape{13, 24, 20, 12, 10};  // sizes that are not multiples of 8 or 16

template <class M>
ConstRowMajorView<double> rm(const M& m) {
  return ConstRowMajorView<double>(m.data(), m.rows(), m.cols(), Eigen::OuterStride<>(m.cols()));
}

inline Matrix<float> random_float(Xoshiro256ss& rng, Index rows, Index cols) {
  Matrix<float> m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

// max |a − b| / (1 + max |b|)
inline float scaled_error(const Matrix<float>& a, const Matrix<float>& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0f + b.cwiseAbs().maxCoeff());
}

inline Matrix<float> naive_product(const Matrix<float>& A, const Matrix<float>& X) {
  Matrix<float> C(A.rows(), X.cols());
  for (Index j = 0; j < X.cols(); ++j)
    for (Index m = 0; m < A.rows(); ++m) {
      double s = 0.0;
      for (Index k = 0; k < A.cols(); ++k) s += double(A(m, k)) * double(X(k, j));
      C(m, j) = static_cast<float>(s);
    }
  return C;
}

template <class Scalar>
SequenceBatch<Scalar> random_batch(const ArtnShape& s, int f, int B, uint64_t seed) {
  Xoshiro256ss rng(seed);
  SequenceBatch<Scalar> batch;
  batch.resize(s.feature_dim, f, B);
  for (Index i = 0; i < batch.truth.size(); ++i) batch.truth.data()[i] = Scalar(rng.uniform(-1, 1));
  for (Index i = 0; i < batch.target.size(); ++i) batch.target.data()[i] = Scalar(rng.uniform(-1, 1));
  draw_teacher_mask(seed + 1, 0.3, batch.teacher_mask);
  return batch;
}

// Runs body() once with each kernel this CPU can run as the active one (a failure names it), then
// restores the kernel that was active. A kernel this CPU cannot run is not run, and says so.
template <class Body>
void for_each_kernel(Body&& body) {
  const packed::Kernel saved = packed::active_kernel();
  for (packed::Kernel k : packed::kAllKernels) {
    if (!packed::use_kernel(k)) {
      std::printf("[  kernel  ] %s not run: this CPU cannot\n", packed::kernel_name(k));
      continue;
    }
    SCOPED_TRACE(std::string("kernel ") + packed::kernel_name(k));
    body();
  }
  packed::use_kernel(saved);
}

// Sets the parameter tensor `name` of a double network to `values` (row-major, its numel).
inline void set(Artn<double>& m, const char* name, std::initializer_list<double> values) {
  const TensorInfo* t = m.params().find(name);
  ASSERT_NE(t, nullptr) << name;
  ASSERT_EQ(t->numel, values.size()) << name;
  std::copy(values.begin(), values.end(), m.params().data() + t->offset);
}

}  // namespace inbetween::nn::test
