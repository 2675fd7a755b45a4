// L2P, L2Q, NPSS and the global quaternions of a positions-only profile (see field_metrics.hpp).
// Sums in double; results in float like the rest of metrics.hpp.
#include "core/data/field_metrics.hpp"

#include <Eigen/SVD>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace inbetween {
namespace {

// Power spectrum of every column of x: (T, D) → (T, D), P(k, d) = |Σ_n x(n, d) e^(−2πikn/T)|².
// cos/sin of 2πm/T for m = k·n mod T come from one table of T entries.
Eigen::MatrixXd power_spectra(const JointQuaternions& x) {
  const Eigen::Index T = x.rows(), D = x.cols();
  Eigen::VectorXd cos_table(T), sin_table(T);
  for (Eigen::Index m = 0; m < T; ++m) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(m) / static_cast<double>(T);
    cos_table[m] = std::cos(a);
    sin_table[m] = std::sin(a);
  }
  Eigen::MatrixXd power(T, D);
  for (Eigen::Index d = 0; d < D; ++d)
    for (Eigen::Index k = 0; k < T; ++k) {
      double re = 0, im = 0;
      for (Eigen::Index n = 0; n < T; ++n) {
        const Eigen::Index m = (k * n) % T;
        re += x(n, d) * cos_table[m];
        im -= x(n, d) * sin_table[m];
      }
      power(k, d) = re * re + im * im;
    }
  return power;
}

// Adds Σ_d w_d EMD_d and Σ_d w_d of one pair of sequences (T, D) to the running sums.
void add_npss(const JointQuaternions& predicted, const JointQuaternions& truth, double& weighted_emd,
              double& total_weight) {
  assert(predicted.rows() == truth.rows() && predicted.cols() == truth.cols());
  const Eigen::MatrixXd p_truth = power_spectra(truth);
  const Eigen::MatrixXd p_pred = power_spectra(predicted);
  for (Eigen::Index d = 0; d < truth.cols(); ++d) {
    const double w = p_truth.col(d).sum();
    const double w_pred = p_pred.col(d).sum();
    double cdf_truth = 0, cdf_pred = 0, emd = 0;
    for (Eigen::Index k = 0; k < truth.rows(); ++k) {
      if (w > 0) cdf_truth += p_truth(k, d) / w;
      if (w_pred > 0) cdf_pred += p_pred(k, d) / w_pred;
      emd += std::abs(cdf_truth - cdf_pred);
    }
    weighted_emd += w * emd;
    total_weight += w;
  }
}

// The rotation Q minimizing Σ_i |Q a_i − b_i|² over unit directions (Kabsch), a_i rest and b_i
// posed; nearly parallel directions fall back to the shortest arc of their means.
Eigen::Quaterniond best_rotation(const std::vector<Eigen::Vector3d>& rest, const std::vector<Eigen::Vector3d>& posed) {
  if (rest.size() == 1) return Eigen::Quaterniond::FromTwoVectors(rest[0], posed[0]);
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // Σ a_i b_iᵀ
  for (size_t i = 0; i < rest.size(); ++i) H += rest[i] * posed[i].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.singularValues()[1] < kRotationFitDegenerate * svd.singularValues()[0]) {
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < rest.size(); ++i) a += rest[i], b += posed[i];
    return Eigen::Quaterniond::FromTwoVectors(a, b);
  }
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  return Eigen::Quaterniond(Eigen::Matrix3d(svd.matrixV() * D * svd.matrixU().transpose()));
}

}  // namespace

float l2p(const JointPositions& predicted, const JointPositions& truth, const Eigen::RowVectorXf& mean,
          const Eigen::RowVectorXf& std) {
  assert(predicted.rows() == truth.rows() && predicted.cols() == truth.cols() && truth.rows() >= 1);
  assert(mean.size() == truth.cols() && std.size() == truth.cols() && (std.array() > 0).all());
  double sum = 0;
  for (Eigen::Index t = 0; t < truth.rows(); ++t) {
    double frame = 0;
    for (Eigen::Index c = 0; c < truth.cols(); ++c) {
      const double z_pred = (static_cast<double>(predicted(t, c)) - mean[c]) / std[c];
      const double z_truth = (static_cast<double>(truth(t, c)) - mean[c]) / std[c];
      frame += (z_pred - z_truth) * (z_pred - z_truth);
    }
    sum += std::sqrt(frame);
  }
  return static_cast<float>(sum / static_cast<double>(truth.rows()));
}

