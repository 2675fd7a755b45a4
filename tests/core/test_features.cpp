// Feature transform of paper §3.1: exact values on hand-built motions, exact inverse, the
// conditioning target, and z-score normalisation.
#include <gtest/gtest.h>

#include "core/data/dataset.hpp"
#include "core/data/features.hpp"
#include "core/motion/profile.hpp"
#include "core/motion/synthetic.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr float kExactTol = 1e-6f;
constexpr float kRoundTripTolCm = 1e-4f;  // features → positions must invert to 1e-4 cm

// Two joints (root, one child), three frames, values chosen by hand.
JointPositions tiny_motion() {
  JointPositions p(3, 6);
  p << 0, 0, 0, 0, 1, 0,  //
      1, 0, 0, 1, 2, 0,   //
      3, 0, 0, 3, 1, 0;
  return p;
}

TEST(Features, RootVelocityAndRelativeJointsByHand) {
  const FeatureMatrix x = to_features(tiny_motion());
  FeatureMatrix expected(3, 6);
  expected << 1, 0, 0, 0, 1, 0,  // g_1 = j_r2 − j_r1
      2, 0, 0, 0, 2, 0,          // g_2 = j_r3 − j_r2
      2, 0, 0, 0, 1, 0;          // g_3: backward difference
  EXPECT_TRUE(x.isApprox(expected, kExactTol)) << x;
}

TEST(Features, InverseIsExactOnHandCase) {
  const JointPositions p = tiny_motion();
  const JointPositions back = from_features(to_features(p), Eigen::Vector3f(0, 0, 0));
  EXPECT_LT((back - p).cwiseAbs().maxCoeff(), kExactTol);
}

TEST(Features, RoundTripOnSyntheticClipWithinTolerance) {
  const Clip clip = synthetic_clip(300);
  auto m = map_profile(clip.skeleton, cmu_aclstm_22_names(), "synthetic");
  ASSERT_TRUE(m) << m.message();
  const JointPositions p = select_joints(forward_kinematics(clip), *m);
  const Eigen::Vector3f root = p.row(0).head<3>().transpose();
  const JointPositions back = from_features(to_features(p), root);
  EXPECT_LT((back - p).cwiseAbs().maxCoeff(), kRoundTripTolCm);
}

TEST(Features, RoundTripOnRealWindowsWithinTolerance) {
  INBETWEEN_REQUIRE_DATA();
  auto clips = load_clips({test::data_dir() / "martial" / "04.bvh"}, cmu_aclstm_22_names());
  ASSERT_TRUE(clips) << clips.message();
  for (const auto& w : all_windows(*clips, 60, 15)) {
    const JointPositions p = window_positions(*clips, w, 60);
    const JointPositions back = from_features(to_features(p), p.row(0).head<3>().transpose());
    ASSERT_LT((back - p).cwiseAbs().maxCoeff(), kRoundTripTolCm) << "window at " << w.start;
  }
}

TEST(Features, TargetHoldsMeanRootVelocityAndRelativePose) {
  const JointPositions p = tiny_motion();
  const Eigen::RowVectorXf c = target_features(p.row(0), p.row(2), 3);
  Eigen::RowVectorXf expected(6);
  expected << 1.5, 0, 0, 0, 1, 0;  // (3 − 0) / (3 − 1); joint relative to root at frame 3
  EXPECT_TRUE(c.isApprox(expected, kExactTol)) << c;
}

TEST(Normalizer, MeanStdAndFloorByHand) {
  FeatureMatrix a(2, 3), b(2, 3);
  a << 1, 5, 7, 3, 5, 7;
  b << 1, 5, 7, 3, 5, 7;
  const Normalizer z = Normalizer::fit({a, b});
  EXPECT_NEAR(z.mean(0), 2.0f, kExactTol);
  EXPECT_NEAR(z.std(0), 1.0f, kExactTol);
  EXPECT_NEAR(z.mean(1), 5.0f, kExactTol);
  EXPECT_NEAR(z.std(1), Normalizer::kStdFloor, kExactTol);  // constant coordinate: floored
  const FeatureMatrix i = z.normalize(a);
  EXPECT_NEAR(i(0, 0), -1.0f, kExactTol);
  EXPECT_NEAR(i(1, 0), 1.0f, kExactTol);
  EXPECT_LT((z.denormalize(i) - a).cwiseAbs().maxCoeff(), 1e-5f);
}

}  // namespace
}  // namespace inbetween
