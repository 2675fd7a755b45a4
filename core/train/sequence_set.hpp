// Training and validation sequences in the network's space: every window of a dataset turned
// into normalized features i_1 … i_f and its conditioning target c (docs/artn.md), stored in one
// contiguous block so a minibatch is a gather of columns. Not for: the split (dataset.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/data/features.hpp"
#include "core/data/network_inputs.hpp"
#include "core/nn/batch.hpp"

namespace inbetween {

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

// Fits μ, σ on the (augmented) training windows as prepared, the paper's protocol (§3.1).
Normalizer fit_normalizer(const Dataset& d, const std::vector<Window>& windows, const InputPrep& prep = {});

}  // namespace inbetween
