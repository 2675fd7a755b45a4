// Feature transform of paper §3.1 and its exact inverse (see features.hpp).
#include "core/data/features.hpp"

#include <cassert>
#include <cmath>

namespace inbetween {

FeatureMatrix to_features(const JointPositions& p) {
  const Eigen::Index f = p.rows(), D = p.cols();
  assert(D % 3 == 0 && f >= 1);
  FeatureMatrix x(f, D);
  for (Eigen::Index t = 0; t < f; ++t) {
    const auto root = p.row(t).head<3>();
    for (Eigen::Index j = 3; j < D; j += 3) x.row(t).segment<3>(j) = p.row(t).segment<3>(j) - root;
    if (f == 1)
      x.row(t).head<3>().setZero();
    else if (t + 1 < f)
      x.row(t).head<3>() = p.row(t + 1).head<3>() - root;
    else
      x.row(t).head<3>() = root - p.row(t - 1).head<3>();
  }
  return x;
}

JointPositions from_features(const FeatureMatrix& x, const Eigen::Vector3f& root_start) {
  const Eigen::Index f = x.rows(), D = x.cols();
  JointPositions p(f, D);
  Eigen::RowVector3f root = root_start.transpose();
  for (Eigen::Index t = 0; t < f; ++t) {
    if (t > 0) root += x.row(t - 1).head<3>();
    p.row(t).head<3>() = root;
    for (Eigen::Index j = 3; j < D; j += 3) p.row(t).segment<3>(j) = x.row(t).segment<3>(j) + root;
  }
  return p;
}

Eigen::RowVectorXf target_features(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                   const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames) {
  assert(frames >= 2 && first.size() == last.size());
  Eigen::RowVectorXf c(last.size());
  const auto root = last.head<3>();
  for (Eigen::Index j = 3; j < last.size(); j += 3) c.segment<3>(j) = last.segment<3>(j) - root;
  c.head<3>() = (root - first.head<3>()) / static_cast<float>(frames - 1);
  return c;
}

Normalizer Normalizer::fit(const std::vector<FeatureMatrix>& windows) {
  assert(!windows.empty());
  const Eigen::Index D = windows.front().cols();
  Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(D), sum_sq = Eigen::RowVectorXd::Zero(D);
  double n = 0;
  for (const auto& w : windows) {
    Eigen::MatrixXd wd = w.cast<double>();
    sum += wd.colwise().sum();
    sum_sq += wd.array().square().matrix().colwise().sum();
    n += static_cast<double>(w.rows());
  }
  Normalizer z;
  Eigen::RowVectorXd mean = sum / n;
  Eigen::RowVectorXd var = (sum_sq / n - mean.array().square().matrix()).cwiseMax(0.0);
  z.mean = mean.cast<float>();
  z.std = var.cwiseSqrt().cast<float>().cwiseMax(kStdFloor);
  return z;
}

FeatureMatrix Normalizer::normalize(const FeatureMatrix& x) const {
  return ((x.rowwise() - mean).array().rowwise() / std.array()).matrix();
}

FeatureMatrix Normalizer::denormalize(const FeatureMatrix& i) const {
  return ((i.array().rowwise() * std.array()).matrix().rowwise() + mean);
}

Eigen::RowVectorXf Normalizer::normalize_row(const Eigen::Ref<const Eigen::RowVectorXf>& x) const {
  return ((x - mean).array() / std.array()).matrix();
}

}  // namespace inbetween
