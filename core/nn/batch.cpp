// SequenceBatch sizing and validation (errors name the member), and the seeded
// scheduled-sampling masks of paper §5.2 (see batch.hpp).
#include "core/nn/batch.hpp"

#include <string>

#include "core/random.hpp"

namespace inbetween::nn {

template <class Scalar>
void SequenceBatch<Scalar>::resize(int feature_dim, int n_frames, int n_batch) {
  frames = n_frames;
  batch = n_batch;
  truth = Matrix<Scalar>::Zero(feature_dim, static_cast<Index>(n_frames) * n_batch);
  target = Matrix<Scalar>::Zero(feature_dim, n_batch);
  teacher_mask = MaskMatrix::Zero(n_frames, n_batch);
  if (residual) base = Matrix<Scalar>::Zero(feature_dim, static_cast<Index>(n_frames) * n_batch);
}

template <class Scalar>
Status SequenceBatch<Scalar>::validate(int feature_dim) const {
  auto shape = [](Index r, Index c) {
    std::string s = "(";
    s += std::to_string(r);
    s += ", ";
    s += std::to_string(c);
    s += ")";
    return s;
  };
  if (frames < 2) return Error{"SequenceBatch.frames: need at least 2, got " + std::to_string(frames)};
  if (batch < 1) return Error{"SequenceBatch.batch: need at least 1, got " + std::to_string(batch)};
  const Index fb = static_cast<Index>(frames) * batch;
  if (truth.rows() != feature_dim || truth.cols() != fb)
    return Error{"SequenceBatch.truth: expected " + shape(feature_dim, fb) + ", got " +
                 shape(truth.rows(), truth.cols())};
  if (target.rows() != feature_dim || target.cols() != batch)
    return Error{"SequenceBatch.target: expected " + shape(feature_dim, batch) + ", got " +
                 shape(target.rows(), target.cols())};
  if (teacher_mask.rows() != frames || teacher_mask.cols() != batch)
    return Error{"SequenceBatch.teacher_mask: expected " + shape(frames, batch) + ", got " +
                 shape(teacher_mask.rows(), teacher_mask.cols())};
  if (residual && (base.rows() != feature_dim || base.cols() != fb))
    return Error{"SequenceBatch.base: expected " + shape(feature_dim, fb) + ", got " +
                 shape(base.rows(), base.cols())};
  if (loss_weight.size() != 0 && loss_weight.size() != feature_dim)
    return Error{"SequenceBatch.loss_weight: expected " + std::to_string(feature_dim) + " values, got " +
                 std::to_string(loss_weight.size())};
  if (loss_weight.size() != 0 && !(loss_weight.array() >= Scalar(0)).all())
    return Error{"SequenceBatch.loss_weight: weights must be ≥ 0"};
  if (!truth.allFinite()) return Error{"SequenceBatch.truth: contains NaN or infinity"};
  if (residual && !base.allFinite()) return Error{"SequenceBatch.base: contains NaN or infinity"};
  if (!target.allFinite()) return Error{"SequenceBatch.target: contains NaN or infinity"};
  return Status::ok();
}

void draw_teacher_mask(uint64_t seed, double p_truth, MaskMatrix& mask) {
  Xoshiro256ss rng(seed);
  mask.setZero();
  for (Index b = 0; b < mask.cols(); ++b)
    for (Index t = 1; t + 1 < mask.rows(); ++t) mask(t, b) = rng.bernoulli(p_truth) ? 1 : 0;
}

template struct SequenceBatch<float>;
template struct SequenceBatch<double>;

}  // namespace inbetween::nn
