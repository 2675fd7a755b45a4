// Cuts of windows -> normalized sequences on the fly (see sampled_sequences.hpp).
#include "core/train/sampled_sequences.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>

#include "core/random.hpp"

namespace inbetween {

SampledSequences::SampledSequences(const Dataset& d, std::vector<Window> windows, const Normalizer& z,
                                   const InputPrep& prep)
    : d_(&d), windows_(std::move(windows)), z_(z), prep_(prep), window_frames_(d.options.frames) {}

JointPositions SampledSequences::positions(const Cut& cut) const {
  assert(cut.window >= 0 && cut.window < size() && cut.offset >= 0 && cut.offset + cut.frames <= window_frames_);
  Window w = windows_[static_cast<size_t>(cut.window)];
  w.start += cut.offset;
  JointPositions p = window_positions(d_->clips, w, cut.frames, d_->options.mirror_map);
  return prep_.canonical_facing ? turn(p, facing_turn(p.row(0), prep_.across)) : p;
}

void SampledSequences::gather(const Cut* cuts, int B, nn::SequenceBatch<float>& batch) const {
  const int f = cuts[0].frames, D = z_.dim();
  if (batch.frames != f || batch.batch != B || batch.truth.rows() != D || batch.residual != prep_.residual) {
    nn::MaskMatrix keep = batch.teacher_mask;
    batch.residual = prep_.residual;
    batch.resize(D, f, B);
    if (keep.rows() == f && keep.cols() == B) batch.teacher_mask = keep;
  }
  for (int b = 0; b < B; ++b) {
    assert(cuts[b].frames == f);
    const JointPositions p = positions(cuts[b]);
    const FeatureMatrix i = z_.normalize(to_features(p));  // row-major (f, D)
    for (int t = 0; t < f; ++t)
      std::memcpy(batch.truth.col(static_cast<Eigen::Index>(t) * B + b).data(), i.row(t).data(), sizeof(float) * D);
    batch.target.col(b) = normalized_target(p.row(0), p.row(f - 1), f, z_).transpose();
    if (prep_.residual) {
      const FeatureMatrix base = normalized_inter(p.row(0), p.row(f - 1), f, z_);
      for (int t = 0; t < f; ++t)
        std::memcpy(batch.base.col(static_cast<Eigen::Index>(t) * B + b).data(), base.row(t).data(), sizeof(float) * D);
    }
  }
}

std::vector<Cut> draw_cuts(std::uint64_t seed, const int* windows, int B, int lo, int hi, int window_frames) {
  assert(lo >= 2 && lo <= hi && hi <= window_frames);
  SplitMix64 rng(seed);
  const int f = lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
  std::vector<Cut> cuts(static_cast<size_t>(B));
  for (int b = 0; b < B; ++b)
    cuts[static_cast<size_t>(b)] = {windows[b], static_cast<int>(rng.below(static_cast<std::uint64_t>(window_frames - f + 1))), f};
  return cuts;
}

std::vector<Cut> validation_cuts(int windows, int lo, int hi) {
  std::vector<int> lengths = {lo};
  for (int f : {5, 15, 30, 45, 60})
    if (f > lo && f < hi) lengths.push_back(f);
  if (hi > lo) lengths.push_back(hi);
  std::vector<Cut> cuts;
  cuts.reserve(static_cast<size_t>(windows));
  for (int k = 0; k < windows; ++k) cuts.push_back({k, 0, lengths[static_cast<size_t>(k) % lengths.size()]});
  std::stable_sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.frames < b.frames; });
  return cuts;
}

}  // namespace inbetween
