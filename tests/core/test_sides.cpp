// Left and right in one place (core/motion/sides.hpp): mirror names of the usual naming schemes,
// the partner table and across pairs of the model's profile, and its users agreeing on them: the
// mirroring augmentation (body_frame.hpp mirror_map), the facing turn (across_pairs) and the rig
// mapper (a rig whose side names are swapped maps each joint onto its partner's). The studio's
// Mirror is checked against the same table in tests/app/test_studio_state.cpp.
#include <gtest/gtest.h>

#include "core/motion/body_frame.hpp"
#include "core/motion/rig_mapping.hpp"
#include "core/motion/sides.hpp"
#include "core/motion/synthetic.hpp"

namespace inbetween {
namespace {

int index_of(const JointProfile& p, const std::string& name) {
  for (int k = 0; k < p.joint_count(); ++k)
    if (p.joint_names[k] == name) return k;
  return -1;
}

TEST(Sides, MirroredNamesOfTheUsualNamingSchemes) {
  const std::pair<const char*, const char*> cases[] = {
      {"rHand", "lHand"},
      {"lFoot_end", "rFoot_end"},
      {"LeftUpLeg", "RightUpLeg"},
      {"mixamorig:RightArm", "mixamorig:LeftArm"},
      {"thigh.L", "thigh.R"},
      {"DEF-upper_arm.R", "DEF-upper_arm.L"},
      {"Bip01 L Thigh", "Bip01 R Thigh"},
      {"Left_hip", "Right_hip"},
      {"Shoulder_R", "Shoulder_L"},
      {"RIGHT_ARM", "LEFT_ARM"},
      {"LHipJoint", "RHipJoint"},
      {"lhand", "rhand"},
      {"upperleg01.L", "upperleg01.R"},
      {"hip", ""},
      {"Neck1", ""},
      {"lowerback", ""},
  };
  for (const auto& [name, mirrored] : cases) EXPECT_EQ(mirrored_name(name), mirrored) << name;
}

// The table of the model's profile, written out by hand.
TEST(Sides, TheModelsProfileHasNinePairsAndFourCentreJoints) {
  const JointProfile p = cmu_aclstm_22_names();
  const SidePartners s = side_partners(p);
  EXPECT_TRUE(s.unpaired.empty());
  const std::pair<const char*, const char*> pairs[] = {
      {"rCollar", "lCollar"}, {"rShldr", "lShldr"}, {"rForeArm", "lForeArm"}, {"rHand", "lHand"},
      {"rButtock", "lButtock"}, {"rThigh", "lThigh"}, {"rShin", "lShin"}, {"rFoot", "lFoot"},
      {"rFoot_end", "lFoot_end"}};
  std::vector<int> expected(p.joint_count());
  for (int k = 0; k < p.joint_count(); ++k) expected[k] = k;
  for (const auto& [r, l] : pairs) {
    expected[index_of(p, r)] = index_of(p, l);
    expected[index_of(p, l)] = index_of(p, r);
  }
  EXPECT_EQ(s.partner, expected);
  const std::vector<std::pair<int, int>> across = {{index_of(p, "rThigh"), index_of(p, "lThigh")},
                                                   {index_of(p, "rShldr"), index_of(p, "lShldr")}};
  EXPECT_EQ(body_across_pairs(p), across);
  // Without thighs and upper arms: buttocks and collars.
  JointProfile no_limbs = p;
  for (const char* n : {"rThigh", "lThigh", "rShldr", "lShldr"}) no_limbs.joint_names[index_of(p, n)] += "X";
  const std::vector<std::pair<int, int>> fallback = {{index_of(p, "rButtock"), index_of(p, "lButtock")},
                                                     {index_of(p, "rCollar"), index_of(p, "lCollar")}};
  EXPECT_EQ(body_across_pairs(no_limbs), fallback);
}

// The augmentation's mirror map, the facing turn's pairs and the rig mapper agree with the table.
TEST(Sides, MirroringFacingAndTheMapperUseTheSameTable) {
  const JointProfile p = cmu_aclstm_22_names();
  const std::vector<int> partner = side_partners(p).partner;
  auto mirror = mirror_map(p);
  ASSERT_TRUE(mirror) << mirror.message();
  EXPECT_EQ(*mirror, partner);
  EXPECT_EQ(across_pairs(p).right_left, body_across_pairs(p));
  // The synthetic body under other names ("mixamorig:rHand"), and the same with every side name
  // swapped: the mapper finds for each profile joint what it found for its partner.
  Clip named = synthetic_clip(4);
  Clip swapped = named;
  for (size_t j = 0; j < named.skeleton.joints.size(); ++j) {
    const std::string n = named.skeleton.joints[j].name, m = mirrored_name(n);
    named.skeleton.joints[j].name = "mixamorig:" + n;
    swapped.skeleton.joints[j].name = "mixamorig:" + (m.empty() ? n : m);
  }
  const RigMapping a = map_rig(named, p, cmu_aclstm_22_aliases());
  const RigMapping b = map_rig(swapped, p, cmu_aclstm_22_aliases());
  ASSERT_TRUE(a.usable()) << mapping_error(a, p, "named");
  ASSERT_TRUE(b.usable()) << mapping_error(b, p, "swapped");
  EXPECT_FALSE(a.by_name());
  for (int k = 0; k < p.joint_count(); ++k) EXPECT_EQ(b.skeleton_joint[k], a.skeleton_joint[partner[k]]) << p.joint_names[k];
}

}  // namespace
}  // namespace inbetween