float l2q(const JointQuaternions& predicted, const JointQuaternions& truth) {
  assert(predicted.rows() == truth.rows() && predicted.cols() == truth.cols() && truth.rows() >= 1);
  assert(truth.cols() % 4 == 0);
  double sum = 0;
  for (Eigen::Index t = 0; t < truth.rows(); ++t) {
    double frame = 0;
    for (Eigen::Index j = 0; 4 * j < truth.cols(); ++j) {
      const Eigen::Vector4d q = truth.block<1, 4>(t, 4 * j).transpose().cast<double>();
      Eigen::Vector4d q_pred = predicted.block<1, 4>(t, 4 * j).transpose().cast<double>();
      if (q_pred.dot(q) < 0) q_pred = -q_pred;  // the same rotation, the ground truth's hemisphere
      frame += (q_pred - q).squaredNorm();
    }
    sum += std::sqrt(frame);
  }
  return static_cast<float>(sum / static_cast<double>(truth.rows()));
}

float npss(const JointQuaternions& predicted, const JointQuaternions& truth) {
  double weighted_emd = 0, total_weight = 0;
  add_npss(predicted, truth, weighted_emd, total_weight);
  if (!(total_weight > 0)) return std::numeric_limits<float>::quiet_NaN();
  return static_cast<float>(weighted_emd / total_weight);
}

float npss(const std::vector<JointQuaternions>& predicted, const std::vector<JointQuaternions>& truth) {
  assert(predicted.size() == truth.size());
  double weighted_emd = 0, total_weight = 0;
  for (size_t i = 0; i < truth.size(); ++i) add_npss(predicted[i], truth[i], weighted_emd, total_weight);
  if (!(total_weight > 0)) return std::numeric_limits<float>::quiet_NaN();
  return static_cast<float>(weighted_emd / total_weight);
}

std::vector<Eigen::Quaterniond> profile_global_rotations(const JointProfile& p, const float* positions) {
  const int J = p.joint_count();
  assert(static_cast<int>(p.parents.size()) == J && p.rest_offsets_cm.rows() == J);
  auto at = [&](int k) {
    return Eigen::Vector3d(positions[3 * k], positions[3 * k + 1], positions[3 * k + 2]);
  };
  std::vector<Eigen::Quaterniond> rotation(static_cast<size_t>(J), Eigen::Quaterniond::Identity());
  std::vector<Eigen::Vector3d> rest, posed;
  for (int k = 0; k < J; ++k) {  // parent-before-child: a leaf's parent is done first
    assert(p.parents[k] < k);
    rest.clear();
    posed.clear();
    for (int c = k + 1; c < J; ++c) {
      if (p.parents[c] != k) continue;
      const Eigen::Vector3d a = p.rest_offsets_cm.row(c).transpose().cast<double>();
      const Eigen::Vector3d b = at(c) - at(k);
      if (a.norm() < kRotationFitMinBoneCm || b.norm() < kRotationFitMinBoneCm) continue;
      rest.push_back(a.normalized());
      posed.push_back(b.normalized());
    }
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    if (!rest.empty())
      q = best_rotation(rest, posed);
    else if (p.parents[k] >= 0)
      q = rotation[static_cast<size_t>(p.parents[k])];
    q.normalize();
    if (q.w() < 0) q.coeffs() *= -1;
    rotation[static_cast<size_t>(k)] = q;
  }
  return rotation;
}

JointQuaternions global_quaternions(const JointProfile& p, const JointPositions& positions) {
  const int J = p.joint_count();
  assert(positions.cols() == 3 * J);
  JointQuaternions out(positions.rows(), 4 * J);
  for (Eigen::Index t = 0; t < positions.rows(); ++t) {
    const std::vector<Eigen::Quaterniond> q = profile_global_rotations(p, positions.row(t).data());
    for (int j = 0; j < J; ++j) {
      Eigen::Vector4d wxyz(q[j].w(), q[j].x(), q[j].y(), q[j].z());
      if (t > 0 && wxyz.dot(out.block<1, 4>(t - 1, 4 * j).transpose().cast<double>()) < 0) wxyz = -wxyz;
      out.block<1, 4>(t, 4 * j) = wxyz.transpose().cast<float>();
    }
  }
  return out;
}

}  // namespace inbetween
