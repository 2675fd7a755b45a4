// Eq. 1, per-frame errors and MPJPE (see metrics.hpp).
#include "core/data/metrics.hpp"

#include <cassert>

namespace inbetween {

const char* space_name(ErrorSpace s) {
  switch (s) {
    case ErrorSpace::kFeatures: return "unnormalized features (cm)";
    case ErrorSpace::kGlobal: return "global positions (cm)";
    case ErrorSpace::kNormalized: return "normalized features";
  }
  return "?";
}

const char* space_key(ErrorSpace s) {
  switch (s) {
    case ErrorSpace::kFeatures: return "features";
    case ErrorSpace::kGlobal: return "global";
    case ErrorSpace::kNormalized: return "normalized";
  }
  return "?";
}

Eigen::VectorXf frame_errors(const FeatureMatrix& predicted, const FeatureMatrix& truth) {
  assert(predicted.rows() == truth.rows() && predicted.cols() == truth.cols());
  return (predicted - truth).rowwise().norm();
}

float eq1_error(const FeatureMatrix& predicted, const FeatureMatrix& truth) {
  return eq1_error(predicted, truth, 0, static_cast<int>(truth.rows()) - 1);
}

float eq1_error(const FeatureMatrix& predicted, const FeatureMatrix& truth, int from, int to) {
  assert(from >= 0 && to < truth.rows() && from <= to);
  const int n = to - from + 1;
  return (predicted.middleRows(from, n) - truth.middleRows(from, n)).rowwise().norm().sum() /
         static_cast<float>(truth.rows());
}

float mpjpe_cm(const JointPositions& predicted, const JointPositions& truth) {
  assert(predicted.rows() == truth.rows() && predicted.cols() == truth.cols());
  const Eigen::Index J = truth.cols() / 3;
  double sum = 0;
  for (Eigen::Index t = 0; t < truth.rows(); ++t)
    for (Eigen::Index j = 0; j < J; ++j)
      sum += (predicted.row(t).segment<3>(3 * j) - truth.row(t).segment<3>(3 * j)).norm();
  return static_cast<float>(sum / static_cast<double>(truth.rows() * J));
}

FeatureMatrix in_space(const JointPositions& positions, ErrorSpace space, const Normalizer* z) {
  switch (space) {
    case ErrorSpace::kGlobal: return positions;
    case ErrorSpace::kFeatures: return to_features(positions);
    case ErrorSpace::kNormalized:
      assert(z);
      return z->normalize(to_features(positions));
  }
  return positions;
}

}  // namespace inbetween
