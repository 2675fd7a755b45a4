// core/nn's packed float kernels (panel GEMM and GEMV, packing, row-major parts, the weight
// operator's backends, the outer-product accumulator) against naive double loops.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/nn/cpu_features.hpp"
#include "tests/core/nn_test_support.hpp"

namespace inbetween::nn {
namespace {

using namespace inbetween::nn::test;

// ---- The packed float kernels against naive double loops ----

TEST(NnKernels, PanelGemmMatchesNaiveLoop) {
  for_each_kernel([&] {
    Xoshiro256ss rng(5);
    // Rows that end a panel after 5, 13 (inside the second 8-row register) and 30 rows.
    const Index shapes[][3] = {{37, 19, 11}, {32, 8, 8}, {1, 1, 1}, {64, 70, 3}, {100, 33, 17},
                               {45, 21, 9}, {62, 12, 5}};
    for (const auto& s : shapes) {
      const Index M = s[0], K = s[1], N = s[2];
      const Matrix<float> A = random_float(rng, M, K), X = random_float(rng, K, N);
      packed::PanelMatrix panels;
      panels.resize(M, K);
      packed::pack_panels(panels, 0, 0, A.data(), M, K, 1, M);  // column-major source
      const Matrix<float> expected = naive_product(A, X);
      Matrix<float> C = Matrix<float>::Constant(M, N, 7.0f);
      packed::gemm(panels, X.data(), K, N, C.data(), M, false);
      EXPECT_LE(scaled_error(C, expected), kKernelTol) << M << "x" << K << "x" << N;
      packed::gemm(panels, X.data(), K, N, C.data(), M, true);  // accumulate: C = 2 A X
      EXPECT_LE(scaled_error(C, 2.0f * expected), kKernelTol);
      // X packed in tiles (the weight-gradient path), from a row-major copy of X.
      const RowMatF Xr = X;
      packed::TileMatrix tiles;
      packed::pack_tiles(tiles, Xr.data(), K, N, N, 1);
      Matrix<float> C2 = Matrix<float>::Zero(M, N);
      packed::gemm(panels, tiles, C2.data(), M, false);
      EXPECT_LE(scaled_error(C2, expected), kKernelTol);
    }
  });
}

// Matrix × few vectors from VectorPanels (B = 1 inference): row counts that fill, cut and leave
// partial groups of panels (one column runs several panels at once), float and fp16 panels,
// plain and accumulating. C's rows below a.rows must not be touched (padding is never stored).
TEST(NnKernels, VectorPanelGemvMatchesNaiveLoop) {
  for_each_kernel([&] {
    constexpr float kHalfKernelTol = 2e-3f;  // fp16 weights: 2^-11 relative per weight
    Xoshiro256ss rng(6);
    const Index shapes[][3] = {{1, 1, 1}, {16, 5, 1}, {17, 66, 1}, {50, 3, 1}, {64, 9, 1},
                               {66, 66, 1}, {130, 40, 1}, {100, 33, 2}, {37, 19, 5},
                               {29, 7, 1}, {45, 10, 3}, {93, 8, 4}};  // last panels of 13 rows
    for (const auto& s : shapes)
      for (bool half : {false, true}) {
        const Index M = s[0], K = s[1], N = s[2];
        const Matrix<float> A = random_float(rng, M, K), X = random_float(rng, K, N);
        packed::VectorPanels panels;
        panels.resize(M, K, half);
        packed::pack_vector_panels(panels, 0, A.data(), M, K, 1, M);  // column-major source
        const Matrix<float> expected = naive_product(A, X);
        const float tol = panels.half ? kHalfKernelTol : kKernelTol;
        Matrix<float> C = Matrix<float>::Constant(M + 1, N, 7.0f);  // one guard row below
        packed::gemv(panels, X.data(), K, N, C.data(), M + 1, false);
        EXPECT_LE(scaled_error(C.topRows(M), expected), tol) << M << "x" << K << "x" << N << " half " << half;
        EXPECT_EQ(C.row(M), Matrix<float>::Constant(1, N, 7.0f)) << "wrote past the last row, M = " << M;
        packed::gemv(panels, X.data(), K, N, C.data(), M + 1, true);
        EXPECT_LE(scaled_error(C.topRows(M), 2.0f * expected), tol) << M << "x" << K << "x" << N;
      }
  });
}

// The panel layout itself, element by element, for both source orientations and for blocks
// placed at offsets that cut panels and 16-row halves.
TEST(NnKernels, PackPanelsLayout) {
  for_each_kernel([&] {
    Xoshiro256ss rng(15);
    const Index rows = 83, depth = 45, row0 = 5, k0 = 3, n_rows = 70, n_depth = 37;
    const RowMatF src = random_float(rng, n_rows, n_depth);  // row-major: (r, k) at r·n_depth + k
    const Matrix<float> src_cm = src;                         // column-major copy
    for (bool row_major : {true, false}) {
      packed::PanelMatrix a;
      a.resize(rows, depth);
      if (row_major)
        packed::pack_panels(a, row0, k0, src.data(), n_rows, n_depth, n_depth, 1);
      else
        packed::pack_panels(a, row0, k0, src_cm.data(), n_rows, n_depth, 1, n_rows);
      for (Index r = 0; r < n_rows; ++r)
        for (Index k = 0; k < n_depth; ++k) {
          const Index m = row0 + r;
          const float got = a.data[((m / 32) * depth + k0 + k) * 32 + m % 32];
          ASSERT_EQ(got, src(r, k)) << (row_major ? "row-major" : "column-major") << " r " << r << " k " << k;
        }
      // Padding rows of the last panel are zero.
      for (Index k = 0; k < depth; ++k)
        for (Index m = rows; m < a.panels() * 32; ++m)
          ASSERT_EQ(a.data[((m / 32) * depth + k) * 32 + m % 32], 0.0f);
    }
  });
}

TEST(NnKernels, RowMajorPartsMatchNaiveLoop) {
  for_each_kernel([&] {
    Xoshiro256ss rng(6);
    const Index M = 13;
    const Index cols[] = {5, 17, 33};  // masked tails, full vectors, mixed
    Matrix<float> W1 = random_float(rng, M, 5), W2 = random_float(rng, M, 17), W3 = random_float(rng, M, 33);
    const RowMatF R1 = W1, R2 = W2, R3 = W3;
    const Index K = cols[0] + cols[1] + cols[2];
    Matrix<float> W(M, K);
    W << W1, W2, W3;
    for (Index N : {1, 2, 3, 4, 6}) {
      const Matrix<float> X = random_float(rng, K, N);
      const packed::RowMajorPart parts[] = {{R1.data(), 5, 5, 0}, {R2.data(), 17, 17, 5},
                                            {R3.data(), 33, 33, 22}};
      Matrix<float> C(M, N);
      packed::gemm_rowmajor(parts, 3, M, X.data(), K, N, C.data(), M, false);
      EXPECT_LE(scaled_error(C, naive_product(W, X)), kKernelTol) << "N = " << N;
    }
  });
}

// A weight operator made of three column blocks, every backend against plain Eigen.
TEST(NnKernels, WeightOperatorBackendsAgree) {
  for_each_kernel([&] {
    Xoshiro256ss rng(7);
    const Index rows = 41, c0 = 9, c1 = 20, ld_a = 3 * 20, c2 = 11, N = 10;
    const RowMatF A = random_float(rng, rows, ld_a), Bm = random_float(rng, rows, c2);
    Matrix<float> W(rows, c0 + c1 + c2);  // [A[:, 0:9] | A[:, 30:50] | Bm]
    W << A.leftCols(c0), A.middleCols(30, c1), Bm;
    using Part = WeightOperator<float>::Part;
    const Matrix<float> X = random_float(rng, c0 + c1 + c2, N), G = random_float(rng, rows, N);
    const Matrix<float> y_ref = W * X, yt_ref = W.transpose() * G;
    for (MatmulBackend backend : {MatmulBackend::kEigen, MatmulBackend::kPacked, MatmulBackend::kRowMajor}) {
      WeightOperator<float> op;
      op.set(rows, {Part{A.data(), c0, ld_a}, Part{A.data() + 30, c1, ld_a}, Part{Bm.data(), c2, c2}});
      op.prepare(backend, true);
      Matrix<float> y(rows, N), yt(c0 + c1 + c2, N);
      op.apply(view(y), view(X), false);
      op.apply_transposed(view(yt), view(G), false);
      EXPECT_LE(scaled_error(y, y_ref), kKernelTol) << static_cast<int>(backend);
      EXPECT_LE(scaled_error(yt, yt_ref), kKernelTol) << static_cast<int>(backend);
      op.apply(view(y), view(X), true);
      EXPECT_LE(scaled_error(y, 2.0f * y_ref), kKernelTol) << static_cast<int>(backend);
    }
  });
}

// gemv on a range of panels writes exactly those rows: each thread of a row split streams its
// own panels.
TEST(NnKernels, VectorPanelRangeWritesOnlyItsRows) {
  for_each_kernel([&] {
    Xoshiro256ss rng(8);
    const Index M = 100, K = 21;  // 7 panels, the last one partial
    for (bool half : {false, true}) {
      const Matrix<float> A = random_float(rng, M, K), X = random_float(rng, K, 1);
      packed::VectorPanels panels;
      panels.resize(M, K, half);
      packed::pack_vector_panels(panels, 0, A.data(), M, K, 1, M);
      const Matrix<float> expected = naive_product(A, X);
      const float tol = panels.half ? 2e-3f : kKernelTol;
      const Index ranges[][2] = {{0, 2}, {2, 7}, {3, 4}, {6, 7}};
      for (const auto& r : ranges) {
        Matrix<float> C = Matrix<float>::Constant(M, 1, 7.0f);
        packed::gemv_panels(panels, r[0], r[1], X.data(), K, 1, C.data(), M, false);
        const Index m0 = r[0] * 16, m1 = std::min(M, r[1] * 16);
        EXPECT_LE(scaled_error(C.middleRows(m0, m1 - m0), expected.middleRows(m0, m1 - m0)), tol)
            << "panels " << r[0] << ".." << r[1] << " half " << half;
        for (Index m = 0; m < M; ++m)
          if (m < m0 || m >= m1) {
            ASSERT_EQ(C(m), 7.0f) << "row " << m << " outside panels " << r[0] << ".." << r[1];
          }
      }
    }
  });
}

// Inference on two cores: at a few columns the output rows are split between the threads, with
// every backend (and the inference snapshots) giving what one thread gives. The sizes are the
// paper network's LSTM gates (4H = 2048 rows), so the split is really taken (row_threads).
TEST(NnKernels, RowSplitBetweenThreadsMatchesOneThread) {
  for_each_kernel([&] {
    Xoshiro256ss rng(9);
    const Index rows = 2048 + 16 * 3 + 5, c0 = 300, c1 = 512;  // rows cut a panel in the last share
    const RowMatF A = random_float(rng, rows, c0), Bm = random_float(rng, rows, c1);
    using Part = WeightOperator<float>::Part;
    const int saved_threads = threads();
    for (MatmulBackend backend : {MatmulBackend::kEigen, MatmulBackend::kRowMajor})
      for (int snapshot : {0, 1, 2})  // none, float, fp16
        for (Index N : {1, 3}) {
          if (snapshot && backend != MatmulBackend::kRowMajor) continue;
          const Matrix<float> X = random_float(rng, c0 + c1, N);
          Matrix<float> y[2];
          for (int n : {1, 2}) {
            set_threads(n);
            WeightOperator<float> op;
            op.set(rows, {Part{A.data(), c0, c0}, Part{Bm.data(), c1, c1}});
            if (snapshot) op.snapshot(snapshot == 2);
            op.prepare(backend, false, snapshot != 0);
            EXPECT_EQ(op.row_threads(N), n) << "the split is not taken";
            y[n - 1] = Matrix<float>::Constant(rows, N, 3.0f);
            op.apply(view(y[n - 1]), view(X), true);
          }
          set_threads(saved_threads);
          EXPECT_LE(scaled_error(y[1], y[0]), kKernelTol)
              << "backend " << static_cast<int>(backend) << " snapshot " << snapshot << " N " << N;
        }
    set_threads(saved_threads);
  });
}

TEST(NnKernels, OuterProductAccumulatorAgrees) {
  for_each_kernel([&] {
    Xoshiro256ss rng(8);
    const Index out = 35, in = 19, N = 29, ld = 24;  // dW is a (35, 19) block of a (35, 24) matrix
    const Matrix<float> delta = random_float(rng, out, N), x = random_float(rng, in, N);
    const RowMatF start = random_float(rng, out, ld);
    RowMatF expected = start;
    expected.leftCols(in) += delta * x.transpose();
    for (MatmulBackend backend : {MatmulBackend::kEigen, MatmulBackend::kPacked}) {
      RowMatF dW = start;
      OuterProductAccumulator<float> acc;
      acc.set_delta(view(delta), backend);
      acc.accumulate(dW.data(), ld, view(x));
      EXPECT_LE((dW - expected).cwiseAbs().maxCoeff() / (1 + expected.cwiseAbs().maxCoeff()), kKernelTol)
          << static_cast<int>(backend);
    }
  });
}

// ---- The run-time choice of kernel ----

// By default the widest kernel the CPU (as cpuid reports it) can run; a kernel it cannot run is
// refused and leaves the choice as it was.
TEST(NnKernels, DispatcherChoosesTheWidestKernelTheCpuRuns) {
  const CpuFeatures& f = cpu_features();
  const bool avx2 = f.avx2 && f.fma && f.f16c && f.os_saves_avx;
  const bool avx512 = avx2 && f.avx512f && f.avx512bw && f.avx512dq && f.avx512vl && f.os_saves_avx512;
  EXPECT_TRUE(packed::kernel_supported(packed::Kernel::kPortable));
  EXPECT_EQ(packed::kernel_supported(packed::Kernel::kAvx2), avx2) << describe(f);
  EXPECT_EQ(packed::kernel_supported(packed::Kernel::kAvx512), avx512) << describe(f);
  const packed::Kernel widest = avx512 ? packed::Kernel::kAvx512 : (avx2 ? packed::Kernel::kAvx2 : packed::Kernel::kPortable);
  if (std::getenv("INBETWEEN_KERNEL") == nullptr) {
    EXPECT_EQ(packed::active_kernel(), widest) << describe(f);
  }
  const packed::Kernel before = packed::active_kernel();
  for (packed::Kernel k : packed::kAllKernels)
    if (!packed::kernel_supported(k)) {
      EXPECT_FALSE(packed::use_kernel(k)) << packed::kernel_name(k);
      EXPECT_EQ(packed::active_kernel(), before);
    }
  ASSERT_TRUE(packed::use_kernel(packed::Kernel::kPortable));
  EXPECT_FALSE(packed::available()) << "the portable loops count as no vector kernel";
  ASSERT_TRUE(packed::use_kernel(before));
}

TEST(NnKernels, KernelNamesRoundTrip) {
  for (packed::Kernel k : packed::kAllKernels) EXPECT_EQ(packed::kernel_named(packed::kernel_name(k)), k);
  EXPECT_EQ(packed::kernel_named("avx512"), packed::Kernel::kAvx512);
  EXPECT_EQ(packed::kernel_named("AVX2"), std::nullopt);
  EXPECT_EQ(packed::kernel_named(""), std::nullopt);
}

}  // namespace
}  // namespace inbetween::nn
