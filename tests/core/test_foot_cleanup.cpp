// The foot-contact clean-up (core/motion/foot_cleanup.hpp, docs/metrics.md "Foot clean-up") on
// hand-built two-leg motions: a planted foot that slides is held (zero skate), the IK keeps the
// thigh and shin and the knee's plane, the keys and every untouched row stay bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "core/data/motion_quality.hpp"
#include "core/motion/foot_cleanup.hpp"

namespace inbetween {
namespace {

constexpr double kFps = 30;
constexpr double kBoneCm = 45;              // thigh and shin of the fixture
constexpr double kIkToleranceCm = 1e-9;     // the IK in double on positions of tens of cm
constexpr double kFloatToleranceCm = 1e-4;  // the same through float positions (≈ 2 ulp of 90 cm)
constexpr int kRows = 20;                   // f: rows 0 and 19 are the keys

// hip (root), then per side the leg joints under their hip: thigh (the hip joint), shin (knee),
// foot (ankle), foot_end (toe). Rest offsets are unused by the clean-up.
JointProfile two_legs() {
  JointProfile p;
  p.name = "two-legs";
  p.joint_names = {"hip", "lThigh", "lShin", "lFoot", "lFoot_end", "rThigh", "rShin", "rFoot", "rFoot_end"};
  p.parents = {-1, 0, 1, 2, 3, 0, 5, 6, 7};
  p.rest_offsets_cm.setZero(p.joint_count(), 3);
  return p;
}
enum : int { kHip = 0, kLThigh, kLShin, kLFoot, kLToe, kRThigh, kRShin, kRFoot, kRToe };

Eigen::Vector3d at(const JointPositions& p, int t, int j) { return p.block<1, 3>(t, 3 * j).transpose().cast<double>(); }
void put(JointPositions& p, int t, int j, const Eigen::Vector3d& v) { p.block<1, 3>(t, 3 * j) = v.transpose().cast<float>(); }

// One leg at row t: hip joint at `hip`, ankle at `ankle`, the knee bent forward (+X) so that
// thigh and shin are kBoneCm, the toe 15 cm ahead of and 5 cm below the ankle.
void pose_leg(JointPositions& p, int t, int thigh, const Eigen::Vector3d& hip, const Eigen::Vector3d& ankle) {
  const Eigen::Vector3d d = ankle - hip;
  const Eigen::Vector3d forward = (Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(d.normalized()) * d.normalized()).normalized();
  const Eigen::Vector3d knee = hip + d / 2 + std::sqrt(kBoneCm * kBoneCm - d.squaredNorm() / 4) * forward;
  put(p, t, thigh, hip);
  put(p, t, thigh + 1, knee);
  put(p, t, thigh + 2, ankle);
  put(p, t, thigh + 3, ankle + Eigen::Vector3d(15, -5, 0));
}

// The body walks along +X at 2 cm/frame; the left ankle is on the floor (y = 0) sliding 0.5 cm a
// frame (15 cm/s, under the contact speed) in rows [plant_first, plant_last] and 30 cm up
// elsewhere (hip joints 80 cm up); the right foot swings fast all the way (5 cm/frame), brushing the floor at 2 cm.
JointPositions walk(int plant_first, int plant_last) {
  JointPositions p = JointPositions::Zero(kRows, 27);
  for (int t = 0; t < kRows; ++t) {
    const double x = 2.0 * t;
    put(p, t, kHip, {x, 95, 0});
    const bool planted = t >= plant_first && t <= plant_last;
    pose_leg(p, t, kLThigh, {x, 80, -10}, {planted ? 0.5 * (t - plant_first) : x, planted ? 0.0 : 30.0, -10});
    pose_leg(p, t, kRThigh, {x, 80, 10}, {5.0 * t - 30, 2.0 + 0.05 * (t - 10) * (t - 10), 10});
  }
  return p;
}

bool rows_equal(const JointPositions& a, const JointPositions& b, int t) { return (a.row(t).array() == b.row(t).array()).all(); }
bool joint_unchanged(const JointPositions& a, const JointPositions& b, int j) {
  return (a.middleCols(3 * j, 3).array() == b.middleCols(3 * j, 3).array()).all();
}

TEST(FootCleanup, FindsTheLegsByName) {
  const std::vector<Leg> legs = profile_legs(two_legs());
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].hip, kLThigh);
  EXPECT_EQ(legs[0].knee, kLShin);
  EXPECT_EQ(legs[0].ankle, kLFoot);
  EXPECT_EQ(legs[0].foot, std::vector<int>{kLToe});
  EXPECT_EQ(legs[1].ankle, kRFoot);
}

