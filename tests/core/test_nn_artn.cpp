// The ARTN wiring of core/nn: a one-unit network computed by hand (Python arithmetic, not this
// code), float backends and thread splits against each other, inference snapshots, no heap
// allocation after the first call, float against double, repeatable generation.
#include <gtest/gtest.h>

#include <atomic>

#include "tests/core/nn_test_support.hpp"

// Counts heap allocations (Eigen, std::vector and operator new all end in malloc): interposes
// glibc's malloc for this test executable. Not under a sanitizer, which owns malloc itself.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define INBETWEEN_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define INBETWEEN_SANITIZED 1
#endif
#endif
namespace {
std::atomic<long> g_malloc_calls{0};
}  // namespace
#ifndef INBETWEEN_SANITIZED
extern "C" void* __libc_malloc(size_t size);
extern "C" void* malloc(size_t size) {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace inbetween::nn {
namespace {

using namespace inbetween::nn::test;

// ---- The ARTN wiring on a one-unit network (D = H = E = dec1 = dec2 = 1), f = 3, B = 1 ----
// Expected values come from an independent Python transcription of docs/artn.md "Forward".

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

TEST(NnArtn, FloatBackendsAgree) {
  for_each_kernel([&] {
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
  });
}

// With 2 threads the sequences are split over the threads for the whole step loop; the result
// must not depend on it (only summation order may differ).
TEST(NnArtn, ThreadSplitMatchesOneThread) {
  for_each_kernel([&] {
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
  });
}

// Inference snapshots (paper size, B = 1, 60 frames): the float one reorders sums only; the fp16
// one rounds every weight to 11 significant bits, which must stay visually irrelevant. The
// model is a "calm" random one (d1.2 scaled by 0.05: displacements of a few hundredths per
// frame, like a trained model); a plain random init random-walks to |x| ~ 80 and amplifies any
// difference, which says nothing about the snapshot.
TEST(NnArtn, InferenceSnapshotsStayCloseToParameters) {
  for_each_kernel([&] {
    constexpr float kFloatSnapshotTol = 1e-5f;  // relative to the output scale
    constexpr float kHalfSnapshotTol = 2e-3f;   // measured 4e-4 (1.7e-3 absolute at frame 55)
    Artn<float> model(ArtnShape{});
    model.init(70);
    model.params().matrix(model.ids().d1_2_w) *= 0.05f;
    Xoshiro256ss rng(71);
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
  });
}

// After a first call with the same sizes nothing allocates: generate (B = 1, the UI's case, and
// B = 32, the packed path), loss_only and forward_backward, at paper size (where Eigen's own
// products would allocate their blocking buffers) and with 2 threads (the split path).
TEST(NnArtn, NoAllocationAfterFirstCall) {
#ifdef INBETWEEN_SANITIZED
  GTEST_SKIP() << "under a sanitizer, which owns malloc, allocations are not counted";
#endif
  if (!packed::available()) GTEST_SKIP() << "Eigen's own products allocate (no vector kernel on this CPU)";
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
  for_each_kernel([&] {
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
  });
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


}  // namespace
}  // namespace inbetween::nn
