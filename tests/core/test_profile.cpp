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
