// Training and validation sequences in the network's space: every window of a dataset turned
// into normalized features i_1 … i_f and its conditioning target c (docs/artn.md), stored in one
// contiguous block so a minibatch is a gather of columns. Not for: the split (dataset.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "core/body_frame.hpp"
#include "core/dataset.hpp"
#include "core/features.hpp"
#include "core/nn/batch.hpp"
#include "core/recipe.hpp"

namespace inbetween {

// How a transition is prepared for the network, from the model's recipe (shared by training and
// generation, so both see the same inputs).
struct InputPrep {
  bool canonical_facing = false;  // turn each transition so x_1 faces +Z (body_frame.hpp)
  AcrossPairs across;             // the profile joints that define the facing
  bool residual = false;          // also give the network INTER's frames (SequenceBatch::base)
};
InputPrep input_prep(const Recipe& recipe, const JointProfile& profile);

// The window's positions (f, 3J) as the network sees them: turned to face +Z when canonical.
JointPositions prepared_positions(const Dataset& d, const Window& w, const InputPrep& prep);

class SequenceSet {
 public:
  // Windows of `d` (augmented, train or test ones) through prepared_positions, to_features +
  // z.normalize, and c (and INTER's normalized frames when prep.residual).
  SequenceSet(const Dataset& d, const std::vector<Window>& windows, const Normalizer& z,
              const InputPrep& prep = {});

  int size() const { return count_; }
  int frames() const { return frames_; }
  int feature_dim() const { return dim_; }

  // Copies sequences ids[0 … B) into `batch` (resized to (D, f, B); batch.residual set as the
  // set's prep says); the mask and the loss settings are left as they are.
  void gather(const int* ids, int batch_size, nn::SequenceBatch<float>& batch) const;

  // Frame t (0-based) of sequence n, (D) normalized.
  const float* frame(int n, int t) const { return truth_.data() + (static_cast<size_t>(n) * frames_ + t) * dim_; }
  const float* target(int n) const { return target_.data() + static_cast<size_t>(n) * dim_; }

 private:
  int count_ = 0, frames_ = 0, dim_ = 0;
  std::vector<float> truth_;   // (N, f, D) row-major
  std::vector<float> target_;  // (N, D)
  std::vector<float> base_;    // (N, f, D) INTER's frames, residual only
  bool residual_ = false;
};

// The conditioning target c of one transition in normalized space (docs/artn.md).
Eigen::RowVectorXf normalized_target(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                     const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames,
                                     const Normalizer& z);

// INTER's frames (Definition 3's keys, linear in global positions) in normalized features,
// (f, D): the residual base. Row 0's root slot is INTER's mean velocity (the base's row 0 is unread).
FeatureMatrix normalized_inter(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                               const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames, const Normalizer& z);

// Fits μ, σ on the (augmented) training windows as prepared, the paper's protocol (§3.1).
Normalizer fit_normalizer(const Dataset& d, const std::vector<Window>& windows, const InputPrep& prep = {});

}  // namespace inbetween