TEST(FootCleanup, ASlidingPlantedFootHasZeroSkateAfterTheCleanUp) {
  const JointPositions in = walk(5, 14);
  const JointProfile profile = two_legs();
  // The truth's contacts of the measure (data/motion_quality): the left ankle and toe in rows 6 … 14
  // (each slow step into them, from row 5 on).
  const std::vector<int> feet = foot_joints(profile);
  const auto contacts = foot_contacts(in, feet, kFps);
  ASSERT_GT(foot_skate_cm(in, feet, contacts), 0.2);  // 0.5 cm a frame on the left foot
  const JointPositions out = clean_foot_contacts(in, profile, kFps);
  EXPECT_NEAR(foot_skate_cm(out, feet, contacts), 0.0, kFloatToleranceCm);
  // Held where it stood on average, at the method's own height (the floor).
  const std::vector<FootContact> found = foot_contacts_of_leg(in, profile_legs(profile), 0, kFps, {});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].first, 5);
  EXPECT_EQ(found[0].last, 14);
  EXPECT_NEAR(at(out, 10, kLFoot).x(), 0.5 * 9 / 2.0, kFloatToleranceCm);
  EXPECT_NEAR(at(out, 10, kLFoot).y(), 0.0, kFloatToleranceCm);
}

TEST(FootCleanup, ThePlantedToeIsHeldAndTheFootsRollKept) {
  // Heel off: in rows 5 … 14 the toe is on the floor, sliding 0.5 cm a frame, while the ankle turns
  // up about it (θ = 0.05 rad a frame). The toe bears the weight: it is held, the roll is kept.
  JointPositions in = walk(5, 14);
  for (int t = 5; t <= 14; ++t) {
    const double theta = 0.05 * (t - 5);
    const Eigen::Vector3d toe(0.5 * (t - 5), 0, -10);
    pose_leg(in, t, kLThigh, {2.0 * t, 80, -10}, toe + Eigen::Vector3d(-15 * std::cos(theta), 5 + 15 * std::sin(theta), 0));
    put(in, t, kLToe, toe);
  }
  const JointPositions out = clean_foot_contacts(in, two_legs(), kFps);
  for (int t = 6; t <= 14; ++t) {
    EXPECT_NEAR(out(t, 3 * kLToe) - out(t - 1, 3 * kLToe), 0.0, kFloatToleranceCm) << "row " << t;
    EXPECT_NEAR((at(out, t, kLFoot) - at(out, t, kLToe) - (at(in, t, kLFoot) - at(in, t, kLToe))).norm(), 0.0,
                kFloatToleranceCm) << "row " << t;
  }
}

TEST(FootCleanup, TwoBoneIkKeepsThighAndShinAndTheKneesPlane) {
  const Eigen::Vector3d hip(0, 90, 0), knee(5, 48, 3), ankle(0, 8, 1), toe_ahead(15, -5, 0);
  const Eigen::Vector3d normal = (knee - hip).cross(ankle - hip).normalized();
  // A target in the leg's own plane: the knee stays in it, on the same side.
  const Eigen::Vector3d target = hip + 0.2 * (knee - hip) + 0.75 * (ankle - hip);
  Eigen::Vector3d k, a;
  solve_two_bone_ik(hip, knee, ankle, target, toe_ahead, k, a);
  EXPECT_NEAR((k - hip).norm(), (knee - hip).norm(), kIkToleranceCm);
  EXPECT_NEAR((a - k).norm(), (ankle - knee).norm(), kIkToleranceCm);
  EXPECT_NEAR((a - target).norm(), 0.0, kIkToleranceCm);
  EXPECT_NEAR((k - hip).dot(normal), 0.0, kIkToleranceCm);
  EXPECT_GT((k - hip).cross(a - hip).dot(normal), 0.0);  // bent the same way
  // A target off the plane: the plane turned about the hip onto the target; the knee's offset from
  // the hip → ankle line keeps its direction wherever it stays perpendicular to the new line.
  const Eigen::Vector3d off = ankle + Eigen::Vector3d(6, 4, -7);
  solve_two_bone_ik(hip, knee, ankle, off, toe_ahead, k, a);
  EXPECT_NEAR((k - hip).norm(), (knee - hip).norm(), kIkToleranceCm);
  EXPECT_NEAR((a - k).norm(), (ankle - knee).norm(), kIkToleranceCm);
  EXPECT_NEAR((a - off).norm(), 0.0, kIkToleranceCm);
  const Eigen::Vector3d u0 = (ankle - hip).normalized(), pole = (knee - hip) - (knee - hip).dot(u0) * u0;
  EXPECT_NEAR((k - hip).dot(pole.cross(off - hip).normalized()), 0.0, kIkToleranceCm);
  EXPECT_GT((k - hip).dot(pole), 0.0);
  // Out of reach: the leg straight towards it, lengths still kept.
  solve_two_bone_ik(hip, knee, ankle, hip + Eigen::Vector3d(0, -200, 0), toe_ahead, k, a);
  EXPECT_NEAR((k - hip).norm(), (knee - hip).norm(), kIkToleranceCm);
  EXPECT_NEAR((a - k).norm(), (ankle - knee).norm(), kIkToleranceCm);
  // A straight leg brought closer bends its knee towards the foot's forward direction.
  const Eigen::Vector3d straight_knee(0, 45, 0), straight_ankle(0, 0, 0);
  solve_two_bone_ik(hip, straight_knee, straight_ankle, Eigen::Vector3d(0, 10, 0), Eigen::Vector3d(0, 0, 15), k, a);
  EXPECT_NEAR((k - hip).norm(), 45.0, kIkToleranceCm);
  EXPECT_NEAR((a - k).norm(), 45.0, kIkToleranceCm);
  EXPECT_GT(k.z(), 10.0);
  EXPECT_NEAR(k.x(), 0.0, kIkToleranceCm);
}

