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

  // Sizes every member for (feature_dim, frames, batch), all zero (the mask: free running).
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
