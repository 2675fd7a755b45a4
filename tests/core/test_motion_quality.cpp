// The motion-quality measures (core/data/motion_quality.hpp, docs/metrics.md "Motion quality")
// against hand-computed motions: a velocity change of known size, a percentile of known values,
// a cubic path's constant third difference, a stretched bone, and a planted foot that slides.
#include <gtest/gtest.h>

#include <cmath>

#include "core/data/motion_quality.hpp"

namespace inbetween {
namespace {

constexpr double kTol = 1e-5;  // float positions of a few cm

// One joint moving along X by steps[t] cm between rows t and t + 1 (rows = steps + 1), Y at 0.
JointPositions along_x(const std::vector<float>& steps, int joints = 1) {
  JointPositions p = JointPositions::Zero(static_cast<Eigen::Index>(steps.size()) + 1, 3 * joints);
  for (size_t t = 0; t < steps.size(); ++t)
    for (int j = 0; j < joints; ++j) p(t + 1, 3 * j) = p(t, 3 * j) + steps[t];
  return p;
}

TEST(MotionQuality, VelocityChangeIsTheLargestJointsSecondDifference) {
  JointPositions p = along_x({1, 4}, 2);  // joint 0 and 1: steps 1 then 4 → change 3 cm/frame
  p(2, 3 * 1 + 2) += 4;                   // joint 1 also moves 4 cm along Z into row 2: |(3, 0, 4)| = 5
  EXPECT_NEAR(max_velocity_change_at(p, 1), 5.0, kTol);
}

TEST(MotionQuality, NinetyFifthPercentileOfTheClipsVelocityChanges) {
  // Steps 0, 1, 3, 6, …: the velocity change at row t is t (t = 1 … 20), so the 95th percentile of
  // the 20 values is the 19th smallest, 19.
  std::vector<float> steps{0};
  for (int t = 1; t <= 20; ++t) steps.push_back(steps.back() + static_cast<float>(t));
  const JointPositions p = along_x(steps);
  ASSERT_EQ(p.rows(), 22);
  EXPECT_NEAR(velocity_change_p95(p), 19.0, kTol);
}

TEST(MotionQuality, JerkOfACubicIsSixTimesItsLeadingCoefficient) {
  JointPositions p = JointPositions::Zero(8, 3);
  for (int t = 0; t < 8; ++t) p(t, 1) = 0.5f * static_cast<float>(t * t * t);  // y = t³/2: Δ³ = 3
  EXPECT_NEAR(mean_jerk(p), 3.0, kTol);
  EXPECT_EQ(mean_jerk(p.topRows(3)), 0.0);
}

TEST(MotionQuality, BoneLengthDeviationAgainstTheRestOffsets) {
  JointProfile profile;
  profile.joint_names = {"hip", "spine", "virtual"};
  profile.parents = {-1, 0, 1};
  profile.rest_offsets_cm.resize(3, 3);
  profile.rest_offsets_cm << 0, 0, 0, 0, 10, 0, 0, 0, 0;  // a 10 cm bone and one of length 0 (skipped)
  JointPositions p = JointPositions::Zero(2, 9);
  p(0, 4) = 12;  // spine 12 cm above the hip: 2 cm too long
  p(1, 4) = 9;   // then 9 cm: 1 cm too short
  p.block<2, 3>(0, 6) = p.block<2, 3>(0, 3);
  EXPECT_NEAR(bone_length_deviation_cm(profile, p), 1.5, kTol);
}

TEST(MotionQuality, FootSkateCountsHorizontalTravelWhileTheTruthsFootIsPlanted) {
  JointProfile profile;
  profile.joint_names = {"hip", "lFoot", "rFoot"};
  profile.parents = {-1, 0, 0};
  profile.rest_offsets_cm = Eigen::MatrixX3f::Zero(3, 3);
  const std::vector<int> feet = foot_joints(profile);
  ASSERT_EQ(feet, (std::vector<int>{1, 2}));
  // Truth at 30 fps, 5 rows: the left foot planted at height 0 throughout; the right foot lifted
  // 20 cm after row 1 (not planted at rows 2–4) and planted at row 1.
  JointPositions truth = JointPositions::Zero(5, 9);
  for (int t = 2; t < 5; ++t) truth(t, 3 * 2 + 1) = 20;
  const auto contacts = foot_contacts(truth, feet, 30.0);
  EXPECT_FALSE(contacts[0][0]);  // row 0: no speed
  for (int t = 1; t < 5; ++t) EXPECT_TRUE(contacts[t][0]) << t;
  EXPECT_TRUE(contacts[1][1]);
  EXPECT_FALSE(contacts[2][1]);  // 20 cm in one frame: 600 cm/s, and 20 cm above its lowest
  EXPECT_FALSE(contacts[3][1]);  // still, but 20 cm above the lowest height of that foot
  // A motion whose left foot slides 1 cm along X and 0.5 cm up each frame, right foot still:
  // contact pairs (t, left) for t = 1 … 4 and (1, right) → (4 · 1 + 0) / 5 = 0.8 cm per planted frame.
  JointPositions p = JointPositions::Zero(5, 9);
  for (int t = 0; t < 5; ++t) p(t, 3) = static_cast<float>(t), p(t, 4) = 0.5f * static_cast<float>(t);
  EXPECT_NEAR(foot_skate_cm(p, feet, contacts), 0.8, kTol);
  EXPECT_EQ(foot_skate_cm(truth, feet, contacts), 0.0);
}

}  // namespace
}  // namespace inbetween