TEST(FootCleanup, CleanedLegsKeepEachFramesThighAndShin) {
  const JointPositions in = walk(5, 14);
  const JointPositions out = clean_foot_contacts(in, two_legs(), kFps);
  int moved = 0;
  for (int t = 0; t < kRows; ++t) {
    moved += rows_equal(in, out, t) ? 0 : 1;
    EXPECT_NEAR((at(out, t, kLShin) - at(out, t, kLThigh)).norm(), kBoneCm, kFloatToleranceCm) << "row " << t;
    EXPECT_NEAR((at(out, t, kLFoot) - at(out, t, kLShin)).norm(), kBoneCm, kFloatToleranceCm) << "row " << t;
    EXPECT_NEAR((at(out, t, kLToe) - at(out, t, kLFoot) - Eigen::Vector3d(15, -5, 0)).norm(), 0.0, kFloatToleranceCm);
    // The knee stays in the leg's plane (here the vertical plane z = −10 of hip and ankle).
    EXPECT_NEAR(at(out, t, kLShin).z(), -10.0, kFloatToleranceCm) << "row " << t;
  }
  EXPECT_EQ(moved, 10 + 2 * kFootBlendFrames);  // the contact (rows 5 … 14) and its fades
}

TEST(FootCleanup, TheKeysStayBitForBit) {
  // Planted at both keys (sliding all the way): each half of the run holds its own key's foot.
  const JointPositions in = walk(0, kRows - 1);
  const JointPositions out = clean_foot_contacts(in, two_legs(), kFps);
  EXPECT_TRUE(rows_equal(in, out, 0));
  EXPECT_TRUE(rows_equal(in, out, kRows - 1));
  EXPECT_FALSE(rows_equal(in, out, 1));
  EXPECT_NEAR((at(out, 1, kLFoot) - at(in, 0, kLFoot)).norm(), 0.0, kFloatToleranceCm);  // held at x_1's foot
  EXPECT_NEAR((at(out, kRows - 2, kLFoot) - at(in, kRows - 1, kLFoot)).norm(), 0.0, kFloatToleranceCm);  // at x_f's
  // Planted at x_1 only: held at x_1's foot, x_1 and x_f as they were.
  const JointPositions early = walk(0, 10);
  const JointPositions early_out = clean_foot_contacts(early, two_legs(), kFps);
  EXPECT_TRUE(rows_equal(early, early_out, 0));
  EXPECT_TRUE(rows_equal(early, early_out, kRows - 1));
  EXPECT_NEAR(early_out(5, 3 * kLFoot) - early(0, 3 * kLFoot), 0.0, kFloatToleranceCm);
  // A contact that ends next to a key it does not contain fades out before it: no jump into x_f.
  const JointPositions late = walk(8, kRows - 3);
  const JointPositions late_out = clean_foot_contacts(late, two_legs(), kFps);
  EXPECT_TRUE(rows_equal(late, late_out, 0));
  EXPECT_TRUE(rows_equal(late, late_out, kRows - 1));
  const FootContact c = foot_contacts_of_leg(late, profile_legs(two_legs()), 0, kFps, {}).at(0);
  ASSERT_EQ(c.last, kRows - 3);
  const int t = kRows - 2;
  EXPECT_LT((at(late_out, t, kLFoot) - at(late, t, kLFoot)).norm(), 0.2 * c.offset.back().norm());
}

