// The whole training path learns: on 8 synthetic smooth sequences (sums of sines, f = 30) Adam
// must drive the free-running loss down by at least 100× within a bounded number of steps AND
// to a tenth of the "nothing moves" baseline (every frame = i_1), for a small network and for
// the paper-size one. Not a quality test of the model on real motion.
#include <gtest/gtest.h>

#include <cmath>

#include "core/nn/artn.hpp"
#include "core/nn/optimizer.hpp"
#include "core/random.hpp"
#include "core/nn/threads.hpp"

namespace inbetween::nn {
namespace {

constexpr int kSequences = 8;
constexpr int kFrames = 30;
constexpr double kRequiredDrop = 100.0;     // initial loss / final loss
constexpr double kBaselineFraction = 0.1;   // final loss / zero-motion loss

// Sequence b, feature d: a·sin(ω t + φ) + a2·sin(2ω t + φ2), slow enough to be smooth over 30
// frames (ω ≤ 0.25 rad/frame), amplitudes near 1 like normalized features.
SequenceBatch<float> smooth_sequences(int feature_dim, uint64_t seed) {
  Xoshiro256ss rng(seed);
  SequenceBatch<float> batch;
  batch.resize(feature_dim, kFrames, kSequences);
  for (int b = 0; b < kSequences; ++b)
    for (int d = 0; d < feature_dim; ++d) {
      const double w = rng.uniform(0.05, 0.25), phase = rng.uniform(0.0, 6.2832);
      const double a = rng.uniform(0.5, 1.2), a2 = rng.uniform(0.0, 0.3), phase2 = rng.uniform(0.0, 6.2832);
      for (int t = 0; t < kFrames; ++t)
        batch.truth(d, t * kSequences + b) =
            static_cast<float>(a * std::sin(w * t + phase) + a2 * std::sin(2 * w * t + phase2));
      batch.target(d, b) = batch.truth(d, (kFrames - 1) * kSequences + b);
    }
  return batch;
}

// Loss of predicting î_t = i_1 for every frame (mean over t = 2 … f, B, D).
double zero_motion_loss(const SequenceBatch<float>& batch) {
  double sum = 0.0;
  for (int t = 1; t < batch.frames; ++t)
    sum += (batch.truth.middleCols(t * batch.batch, batch.batch) - batch.truth.leftCols(batch.batch))
               .cast<double>()
               .squaredNorm();
  return sum / (static_cast<double>(batch.frames - 1) * batch.batch * batch.truth.rows());
}

struct OverfitResult {
  double initial_loss = 0;
  double final_loss = 0;
  double baseline_loss = 0;
  int steps = 0;
  bool learned() const {
    return final_loss * kRequiredDrop <= initial_loss && final_loss <= kBaselineFraction * baseline_loss;
  }
};

// Adam on one fixed batch with a fresh teacher mask (p = 0.2) every step, until learned() or
// max_steps ran. Losses are free-running (the inference setting), checked every 10 steps.
OverfitResult overfit(const ArtnShape& shape, float learning_rate, int max_steps) {
  set_threads(1);  // the test machine's cores are shared; one thread is the stable choice
  Artn<float> model(shape);
  model.init(7);
  SequenceBatch<float> batch = smooth_sequences(shape.feature_dim, 8);
  Optimizer<float> adam(OptimizerKind::kAdam, model.params().size(), learning_rate);
  ArtnWorkspace<float> ws;
  OverfitResult r;
  r.initial_loss = model.loss_only(batch, Feedback::kFreeRunning, ws);
  r.final_loss = r.initial_loss;
  r.baseline_loss = zero_motion_loss(batch);
  for (r.steps = 1; r.steps <= max_steps; ++r.steps) {
    draw_teacher_mask(1000 + static_cast<uint64_t>(r.steps), kTeacherForcingProbability, batch.teacher_mask);
    model.zero_grad();
    model.forward_backward(batch, ws);
    clip_grad_norm(model.params(), 1.0f);
    adam.step(model.params());
    if (r.steps % 10 == 0) {
      r.final_loss = model.loss_only(batch, Feedback::kFreeRunning, ws);
      if (r.learned()) break;
    }
  }
  return r;
}

TEST(NnOverfit, SmallNetwork) {
  const ArtnShape shape{12, 64, 64, 32, 16};
  constexpr int kMaxSteps = 500;  // learned after ~250
  const OverfitResult r = overfit(shape, 3e-3f, kMaxSteps);
  RecordProperty("steps", r.steps);
  EXPECT_TRUE(r.learned()) << "loss " << r.initial_loss << " -> " << r.final_loss << " after "
                           << r.steps << " steps (zero-motion baseline " << r.baseline_loss << ")";
}

TEST(NnOverfit, PaperSizeNetwork) {
  const ArtnShape shape{};  // D = 66, H = 512, E = 512, D1 = 256/128
  constexpr int kMaxSteps = 300;  // learned after ~150
  const OverfitResult r = overfit(shape, 5e-4f, kMaxSteps);
  RecordProperty("steps", r.steps);
  EXPECT_TRUE(r.learned()) << "loss " << r.initial_loss << " -> " << r.final_loss << " after "
                           << r.steps << " steps (zero-motion baseline " << r.baseline_loss << ")";
}

}  // namespace
}  // namespace inbetween::nn
