// Variable-length training (README "The general model"): transitions of every length in
// [min_frames, frames] cut from a dataset's windows of `frames` frames and prepared for the network
// on the fly (positions → canonical facing → normalized features, c and INTER's frames), so memory
// holds only the clips. Not for: fixed-length runs (sequence_set.hpp precomputes those).
#pragma once

#include <cstdint>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/data/features.hpp"
#include "core/data/network_inputs.hpp"
#include "core/nn/batch.hpp"

namespace inbetween {

// One transition: `frames` frames of window `window` (an index into the set's windows) from its
// frame `offset` (0-based; offset + frames ≤ the window's length).
struct Cut {
  int window = 0;
  int offset = 0;
  int frames = 0;
};

class SampledSequences {
 public:
  // `windows` of d (each d.options.frames long), prepared as `prep` says with normalizer z.
  SampledSequences(const Dataset& d, std::vector<Window> windows, const Normalizer& z, const InputPrep& prep);

  int size() const { return static_cast<int>(windows_.size()); }
  int window_frames() const { return window_frames_; }

  // Fills `batch` (resized to (D, L, B), batch.residual as prep says) with the B cuts, all of one
  // length L = cuts[0].frames; the mask and loss settings are kept.
  void gather(const Cut* cuts, int batch_size, nn::SequenceBatch<float>& batch) const;

  // The cut's positions (L, 3J) as the network sees them (turned to face +Z when canonical).
  JointPositions positions(const Cut& cut) const;

 private:
  const Dataset* d_;
  std::vector<Window> windows_;
  Normalizer z_;
  InputPrep prep_;
  int window_frames_ = 0;
};

// The minibatch's length, uniform in [lo, hi], and each sequence's offset, uniform in
// [0, window_frames − L], from one SplitMix64 stream of `seed` (length first, then the offsets in
// order): a resumed run draws the same cuts.
std::vector<Cut> draw_cuts(std::uint64_t seed, const int* windows, int batch_size, int lo, int hi, int window_frames);

// The validation transitions: window k at length lengths[k mod n] from offset 0, where lengths are
// the field's 5, 15, 30, 45 and 60 frames (and lo and hi) inside [lo, hi]. Sorted by length, so
// consecutive cuts share a length.
std::vector<Cut> validation_cuts(int windows, int lo, int hi);

}  // namespace inbetween
