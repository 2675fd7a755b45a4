// Exact small-case checks of core/nn: each layer's forward (and backward) on hand-computed
// values, the packed float kernels against naive loops, the ARTN wiring on a one-unit network
// computed by hand (Python arithmetic, not this code), backends against each other, the
// parameter table, init, masks, RNG and the optimizers.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <set>

#include "core/nn/activation.hpp"
#include "core/nn/artn.hpp"
#include "core/nn/init.hpp"
#include "core/nn/linear.hpp"
#include "core/nn/lstm.hpp"
#include "core/nn/optimizer.hpp"
#include "core/nn/packed_gemm.hpp"
#include "core/nn/rng.hpp"
#include "core/nn/threads.hpp"
#include "core/nn/weight_operator.hpp"

// Counts heap allocations (Eigen, std::vector and operator new all end in malloc): interposes
// glibc's malloc for this test executable.
namespace {
std::atomic<long> g_malloc_calls{0};
}  // namespace
extern "C" void* __libc_malloc(size_t size);
extern "C" void* malloc(size_t size) {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace inbetween::nn {
namespace {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr double kExactTol = 1e-12;     // double arithmetic on hand-computed values
constexpr float kKernelTol = 2e-5f;     // float kernels vs a double-accumulated naive loop, relative
constexpr float kBackendTol = 1e-4f;    // float backends vs each other, relative to the scale

template <class M>
ConstRowMajorView<double> rm(const M& m) {
  return ConstRowMajorView<double>(m.data(), m.rows(), m.cols(), Eigen::OuterStride<>(m.cols()));
}

// ---- Layers on hand-computed values ----

TEST(NnLayers, LinearForwardBackward) {
  RowMat W(2, 3);
  W << 1, 2, 3, 4, 5, 6;
  Vector<double> b(2);
  b << 0.5, -1.0;
  Matrix<double> x(3, 2);
  x << 1, 0, -1, 1, 2, 0;  // columns (1, −1, 2) and (0, 1, 0)
  Matrix<double> y(2, 2);
  linear_forward<double>(view(y), view(std::as_const(x)), rm(W), ConstVecView<double>(b.data(), 2));
  EXPECT_NEAR(y(0, 0), 5.5, kExactTol);  // 1 − 2 + 6 + 0.5
  EXPECT_NEAR(y(1, 0), 10.0, kExactTol); // 4 − 5 + 12 − 1
  EXPECT_NEAR(y(0, 1), 2.5, kExactTol);
  EXPECT_NEAR(y(1, 1), 4.0, kExactTol);

  Matrix<double> dy(2, 2);
  dy << 1, 0, 0, 2;
  RowMat dW = RowMat::Zero(2, 3);
  Vector<double> db = Vector<double>::Zero(2);
  Matrix<double> dx = Matrix<double>::Zero(3, 2);
  linear_backward<double>(view(dx), RowMajorView<double>(dW.data(), 2, 3, Eigen::OuterStride<>(3)),
                          VecView<double>(db.data(), 2), view(std::as_const(dy)),
                          view(std::as_const(x)), rm(W));
  Matrix<double> dx_expected(3, 2);
  dx_expected << 1, 8, 2, 10, 3, 12;  // Wᵀ dy
  RowMat dW_expected(2, 3);
  dW_expected << 1, -1, 2, 0, 2, 0;   // dy xᵀ
  EXPECT_LE((dx - dx_expected).cwiseAbs().maxCoeff(), kExactTol);
  EXPECT_LE((dW - dW_expected).cwiseAbs().maxCoeff(), kExactTol);
  EXPECT_NEAR(db(0), 1.0, kExactTol);
  EXPECT_NEAR(db(1), 2.0, kExactTol);
}

TEST(NnLayers, Activations) {
  Matrix<double> x(3, 1), y(3, 1), dy = Matrix<double>::Ones(3, 1), dx(3, 1);
  x << -2.0, 0.0, 3.0;
  leaky_relu_forward<double>(view(y), view(std::as_const(x)));
  EXPECT_NEAR(y(0), -0.02, kExactTol);
  EXPECT_NEAR(y(1), 0.0, kExactTol);
  EXPECT_NEAR(y(2), 3.0, kExactTol);
  leaky_relu_backward<double>(view(dx), view(std::as_const(dy)), view(std::as_const(y)));
  EXPECT_NEAR(dx(0), 0.01, kExactTol);
  EXPECT_NEAR(dx(1), 0.01, kExactTol);  // torch: slope at 0 is the negative slope
  EXPECT_NEAR(dx(2), 1.0, kExactTol);

  x << 0.0, std::log(3.0), -std::log(3.0);
  sigmoid_forward<double>(view(y), view(std::as_const(x)));
  EXPECT_NEAR(y(0), 0.5, kExactTol);
  EXPECT_NEAR(y(1), 0.75, kExactTol);
  EXPECT_NEAR(y(2), 0.25, kExactTol);
  sigmoid_backward<double>(view(dx), view(std::as_const(dy)), view(std::as_const(y)));
  EXPECT_NEAR(dx(0), 0.25, kExactTol);
  EXPECT_NEAR(dx(1), 0.1875, kExactTol);

  x << 0.0, std::log(2.0), -std::log(2.0);  // tanh(ln 2) = (4 − 1) / (4 + 1)
  tanh_forward<double>(view(y), view(std::as_const(x)));
  EXPECT_NEAR(y(0), 0.0, kExactTol);
  EXPECT_NEAR(y(1), 0.6, kExactTol);
  EXPECT_NEAR(y(2), -0.6, kExactTol);
  tanh_backward<double>(view(dx), view(std::as_const(dy)), view(std::as_const(y)));
  EXPECT_NEAR(dx(0), 1.0, kExactTol);
  EXPECT_NEAR(dx(1), 0.64, kExactTol);

  Matrix<double> z(2, 1);
  z << -1.0, 1.0;
  Vector<double> b(2);
  b << 0.5, -2.0;
  bias_leaky_relu_forward<double>(view(z), ConstVecView<double>(b.data(), 2));
  EXPECT_NEAR(z(0), -0.005, kExactTol);
  EXPECT_NEAR(z(1), -0.01, kExactTol);
}

TEST(NnLayers, LstmCellForwardBackward) {
  // H = 1: pre-activations i 0, f ln 3, g ln 2, o 0 → i 0.5, f 0.75, g 0.6, o 0.5; c_prev 2.
  Matrix<double> gates(4, 1), cell_prev(1, 1), cell(1, 1), tanh_cell(1, 1), h(1, 1);
  gates << 0.0, std::log(3.0), std::log(2.0), 0.0;
  cell_prev << 2.0;
  lstm_cell_forward<double>(view(gates), view(std::as_const(cell_prev)), view(cell),
                            view(tanh_cell), view(h));
  EXPECT_NEAR(gates(0), 0.5, kExactTol);
  EXPECT_NEAR(gates(1), 0.75, kExactTol);
  EXPECT_NEAR(gates(2), 0.6, kExactTol);
  EXPECT_NEAR(gates(3), 0.5, kExactTol);
  EXPECT_NEAR(cell(0), 1.8, kExactTol);  // 0.75·2 + 0.5·0.6
  EXPECT_NEAR(tanh_cell(0), 0.9468060128462683, kExactTol);
  EXPECT_NEAR(h(0), 0.47340300642313415, kExactTol);

  // dh = 1, ∂L/∂c_t from later = 0.5: dc = 0.5 + o(1 − tanh²c) = 0.551779187019076.
  Matrix<double> dh = Matrix<double>::Ones(1, 1), dcell(1, 1), dgates(4, 1);
  dcell << 0.5;
  lstm_cell_backward<double>(view(dgates), view(dcell), view(dcell), view(std::as_const(dh)),
                             view(std::as_const(gates)), view(std::as_const(cell_prev)),
                             view(std::as_const(tanh_cell)));
  EXPECT_NEAR(dgates(0), 0.0827668780528614, kExactTol);   // dc·g·i(1−i)
  EXPECT_NEAR(dgates(1), 0.2069171951321535, kExactTol);   // dc·c_prev·f(1−f)
  EXPECT_NEAR(dgates(2), 0.17656933984610432, kExactTol);  // dc·i·(1−g²)
  EXPECT_NEAR(dgates(3), 0.23670150321156708, kExactTol);  // dh·tanh(c)·o(1−o)
  EXPECT_NEAR(dcell(0), 0.413834390264307, kExactTol);     // dc·f
}

// ---- The packed float kernels against naive double loops ----

Matrix<float> random_float(Rng& rng, Index rows, Index cols) {
  Matrix<float> m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

// max |a − b| / (1 + max |b|)
float scaled_error(const Matrix<float>& a, const Matrix<float>& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0f + b.cwiseAbs().maxCoeff());
}

Matrix<float> naive_product(const Matrix<float>& A, const Matrix<float>& X) {
  Matrix<float> C(A.rows(), X.cols());
  for (Index j = 0; j < X.cols(); ++j)
    for (Index m = 0; m < A.rows(); ++m) {
      double s = 0.0;
      for (Index k = 0; k < A.cols(); ++k) s += double(A(m, k)) * double(X(k, j));
      C(m, j) = static_cast<float>(s);
    }
  return C;
}

TEST(NnKernels, PanelGemmMatchesNaiveLoop) {
  Rng rng(5);
  const Index shapes[][3] = {{37, 19, 11}, {32, 8, 8}, {1, 1, 1}, {64, 70, 3}, {100, 33, 17}};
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
}

// Matrix × few vectors from VectorPanels (B = 1 inference): row counts that fill, cut and leave
// partial groups of panels (one column runs several panels at once), float and fp16 panels,
// plain and accumulating. C's rows below a.rows must not be touched (padding is never stored).
TEST(NnKernels, VectorPanelGemvMatchesNaiveLoop) {
  constexpr float kHalfKernelTol = 2e-3f;  // fp16 weights: 2^-11 relative per weight
  Rng rng(6);
  const Index shapes[][3] = {{1, 1, 1}, {16, 5, 1}, {17, 66, 1}, {50, 3, 1}, {64, 9, 1},
                             {66, 66, 1}, {130, 40, 1}, {100, 33, 2}, {37, 19, 5}};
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
}

// The panel layout itself, element by element, for both source orientations and for blocks
// placed at offsets that cut panels and 16-row halves.
TEST(NnKernels, PackPanelsLayout) {
  Rng rng(15);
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
}

TEST(NnKernels, RowMajorPartsMatchNaiveLoop) {
  Rng rng(6);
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
}

// A weight operator made of three column blocks, every backend against plain Eigen.
TEST(NnKernels, WeightOperatorBackendsAgree) {
  Rng rng(7);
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
}

TEST(NnKernels, OuterProductAccumulatorAgrees) {
  Rng rng(8);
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
}

// ---- The ARTN wiring on a one-unit network (D = H = E = dec1 = dec2 = 1), f = 3, B = 1 ----
// Expected values come from an independent Python transcription of docs/artn.md "Forward".

void set(Artn<double>& m, const char* name, std::initializer_list<double> values) {
  const TensorInfo* t = m.params().find(name);
  ASSERT_NE(t, nullptr) << name;
  ASSERT_EQ(t->numel, values.size()) << name;
  std::copy(values.begin(), values.end(), m.params().data() + t->offset);
}

Artn<double> one_unit_network() {
  Artn<double> m(ArtnShape{1, 1, 1, 1, 1});
  set(m, "init.weight", {0.5, -1.0});
  set(m, "init.bias", {0.0, 0.25});
  set(m, "e1.0.weight", {1.0});
  set(m, "e1.0.bias", {0.0});
  set(m, "e1.1.weight", {2.0});
  set(m, "e1.1.bias", {-1.0});
  set(m, "e2.0.weight", {-1.0});
  set(m, "e2.0.bias", {0.0});
  set(m, "e2.1.weight", {1.0});
  set(m, "e2.1.bias", {0.5});
  set(m, "e3.0.weight", {1.0});
  set(m, "e3.0.bias", {0.0});
  set(m, "e3.1.weight", {-1.0});
  set(m, "e3.1.bias", {0.0});
  // rows i f g o, columns e1 e2 e3
  set(m, "lstm.weight_ih", {0.1, 0.2, 0.3, 0.0, -0.1, 0.2, 0.5, 0.0, -0.5, 0.3, 0.3, 0.3});
  set(m, "lstm.weight_hh", {0.1, -0.2, 0.4, 0.0});
  set(m, "lstm.bias", {0.0, 1.0, 0.0, -0.5});
  set(m, "d1.0.weight", {1.5});
  set(m, "d1.0.bias", {0.1});
  set(m, "d1.1.weight", {-1.0});
  set(m, "d1.1.bias", {0.2});
  set(m, "d1.2.weight", {0.5});
  set(m, "d1.2.bias", {0.1});
  return m;
}

TEST(NnArtn, OneUnitNetworkByHand) {
  const Artn<double> model = one_unit_network();
  SequenceBatch<double> batch;
  batch.resize(1, 3, 1);
  batch.truth << 2.0, 1.0, 0.0;  // i_1, i_2, i_3
  batch.target << -1.0;          // c
  ArtnWorkspace<double> ws;
  // Fed back (m_2 = 0): î_2 = 2.202079578136493, î_3 = 2.301468122587545.
  EXPECT_NEAR(model.loss_only(batch, Feedback::kTeacherMask, ws), 3.3708754157297234, kExactTol);
  EXPECT_NEAR(model.loss_only(batch, Feedback::kFreeRunning, ws), 3.3708754157297234, kExactTol);
  // Teacher-forced (m_2 = 1, x_2 = i_2): î_3 = 1.2002291170932955.
  batch.teacher_mask(1, 0) = 1;
  EXPECT_NEAR(model.loss_only(batch, Feedback::kTeacherMask, ws), 1.44277262284568, kExactTol);

  Matrix<double> out(1, 3);
  model.generate(batch.truth.leftCols(1), batch.target, 3, ws, out);
  EXPECT_EQ(out(0, 0), 2.0);
  EXPECT_NEAR(out(0, 1), 2.202079578136493, kExactTol);
  EXPECT_NEAR(out(0, 2), 2.301468122587545, kExactTol);
}

// ---- Float backends (packed / row-major kernels vs Eigen) and float vs double ----

constexpr ArtnShape kOddShape{13, 24, 20, 12, 10};  // sizes that are not multiples of 8 or 16

template <class Scalar>
SequenceBatch<Scalar> random_batch(const ArtnShape& s, int f, int B, uint64_t seed) {
  Rng rng(seed);
  SequenceBatch<Scalar> batch;
  batch.resize(s.feature_dim, f, B);
  for (Index i = 0; i < batch.truth.size(); ++i) batch.truth.data()[i] = Scalar(rng.uniform(-1, 1));
  for (Index i = 0; i < batch.target.size(); ++i) batch.target.data()[i] = Scalar(rng.uniform(-1, 1));
  draw_teacher_mask(seed + 1, 0.3, batch.teacher_mask);
  return batch;
}

TEST(NnArtn, FloatBackendsAgree) {
  for (int B : {3, 9}) {
    Artn<float> model(kOddShape);
    model.init(40);
    const SequenceBatch<float> batch = random_batch<float>(kOddShape, 6, B, 41);
    ArtnWorkspace<float> ws_eigen, ws_auto;
    ws_eigen.set_backend(MatmulBackend::kEigen);
    model.zero_grad();
    const float loss_eigen = model.forward_backward(batch, ws_eigen);
    const Vector<float> grads_eigen = model.params().grads();
    model.zero_grad();
    const float loss_auto = model.forward_backward(batch, ws_auto);
    const Vector<float> grads_auto = model.params().grads();
    EXPECT_NEAR(loss_auto, loss_eigen, kBackendTol * loss_eigen) << "B = " << B;
    const float scale = grads_eigen.cwiseAbs().maxCoeff();
    EXPECT_LE((grads_auto - grads_eigen).cwiseAbs().maxCoeff(), kBackendTol * scale) << "B = " << B;

    Matrix<float> out_eigen(kOddShape.feature_dim, 7 * B), out_auto(kOddShape.feature_dim, 7 * B);
    const Matrix<float> first = batch.truth.leftCols(B);
    model.generate(first, batch.target, 7, ws_eigen, out_eigen);
    model.generate(first, batch.target, 7, ws_auto, out_auto);
    EXPECT_LE(scaled_error(out_auto, out_eigen), kBackendTol) << "B = " << B;
  }
}

// With 2 threads the sequences are split over the threads for the whole step loop; the result
// must not depend on it (only summation order may differ).
TEST(NnArtn, ThreadSplitMatchesOneThread) {
  constexpr float kSplitTol = 1e-5f;
  Artn<float> model(kOddShape);
  model.init(45);
  const SequenceBatch<float> batch = random_batch<float>(kOddShape, 5, 21, 46);
  const Matrix<float> first = batch.truth.leftCols(21);
  Vector<float> grads[2];
  float losses[2];
  Matrix<float> outs[2];
  const int saved_threads = threads();
  for (int n : {1, 2}) {
    set_threads(n);
    ArtnWorkspace<float> ws;
    model.zero_grad();
    losses[n - 1] = model.forward_backward(batch, ws);
    grads[n - 1] = model.params().grads();
    outs[n - 1].resize(kOddShape.feature_dim, 6 * 21);
    model.generate(first, batch.target, 6, ws, outs[n - 1]);
  }
  set_threads(saved_threads);
  EXPECT_NEAR(losses[1], losses[0], kSplitTol * losses[0]);
  EXPECT_LE((grads[1] - grads[0]).cwiseAbs().maxCoeff(), kSplitTol * grads[0].cwiseAbs().maxCoeff());
  EXPECT_LE(scaled_error(outs[1], outs[0]), kSplitTol);
}

// Inference snapshots (paper size, B = 1, 60 frames): the float one reorders sums only; the fp16
// one rounds every weight to 11 significant bits, which must stay visually irrelevant. The
// model is a "calm" random one (d1.2 scaled by 0.05: displacements of a few hundredths per
// frame, like a trained model); a plain random init random-walks to |x| ~ 80 and amplifies any
// difference, which says nothing about the snapshot.
TEST(NnArtn, InferenceSnapshotsStayCloseToParameters) {
  constexpr float kFloatSnapshotTol = 1e-5f;  // relative to the output scale
  constexpr float kHalfSnapshotTol = 2e-3f;   // measured 4e-4 (1.7e-3 absolute at frame 55)
  Artn<float> model(ArtnShape{});
  model.init(70);
  model.params().matrix(model.ids().d1_2_w) *= 0.05f;
  Rng rng(71);
  Matrix<float> first(66, 1), target(66, 1);
  for (Index i = 0; i < 66; ++i) {
    first(i) = static_cast<float>(rng.uniform(-1, 1));
    target(i) = static_cast<float>(rng.uniform(-1, 1));
  }
  Matrix<float> exact(66, 60), from_float(66, 60), from_half(66, 60);
  ArtnWorkspace<float> ws;
  model.generate(first, target, 60, ws, exact);
  ws.snapshot_inference_weights(model, InferencePrecision::kFloat);
  model.generate(first, target, 60, ws, from_float);
  ws.snapshot_inference_weights(model, InferencePrecision::kHalf);
  model.generate(first, target, 60, ws, from_half);
  ws.clear_inference_snapshot();
  Matrix<float> again(66, 60);
  model.generate(first, target, 60, ws, again);
  EXPECT_EQ(again, exact);
  EXPECT_LE(scaled_error(from_float, exact), kFloatSnapshotTol);
  const float half_error = scaled_error(from_half, exact);
  RecordProperty("half_snapshot_error", std::to_string(half_error));
  EXPECT_LE(half_error, kHalfSnapshotTol);
  if (packed::available()) {
    EXPECT_GT(half_error, 0.0f);  // it really is the fp16 copy
  }
}

// After a first call with the same sizes nothing allocates: generate (B = 1, the UI's case, and
// B = 32, the packed path), loss_only and forward_backward, at paper size (where Eigen's own
// products would allocate their blocking buffers) and with 2 threads (the split path).
TEST(NnArtn, NoAllocationAfterFirstCall) {
  if (!packed::available()) GTEST_SKIP() << "Eigen's own products allocate (no AVX-512 build)";
  const int saved_threads = threads();
  set_threads(2);
  Artn<float> model(ArtnShape{});
  model.init(80);
  for (int B : {1, 32}) {
    const SequenceBatch<float> batch = random_batch<float>(ArtnShape{}, 4, B, 81);
    const Matrix<float> first = batch.truth.leftCols(B);
    Matrix<float> out(66, 4 * B);
    ArtnWorkspace<float> ws;
    model.generate(first, batch.target, 4, ws, out);
    model.loss_only(batch, Feedback::kTeacherMask, ws);
    model.forward_backward(batch, ws);
    const long before = g_malloc_calls.load();
    model.generate(first, batch.target, 4, ws, out);
    const long after_generate = g_malloc_calls.load();
    model.loss_only(batch, Feedback::kTeacherMask, ws);
    model.forward_backward(batch, ws);
    const long after_training = g_malloc_calls.load();
    EXPECT_EQ(after_generate - before, 0) << "generate, B = " << B;
    EXPECT_EQ(after_training - after_generate, 0) << "loss_only + forward_backward, B = " << B;
  }
  const long before = g_malloc_calls.load();
  Matrix<float> probe = Matrix<float>::Zero(100, 100);  // the counter itself works
  EXPECT_EQ(g_malloc_calls.load() - before, 1);
  EXPECT_EQ(probe.sum(), 0.0f);
  set_threads(saved_threads);
}

TEST(NnArtn, FloatMatchesDouble) {
  Artn<double> reference(kOddShape);
  reference.init(50);
  Artn<float> model(kOddShape);
  model.params().values() = reference.params().values().cast<float>();
  const SequenceBatch<double> batch_d = random_batch<double>(kOddShape, 8, 9, 51);
  SequenceBatch<float> batch_f;
  batch_f.resize(kOddShape.feature_dim, 8, 9);
  batch_f.truth = batch_d.truth.cast<float>();
  batch_f.target = batch_d.target.cast<float>();
  batch_f.teacher_mask = batch_d.teacher_mask;
  ArtnWorkspace<double> ws_d;
  ArtnWorkspace<float> ws_f;
  reference.zero_grad();
  model.zero_grad();
  const double loss_d = reference.forward_backward(batch_d, ws_d);
  const float loss_f = model.forward_backward(batch_f, ws_f);
  EXPECT_NEAR(loss_f, loss_d, kBackendTol * loss_d);
  const Vector<double>& gd = reference.params().grads();
  const Vector<double> gf = model.params().grads().cast<double>();
  EXPECT_LE((gf - gd).cwiseAbs().maxCoeff(), kBackendTol * gd.cwiseAbs().maxCoeff());
}

TEST(NnArtn, GenerateIsRepeatableAndStartsWithFirstFrame) {
  Artn<float> model(kOddShape);
  model.init(60);
  const SequenceBatch<float> batch = random_batch<float>(kOddShape, 2, 2, 61);
  ArtnWorkspace<float> ws;
  const Matrix<float> first = batch.truth.leftCols(2);
  Matrix<float> a(kOddShape.feature_dim, 10 * 2), b(kOddShape.feature_dim, 10 * 2);
  model.generate(first, batch.target, 10, ws, a);
  model.generate(first, batch.target, 10, ws, b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.leftCols(2), first);
  EXPECT_TRUE(a.allFinite());
}

// ---- Parameter table, init, masks, RNG ----

TEST(NnParams, TableNamesShapesOffsets) {
  const Artn<float> model(ArtnShape{});
  const auto& t = model.params().tensors();
  ASSERT_EQ(t.size(), 23u);
  EXPECT_EQ(t[0].name, "init.weight");
  EXPECT_EQ(t[0].shape, (std::vector<int64_t>{1024, 66}));
  const TensorInfo* w_ih = model.params().find("lstm.weight_ih");
  ASSERT_NE(w_ih, nullptr);
  EXPECT_EQ(w_ih->shape, (std::vector<int64_t>{2048, 1536}));
  EXPECT_EQ(model.params().find("d1.2.bias")->shape, (std::vector<int64_t>{66}));
  EXPECT_EQ(model.params().find("nope"), nullptr);
  size_t end = 0, numel = 0;
  std::set<std::string> names;
  for (const TensorInfo& info : t) {
    EXPECT_EQ(info.offset % ParamBuffer<float>::kAlignment, 0u) << info.name;
    EXPECT_GE(info.offset, end) << info.name;  // in order, no overlap
    end = info.offset + info.numel;
    numel += info.numel;
    names.insert(info.name);
  }
  EXPECT_EQ(names.size(), t.size());
  EXPECT_LE(end, model.params().size());
  // The paper's network (D = 66): 5,328,578 parameters, weights and biases of every layer.
  const size_t expected = 1024 * 67 + 3 * (512 * 67 + 512 * 513) + 2048 * 1536 + 2048 * 512 + 2048 +
                          256 * 513 + 128 * 257 + 66 * 129;
  EXPECT_EQ(numel, expected);
}

TEST(NnParams, MatrixViewIsRowMajor) {
  Artn<double> model(ArtnShape{2, 1, 1, 1, 1});
  set(model, "init.weight", {1, 2, 3, 4});  // (2H, D) = (2, 2)
  const auto W = std::as_const(model.params()).matrix(model.ids().init_w);
  EXPECT_EQ(W(0, 1), 2);
  EXPECT_EQ(W(1, 0), 3);
}

TEST(NnParams, InitFollowsTheContract) {
  const ArtnShape s{};
  Artn<float> a(s), b(s), c(s);
  a.init(123);
  b.init(123);
  c.init(124);
  EXPECT_EQ(a.params().values(), b.params().values());
  EXPECT_NE(a.params().values(), c.params().values());
  auto bound_of = [&](const char* name) {
    const TensorInfo* t = a.params().find(name);
    return a.params().values().segment(static_cast<Index>(t->offset), static_cast<Index>(t->numel)).cwiseAbs().maxCoeff();
  };
  // Kaiming sqrt(6 / fan_in), Xavier sqrt(6 / (fan_in + fan_out)), LSTM 1/sqrt(H); a uniform
  // draw of ≥ 30k values comes within 1% of its bound.
  const std::pair<const char*, double> bounds[] = {
      {"e1.0.weight", std::sqrt(6.0 / 66)},         {"e2.1.weight", std::sqrt(6.0 / 512)},
      {"d1.0.weight", std::sqrt(6.0 / 512)},        {"d1.1.weight", std::sqrt(6.0 / 256)},
      {"d1.2.weight", std::sqrt(6.0 / (128 + 66))}, {"init.weight", std::sqrt(6.0 / (66 + 1024))},
      {"lstm.weight_ih", 1.0 / std::sqrt(512.0)},   {"lstm.weight_hh", 1.0 / std::sqrt(512.0)}};
  for (const auto& [name, bound] : bounds) {
    EXPECT_LE(bound_of(name), bound) << name;
    EXPECT_GE(bound_of(name), 0.99 * bound) << name;
  }
  const auto bias = std::as_const(a.params()).vector(a.ids().lstm_b);
  EXPECT_EQ(bias.segment(512, 512), Vector<float>::Ones(512));
  EXPECT_LE(bias.head(512).cwiseAbs().maxCoeff(), 1.0 / std::sqrt(512.0));
  EXPECT_GT(bias.head(512).cwiseAbs().maxCoeff(), 0.0f);
  for (const char* zero : {"init.bias", "e1.0.bias", "e2.1.bias", "e3.1.bias", "d1.0.bias", "d1.2.bias"})
    EXPECT_EQ(bound_of(zero), 0.0f) << zero;
}

TEST(NnRng, KnownValuesAndRanges) {
  uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xE220A8397B1DCDAFull);  // the published SplitMix64 sequence
  Rng a(42), b(42);
  double sum = 0, sum_sq_normal = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = a.uniform01();
    EXPECT_EQ(u, b.uniform01());
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    const double z = a.normal();
    b.normal();
    sum_sq_normal += z * z;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.01);
  EXPECT_NEAR(sum_sq_normal / n, 1.0, 0.02);
}

TEST(NnBatch, TeacherMaskRowsAndRate) {
  MaskMatrix mask(30, 2000);
  draw_teacher_mask(7, kTeacherForcingProbability, mask);
  EXPECT_EQ(mask.row(0).cast<int>().sum(), 0);
  EXPECT_EQ(mask.row(29).cast<int>().sum(), 0);
  const double rate = mask.middleRows(1, 28).cast<double>().mean();
  EXPECT_NEAR(rate, 0.2, 0.01);
  MaskMatrix again(30, 2000);
  draw_teacher_mask(7, kTeacherForcingProbability, again);
  EXPECT_EQ(mask, again);
}

TEST(NnBatch, ValidateNamesTheMember) {
  SequenceBatch<float> batch;
  batch.resize(66, 30, 4);
  EXPECT_TRUE(batch.validate(66).is_ok());
  EXPECT_NE(batch.validate(65).message().find("truth"), std::string::npos);
  batch.target.resize(66, 3);
  EXPECT_NE(batch.validate(66).message().find("target"), std::string::npos);
}

// ---- Optimizers ----

ParamBuffer<double> one_parameter(double value) {
  ParamBuffer<double> p;
  p.add("w", {1});
  p.finalize();
  p.values()(0) = value;
  return p;
}

TEST(NnOptimizer, AdamMatchesTorchFormula) {
  ParamBuffer<double> p = one_parameter(1.0);
  Optimizer<double> adam(OptimizerKind::kAdam, p.size(), 0.1);
  p.grads()(0) = 0.5;
  adam.step(p);
  EXPECT_NEAR(p.values()(0), 0.900000002, kExactTol);
  p.grads()(0) = -1.0;
  adam.step(p);
  EXPECT_NEAR(p.values()(0), 0.9366103542405654, kExactTol);
  EXPECT_NEAR(adam.first_moment()(0), -0.055, kExactTol);
  EXPECT_NEAR(adam.second_moment()(0), 0.00124975, kExactTol);
  EXPECT_EQ(adam.step_count(), 2);
}

TEST(NnOptimizer, SgdMomentum) {
  ParamBuffer<double> p = one_parameter(1.0);
  Optimizer<double> sgd(OptimizerKind::kSgd, p.size(), 0.1, 0.9);
  p.grads()(0) = 0.5;
  sgd.step(p);
  EXPECT_NEAR(p.values()(0), 0.95, kExactTol);
  p.grads()(0) = -1.0;
  sgd.step(p);
  EXPECT_NEAR(p.values()(0), 1.005, kExactTol);  // buf = 0.9·0.5 − 1
  Optimizer<double> plain(OptimizerKind::kSgd, p.size(), 0.1);
  plain.step(p);
  EXPECT_NEAR(p.values()(0), 1.105, kExactTol);
  EXPECT_EQ(plain.first_moment().size(), 0);
}

TEST(NnOptimizer, RestoredStateResumesExactly) {
  for (OptimizerKind kind : {OptimizerKind::kAdam, OptimizerKind::kSgd}) {
    ParamBuffer<float> a;
    a.add("w", {3, 5});
    a.finalize();
    Optimizer<float> opt(kind, a.size(), 0.01f, 0.9f);
    Rng rng(9);
    auto step = [&](ParamBuffer<float>& p, Optimizer<float>& o) {
      for (Index i = 0; i < p.grads().size(); ++i) p.grads()(i) = static_cast<float>(rng.uniform(-1, 1));
      o.step(p);
    };
    for (int i = 0; i < 3; ++i) step(a, opt);
    ParamBuffer<float> b = a;
    Optimizer<float> resumed(kind, b.size(), 0.01f, 0.9f);
    resumed.first_moment() = opt.first_moment();
    resumed.second_moment() = opt.second_moment();
    resumed.set_step_count(opt.step_count());
    Rng saved = rng;
    step(a, opt);
    rng = saved;
    step(b, resumed);
    EXPECT_EQ(a.values(), b.values());
  }
}

TEST(NnOptimizer, ClipGradNorm) {
  ParamBuffer<double> p;
  p.add("w", {2});
  p.finalize();
  p.grads() << 3.0, 4.0;
  EXPECT_NEAR(clip_grad_norm(p, 1.0), 5.0, kExactTol);
  EXPECT_NEAR(p.grads()(0), 0.6, kExactTol);
  EXPECT_NEAR(p.grads()(1), 0.8, kExactTol);
  EXPECT_NEAR(clip_grad_norm(p, 10.0), 1.0, kExactTol);  // below the limit: unchanged
  EXPECT_NEAR(p.grads()(1), 0.8, kExactTol);
}

}  // namespace
}  // namespace inbetween::nn
