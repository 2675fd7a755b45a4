// Tests of the field's metrics (core/data/field_metrics.hpp) on cases worked out by hand in the
// comments: L2P, L2Q, NPSS, and the global quaternions of a positions-only profile.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/data/field_metrics.hpp"
#include "motion_fixtures.hpp"

namespace inbetween {
namespace {

constexpr double kMetricTol = 1e-6;       // float results of sums done in double
constexpr double kQuaternionTol = 1e-6;   // float quaternion components
constexpr double kDirectionTol = 1e-6;    // unit directions compared component-wise
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// One joint, two frames; μ = (1, 2, 3), σ = (2, 4, 0.5).
//   frame 0: truth (1, 2, 3), predicted (3, 6, 3): z-score difference (2/2, 4/4, 0/0.5) = (1, 1, 0),
//            norm √2;
//   frame 1: truth (3, 2, 3), predicted (3, 2, 4): difference (0, 0, 1/0.5) = (0, 0, 2), norm 2.
// L2P = (√2 + 2) / 2 = 1.70710678… (μ cancels in the difference; σ does not).
TEST(FieldMetrics, L2pOfTwoFramesOfOneJoint) {
  JointPositions truth(2, 3), predicted(2, 3);
  truth << 1, 2, 3, 3, 2, 3;
  predicted << 3, 6, 3, 3, 2, 4;
  Eigen::RowVectorXf mean(3), std(3);
  mean << 1, 2, 3;
  std << 2, 4, 0.5;
  EXPECT_NEAR(l2p(predicted, truth, mean, std), (std::sqrt(2.0) + 2.0) / 2.0, kMetricTol);
}

// q and −q are the same rotation: L2Q 0. A quarter turn about X against identity:
// (cos 45°, sin 45°, 0, 0) − (1, 0, 0, 0) has norm √((1 − cos 45°)² + sin² 45°) = √(2 − √2).
TEST(FieldMetrics, L2qSeesQAndMinusQAsTheSame) {
  JointQuaternions truth(2, 8), predicted(2, 8);
  const double h = std::sqrt(0.5);
  truth << 1, 0, 0, 0, 0.5, 0.5, 0.5, 0.5,  //
      0, 0, 1, 0, static_cast<float>(h), 0, static_cast<float>(h), 0;
  predicted = -truth;
  predicted.block<1, 4>(1, 0) = truth.block<1, 4>(1, 0);  // one joint of one frame unchanged
  EXPECT_NEAR(l2q(predicted, truth), 0.0, kMetricTol);

  JointQuaternions identity(1, 4), quarter(1, 4);
  identity << 1, 0, 0, 0;
  quarter << -static_cast<float>(h), -static_cast<float>(h), 0, 0;  // −q of the quarter turn
  EXPECT_NEAR(l2q(quarter, identity), std::sqrt(2.0 - std::sqrt(2.0)), kMetricTol);
}

TEST(FieldMetrics, NpssOfIdenticalSequencesIsZero) {
  JointQuaternions x(30, 8);
  for (int t = 0; t < 30; ++t)
    for (int d = 0; d < 8; ++d) x(t, d) = static_cast<float>(std::sin(0.3 * t * (d + 1) + d) + 0.1 * d);
  const JointQuaternions copy = x;
  EXPECT_EQ(npss(copy, x), 0.0f);
}

// T = 4. Truth (1, 0, −1, 0): DFT X_k = Σ x_n e^(−iπkn/2) = (0, 2, 0, 2), power (0, 4, 0, 4),
// normalized (0, ½, 0, ½), cdf (0, ½, ½, 1). Predicted (1, −1, 1, −1): X = (0, 0, 4, 0), power
// (0, 0, 16, 0), cdf (0, 0, 1, 1). EMD = 0 + ½ + ½ + 0 = 1; one dimension: NPSS = 1.
TEST(FieldMetrics, NpssOfAFourFrameCaseByHand) {
  JointQuaternions truth(4, 1), predicted(4, 1);
  truth << 1, 0, -1, 0;
  predicted << 1, -1, 1, -1;
  EXPECT_NEAR(npss(predicted, truth), 1.0, kMetricTol);
}

// Add a second dimension, constant 1 in both (power (16, 0, 0, 0), EMD 0): the weights are the
// truth's total powers 8 and 16, NPSS = (8·1 + 16·0) / 24 = 1/3 (an unweighted mean would be ½).
// The same two as two one-dimensional sequences pooled: 1/3 again.
TEST(FieldMetrics, NpssWeightsEachDimensionByItsTruthPower) {
  JointQuaternions truth(4, 2), predicted(4, 2);
  truth << 1, 1, 0, 1, -1, 1, 0, 1;
  predicted << 1, 1, -1, 1, 1, 1, -1, 1;
  EXPECT_NEAR(npss(predicted, truth), 1.0 / 3.0, kMetricTol);
  const std::vector<JointQuaternions> p = {predicted.col(0), predicted.col(1)};
  const std::vector<JointQuaternions> t = {truth.col(0), truth.col(1)};
  EXPECT_NEAR(npss(p, t), 1.0 / 3.0, kMetricTol);
}

// T = 60. sin(2π·2n/60) has its power at bins 2 and 58, half each: cdf 0 below 2, ½ on 2 … 57,
// 1 on 58, 59. sin(2π·5n/60): 0 below 5, ½ on 5 … 54, 1 on 55 … 59. They differ by ½ on bins
// 2, 3, 4 and 55, 56, 57: EMD = 6 · ½ = 3.
TEST(FieldMetrics, NpssOfSinesOfDifferentFrequencies) {
  const int T = 60;
  JointQuaternions truth(T, 1), predicted(T, 1);
  for (int n = 0; n < T; ++n) {
    truth(n, 0) = static_cast<float>(std::sin(2 * std::numbers::pi * 2 * n / T));
    predicted(n, 0) = static_cast<float>(std::sin(2 * std::numbers::pi * 5 * n / T));
  }
  const float value = npss(predicted, truth);
  EXPECT_GT(value, 0.0f);
  EXPECT_NEAR(value, 3.0, kMetricTol);
}

JointProfile test_profile() { return test::eleven_joint_profile(); }

// Rest positions of the profile turned by R about the origin and moved by `root`: (1, 3J).
JointPositions posed_rest(const JointProfile& p, const Eigen::Matrix3d& R, const Eigen::Vector3d& root) {
  const int J = p.joint_count();
  std::vector<Eigen::Vector3d> x(J);
  JointPositions out(1, 3 * J);
  for (int k = 0; k < J; ++k) {
    const Eigen::Vector3d offset = p.rest_offsets_cm.row(k).transpose().cast<double>();
    x[k] = p.parents[k] < 0 ? Eigen::Vector3d(offset) : Eigen::Vector3d(x[p.parents[k]] + offset);
  }
  for (int k = 0; k < J; ++k) out.block<1, 3>(0, 3 * k) = (R * x[k] + root).transpose().cast<float>();
  return out;
}

Eigen::Quaterniond quaternion_at(const JointQuaternions& q, int row, int joint) {
  return Eigen::Quaterniond(q(row, 4 * joint), q(row, 4 * joint + 1), q(row, 4 * joint + 2), q(row, 4 * joint + 3));
}

TEST(FieldMetrics, GlobalQuaternionsOfTheRestPoseAreIdentity) {
  const JointProfile p = test_profile();
  const JointQuaternions q = global_quaternions(p, posed_rest(p, Eigen::Matrix3d::Identity(), {0, 90, 0}));
  ASSERT_EQ(q.rows(), 1);
  ASSERT_EQ(q.cols(), 4 * p.joint_count());
  for (int k = 0; k < p.joint_count(); ++k) {
    const Eigen::Vector4d got(q(0, 4 * k), q(0, 4 * k + 1), q(0, 4 * k + 2), q(0, 4 * k + 3));
    EXPECT_LT((got - Eigen::Vector4d(1, 0, 0, 0)).cwiseAbs().maxCoeff(), kQuaternionTol) << p.joint_names[k] << ": " << got.transpose();
  }
}

// The whole rest pose turned by R: joints with several children (hip, chest) are R; a one-child
// joint turns its rest bone onto the posed bone with no twist (axis ⟂ bone); a leaf is its parent's.
TEST(FieldMetrics, GlobalQuaternionsOfATurnedRestPose) {
  const JointProfile p = test_profile();
  const Eigen::Quaterniond R(Eigen::AngleAxisd(70 * kRadPerDeg, Eigen::Vector3d(0.3, 1, -0.2).normalized()));
  const JointPositions x = posed_rest(p, R.toRotationMatrix(), {5, 90, -3});
  const JointQuaternions q = global_quaternions(p, x);
  for (int k : {0, 2}) EXPECT_LT(quaternion_at(q, 0, k).angularDistance(R), kQuaternionTol) << p.joint_names[k];
  for (auto [k, child] : {std::pair{1, 2}, std::pair{3, 4}, std::pair{7, 8}, std::pair{9, 10}}) {
    SCOPED_TRACE(p.joint_names[k]);
    const Eigen::Quaterniond g = quaternion_at(q, 0, k);
    const Eigen::Vector3d rest = p.rest_offsets_cm.row(child).transpose().cast<double>().normalized();
    const Eigen::Vector3d posed = (x.block<1, 3>(0, 3 * child) - x.block<1, 3>(0, 3 * k)).transpose().cast<double>().normalized();
    EXPECT_LT((g * rest - posed).cwiseAbs().maxCoeff(), kDirectionTol);
    EXPECT_NEAR(g.vec().normalized().dot(rest), 0.0, kDirectionTol);  // a swing: no twist about the bone
  }
  for (auto [leaf, parent] : {std::pair{4, 3}, std::pair{5, 2}, std::pair{6, 2}, std::pair{8, 7}, std::pair{10, 9}})
    EXPECT_LT(quaternion_at(q, 0, leaf).angularDistance(quaternion_at(q, 0, parent)), kQuaternionTol) << p.joint_names[leaf];
}

// A full turn about Y in 36 frames: the hip's quaternion passes w = 0 at 180° and must keep its
// sign from frame to frame (q·q_prev > 0) instead of jumping to −q.
TEST(FieldMetrics, GlobalQuaternionsHaveNoSignJumpsInTime) {
  const JointProfile p = test_profile();
  const int frames = 36;
  JointPositions x(frames, 3 * p.joint_count());
  for (int t = 0; t < frames; ++t)
    x.row(t) = posed_rest(p, Eigen::AngleAxisd(10.0 * t * kRadPerDeg, Eigen::Vector3d::UnitY()).toRotationMatrix(), {0, 90, 0});
  const JointQuaternions q = global_quaternions(p, x);
  EXPECT_GE(q(0, 0), 0.0f);
  for (int t = 1; t < frames; ++t)
    for (int k = 0; k < p.joint_count(); ++k)
      EXPECT_GT(quaternion_at(q, t, k).dot(quaternion_at(q, t - 1, k)), 0.0) << "frame " << t << " joint " << k;
}

}  // namespace
}  // namespace inbetween