TEST(FootCleanup, ASwingingFootIsUntouched) {
  const JointPositions in = walk(5, 14);
  const JointPositions out = clean_foot_contacts(in, two_legs(), kFps);
  for (int j : {kHip, kLThigh, kRThigh, kRShin, kRFoot, kRToe}) EXPECT_TRUE(joint_unchanged(in, out, j)) << "joint " << j;
  EXPECT_TRUE(foot_contacts_of_leg(in, profile_legs(two_legs()), 1, kFps, {}).empty());
}

TEST(FootCleanup, RowsBeyondTheBlendAreUntouchedAndTheHoldFadesIn) {
  const JointPositions in = walk(8, 14);  // the contact: rows 8 … 14, held at x = 1.5 (its mean)
  const JointPositions out = clean_foot_contacts(in, two_legs(), kFps);
  for (int t = 0; t < 8 - kFootBlendFrames; ++t) EXPECT_TRUE(rows_equal(in, out, t)) << "row " << t;
  for (int t = 15 + kFootBlendFrames; t < kRows; ++t) EXPECT_TRUE(rows_equal(in, out, t)) << "row " << t;
  // Before the contact the ankle carries part of the contact's offset at its first row, mean −
  // ankle(8) = (1.5, 0, 0): more of it each row closer to the contact.
  double previous = 0;
  for (int t = 8 - kFootBlendFrames; t < 8; ++t) {
    const Eigen::Vector3d moved = at(out, t, kLFoot) - at(in, t, kLFoot);
    EXPECT_GT(moved.x(), previous + kFloatToleranceCm) << "row " << t;
    EXPECT_LT(moved.x(), 1.5) << "row " << t;
    EXPECT_NEAR(moved.y(), 0.0, kFloatToleranceCm) << "row " << t;
    EXPECT_NEAR(moved.z(), 0.0, kFloatToleranceCm) << "row " << t;
    previous = moved.x();
  }
}

TEST(FootCleanup, NoContactAnywhereLeavesTheMotionBitForBit) {
  JointPositions in = walk(5, 14);
  for (int t = 0; t < kRows; ++t) pose_leg(in, t, kLThigh, {2.0 * t, 80, -10}, {4.0 * t, 12.0 + t, -10});  // swinging up
  const JointPositions out = clean_foot_contacts(in, two_legs(), kFps);
  EXPECT_TRUE((out.array() == in.array()).all());
  FootCleanupOptions off;
  off.enabled = false;
  const JointPositions sliding = walk(5, 14);
  EXPECT_TRUE((clean_foot_contacts(sliding, two_legs(), kFps, off).array() == sliding.array()).all());
}

TEST(FootCleanup, TheDefaultRuleAsMeasured) {
  // The decisions of foot_cleanup_default (its .cpp gives the validation numbers).
  EXPECT_TRUE(foot_cleanup_by_default(Method::kArtnPlus, 5));
  EXPECT_EQ(foot_cleanup_default(Method::kArtnPlus, 5).residual_slide_cm_per_s, 0.0);
  EXPECT_EQ(foot_cleanup_default(Method::kArtnPlus, 30).residual_slide_cm_per_s, kFootLearnedResidualSlideCmPerS);
  EXPECT_EQ(foot_cleanup_default(Method::kArtn, 60).residual_slide_cm_per_s, kFootLearnedResidualSlideCmPerS);
  EXPECT_FALSE(foot_cleanup_by_default(Method::kInter, 30));
  EXPECT_FALSE(foot_cleanup_by_default(Method::kInter, 24));  // nearest measured length 30
  EXPECT_TRUE(foot_cleanup_by_default(Method::kInter, 45));
  EXPECT_TRUE(foot_cleanup_by_default(Method::kSlerp, 30));
  EXPECT_TRUE(foot_cleanup_by_default(Method::kHermite, 60));
  EXPECT_FALSE(foot_cleanup_by_default(Method::kGroundTruth, 30));
}

}  // namespace
}  // namespace inbetween
