// Euler channels through gimbal lock (middle angle at ±90°, where only the sum or difference of
// the other two is fixed): the decomposition keeps the split nearest its reference, so exported
// curves do not jump from frame to frame (core/motion/retarget.hpp euler_nearest_degrees), and
// SLERP's exported channels stay continuous through a held 90° pose (core/slerp.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/motion/kinematics.hpp"
#include "core/motion/retarget.hpp"
#include "core/slerp.hpp"
#include "motion_fixtures.hpp"

namespace inbetween {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kRebuildTol = 1e-6;  // rotation-matrix entries, as the decomposition's own check

Eigen::Matrix3d from_euler_deg(const std::array<int, 3>& axis, const Eigen::Vector3d& deg) {
  return (Eigen::AngleAxisd(deg[0] * kRadPerDeg, Eigen::Vector3d::Unit(axis[0])) *
          Eigen::AngleAxisd(deg[1] * kRadPerDeg, Eigen::Vector3d::Unit(axis[1])) *
          Eigen::AngleAxisd(deg[2] * kRadPerDeg, Eigen::Vector3d::Unit(axis[2])))
      .toRotationMatrix();
}

// A locked rotation (middle angle exactly 90°) whose first and third angles both move 2° per
// frame: every frame's decomposition, referenced to the true angles of the frame, rebuilds the
// rotation and stays within the frame's own motion of the reference — whatever split Eigen's
// eulerAngles happens to return.
TEST(EulerContinuity, TheSplitAtGimbalLockIsTheOneNearestTheReference) {
  for (const std::array<int, 3> axis : {std::array{2, 1, 0}, std::array{0, 1, 2}, std::array{2, 0, 1}, std::array{1, 2, 0}}) {
    for (const double middle : {90.0, -90.0}) {
      for (int t = 0; t <= 20; ++t) {
        const Eigen::Vector3d truth(10.0 + 2.0 * t, middle, -30.0 + 2.0 * t);
        const Eigen::Matrix3d R = from_euler_deg(axis, truth);
        const Eigen::Vector3d got = euler_nearest_degrees(R, axis, truth);
        EXPECT_LT((from_euler_deg(axis, got) - R).cwiseAbs().maxCoeff(), kRebuildTol)
            << "axes " << axis[0] << axis[1] << axis[2] << " frame " << t;
        EXPECT_LT((got - truth).cwiseAbs().maxCoeff(), 1e-3)
            << "axes " << axis[0] << axis[1] << axis[2] << " middle " << middle << " frame " << t << ": got "
            << got.transpose() << ", the reference (a solution itself) is " << truth.transpose();
      }
    }
  }
}

// SLERP between two keys that both hold the spine at Y 90° (order X Y Z, so X and Z share one
// degree of freedom): the exported channels change by no more than a lerp of the keys' angles
// would per row, and the last row before the key runs into it without a jump.
TEST(EulerContinuity, SlerpedChannelsRunSmoothlyThroughAHeldNinetyDegreePose) {
  using test::make_joint;
  using C = Channel;
  Clip clip;
  clip.source = "locked-spine.bvh";
  clip.skeleton.joints.push_back(make_joint("root", -1, {0, 0, 0}, {C::Xposition, C::Yposition, C::Zposition}, 0));
  clip.skeleton.joints.push_back(make_joint("spine", 0, {0, 10, 0}, {C::Xrotation, C::Yrotation, C::Zrotation}, 3));
  clip.skeleton.joints.push_back(make_joint("spine_end", 1, {0, 10, 0}, {}, 6, true));
  constexpr int kRows = 17;
  clip.channels = ChannelMatrix::Zero(kRows, 6);
  clip.channels.row(0) << 0, 0, 0, 10, 90, -20;
  clip.channels.row(kRows - 1) << 0, 0, 0, 50, 90, 40;
  const Result<ChannelMatrix> out = slerp_channels(clip, 0, kRows - 1);
  ASSERT_TRUE(out) << out.message();
  const double lerp_step_deg = 60.0 / (kRows - 1);  // the larger key difference (Z) per row
  for (int row = 1; row < kRows; ++row)
    for (int c = 3; c < 6; ++c)
      EXPECT_LE(std::abs((*out)(row, c) - (*out)(row - 1, c)), 1.5 * lerp_step_deg)
          << "channel " << c << " jumps from row " << row - 1 << " (" << (*out)(row - 1, c) << "°) to row " << row
          << " (" << (*out)(row, c) << "°)";
}

}  // namespace
}  // namespace inbetween
