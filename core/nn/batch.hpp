// SequenceBatch: what one training step of ARTN reads (docs/artn.md "Symbols"): the ground-truth
// frames of B sequences, their conditioning targets c and the scheduled-sampling mask.
// Not a data loader: the trainer fills it (frame-major, one column per sequence).
#pragma once

#include <cstdint>

#include "core/nn/views.hpp"
#include "core/result.hpp"

namespace inbetween::nn {

// Probability that a step is teacher-forced (paper §5.2: p = 0.2 for the ground truth).
inline constexpr double kTeacherForcingProbability = 0.2;

// The training loss over frames t = 2 … f (docs/artn.md "Loss"), e = î_t − i_t per sequence:
enum class LossKind {
  kSquared,    // mean over t, b and d of w_d e_d² (w = 1: the paper's normalized MSE)
  kFrameNorm,  // mean over t and b of sqrt(Σ_d w_d e_d²) (w = σ²: Eq. 1 in cm)
};
// Added under the square root of kFrameNorm so its gradient stays finite at e = 0 (weighted
// units, cm² for w = σ²).
inline constexpr double kFrameNormEpsilon = 1e-6;

template <class Scalar>
struct SequenceBatch {
  int frames = 0;  // f ≥ 2: i_1 … i_f
  int batch = 0;   // B ≥ 1
  // (D, f·B), frame-major: column t·B + b is frame t+1 (i_{t+1}, 0-based t) of sequence b.
  Matrix<Scalar> truth;
  // (D, B): c of each sequence (x_f's features with the mean root velocity in the root slot).
  Matrix<Scalar> target;
  // (f, B): row t ↔ frame t+1, like truth. 1 = feed the ground truth i_{t+1} at that step,
  // 0 = feed the model's own prediction. Only rows 1 … f−2 (frames 2 … f−1) are read: frame 1
  // is always the given i_1 and frame f is never fed.
  MaskMatrix teacher_mask;
  // Residual mode (docs/artn.md "Residual on interpolation"): when set, î_{t+1} = base_{t+1} +
  // D1(h_t) instead of x_t + D1(h_t). base (D, f·B), frame-major like truth (block 0 unread):
  // INTER's frames in normalized features, so a zero decoder output gives INTER exactly.
  bool residual = false;
  Matrix<Scalar> base;
  // Loss (see LossKind); loss_weight (D) holds w, or is empty for w = 1.
  LossKind loss = LossKind::kSquared;
  Vector<Scalar> loss_weight;

  // Sizes truth, target, mask (and base when residual) for (feature_dim, frames, batch), all
  // zero (the mask: free running). residual and the loss settings are kept.
  void resize(int feature_dim, int n_frames, int n_batch);
  // Ok, or an error naming the first member whose size disagrees, or a non-finite value.
  Status validate(int feature_dim) const;
};

// Draws mask (f, B) with P(1) = p_truth for rows 1 … f−2 from one xoshiro256** stream seeded with
// `seed` (column by column, rows ascending); rows 0 and f−1 are set to 0.
void draw_teacher_mask(uint64_t seed, double p_truth, MaskMatrix& mask);

extern template struct SequenceBatch<float>;
extern template struct SequenceBatch<double>;

}  // namespace inbetween::nn
