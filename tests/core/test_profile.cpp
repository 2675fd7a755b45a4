// Joint profiles: the 22-joint CMU profile, profiles from joint names, mapping errors.
#include <gtest/gtest.h>

#include "core/motion/bvh.hpp"
#include "core/motion/profile.hpp"
#include "core/motion/synthetic.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr float kExactTol = 1e-5f;

TEST(Profile, CmuProfileHas22BodyJointsParentFirst) {
  const JointProfile p = cmu_aclstm_22_names();
  ASSERT_EQ(p.joint_count(), 22);
  EXPECT_EQ(p.feature_dim(), 66);
  ASSERT_EQ(p.parents.size(), 22u);
  EXPECT_EQ(p.parents[0], -1);
  for (int k = 1; k < 22; ++k) EXPECT_LT(p.parents[k], k) << p.joint_names[k];
  for (const auto& n : p.joint_names)
    for (const char* banned : {"Eye", "Thumb", "Index", "Mid", "Ring", "Pinky"})
      EXPECT_EQ(n.find(banned), std::string::npos) << n;
}

TEST(Profile, FromSkeletonSkipsUnlistedAncestorsAndSumsOffsets) {
  auto p = profile_from_skeleton(synthetic_skeleton(), cmu_aclstm_22_names().joint_names, "t");
  ASSERT_TRUE(p) << p.message();
  EXPECT_EQ(p->parents, cmu_aclstm_22_names().parents);
  // chest hangs from hip through the unlisted abdomen: (0,20,0) + (0,12,0).
  EXPECT_NEAR(p->rest_offsets_cm(1, 1), 32.0f, kExactTol);
  // toe tip End Site below rFoot: (0,−4,12).
  EXPECT_NEAR(p->rest_offsets_cm(16, 1), -4.0f, kExactTol);
  EXPECT_NEAR(p->rest_offsets_cm(16, 2), 12.0f, kExactTol);
}

TEST(Profile, MissingJointIsNamed) {
  Skeleton s = synthetic_skeleton();
  s.joints[s.find("lShin")].name = "lKnee";
  auto m = map_profile(s, cmu_aclstm_22_names(), "clip.bvh");
  ASSERT_FALSE(m);
  EXPECT_NE(m.message().find("clip.bvh"), std::string::npos) << m.message();
  EXPECT_NE(m.message().find("lShin"), std::string::npos) << m.message();
  auto p = profile_from_skeleton(s, cmu_aclstm_22_names().joint_names, "cmu");
  ASSERT_FALSE(p);
  EXPECT_NE(p.message().find("lShin"), std::string::npos) << p.message();
}

TEST(Profile, WrongParentIsNamed) {
  JointProfile p = cmu_aclstm_22_names();
  p.parents[7] = 4;  // rHand under rCollar instead of rForeArm
  auto m = map_profile(synthetic_skeleton(), p, "clip.bvh");
  ASSERT_FALSE(m);
  EXPECT_NE(m.message().find("rHand"), std::string::npos) << m.message();
}

TEST(Profile, OtherProfilesAreListsOfNames) {
  auto p = profile_from_skeleton(synthetic_skeleton(), {"hip", "chest", "head", "rHand", "lHand"}, "five");
  ASSERT_TRUE(p) << p.message();
  EXPECT_EQ(p->parents, (std::vector<int>{-1, 0, 1, 1, 1}));
  auto bad = profile_from_skeleton(synthetic_skeleton(), {"chest", "hip"}, "reversed");
  EXPECT_FALSE(bad);
}

TEST(Profile, MapsOntoRealSkeleton) {
  INBETWEEN_REQUIRE_DATA();
  auto clip = read_bvh(test::data_dir() / "standard.bvh");
  ASSERT_TRUE(clip) << clip.message();
  auto m = map_profile(clip->skeleton, cmu_aclstm_22_names(), "standard.bvh");
  ASSERT_TRUE(m) << m.message();
  EXPECT_EQ(m->skeleton_joint.size(), 22u);
}

}  // namespace
}  // namespace inbetween

namespace inbetween {
namespace {

// A chain root → a → b (rest lengths 10 and 5 cm) whose middle frame is stretched (a at 20 cm, b
// 8 cm further along x and 6 along y): laid out with the rest lengths along the same directions;
// the keys (first and last rows) stay bit for bit.
TEST(Profile, WithProfileBoneLengthsKeepsDirectionsAndTheKeys) {
  constexpr float kTolCm = 1e-5f;
  JointProfile p;
  p.joint_names = {"root", "a", "b"};
  p.parents = {-1, 0, 1};
  p.rest_offsets_cm.resize(3, 3);
  p.rest_offsets_cm << 0, 0, 0, 0, 10, 0, 0, 5, 0;
  JointPositions m(3, 9);
  m << 0, 0, 0, 0, 10, 0, 0, 15, 0,   //
      1, 0, 0, 21, 0, 0, 29, 6, 0,   // stretched: |a − root| = 20, |b − a| = 10
      2, 0, 0, 2, 9.5f, 0, 2, 14.3f, 0;  // a key off its lengths: kept as it is
  const JointPositions out = with_profile_bone_lengths(p, m);
  EXPECT_TRUE(out.row(0) == m.row(0));
  EXPECT_TRUE(out.row(2) == m.row(2));
  EXPECT_TRUE((out.block<1, 3>(1, 0) == m.block<1, 3>(1, 0)));  // the root's path
  EXPECT_NEAR(out(1, 3), 11.0f, kTolCm);  // a: 10 cm along +x from the root at x = 1
  EXPECT_NEAR(out(1, 4), 0.0f, kTolCm);
  EXPECT_NEAR(out(1, 6), 11.0f + 5 * 0.8f, kTolCm);  // b: 5 cm along (8, 6)/10 from a
  EXPECT_NEAR(out(1, 7), 5 * 0.6f, kTolCm);
}

}  // namespace
}  // namespace inbetween
