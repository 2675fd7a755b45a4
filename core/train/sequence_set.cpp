// Windows -> normalized sequences and targets (see sequence_set.hpp).
#include "core/train/sequence_set.hpp"

#include <cassert>
#include <cstring>

namespace inbetween {

Eigen::RowVectorXf normalized_target(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                     const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames,
                                     const Normalizer& z) {
  return z.normalize_row(target_features(first, last, frames));
}

Normalizer fit_normalizer(const Dataset& d, const std::vector<Window>& windows) {
  std::vector<FeatureMatrix> feats;
  feats.reserve(windows.size());
  for (const auto& w : windows) feats.push_back(to_features(window_positions(d, w)));
  return Normalizer::fit(feats);
}

SequenceSet::SequenceSet(const Dataset& d, const std::vector<Window>& windows, const Normalizer& z)
    : count_(static_cast<int>(windows.size())), frames_(d.options.frames), dim_(z.dim()) {
  truth_.resize(static_cast<size_t>(count_) * frames_ * dim_);
  target_.resize(static_cast<size_t>(count_) * dim_);
  for (int n = 0; n < count_; ++n) {
    const JointPositions p = window_positions(d, windows[n]);
    const FeatureMatrix i = z.normalize(to_features(p));  // row-major (f, D)
    std::memcpy(truth_.data() + static_cast<size_t>(n) * frames_ * dim_, i.data(), sizeof(float) * i.size());
    const Eigen::RowVectorXf c = normalized_target(p.row(0), p.row(frames_ - 1), frames_, z);
    std::memcpy(target_.data() + static_cast<size_t>(n) * dim_, c.data(), sizeof(float) * dim_);
  }
}

void SequenceSet::gather(const int* ids, int B, nn::SequenceBatch<float>& batch) const {
  if (batch.frames != frames_ || batch.batch != B || batch.truth.rows() != dim_) {
    nn::MaskMatrix keep = batch.teacher_mask;
    batch.resize(dim_, frames_, B);
    if (keep.rows() == frames_ && keep.cols() == B) batch.teacher_mask = keep;
  }
  for (int b = 0; b < B; ++b) {
    assert(ids[b] >= 0 && ids[b] < count_);
    for (int t = 0; t < frames_; ++t)
      std::memcpy(batch.truth.col(static_cast<Eigen::Index>(t) * B + b).data(), frame(ids[b], t), sizeof(float) * dim_);
    std::memcpy(batch.target.col(b).data(), target(ids[b]), sizeof(float) * dim_);
  }
}

}  // namespace inbetween
