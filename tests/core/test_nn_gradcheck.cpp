// Central finite differences in double against every hand-written backward of core/nn: each
// layer alone, the LSTM cell over several steps, and the whole ARTN through time (mixed
// teacher-forced and fed-back steps), every entry of every parameter tensor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "core/nn/activation.hpp"
#include "core/nn/artn.hpp"
#include "core/nn/linear.hpp"
#include "core/nn/lstm.hpp"
#include "core/random.hpp"

namespace inbetween::nn {
namespace {

using Mat = Matrix<double>;
using Vec = Vector<double>;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr double kFdStep = 1e-5;         // central-difference step (double)
constexpr double kGradRelTol = 1e-6;     // |analytic − numeric| / (|analytic| + |numeric| + floor)
// Central differences carry ~1e-11 absolute rounding noise here (loss ~1, h = 1e-5): entries
// below ~1e-4 are therefore compared absolutely (to ~1e-10), larger ones relatively.
constexpr double kGradAbsFloor = 1e-4;

double rel_error(double analytic, double numeric) {
  return std::abs(analytic - numeric) / (std::abs(analytic) + std::abs(numeric) + kGradAbsFloor);
}

Mat random_matrix(Xoshiro256ss& rng, Index rows, Index cols, double scale = 1.0) {
  Mat m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = rng.uniform(-scale, scale);
  return m;
}

// Random values kept at least `gap` away from 0, so leaky ReLU's kink is never crossed by ±h.
Mat away_from_zero(Xoshiro256ss& rng, Index rows, Index cols, double gap = 0.05) {
  Mat m = random_matrix(rng, rows, cols);
  for (Index i = 0; i < m.size(); ++i) {
    double& v = m.data()[i];
    v = v < 0 ? v - gap : v + gap;
  }
  return m;
}

// Checks analytic[i] against the central difference of loss() in value[i], for every i.
void expect_gradient(const std::string& what, double* value, const double* analytic, Index n,
                     const std::function<double()>& loss) {
  double worst = 0.0;
  Index worst_i = -1;
  for (Index i = 0; i < n; ++i) {
    const double saved = value[i];
    value[i] = saved + kFdStep;
    const double up = loss();
    value[i] = saved - kFdStep;
    const double down = loss();
    value[i] = saved;
    const double numeric = (up - down) / (2.0 * kFdStep);
    const double e = rel_error(analytic[i], numeric);
    if (e > worst) {
      worst = e;
      worst_i = i;
    }
    if (e > kGradRelTol)
      ADD_FAILURE() << what << "[" << i << "]: analytic " << analytic[i] << ", numeric " << numeric
                    << ", relative error " << e;
  }
  SCOPED_TRACE(what);
  EXPECT_LE(worst, kGradRelTol) << "worst entry " << worst_i;
}

TEST(NnGradcheck, Linear) {
  Xoshiro256ss rng(1);
  const Index in = 5, out = 4, N = 3;
  RowMat W = random_matrix(rng, out, in);
  Vec b = random_matrix(rng, out, 1);
  Mat x = random_matrix(rng, in, N);
  const Mat probe = random_matrix(rng, out, N);  // L = Σ probe ⊙ y
  auto loss = [&] {
    Mat y(out, N);
    linear_forward<double>(view(y), view(std::as_const(x)),
                           ConstRowMajorView<double>(W.data(), out, in, Eigen::OuterStride<>(in)),
                           ConstVecView<double>(b.data(), out));
    return (y.array() * probe.array()).sum();
  };
  RowMat dW = RowMat::Zero(out, in);
  Vec db = Vec::Zero(out);
  Mat dx = Mat::Zero(in, N);
  linear_backward<double>(view(dx), RowMajorView<double>(dW.data(), out, in, Eigen::OuterStride<>(in)),
                          VecView<double>(db.data(), out), view(probe), view(std::as_const(x)),
                          ConstRowMajorView<double>(W.data(), out, in, Eigen::OuterStride<>(in)));
  expect_gradient("linear dW", W.data(), dW.data(), W.size(), loss);
  expect_gradient("linear db", b.data(), db.data(), b.size(), loss);
  expect_gradient("linear dx", x.data(), dx.data(), x.size(), loss);
}

// One element-wise activation: forward(out, x), backward(dx, dout, out).
void check_activation(const std::string& name,
                      void (*forward)(MatView<double>, ConstMatView<double>),
                      void (*backward)(MatView<double>, ConstMatView<double>, ConstMatView<double>)) {
  Xoshiro256ss rng(2);
  Mat x = away_from_zero(rng, 6, 4);
  const Mat probe = random_matrix(rng, 6, 4);
  auto loss = [&] {
    Mat y(6, 4);
    forward(view(y), view(std::as_const(x)));
    return (y.array() * probe.array()).sum();
  };
  Mat y(6, 4), dx(6, 4);
  forward(view(y), view(std::as_const(x)));
  backward(view(dx), view(probe), view(std::as_const(y)));
  expect_gradient(name, x.data(), dx.data(), x.size(), loss);
}

TEST(NnGradcheck, LeakyRelu) {
  check_activation("leaky_relu", &leaky_relu_forward<double>, &leaky_relu_backward<double>);
}
TEST(NnGradcheck, Sigmoid) {
  check_activation("sigmoid", &sigmoid_forward<double>, &sigmoid_backward<double>);
}
TEST(NnGradcheck, Tanh) {
  check_activation("tanh", &tanh_forward<double>, &tanh_backward<double>);
}

TEST(NnGradcheck, BiasLeakyRelu) {
  Xoshiro256ss rng(3);
  Mat x = away_from_zero(rng, 5, 3, 0.3);
  Vec b = random_matrix(rng, 5, 1, 0.1);
  const Mat probe = random_matrix(rng, 5, 3);
  auto loss = [&] {
    Mat y = x;
    bias_leaky_relu_forward<double>(view(y), ConstVecView<double>(b.data(), 5));
    return (y.array() * probe.array()).sum();
  };
  Mat y = x, dz(5, 3);
  bias_leaky_relu_forward<double>(view(y), ConstVecView<double>(b.data(), 5));
  leaky_relu_backward<double>(view(dz), view(probe), view(std::as_const(y)));
  const Vec db = dz.rowwise().sum();
  expect_gradient("bias_leaky_relu dx", x.data(), dz.data(), x.size(), loss);
  expect_gradient("bias_leaky_relu db", b.data(), db.data(), b.size(), loss);
}

// An LSTM over T steps: g_t = W_ih x_t + W_hh h_{t−1} + b, the cell pieces of lstm.hpp,
// L = Σ_t probe_h_t ⊙ h_t + probe_c ⊙ c_T. Checks the weights, inputs and initial state.
TEST(NnGradcheck, LstmCellThroughTime) {
  Xoshiro256ss rng(4);
  const Index H = 3, I = 4, B = 2, T = 4;
  Mat W_ih = random_matrix(rng, 4 * H, I), W_hh = random_matrix(rng, 4 * H, H);
  Vec b = random_matrix(rng, 4 * H, 1);
  Mat xs = random_matrix(rng, I, T * B), h0 = random_matrix(rng, H, B), c0 = random_matrix(rng, H, B);
  const Mat probe_h = random_matrix(rng, H, T * B), probe_c = random_matrix(rng, H, B);
  // Forward saving what backward needs: gates (4H, T·B), cells (H, (T+1)·B), tanh (H, T·B),
  // hs (H, (T+1)·B) with block 0 = h_0.
  Mat gates(4 * H, T * B), cells(H, (T + 1) * B), tanh_cells(H, T * B), hs(H, (T + 1) * B);
  auto forward = [&] {
    cells.leftCols(B) = c0;
    hs.leftCols(B) = h0;
    for (Index t = 0; t < T; ++t) {
      MatView<double> g = step_block(gates, t, B);
      g.noalias() = W_ih * xs.middleCols(t * B, B) + W_hh * hs.middleCols(t * B, B);
      g.colwise() += b;
      lstm_cell_forward<double>(g, step_block(std::as_const(cells), t, B), step_block(cells, t + 1, B),
                                step_block(tanh_cells, t, B), step_block(hs, t + 1, B));
    }
    return (hs.rightCols(T * B).array() * probe_h.array()).sum() +
           (cells.rightCols(B).array() * probe_c.array()).sum();
  };
  forward();
  Mat dW_ih = Mat::Zero(4 * H, I), dW_hh = Mat::Zero(4 * H, H);
  Vec db = Vec::Zero(4 * H);
  Mat dxs(I, T * B), dh(H, B), dcell = probe_c, dg(4 * H, B);
  Mat dh_next = Mat::Zero(H, B);
  for (Index t = T - 1; t >= 0; --t) {
    dh = probe_h.middleCols(t * B, B) + dh_next;
    lstm_cell_backward<double>(view(dg), view(dcell), view(dcell), view(std::as_const(dh)),
                               step_block(std::as_const(gates), t, B),
                               step_block(std::as_const(cells), t, B),
                               step_block(std::as_const(tanh_cells), t, B));
    dW_ih += dg * xs.middleCols(t * B, B).transpose();
    dW_hh += dg * hs.middleCols(t * B, B).transpose();
    db += dg.rowwise().sum();
    dxs.middleCols(t * B, B) = W_ih.transpose() * dg;
    dh_next = W_hh.transpose() * dg;
  }
  // Column-major matrices: expect_gradient walks raw storage, so compare like for like.
  expect_gradient("lstm dW_ih", W_ih.data(), dW_ih.data(), W_ih.size(), forward);
  expect_gradient("lstm dW_hh", W_hh.data(), dW_hh.data(), W_hh.size(), forward);
  expect_gradient("lstm db", b.data(), db.data(), b.size(), forward);
  expect_gradient("lstm dx", xs.data(), dxs.data(), xs.size(), forward);
  expect_gradient("lstm dh0", h0.data(), dh_next.data(), h0.size(), forward);
  expect_gradient("lstm dc0", c0.data(), dcell.data(), c0.size(), forward);
}

// ---- The whole network ----

constexpr ArtnShape kSmallShape{6, 8, 7, 5, 4};  // D, hidden, encoder, dec1, dec2
constexpr int kSmallFrames = 5;
constexpr int kSmallBatch = 3;

SequenceBatch<double> small_batch(uint64_t seed) {
  Xoshiro256ss rng(seed);
  SequenceBatch<double> batch;
  batch.resize(kSmallShape.feature_dim, kSmallFrames, kSmallBatch);
  batch.truth = random_matrix(rng, batch.truth.rows(), batch.truth.cols());
  batch.target = random_matrix(rng, batch.target.rows(), batch.target.cols());
  return batch;
}

void randomize(Artn<double>& model, uint64_t seed) {
  Xoshiro256ss rng(seed);
  Vector<double>& v = model.params().values();
  for (const TensorInfo& t : model.params().tensors())
    for (size_t k = 0; k < t.numel; ++k) v[static_cast<Index>(t.offset + k)] = rng.uniform(-0.5, 0.5);
}

// The batch's loss and residual settings (docs/artn.md "Loss", "Residual on interpolation").
struct LossSetup {
  LossKind kind = LossKind::kSquared;
  bool weighted = false;
  bool residual = false;
  int tta = 0;  // rows of the time-to-arrival table (ArtnShape::tta); 0 = none
};

void check_whole_network(const MaskMatrix& mask, const LossSetup& setup = {}) {
  ArtnShape shape = kSmallShape;
  shape.tta = setup.tta;
  Artn<double> model(shape);
  randomize(model, 11);
  SequenceBatch<double> batch = small_batch(12);
  batch.teacher_mask = mask;
  batch.loss = setup.kind;
  Xoshiro256ss rng(13);
  if (setup.weighted) batch.loss_weight = (random_matrix(rng, kSmallShape.feature_dim, 1).array() + 1.5).matrix();
  if (setup.residual) {
    batch.residual = true;
    batch.base = random_matrix(rng, batch.truth.rows(), batch.truth.cols());
  }
  ArtnWorkspace<double> ws;
  model.zero_grad();
  const double loss = model.forward_backward(batch, ws);
  EXPECT_NEAR(loss, model.loss_only(batch, Feedback::kTeacherMask, ws), 1e-14);
  const Vector<double> grads = model.params().grads();
  auto objective = [&] { return model.loss_only(batch, Feedback::kTeacherMask, ws); };
  for (const TensorInfo& t : model.params().tensors())
    expect_gradient(t.name, model.params().data() + t.offset, grads.data() + t.offset,
                    static_cast<Index>(t.numel), objective);
}

TEST(NnGradcheck, WholeNetworkMixedMask) {
  MaskMatrix mask = MaskMatrix::Zero(kSmallFrames, kSmallBatch);
  // Frames 2 … f−1 (rows 1 … 3): each sequence mixes teacher-forced and fed-back steps.
  mask(1, 0) = 1;
  mask(3, 0) = 1;
  mask(2, 1) = 1;
  mask(1, 2) = 1;
  mask(2, 2) = 1;
  check_whole_network(mask);
}

TEST(NnGradcheck, WholeNetworkFreeRunning) {
  check_whole_network(MaskMatrix::Zero(kSmallFrames, kSmallBatch));
}

TEST(NnGradcheck, WholeNetworkTeacherForced) {
  MaskMatrix mask = MaskMatrix::Ones(kSmallFrames, kSmallBatch);
  check_whole_network(mask);
}

TEST(NnGradcheck, WholeNetworkWeightedSquaredLoss) {
  MaskMatrix mask = MaskMatrix::Zero(kSmallFrames, kSmallBatch);
  mask(2, 1) = 1;
  check_whole_network(mask, {LossKind::kSquared, true, false});
}

TEST(NnGradcheck, WholeNetworkFrameNormLoss) {
  MaskMatrix mask = MaskMatrix::Zero(kSmallFrames, kSmallBatch);
  mask(1, 2) = 1;
  check_whole_network(mask, {LossKind::kFrameNorm, true, false});
  check_whole_network(mask, {LossKind::kFrameNorm, false, false});
}

TEST(NnGradcheck, WholeNetworkResidualMode) {
  MaskMatrix mask = MaskMatrix::Zero(kSmallFrames, kSmallBatch);
  mask(1, 0) = 1;
  mask(3, 2) = 1;
  check_whole_network(mask, {LossKind::kSquared, false, true});
  check_whole_network(mask, {LossKind::kFrameNorm, true, true});
}

// Time-to-arrival table of 3 rows on 5 frames: the steps read rows min(f − t − 1, 2) = 2, 2, 1,
// 0, so the clamped row is shared by two steps and every row gets a gradient.
TEST(NnGradcheck, WholeNetworkTimeToArrival) {
  MaskMatrix mask = MaskMatrix::Zero(kSmallFrames, kSmallBatch);
  mask(2, 0) = 1;
  check_whole_network(mask, {LossKind::kSquared, false, false, 3});
  check_whole_network(mask, {LossKind::kFrameNorm, true, true, 3});
}

// A zero time-to-arrival table is the fixed-length network exactly (artn_params.hpp); a non-zero
// row changes only the steps that read it.
TEST(NnTimeToArrival, ZeroTableIsTheFixedLengthNetwork) {
  Artn<double> fixed(kSmallShape);
  randomize(fixed, 21);
  ArtnShape shape = kSmallShape;
  shape.tta = kSmallFrames - 1;
  Artn<double> timed(shape);
  const auto& ft = fixed.params().tensors();
  for (size_t k = 0; k < ft.size(); ++k)
    std::copy_n(fixed.params().data() + ft[k].offset, ft[k].numel, timed.params().data() + timed.params().tensors()[k].offset);
  const SequenceBatch<double> batch = small_batch(22);
  ArtnWorkspace<double> ws;
  const Matrix<double> first = batch.truth.leftCols(kSmallBatch);
  Matrix<double> a(kSmallShape.feature_dim, kSmallFrames * kSmallBatch), b = a;
  fixed.generate(first, batch.target, kSmallFrames, ws, a);
  timed.generate(first, batch.target, kSmallFrames, ws, b);
  EXPECT_EQ(a, b);
  // Row 0 (no frame left after the predicted one) is read only by the last step, t = f − 1.
  timed.params().matrix(timed.ids().lstm_tta).row(0).setConstant(0.5);
  timed.generate(first, batch.target, kSmallFrames, ws, b);
  const Index D = kSmallShape.feature_dim, last = (kSmallFrames - 1) * kSmallBatch;
  EXPECT_EQ(a.leftCols(last), b.leftCols(last));
  EXPECT_GT((a.rightCols(kSmallBatch) - b.rightCols(kSmallBatch)).cwiseAbs().maxCoeff(), 1e-6) << D;
}

// Each loss follows its formula: computed here from the free-running predictions of generate().
TEST(NnLoss, EachKindFollowsItsFormula) {
  Artn<double> model(kSmallShape);
  randomize(model, 41);
  SequenceBatch<double> batch = small_batch(42);
  Xoshiro256ss rng(43);
  const Index D = kSmallShape.feature_dim, B = kSmallBatch, f = kSmallFrames;
  const Vector<double> w = (random_matrix(rng, D, 1).array() + 1.5).matrix();
  Mat out(D, f * B);
  ArtnWorkspace<double> ws;
  model.generate(batch.truth.leftCols(B), batch.target, f, ws, out);
  double squared = 0, weighted = 0, frame_norm = 0;
  for (Index t = 1; t < f; ++t)
    for (Index b = 0; b < B; ++b) {
      const Vec e = out.col(t * B + b) - batch.truth.col(t * B + b);
      squared += e.squaredNorm();
      weighted += (w.array() * e.array().square()).sum();
      frame_norm += std::sqrt((w.array() * e.array().square()).sum() + kFrameNormEpsilon);
    }
  const double terms = static_cast<double>((f - 1) * B);
  constexpr double kLossTolerance = 1e-12;
  EXPECT_NEAR(model.loss_only(batch, Feedback::kFreeRunning, ws), squared / (terms * D), kLossTolerance);
  batch.loss_weight = w;
  EXPECT_NEAR(model.loss_only(batch, Feedback::kFreeRunning, ws), weighted / (terms * D), kLossTolerance);
  batch.loss = LossKind::kFrameNorm;
  EXPECT_NEAR(model.loss_only(batch, Feedback::kFreeRunning, ws), frame_norm / terms, kLossTolerance);
}

// Residual mode: a zero last decoder layer outputs the base exactly, in training and inference.
TEST(NnLoss, ResidualWithZeroDecoderOutputsTheBase) {
  Artn<double> model(kSmallShape);
  randomize(model, 51);
  model.params().matrix(model.ids().d1_2_w).setZero();
  model.params().vector(model.ids().d1_2_b).setZero();
  SequenceBatch<double> batch = small_batch(52);
  Xoshiro256ss rng(53);
  const Index D = kSmallShape.feature_dim, B = kSmallBatch, f = kSmallFrames;
  batch.residual = true;
  batch.base = random_matrix(rng, D, f * B);
  Mat out(D, f * B);
  ArtnWorkspace<double> ws;
  model.generate(batch.truth.leftCols(B), batch.target, batch.base, f, ws, out);
  EXPECT_EQ(out.leftCols(B), batch.truth.leftCols(B));                    // i_1 as given
  EXPECT_EQ(out.rightCols((f - 1) * B), batch.base.rightCols((f - 1) * B));  // exactly the base
  double expected = 0;
  for (Index c = B; c < f * B; ++c) expected += (batch.base.col(c) - batch.truth.col(c)).squaredNorm();
  EXPECT_NEAR(model.loss_only(batch, Feedback::kFreeRunning, ws), expected / ((f - 1) * B * D), 1e-12);
}

TEST(NnGradcheck, ForwardBackwardAccumulates) {
  Artn<double> model(kSmallShape);
  randomize(model, 21);
  SequenceBatch<double> batch = small_batch(22);
  draw_teacher_mask(23, 0.5, batch.teacher_mask);
  ArtnWorkspace<double> ws;
  model.zero_grad();
  model.forward_backward(batch, ws);
  const Vector<double> once = model.params().grads();
  model.forward_backward(batch, ws);
  EXPECT_LE((model.params().grads() - 2.0 * once).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(once.cwiseAbs().minCoeff() + once.cwiseAbs().maxCoeff(), 0.0);
}

// Frame 1 is the given i_1 and the last frame is never fed: those mask rows must not matter.
TEST(NnGradcheck, UnusedMaskRowsAreIgnored) {
  Artn<double> model(kSmallShape);
  randomize(model, 31);
  SequenceBatch<double> batch = small_batch(32);
  ArtnWorkspace<double> ws;
  const double free_loss = model.loss_only(batch, Feedback::kTeacherMask, ws);
  batch.teacher_mask.row(0).setOnes();
  batch.teacher_mask.row(kSmallFrames - 1).setOnes();
  EXPECT_EQ(model.loss_only(batch, Feedback::kTeacherMask, ws), free_loss);
  batch.teacher_mask.setOnes();
  EXPECT_EQ(model.loss_only(batch, Feedback::kFreeRunning, ws), free_loss);
  EXPECT_NE(model.loss_only(batch, Feedback::kTeacherMask, ws), free_loss);
}

}  // namespace
}  // namespace inbetween::nn
