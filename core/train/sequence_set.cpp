// Windows -> normalized sequences and targets (see sequence_set.hpp).
#include "core/train/sequence_set.hpp"

#include <cassert>
#include <cstring>

namespace inbetween {

Normalizer fit_normalizer(const Dataset& d, const std::vector<Window>& windows, const InputPrep& prep) {
  std::vector<FeatureMatrix> feats;
  feats.reserve(windows.size());
  for (const auto& w : windows) feats.push_back(to_features(prepared_positions(d, w, prep)));
  return Normalizer::fit(feats);
}

SequenceSet::SequenceSet(const Dataset& d, const std::vector<Window>& windows, const Normalizer& z,
                         const InputPrep& prep)
    : count_(static_cast<int>(windows.size())), frames_(d.options.frames), dim_(z.dim()), residual_(prep.residual) {
  truth_.resize(static_cast<size_t>(count_) * frames_ * dim_);
  target_.resize(static_cast<size_t>(count_) * dim_);
  if (residual_) base_.resize(truth_.size());
  for (int n = 0; n < count_; ++n) {
    const JointPositions p = prepared_positions(d, windows[n], prep);
    const FeatureMatrix i = z.normalize(to_features(p));  // row-major (f, D)
    std::memcpy(truth_.data() + static_cast<size_t>(n) * frames_ * dim_, i.data(), sizeof(float) * i.size());
    const Eigen::RowVectorXf c = normalized_target(p.row(0), p.row(frames_ - 1), frames_, z);
    std::memcpy(target_.data() + static_cast<size_t>(n) * dim_, c.data(), sizeof(float) * dim_);
    if (residual_) {
      const FeatureMatrix base = normalized_inter(p.row(0), p.row(frames_ - 1), frames_, z);
      std::memcpy(base_.data() + static_cast<size_t>(n) * frames_ * dim_, base.data(), sizeof(float) * base.size());
    }
  }
}

void SequenceSet::gather(const int* ids, int B, nn::SequenceBatch<float>& batch) const {
  if (batch.frames != frames_ || batch.batch != B || batch.truth.rows() != dim_ || batch.residual != residual_) {
    nn::MaskMatrix keep = batch.teacher_mask;
    batch.residual = residual_;
    batch.resize(dim_, frames_, B);
    if (keep.rows() == frames_ && keep.cols() == B) batch.teacher_mask = keep;
  }
  for (int b = 0; b < B; ++b) {
    assert(ids[b] >= 0 && ids[b] < count_);
    for (int t = 0; t < frames_; ++t)
      std::memcpy(batch.truth.col(static_cast<Eigen::Index>(t) * B + b).data(), frame(ids[b], t), sizeof(float) * dim_);
    std::memcpy(batch.target.col(b).data(), target(ids[b]), sizeof(float) * dim_);
    if (residual_)
      for (int t = 0; t < frames_; ++t)
        std::memcpy(batch.base.col(static_cast<Eigen::Index>(t) * B + b).data(),
                    base_.data() + (static_cast<size_t>(ids[b]) * frames_ + t) * dim_, sizeof(float) * dim_);
  }
}

}  // namespace inbetween
