// Tests of other exporters' rigs: position channels (hand-built fixtures), joint-name reading,
// the mapping onto the profile (every file of ../shared/data/bvh-zoo against the facts of its
// SOURCES.md, the structural fallback on renamed joints, user mapping files, a partial rig), the
// units and up-axis guesses, retargeting and the fit back to channels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>

#include "core/motion/bvh.hpp"
#include "core/clip_transition.hpp"
#include "core/data/dataset.hpp"
#include "core/motion/kinematics.hpp"
#include "core/io/model_file.hpp"
#include "core/motion/profile.hpp"
#include "core/motion/retarget.hpp"
#include "core/motion/rig_mapping.hpp"
#include "core/motion/rig_names.hpp"
#include "core/motion/rig_plausibility.hpp"
#include "core/motion/rig_space.hpp"
#include "core/transition.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr float kPositionTol = 1e-4f;     // FK of hand-built fixtures (float output)
constexpr double kRetargetTol_cm = 1e-3;  // the model's own rig through to_model: unchanged
// Fitting a clip's own motion back, mean over mapped joints: joints between mapped ones (spine
// joints between hip and chest) start from slerped rotations, so the hip's best-fitting turn
// cannot put all three of its targets exactly where they were.
constexpr double kFitTol_cm = 0.5;
constexpr double kBoneTol_cm = 1e-3;      // to_model: bones take the model's length

Eigen::Vector3f at(const JointPositions& p, int row, int joint) { return p.block<1, 3>(row, 3 * joint).transpose(); }

Clip parse(const std::string& text) {
  auto c = parse_bvh(text, "fixture.bvh");
  EXPECT_TRUE(c) << (c ? "" : c.message());
  return c ? *c : Clip{};
}

// Six channels on every joint whose position values equal the OFFSETs (as exporters that key
// every joint's translation write them): bones keep their OFFSET length instead of doubling.
TEST(PositionChannels, SixChannelsOnEveryJointReplaceTheOffsets) {
  const Clip c = parse(R"(HIERARCHY
ROOT hip
{
  OFFSET 0 95 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT thigh
  {
    OFFSET 10 -5 0
    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -40 0
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.033333
0 95 0 0 0 0 10 -5 0 0 0 0
)");
  const JointPositions p = forward_kinematics(c);
  // Root OFFSET (0, 95, 0) equals frame 0's root position: the body stands at 95, not 190.
  EXPECT_LT((at(p, 0, 0) - Eigen::Vector3f(0, 95, 0)).norm(), kPositionTol);
  EXPECT_LT((at(p, 0, 1) - Eigen::Vector3f(10, 90, 0)).norm(), kPositionTol);
  EXPECT_LT((at(p, 0, 2) - Eigen::Vector3f(10, 50, 0)).norm(), kPositionTol);
}

// A joint with only some of the three position channels: the others keep OFFSET's values.
TEST(PositionChannels, MissingAxesKeepTheOffset) {
  const Clip c = parse(R"(HIERARCHY
ROOT root
{
  OFFSET 1 2 3
  CHANNELS 2 Yposition Zrotation
  End Site
  {
    OFFSET 0 0 1
  }
}
MOTION
Frames: 1
Frame Time: 0.1
7 0
)");
  const JointPositions p = forward_kinematics(c);
  EXPECT_LT((at(p, 0, 0) - Eigen::Vector3f(1, 7, 3)).norm(), kPositionTol);  // y from the channel, x z from OFFSET
  EXPECT_LT((at(p, 0, 1) - Eigen::Vector3f(1, 7, 4)).norm(), kPositionTol);
}

// MakeHuman writes position channels that stay 0 on every non-root joint: read as "no extra
// translation" (added to OFFSET) with a warning, not as translations that collapse every bone.
TEST(PositionChannels, ChannelsThatAreZeroInEveryFrameAddToTheOffset) {
  std::vector<std::string> warnings;
  auto c = parse_bvh(R"(HIERARCHY
ROOT root
{
  OFFSET 0 90 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT thigh
  {
    OFFSET 10 -5 0
    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -40 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.033333
0 90 0 0 0 0 0 0 0 0 0 0
0 91 0 0 0 0 0.000001 0 0 0 0 0
)", "makehuman-like.bvh", &warnings);
  ASSERT_TRUE(c) << c.message();
  EXPECT_FALSE(c->skeleton.joints[0].position_channels_add);  // the root's are its translation
  EXPECT_TRUE(c->skeleton.joints[1].position_channels_add);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("makehuman-like.bvh: 1 joints (thigh, ...) have position channels that are 0"), std::string::npos)
      << warnings[0];
  const JointPositions p = forward_kinematics(*c);
  EXPECT_LT((at(p, 1, 1) - Eigen::Vector3f(10, 86, 0)).norm(), kPositionTol);
}

TEST(JointWords, SidesAndBasesOfTheUsualNamingSchemes) {
  struct Case {
    const char* name;
    Side side;
    const char* base;
  };
  const Case cases[] = {
      {"LeftUpLeg", Side::kLeft, "upleg"},      {"mixamorig:RightForeArm", Side::kRight, "forearm"},
      {"Bip01 L Thigh", Side::kLeft, "thigh"},  {"upperleg01.L", Side::kLeft, "upperleg"},
      {"lShldr", Side::kLeft, "shldr"},         {"rFoot_end", Side::kRight, "footend"},
      {"Left_hip", Side::kLeft, "hip"},         {"Shoulder_R", Side::kRight, "shoulder"},
      {"LHipJoint", Side::kLeft, "hipjoint"},   {"lhand", Side::kLeft, "hand"},
      {"lowerback", Side::kNone, "lowerback"},  {"Spine2", Side::kNone, "spine"},
      {"RightHand_End", Side::kRight, "handend"}, {"DEF-thigh.R", Side::kRight, "thigh"},
      {"joint_Root", Side::kNone, "jointroot"}, {"hip", Side::kNone, "hip"},
  };
  for (const Case& c : cases) {
    const JointWords w = joint_words(c.name);
    EXPECT_EQ(w.side, c.side) << c.name;
    EXPECT_EQ(w.base, c.base) << c.name;
  }
}

TEST(RigMapping, EmbeddedAliasesParseAndBadAliasFilesAreRefused) {
  EXPECT_EQ(cmu_aclstm_22_aliases().profile, "cmu-aclstm-22");
  EXPECT_NE(cmu_aclstm_22_aliases().find("shldr"), nullptr);
  auto bad = parse_joint_aliases(R"({"profile": "p", "aliases": {"hand": ["Hand"]}})", "a.json");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("a.json: aliases.hand"), std::string::npos) << bad.message();
}

// Facts of ../shared/data/bvh-zoo/SOURCES.md (read from the files' headers, not from our code):
// joints + End Sites, frames, fps, unit and up axis, and a few joints a person picked by hand.
struct ZooFacts {
  const char* file;
  int joints, end_sites, frames;
  double fps;
  const char* unit;  // "" = unclear in SOURCES.md
  const char* up;
  std::map<std::string, std::string> picked;  // profile joint → file joint ("" = virtual)
};

const std::vector<ZooFacts>& zoo_facts() {
  static const std::vector<ZooFacts> facts = {
      {"makehuman_tpose.bvh", 173, 49, 1, 24, "dm", "Z", {{"hip", "root"}, {"rThigh", "upperleg01.R"}, {"lHand", "wrist.L"}}},
      {"mocapbank_biovision_crlf.bvh", 19, 5, 455, 30, "cm", "Y",
       {{"chest", "Chest2"}, {"lCollar", "LeftCollar"}, {"lShldr", "LeftShoulder"}, {"rThigh", "RightHip"}}},
      {"pymo_walk_120fps.bvh", 23, 7, 1064, 120, "in", "Y", {{"neck", ""}, {"rShldr", "RightArm"}, {"rCollar", "RightShoulder"}}},
      {"cmu_cgspeed_mixed_eol.bvh", 31, 7, 278, 120, "cmu-asf", "Y",
       {{"lButtock", "LHipJoint"}, {"rButtock", "RHipJoint"}, {"lThigh", "LeftUpLeg"}, {"chest", "Spine1"}, {"neck", "Neck1"},
        {"head", "Head"}, {"lCollar", "LeftShoulder"}, {"rCollar", "RightShoulder"}}},
      {"cmu_amc2bvh_jumping_jacks.bvh", 31, 7, 125, 30, "cmu-asf", "Y",
       {{"lThigh", "LeftHip"}, {"lShin", "LeftKnee"}, {"lHand", "LeftWrist"}, {"rForeArm", "RightElbow"}}},
      {"animdrawings_dab_zup.bvh", 27, 7, 339, 30, "", "Z", {{"chest", "Spine3"}, {"rHand", "RightHand"}}},
      {"rokoko_dance_100fps.bvh", 60, 13, 1007, 100, "cm", "Y",
       {{"rShldr", "RightArm"}, {"rCollar", "RightShoulder"}, {"chest", "Spine2"}, {"rButtock", ""}}},
      {"video2bvh_zup_mm.bvh", 22, 5, 900, 30, "mm", "Z", {{"head", "Neck1"}, {"lThigh", "LeftUpLeg"}}},
      {"momask_smpl24_cm.bvh", 24, 5, 720, 60, "cm", "Y",
       {{"hip", "Pelvis"}, {"rFoot", "Right_ankle"}, {"rFoot_end", "Right_foot_end"}, {"lCollar", "Left_collar"}}},
      {"momask_template22_m.bvh", 22, 5, 720, 60, "m", "Y", {{"rFoot", "RightFoot"}, {"rShldr", "RightArm"}}},
      {"sl_poser_walk_noindent.bvh", 51, 13, 36, 33.333, "cm", "Y", {{"lShldr", "lShldr"}, {"lThigh", "lThigh"}, {"chest", "chest"}}},
      {"xsens_mvn_tpose.bvh", 23, 5, 9, 60, "cm", "Y", {{"chest", "Chest4"}, {"rShin", "RightKnee"}, {"rFoot_end", "RightToe_end"}}},
      {"bvhio_rotonly_root_m.bvh", 22, 5, 194, 30, "m", "Y", {{"hip", "Hips"}, {"rShldr", "UpperArm_R"}, {"rCollar", "Shoulder_R"}}},
  };
  return facts;
}

int index_of(const JointProfile& p, const std::string& name) {
  for (int k = 0; k < p.joint_count(); ++k)
    if (p.joint_names[k] == name) return k;
  return -1;
}

TEST(RigMapping, EveryZooFileLoadsMapsAndGuessesItsUnitsAndAxes) {
  INBETWEEN_REQUIRE_ZOO();
  const JointProfile profile = cmu_aclstm_22_names();
  for (const ZooFacts& f : zoo_facts()) {
    auto clip = read_bvh(test::zoo_dir() / f.file);
    ASSERT_TRUE(clip) << clip.message();
    int joints = 0, ends = 0;
    for (const Joint& j : clip->skeleton.joints) (j.end_site ? ends : joints) += 1;
    EXPECT_EQ(joints, f.joints) << f.file;
    EXPECT_EQ(ends, f.end_sites) << f.file;
    EXPECT_EQ(clip->frame_count(), f.frames) << f.file;
    EXPECT_NEAR(clip->fps(), f.fps, 0.01) << f.file;
    const RigMapping m = map_rig(*clip, profile, cmu_aclstm_22_aliases());
    EXPECT_TRUE(m.usable()) << f.file << ": " << mapping_error(m, profile, f.file);
    for (const auto& [pj, fj] : f.picked) {
      const int k = index_of(profile, pj);
      ASSERT_GE(k, 0) << pj;
      const int j = m.skeleton_joint[k];
      EXPECT_EQ(j >= 0 ? clip->skeleton.joints[j].name : std::string(), fj) << f.file << ": " << pj;
    }
    const JointPositions positions = forward_kinematics(*clip);
    auto space = rig_space(*clip, positions, profile, m);
    ASSERT_TRUE(space) << space.message();
    if (*f.unit) {
      EXPECT_STREQ(space->unit.name, f.unit) << f.file << " height " << space->height;
    }
    EXPECT_EQ(space->up.name(), f.up) << f.file;
  }
}

TEST(RigMapping, TheModelsOwnRigMapsByName) {
  INBETWEEN_REQUIRE_DATA();
  auto clip = read_bvh(test::data_dir() / "martial" / "03.bvh");
  ASSERT_TRUE(clip) << clip.message();
  const JointProfile profile = cmu_aclstm_22_names();
  const RigMapping m = map_rig(*clip, profile, cmu_aclstm_22_aliases());
  EXPECT_TRUE(m.by_name());
  auto old = map_profile(clip->skeleton, profile, "03.bvh");
  ASSERT_TRUE(old);
  EXPECT_EQ(m.skeleton_joint, old->skeleton_joint);
}

// Names carry nothing: every joint renamed "j<index>". The structural fallback must find the same
// legs and arms (and tell left from right by the pose) as the names did.
TEST(RigMapping, StructuralFallbackFindsTheLimbsOfARenamedRig) {
  INBETWEEN_REQUIRE_ZOO();
  const JointProfile profile = cmu_aclstm_22_names();
  for (const char* file : {"momask_template22_m.bvh", "mocapbank_biovision_crlf.bvh", "rokoko_dance_100fps.bvh"}) {
    auto clip = read_bvh(test::zoo_dir() / file);
    ASSERT_TRUE(clip) << clip.message();
    const RigMapping named = map_rig(*clip, profile, cmu_aclstm_22_aliases());
    Clip renamed = *clip;
    for (size_t j = 0; j < renamed.skeleton.joints.size(); ++j) {
    char name[24];  // (not "j" + std::to_string(j): GCC 12 reports a false -Wrestrict there)
    std::snprintf(name, sizeof name, "j%zu", j);
    renamed.skeleton.joints[j].name = name;
  }
    const RigMapping found = map_rig(renamed, profile, cmu_aclstm_22_aliases());
    for (const char* pj : {"hip", "chest", "rThigh", "rShin", "rFoot", "lThigh", "lShin", "lFoot", "rForeArm", "rHand",
                           "lForeArm", "lHand"}) {
      const int k = index_of(profile, pj);
      EXPECT_EQ(found.skeleton_joint[k], named.skeleton_joint[k]) << file << ": " << pj;
      EXPECT_EQ(found.how[k], MappedBy::kStructure) << file << ": " << pj;
    }
  }
}

TEST(RigMapping, AUserMappingWinsAndItsMistakesNameTheFile) {
  INBETWEEN_REQUIRE_ZOO();
  auto clip = read_bvh(test::zoo_dir() / "momask_template22_m.bvh");
  ASSERT_TRUE(clip);
  const JointProfile profile = cmu_aclstm_22_names();
  auto user = parse_user_mapping(R"({"profile": "cmu-aclstm-22", "joints": {"rHand": "RightHand", "rCollar": null}})", "my.json");
  ASSERT_TRUE(user) << user.message();
  const RigMapping m = map_rig(*clip, profile, cmu_aclstm_22_aliases(), &*user);
  EXPECT_TRUE(m.usable()) << mapping_error(m, profile, "template");
  EXPECT_EQ(clip->skeleton.joints[m.skeleton_joint[index_of(profile, "rHand")]].name, "RightHand");
  EXPECT_EQ(m.how[index_of(profile, "rHand")], MappedBy::kUser);
  EXPECT_EQ(m.how[index_of(profile, "rCollar")], MappedBy::kVirtual);
  // The user's choice wins even when it is wrong, and the proportions check says so: the right
  // arm one joint too high makes its "upper arm" the collar bone, far shorter than the left one.
  auto too_high = parse_user_mapping(R"({"joints": {"rHand": "RightForeArm", "rForeArm": "RightArm",
                                         "rShldr": "RightShoulder", "rCollar": null}})", "high.json");
  ASSERT_TRUE(too_high) << too_high.message();
  const RigMapping h = map_rig(*clip, profile, cmu_aclstm_22_aliases(), &*too_high);
  EXPECT_EQ(clip->skeleton.joints[h.skeleton_joint[index_of(profile, "rHand")]].name, "RightForeArm");
  EXPECT_EQ(h.how[index_of(profile, "rHand")], MappedBy::kUser);
  ASSERT_FALSE(h.usable());
  const std::string high = mapping_error(h, profile, "template.bvh");
  EXPECT_NE(high.find("implausible mapping"), std::string::npos) << high;
  EXPECT_NE(high.find("rShldr → rForeArm (RightShoulder → RightArm)"), std::string::npos) << high;
  auto wrong = parse_user_mapping(R"({"joints": {"rHand": "NoSuchJoint", "tail": "Hips"}})", "my.json");
  ASSERT_TRUE(wrong);
  const RigMapping w = map_rig(*clip, profile, cmu_aclstm_22_aliases(), &*wrong);
  ASSERT_FALSE(w.usable());
  const std::string msg = mapping_error(w, profile, "template.bvh");
  EXPECT_NE(msg.find("my.json: rHand → NoSuchJoint: no joint NoSuchJoint"), std::string::npos) << msg;
  EXPECT_NE(msg.find("my.json: tail is not a joint of profile cmu-aclstm-22"), std::string::npos) << msg;
  auto not_json = parse_user_mapping("{\"joints\": [", "bad.json");
  ASSERT_FALSE(not_json);
  EXPECT_EQ(not_json.message().rfind("bad.json: ", 0), 0u) << not_json.message();
  // The saved form reads back to the same mapping.
  auto again = parse_user_mapping(format_user_mapping(m, clip->skeleton, profile), "saved.json");
  ASSERT_TRUE(again) << again.message();
  EXPECT_EQ(map_rig(*clip, profile, cmu_aclstm_22_aliases(), &*again).skeleton_joint, m.skeleton_joint);
}

// An upper body only: still read and described; the model's message names every missing joint.
TEST(RigMapping, APartialRigNamesWhatIsMissing) {
  const Clip c = parse(R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 100 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 20 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT Neck
    {
      OFFSET 0 25 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT Head
      {
        OFFSET 0 8 0
        CHANNELS 3 Zrotation Xrotation Yrotation
        End Site
        {
          OFFSET 0 10 0
        }
      }
    }
    JOINT LeftArm
    {
      OFFSET 15 22 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT LeftForeArm
      {
        OFFSET 28 0 0
        CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT LeftHand
        {
          OFFSET 25 0 0
          CHANNELS 3 Zrotation Xrotation Yrotation
          End Site
          {
            OFFSET 8 0 0
          }
        }
      }
    }
    JOINT RightArm
    {
      OFFSET -15 22 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT RightForeArm
      {
        OFFSET -28 0 0
        CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT RightHand
        {
          OFFSET -25 0 0
          CHANNELS 3 Zrotation Xrotation Yrotation
          End Site
          {
            OFFSET -8 0 0
          }
        }
      }
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.033333
0 100 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
)");
  const JointProfile profile = cmu_aclstm_22_names();
  const RigMapping m = map_rig(c, profile, cmu_aclstm_22_aliases());
  ASSERT_FALSE(m.usable());
  EXPECT_EQ(mapping_error(m, profile, "upper.bvh"),
            "skeleton of upper.bvh does not fit profile cmu-aclstm-22: no joint for rButtock, rThigh, rShin, rFoot, "
            "rFoot_end, lButtock, lThigh, lShin, lFoot, lFoot_end");
  EXPECT_EQ(c.skeleton.joints[m.skeleton_joint[index_of(profile, "lHand")]].name, "LeftHand");
}

// The joints of one naming scheme, for a body of the usual shape (Y up, cm, T-pose).
struct SchemeNames {
  const char* scheme;
  std::string root, pelvis;  // pelvis: "" when the legs hang from the root
  std::vector<std::string> spine;  // root → chest, the last one holds neck and collars
  std::string neck, head;
  std::string collar[2], upper[2], twist[2], fore[2], hand[2];  // [0] right, [1] left; twist may be ""
  std::string thigh[2], shin[2], foot[2], toe[2];
};

// A BVH of that body: the hierarchy with End Sites and 2 frames of rest pose.
std::string scheme_bvh(const SchemeNames& n) {
  std::string out = "HIERARCHY\n";
  int channels = 0;
  struct Node { std::string name; Eigen::Vector3f offset; std::vector<Node> kids; };
  auto chain = [](std::vector<std::pair<std::string, Eigen::Vector3f>> joints) {
    Node top{joints.back().first, joints.back().second, {}};
    for (int i = static_cast<int>(joints.size()) - 2; i >= 0; --i) {
      if (joints[i].first.empty()) continue;
      top = Node{joints[i].first, joints[i].second, {top}};
    }
    return top;
  };
  std::vector<Node> legs, arms;
  for (int s = 0; s < 2; ++s) {
    const float x = s == 1 ? 1.0f : -1.0f;  // left is +x when the body faces +z
    legs.push_back(chain({{n.thigh[s], {x * 9, -6, 0}}, {n.shin[s], {0, -42, 0}}, {n.foot[s], {0, -40, 0}}, {n.toe[s], {0, -6, 12}}}));
    arms.push_back(chain({{n.collar[s], {x * 3, 12, 0}}, {n.upper[s], {x * 14, 0, 0}}, {n.twist[s], {x * 14, 0, 0}},
                          {n.fore[s], {x * (n.twist[s].empty() ? 28.0f : 14.0f), 0, 0}}, {n.hand[s], {x * 25, 0, 0}}}));
  }
  Node chest{n.spine.back(), {0, 10, 0}, {chain({{n.neck, {0, 14, 0}}, {n.head, {0, 10, 0}}}), arms[0], arms[1]}};
  Node spine = chest;
  for (int i = static_cast<int>(n.spine.size()) - 2; i >= 0; --i) spine = Node{n.spine[i], {0, 10, 0}, {spine}};
  Node root{n.root, {0, 0, 0}, {}};
  if (n.pelvis.empty()) root.kids = {legs[0], legs[1], spine};
  else root.kids = {Node{n.pelvis, {0, -2, 0}, legs}, spine};
  std::function<void(const Node&, int)> write = [&](const Node& j, int depth) {
    const std::string in(2 * depth, ' ');
    out += in + (depth == 0 ? "ROOT " : "JOINT ") + j.name + "\n" + in + "{\n";
    out += in + "  OFFSET " + std::to_string(j.offset.x()) + " " + std::to_string(j.offset.y()) + " " + std::to_string(j.offset.z()) + "\n";
    out += in + (depth == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n" : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    channels += depth == 0 ? 6 : 3;
    for (const Node& k : j.kids) write(k, depth + 1);
    if (j.kids.empty()) out += in + "  End Site\n" + in + "  {\n" + in + "    OFFSET 0 4 0\n" + in + "  }\n";
    out += in + "}\n";
  };
  write(root, 0);
  out += "MOTION\nFrames: 2\nFrame Time: 0.033333\n";
  for (int f = 0; f < 2; ++f) {
    out += std::to_string(f) + " 98 0";
    for (int c = 3; c < channels; ++c) out += " 0";
    out += "\n";
  }
  return out;
}

// The naming schemes animators bring that bvh-zoo has no file of (Mixamo, Unreal, 3ds Max Biped,
// LAFAN1, Blender Rigify's deform and metarig bones, DAZ Genesis) map by name onto the right
// joints; the DAZ body renamed to nothing still maps by structure although its legs hang from a
// pelvis below the root, beside the spine.
TEST(RigMapping, TheUsualNamingSchemesMapByName) {
  const JointProfile profile = cmu_aclstm_22_names();
  const std::vector<SchemeNames> schemes = {
      {"mixamo", "mixamorig:Hips", "", {"mixamorig:Spine", "mixamorig:Spine1", "mixamorig:Spine2"}, "mixamorig:Neck", "mixamorig:Head",
       {"mixamorig:RightShoulder", "mixamorig:LeftShoulder"}, {"mixamorig:RightArm", "mixamorig:LeftArm"}, {"", ""},
       {"mixamorig:RightForeArm", "mixamorig:LeftForeArm"}, {"mixamorig:RightHand", "mixamorig:LeftHand"},
       {"mixamorig:RightUpLeg", "mixamorig:LeftUpLeg"}, {"mixamorig:RightLeg", "mixamorig:LeftLeg"},
       {"mixamorig:RightFoot", "mixamorig:LeftFoot"}, {"mixamorig:RightToeBase", "mixamorig:LeftToeBase"}},
      {"unreal", "pelvis", "", {"spine_01", "spine_02", "spine_03"}, "neck_01", "head", {"clavicle_r", "clavicle_l"},
       {"upperarm_r", "upperarm_l"}, {"upperarm_twist_01_r", "upperarm_twist_01_l"}, {"lowerarm_r", "lowerarm_l"}, {"hand_r", "hand_l"},
       {"thigh_r", "thigh_l"}, {"calf_r", "calf_l"}, {"foot_r", "foot_l"}, {"ball_r", "ball_l"}},
      {"biped", "Bip01", "Bip01 Pelvis", {"Bip01 Spine", "Bip01 Spine1", "Bip01 Spine2"}, "Bip01 Neck", "Bip01 Head",
       {"Bip01 R Clavicle", "Bip01 L Clavicle"}, {"Bip01 R UpperArm", "Bip01 L UpperArm"}, {"", ""},
       {"Bip01 R Forearm", "Bip01 L Forearm"}, {"Bip01 R Hand", "Bip01 L Hand"}, {"Bip01 R Thigh", "Bip01 L Thigh"},
       {"Bip01 R Calf", "Bip01 L Calf"}, {"Bip01 R Foot", "Bip01 L Foot"}, {"Bip01 R Toe0", "Bip01 L Toe0"}},
      {"lafan1", "Hips", "", {"Spine", "Spine1", "Spine2"}, "Neck", "Head", {"RightShoulder", "LeftShoulder"},
       {"RightArm", "LeftArm"}, {"", ""}, {"RightForeArm", "LeftForeArm"}, {"RightHand", "LeftHand"},
       {"RightUpLeg", "LeftUpLeg"}, {"RightLeg", "LeftLeg"}, {"RightFoot", "LeftFoot"}, {"RightToe", "LeftToe"}},
      {"rigify-def", "DEF-spine", "", {"DEF-spine.001", "DEF-spine.002", "DEF-spine.003"}, "DEF-spine.004", "DEF-spine.006",
       {"DEF-shoulder.R", "DEF-shoulder.L"}, {"DEF-upper_arm.R", "DEF-upper_arm.L"}, {"", ""}, {"DEF-forearm.R", "DEF-forearm.L"},
       {"DEF-hand.R", "DEF-hand.L"}, {"DEF-thigh.R", "DEF-thigh.L"}, {"DEF-shin.R", "DEF-shin.L"}, {"DEF-foot.R", "DEF-foot.L"},
       {"DEF-toe.R", "DEF-toe.L"}},
      {"rigify-metarig", "hips", "", {"spine", "chest", "upper_chest"}, "neck", "head", {"shoulder.R", "shoulder.L"},
       {"upper_arm.R", "upper_arm.L"}, {"", ""}, {"forearm.R", "forearm.L"}, {"hand.R", "hand.L"}, {"thigh.R", "thigh.L"},
       {"shin.R", "shin.L"}, {"foot.R", "foot.L"}, {"toe.R", "toe.L"}},
      {"daz-genesis", "hip", "pelvis", {"abdomenLower", "abdomenUpper", "chestLower", "chestUpper"}, "neckLower", "head",
       {"rCollar", "lCollar"}, {"rShldrBend", "lShldrBend"}, {"rShldrTwist", "lShldrTwist"}, {"rForearmBend", "lForearmBend"},
       {"rHand", "lHand"}, {"rThighBend", "lThighBend"}, {"rShin", "lShin"}, {"rFoot", "lFoot"}, {"rToe", "lToe"}},
  };
  for (const SchemeNames& n : schemes) {
    const Clip c = parse(scheme_bvh(n));
    const RigMapping m = map_rig(c, profile, cmu_aclstm_22_aliases());
    ASSERT_TRUE(m.usable()) << n.scheme << ": " << mapping_error(m, profile, n.scheme);
    auto name_of = [&](const char* pj) {
      const int j = m.skeleton_joint[index_of(profile, pj)];
      return j < 0 ? std::string("(none)") : c.skeleton.joints[j].name;
    };
    const std::pair<const char*, std::string> expect[] = {
        {"hip", n.root}, {"head", n.head}, {"rShldr", n.upper[0]}, {"lShldr", n.upper[1]}, {"rForeArm", n.fore[0]},
        {"lForeArm", n.fore[1]}, {"rHand", n.hand[0]}, {"lHand", n.hand[1]}, {"rThigh", n.thigh[0]}, {"lThigh", n.thigh[1]},
        {"rShin", n.shin[0]}, {"lShin", n.shin[1]}, {"rFoot", n.foot[0]}, {"lFoot", n.foot[1]}, {"chest", n.spine.back()},
        {"rCollar", n.collar[0]}, {"lCollar", n.collar[1]}};
    for (const auto& [pj, file] : expect) EXPECT_EQ(name_of(pj), file) << n.scheme << ": " << pj;
    for (const char* pj : {"rThigh", "lShin", "rForeArm", "lHand"}) EXPECT_NE(m.how[index_of(profile, pj)], MappedBy::kStructure) << n.scheme << ": " << pj;
    // One joint cannot be both buttocks: a pelvis shared by the legs leaves them virtual.
    const int rb = m.skeleton_joint[index_of(profile, "rButtock")], lb = m.skeleton_joint[index_of(profile, "lButtock")];
    EXPECT_TRUE(rb < 0 || rb != lb) << n.scheme << ": both buttocks on " << c.skeleton.joints[rb].name;
  }
  // The DAZ body with every joint renamed: found by structure, the same limbs.
  const SchemeNames& daz = schemes.back();
  Clip named = parse(scheme_bvh(daz));
  Clip renamed = named;
  for (size_t j = 0; j < renamed.skeleton.joints.size(); ++j) {
    char name[24];  // (not "j" + std::to_string(j): GCC 12 reports a false -Wrestrict there)
    std::snprintf(name, sizeof name, "j%zu", j);
    renamed.skeleton.joints[j].name = name;
  }
  const RigMapping by_name = map_rig(named, profile, cmu_aclstm_22_aliases());
  const RigMapping found = map_rig(renamed, profile, cmu_aclstm_22_aliases());
  ASSERT_TRUE(found.usable()) << mapping_error(found, profile, "renamed daz");
  for (const char* pj : {"hip", "rThigh", "rShin", "rFoot", "lThigh", "lShin", "lFoot", "rHand", "lHand", "chest"}) {
    const int k = index_of(profile, pj);
    EXPECT_EQ(found.skeleton_joint[k], by_name.skeleton_joint[k]) << pj;
    EXPECT_EQ(found.how[k], MappedBy::kStructure) << pj;
  }
}

// A hand-built rig for the mapping tests: joints with OFFSETs (cm, Y up, facing +Z, left = +x)
// and 3 rotation channels (ZXY), the root 6; a leaf gets an End Site at `end_cm`.
struct FixtureJoint {
  std::string name;
  Eigen::Vector3d offset_cm;
  std::vector<FixtureJoint> kids;
  Eigen::Vector3d end_cm = Eigen::Vector3d(0, 5, 0);
};

// BVH text of the rig at 30 fps: frame f holds the root at (0, 100, 0) and the rotations
// `pose(f, joint name)` (degrees about Z, X, Y).
std::string fixture_bvh(const FixtureJoint& root, int frames,
                        const std::function<Eigen::Vector3d(int, const std::string&)>& pose) {
  std::string out = "HIERARCHY\n";
  std::vector<std::string> order;  // joints with channels, file order
  auto num = [](double v) { return std::to_string(v); };
  std::function<void(const FixtureJoint&, int)> write = [&](const FixtureJoint& j, int depth) {
    const std::string in(2 * depth, ' ');
    out += in + (depth == 0 ? "ROOT " : "JOINT ") + j.name + "\n" + in + "{\n";
    out += in + "  OFFSET " + num(j.offset_cm.x()) + " " + num(j.offset_cm.y()) + " " + num(j.offset_cm.z()) + "\n";
    out += in + (depth == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                            : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    order.push_back(j.name);
    for (const FixtureJoint& k : j.kids) write(k, depth + 1);
    if (j.kids.empty())
      out += in + "  End Site\n" + in + "  {\n" + in + "    OFFSET " + num(j.end_cm.x()) + " " + num(j.end_cm.y()) + " " +
             num(j.end_cm.z()) + "\n" + in + "  }\n";
    out += in + "}\n";
  };
  write(root, 0);
  out += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.0333333\n";
  for (int f = 0; f < frames; ++f) {
    out += "0 100 0";
    for (const std::string& name : order) {
      const Eigen::Vector3d r = pose(f, name);
      for (int i = 0; i < 3; ++i) out.append(" ").append(num(r[i]));  // (not " " + num(): GCC 12's false -Wstringop-overflow)
    }
    out += "\n";
  }
  return out;
}

// A leg of three bones ending in an End Site at the toe tip; x = ±1 for left/right.
FixtureJoint fixture_leg(const std::string& thigh, const std::string& shin, const std::string& foot, double x) {
  FixtureJoint f{foot, {0, -40, 0}, {}, {0, -6, 12}};
  return {thigh, {x * 9, -6, 0}, {{shin, {0, -42, 0}, {f}}}};
}

// Blender's Rigify metarig exported without hand bones: spine → pelvis.L/.R (leaves), thighs and
// spine.001 (the chest) → spine.002 (neck) → spine.003 (head), and shoulder → upper_arm → forearm,
// whose End Site is the wrist (forearm.R_end).
FixtureJoint rigify_no_hands(double forearm_cm = 25) {
  auto arm = [&](const std::string& side, double x) {
    FixtureJoint forearm{"forearm." + side, {x * 28, 0, 0}, {}, {x * forearm_cm, 0, 0}};
    FixtureJoint upper{"upper_arm." + side, {x * 15, 0, 0}, {forearm}};
    return FixtureJoint{"shoulder." + side, {x * 3, 12, 0}, {upper}};
  };
  FixtureJoint head{"spine.003", {0, 10, 0}, {}, {0, 12, 0}};
  FixtureJoint chest{"spine.001", {0, 30, 0}, {{"spine.002", {0, 14, 0}, {head}}, arm("R", -1), arm("L", 1)}};
  return {"spine", {0, 0, 0},
          {{"pelvis.L", {3, 2, 2}, {}, {4, -4, 6}}, {"pelvis.R", {-3, 2, 2}, {}, {-4, -4, 6}},
           fixture_leg("thigh.R", "shin.R", "foot.R", -1), fixture_leg("thigh.L", "shin.L", "foot.L", 1), chest}};
}

// Frame f of the Rigify fixture: the right elbow bends by 6° a frame about the vertical, the right
// upper arm swings down by 3° a frame, the whole body turns by 4° a frame.
Eigen::Vector3d rigify_motion(int f, const std::string& joint) {
  if (joint == "forearm.R") return {0, 0, 6.0 * f};
  if (joint == "upper_arm.R") return {3.0 * f, 0, 0};
  if (joint == "spine") return {0, 0, 4.0 * f};
  return Eigen::Vector3d::Zero();
}

std::string name_of(const Clip& c, const RigMapping& m, const JointProfile& p, const char* profile_joint) {
  const int j = m.skeleton_joint[index_of(p, profile_joint)];
  return j < 0 ? std::string("(none)") : c.skeleton.joints[j].name;
}

// Arms that end in End Sites: the collar is Rigify's shoulder bone, the upper arm its upper_arm,
// and the End Site past the forearm stands for the hand, by names and by structure alike.
TEST(RigMapping, AnArmThatEndsInAnEndSiteHasItsHandThere) {
  const JointProfile profile = cmu_aclstm_22_names();
  const Clip c = parse(fixture_bvh(rigify_no_hands(), 2, rigify_motion));
  const RigMapping m = map_rig(c, profile, cmu_aclstm_22_aliases());
  EXPECT_TRUE(m.usable()) << mapping_error(m, profile, "rigify");
  EXPECT_EQ(m.count(MappedBy::kMissing), 0);
  const std::pair<const char*, const char*> expect[] = {
      {"rCollar", "shoulder.R"}, {"rShldr", "upper_arm.R"}, {"rForeArm", "forearm.R"}, {"rHand", "forearm.R_end"},
      {"lCollar", "shoulder.L"}, {"lShldr", "upper_arm.L"}, {"lForeArm", "forearm.L"}, {"lHand", "forearm.L_end"},
      {"chest", "spine.001"},    {"hip", "spine"},          {"rThigh", "thigh.R"},     {"rFoot", "foot.R"},
      {"rFoot_end", "foot.R_end"}};
  for (const auto& [pj, file] : expect) EXPECT_EQ(name_of(c, m, profile, pj), file) << pj;
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  // Saved as a mapping file (the End Site by its name, forearm.R_end), it reads back the same.
  auto saved = parse_user_mapping(format_user_mapping(m, c.skeleton, profile), "saved.json");
  ASSERT_TRUE(saved) << saved.message();
  EXPECT_EQ(map_rig(c, profile, cmu_aclstm_22_aliases(), &*saved).skeleton_joint, m.skeleton_joint);
  // The same rig with every joint renamed: the structural fallback finds the same arms.
  Clip renamed = c;
  for (size_t j = 0; j < renamed.skeleton.joints.size(); ++j) {
    char name[24];
    std::snprintf(name, sizeof name, "j%zu", j);
    renamed.skeleton.joints[j].name = name;
  }
  const RigMapping s = map_rig(renamed, profile, cmu_aclstm_22_aliases());
  EXPECT_TRUE(s.usable()) << mapping_error(s, profile, "renamed rigify");
  for (const char* pj : {"rCollar", "rShldr", "rForeArm", "rHand", "lCollar", "lShldr", "lForeArm", "lHand"})
    EXPECT_EQ(s.skeleton_joint[index_of(profile, pj)], m.skeleton_joint[index_of(profile, pj)]) << pj;
}

// The proportions check on the same rig with shorter forearms (the body 160 cm along its bones):
// 13 cm (8 %) is odd but used, 3 cm (2 %) is refused, each naming the joints.
TEST(RigMapping, LimbsOfAnUnusualLengthWarnAndClearlyWrongOnesAreRefused) {
  const JointProfile profile = cmu_aclstm_22_names();
  const Clip odd = parse(fixture_bvh(rigify_no_hands(13), 1, rigify_motion));
  const RigMapping w = map_rig(odd, profile, cmu_aclstm_22_aliases());
  EXPECT_TRUE(w.usable()) << mapping_error(w, profile, "odd");
  ASSERT_EQ(w.warnings.size(), 2u);
  EXPECT_EQ(w.warnings[0], "right forearm rForeArm → rHand (forearm.R → forearm.R_end) is 8 % of the body height, 10 %–35 % expected");
  const Clip wrong = parse(fixture_bvh(rigify_no_hands(3), 1, rigify_motion));
  const RigMapping r = map_rig(wrong, profile, cmu_aclstm_22_aliases());
  ASSERT_FALSE(r.usable());
  EXPECT_EQ(r.problems.front(),
            "implausible mapping: right forearm rForeArm → rHand (forearm.R → forearm.R_end) is 2 % of the body height, "
            "10 %–35 % expected");
}

// End to end through the rig: the model sees its hand where the forearm ends (the End Site),
// and the transition generated back onto the rig puts that End Site where the model's hand is.
TEST(Retarget, AnEndSiteStandingForTheHandIsWhereTheModelsHandGoes) {
  auto model = load_model(std::filesystem::path(INBETWEEN_SOURCE_DIR) / "assets/models/martial-30.safetensors");
  ASSERT_TRUE(model) << model.message();
  const JointProfile& profile = model->info.profile;
  const Clip c = parse(fixture_bvh(rigify_no_hands(), 12, rigify_motion));
  const JointPositions all = forward_kinematics(c);
  const RigMapping m = map_rig(c, profile, cmu_aclstm_22_aliases());
  auto space = rig_space(c, all, profile, m);
  ASSERT_TRUE(space);
  auto r = make_retarget(c, profile, m, *space);
  ASSERT_TRUE(r) << r.message();
  const int elbow = c.skeleton.find("forearm.R"), wrist = c.skeleton.find("forearm.R_end");
  const int fore = index_of(profile, "rForeArm"), hand = index_of(profile, "rHand");
  // The model's forearm bone along the file's elbow → wrist, every frame (the elbow bends 66°).
  constexpr float kDirectionTol = 1e-4f;  // 1 − cos of the angle between the directions
  const JointPositions view = to_model(*r, all);
  for (int f = 0; f < c.frame_count(); ++f) {
    const Eigen::Vector3f model_bone = (at(view, f, hand) - at(view, f, fore)).normalized();
    const Eigen::Vector3f file_bone = (at(all, f, wrist) - at(all, f, elbow)).normalized();
    EXPECT_GT(model_bone.dot(r->axes * file_bone), 1 - kDirectionTol) << "frame " << f;
  }
  // Generated through the rig: the fitted motion's End Site follows the model's hand.
  TransitionGenerator gen(*model);
  auto t = clip_transition(c, all, &*r, &gen, &model->info, 2, 2 + model_span_frames(c.fps(), model->info));
  ASSERT_TRUE(t) << t.message();
  ASSERT_TRUE(t->has_model);
  constexpr double kHandFitTol_cm = 0.5;  // the fit's mean distance over the mapped joints
  EXPECT_LT(t->artn_fit_cm, kHandFitTol_cm);
  // The fit back onto the rig, with the model's view of the clip's own frames as the generated
  // motion: the End Site points from the elbow where the model's forearm points.
  const int start = 2, end = 9, n = end - start + 1;
  const JointPositions targets = from_model(*r, view.middleRows(start, n));
  Clip fitted = c;
  fitted.channels.middleRows(start, n) = fit_channels(c, *r, start, end, targets);
  const JointPositions played = forward_kinematics(fitted);
  for (int row = 0; row < n; ++row) {
    const Eigen::Vector3f want = (at(targets, row, hand) - at(targets, row, fore)).normalized();
    const Eigen::Vector3f got = (at(played, start + row, wrist) - at(played, start + row, elbow)).normalized();
    EXPECT_GT(got.dot(want), 1 - kDirectionTol) << "row " << row;
  }
}

// CMU's cgspeed names: collars, buttocks and the first neck joint have zero OFFSETs. They map by
// name all the same; of Neck (on the chest) and Neck1 (halfway to the head) the one nearer where
// the model's neck sits wins; and a body turned half round is retargeted turned half round.
FixtureJoint cgspeed_body() {
  auto arm = [](const std::string& side, double x) {
    FixtureJoint hand{side + "Hand", {x * 25, 0, 0}, {}, {x * 8, 0, 0}};
    FixtureJoint fore{side + "ForeArm", {x * 28, 0, 0}, {hand}};
    return FixtureJoint{side + "Shoulder", {0, 0, 0}, {{side + "Arm", {x * 17, 8, 0}, {fore}}}};
  };
  auto leg = [](const std::string& side, const char* letter, double x) {
    FixtureJoint toe{side + "ToeBase", {0, -2, 12}, {}, {0, 0, 5}};
    FixtureJoint foot{side + "Foot", {0, -40, 0}, {toe}};
    FixtureJoint shin{side + "Leg", {0, -42, 0}, {foot}};
    return FixtureJoint{std::string(letter) + "HipJoint", {0, 0, 0}, {{side + "UpLeg", {x * 9, -8, 0}, {shin}}}};
  };
  FixtureJoint head{"Head", {0, 9, 0}, {}, {0, 10, 0}};
  FixtureJoint spine1{"Spine1", {0, 20, 0}, {{"Neck", {0, 0, 0}, {{"Neck1", {0, 9, 0}, {head}}}}, arm("Left", 1), arm("Right", -1)}};
  FixtureJoint lower{"LowerBack", {0, 0, 0}, {{"Spine", {0, 15, 0}, {spine1}}}};
  return {"Hips", {0, 0, 0}, {leg("Left", "L", 1), leg("Right", "R", -1), lower}};
}

TEST(RigMapping, ZeroLengthCollarsButtocksAndNecksMapByName) {
  const JointProfile names = cmu_aclstm_22_names();
  const Clip c = parse(fixture_bvh(cgspeed_body(), 2, [](int f, const std::string& j) {
    return j == "Hips" ? Eigen::Vector3d(0, 0, 180.0 * f) : Eigen::Vector3d::Zero();
  }));
  const RigMapping m = map_rig(c, names, cmu_aclstm_22_aliases());
  EXPECT_TRUE(m.usable()) << mapping_error(m, names, "cgspeed");
  const std::pair<const char*, const char*> expect[] = {
      {"neck", "Neck1"},       {"head", "Head"},           {"chest", "Spine1"},      {"lCollar", "LeftShoulder"},
      {"rCollar", "RightShoulder"}, {"lButtock", "LHipJoint"}, {"rButtock", "RHipJoint"}, {"lShldr", "LeftArm"}};
  for (const auto& [pj, file] : expect) {
    EXPECT_EQ(name_of(c, m, names, pj), file) << pj;
    EXPECT_EQ(m.how[index_of(names, pj)], MappedBy::kAlias) << pj;
  }
  // Frame 1 is frame 0 turned 180° about the vertical through the hip: so is the model's view.
  auto model = load_model(std::filesystem::path(INBETWEEN_SOURCE_DIR) / "assets/models/martial-30.safetensors");
  ASSERT_TRUE(model) << model.message();
  const JointProfile& profile = model->info.profile;
  const JointPositions all = forward_kinematics(c);
  const RigMapping mm = map_rig(c, profile, cmu_aclstm_22_aliases());
  auto space = rig_space(c, all, profile, mm);
  ASSERT_TRUE(space);
  auto r = make_retarget(c, profile, mm, *space);
  ASSERT_TRUE(r) << r.message();
  const JointPositions view = to_model(*r, all);
  const Eigen::Matrix3f half_turn = Eigen::AngleAxisf(3.14159265f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  constexpr float kTurnTol_cm = 1e-3f;  // float FK and retargeting of a body 169 cm tall
  for (int k = 0; k < profile.joint_count(); ++k) {
    const Eigen::Vector3f want = half_turn * (at(view, 0, k) - at(view, 0, 0));
    EXPECT_LT((at(view, 1, k) - at(view, 1, 0) - want).norm(), kTurnTol_cm) << profile.joint_names[k];
  }
}

// A partial rig of the model's own names (Second Life's hip, abdomen, chest, neck, head and no
// limbs): what it has maps by name, and only what it lacks is missing.
TEST(RigMapping, APartialRigOfTheModelsNamesMapsWhatItHas) {
  FixtureJoint head{"head", {0, 9, 0}, {}, {0, 10, 0}};
  const FixtureJoint sl{"hip", {0, 0, 0}, {{"abdomen", {0, 12, 0}, {{"chest", {0, 20, 0}, {{"neck", {0, 22, 0}, {head}}}}}}}};
  const Clip c = parse(fixture_bvh(sl, 2, [](int, const std::string&) { return Eigen::Vector3d::Zero(); }));
  const JointProfile profile = cmu_aclstm_22_names();
  const RigMapping m = map_rig(c, profile, cmu_aclstm_22_aliases());
  ASSERT_FALSE(m.usable());
  for (const char* pj : {"hip", "chest", "neck", "head"}) {
    EXPECT_EQ(name_of(c, m, profile, pj), pj);
    EXPECT_EQ(m.how[index_of(profile, pj)], MappedBy::kName) << pj;
  }
  EXPECT_EQ(mapping_error(m, profile, "sl.bvh"),
            "skeleton of sl.bvh does not fit profile cmu-aclstm-22: no joint for rCollar, rShldr, rForeArm, rHand, "
            "lCollar, lShldr, lForeArm, lHand, rButtock, rThigh, rShin, rFoot, rFoot_end, lButtock, lThigh, lShin, "
            "lFoot, lFoot_end");
}

// Every real rig maps with limbs of a body's proportions: no warning. Prints each bone's
// fraction of the body height and the largest left/right ratio (the thresholds' evidence).
TEST(RigMapping, RealRigsHaveLimbsOfABodysProportions) {
  INBETWEEN_REQUIRE_ZOO();
  INBETWEEN_REQUIRE_DATA();
  std::vector<std::filesystem::path> files = {test::data_dir() / "standard.bvh", test::data_dir() / "martial" / "03.bvh"};
  for (const ZooFacts& f : zoo_facts()) files.push_back(test::zoo_dir() / f.file);
  if (std::filesystem::exists(test::bandai_dir() / "dataset-2_raise-up-both-hands_active_001.bvh"))
    files.push_back(test::bandai_dir() / "dataset-2_raise-up-both-hands_active_001.bvh");
  const JointProfile profile = cmu_aclstm_22_names();
  for (const auto& file : files) {
    auto clip = read_bvh(file);
    ASSERT_TRUE(clip) << clip.message();
    const RigMapping m = map_rig(*clip, profile, cmu_aclstm_22_aliases());
    EXPECT_TRUE(m.usable()) << mapping_error(m, profile, file.filename().string());
    EXPECT_TRUE(m.warnings.empty()) << file.filename() << ": " << m.warnings.front();
    const double height = chain_height(clip->skeleton, profile, m);
    std::string line;
    double worst_sides = 1;
    const std::vector<LimbBone> bones = limb_bones(*clip, profile, m);
    for (const LimbBone& b : bones) {
      char text[64];
      std::snprintf(text, sizeof text, " %s %.3f", profile.joint_names[b.k].c_str(), b.length / height);
      line += text;
      for (const LimbBone& o : bones)
        if (o.k != b.k && o.what.substr(o.what.find(' ')) == b.what.substr(b.what.find(' ')))
          worst_sides = std::max(worst_sides, b.length / o.length);
    }
    std::printf("%s: bone / height%s; left/right up to %.3f\n", file.filename().string().c_str(), line.c_str(), worst_sides);
  }
}

// The model's own rig goes through to_model unchanged (scale 1, Y up, same bone lengths).
TEST(Retarget, TheModelsOwnRigIsUnchanged) {
  INBETWEEN_REQUIRE_DATA();
  const std::filesystem::path file = test::data_dir() / "martial" / "03.bvh";
  auto profile = profile_for_clips({file}, cmu_aclstm_22_names());
  ASSERT_TRUE(profile) << profile.message();
  auto clip = read_bvh(file);
  ASSERT_TRUE(clip);
  const JointPositions all = forward_kinematics(*clip).topRows(200);
  const RigMapping m = map_rig(*clip, *profile, cmu_aclstm_22_aliases());
  auto space = rig_space(*clip, all, *profile, m);
  ASSERT_TRUE(space);
  auto r = make_retarget(*clip, *profile, m, *space);
  ASSERT_TRUE(r) << r.message();
  EXPECT_NEAR(r->scale, 1.0f, 1e-5f);
  auto mp = map_profile(clip->skeleton, *profile, "03.bvh");
  ASSERT_TRUE(mp);
  EXPECT_LT((to_model(*r, all) - select_joints(all, *mp)).cwiseAbs().maxCoeff(), kRetargetTol_cm);
}

// A Z-up rig in millimetres: the model sees it Y up, on the model's bone lengths.
TEST(Retarget, AZUpMillimetreRigStandsUpOnTheModelsBones) {
  INBETWEEN_REQUIRE_ZOO();
  INBETWEEN_REQUIRE_DATA();
  auto profile = profile_for_clips({test::data_dir() / "martial" / "03.bvh"}, cmu_aclstm_22_names());
  ASSERT_TRUE(profile);
  auto clip = read_bvh(test::zoo_dir() / "video2bvh_zup_mm.bvh");
  ASSERT_TRUE(clip);
  const JointPositions all = forward_kinematics(*clip);
  const RigMapping m = map_rig(*clip, *profile, cmu_aclstm_22_aliases());
  auto space = rig_space(*clip, all, *profile, m);
  ASSERT_TRUE(space);
  auto r = make_retarget(*clip, *profile, m, *space);
  ASSERT_TRUE(r) << r.message();
  const JointPositions x = to_model(*r, all.topRows(50));
  const int head = index_of(*profile, "head");
  for (int f = 0; f < x.rows(); ++f) {
    EXPECT_GT(x(f, 3 * head + 1) - x(f, 1), 40.0f) << "frame " << f;  // head above hip by about 60 cm
    for (int k = 1; k < profile->joint_count(); ++k)
      EXPECT_NEAR((at(x, f, k) - at(x, f, profile->parents[k])).norm(), profile->rest_offsets_cm.row(k).norm(), kBoneTol_cm);
  }
  // Back to the file: the hip where it was (mm, Z up).
  const JointPositions back = from_model(*r, x);
  EXPECT_LT((at(back, 0, 0) - at(all, 0, m.skeleton_joint[0])).norm(), 1e-2f);
}

// Fitting a clip's own motion as the target: the keys are its rows bit for bit and the fitted
// channels reproduce the mapped joints (the fit is exact for a rigid motion of the same rig).
TEST(Retarget, FittingAClipsOwnMotionReproducesIt) {
  INBETWEEN_REQUIRE_ZOO();
  const JointProfile profile = cmu_aclstm_22_names();
  for (const char* file : {"momask_template22_m.bvh", "bvhio_rotonly_root_m.bvh", "sl_poser_walk_noindent.bvh"}) {
    auto clip = read_bvh(test::zoo_dir() / file);
    ASSERT_TRUE(clip);
    const JointPositions all = forward_kinematics(*clip);
    const RigMapping m = map_rig(*clip, profile, cmu_aclstm_22_aliases());
    auto space = rig_space(*clip, all, profile, m);
    ASSERT_TRUE(space);
    Retarget r;
    r.profile = profile;
    r.mapping = m;
    r.space = *space;
    const int start = 5, end = 20, n = end - start + 1;
    JointPositions targets = JointPositions::Zero(n, profile.feature_dim());
    for (int t = 0; t < n; ++t)
      for (int k = 0; k < profile.joint_count(); ++k)
        if (m.skeleton_joint[k] >= 0) targets.block<1, 3>(t, 3 * k) = all.block<1, 3>(start + t, 3 * m.skeleton_joint[k]);
    const ChannelMatrix channels = fit_channels(*clip, r, start, end, targets);
    EXPECT_EQ(channels.row(0), clip->channels.row(start)) << file;
    EXPECT_EQ(channels.row(n - 1), clip->channels.row(end)) << file;
    Clip fitted = *clip;
    fitted.channels = channels;
    const double cm = space->unit.cm;
    const double fit_cm = mean_target_distance(r, forward_kinematics(fitted), targets) * cm;
    std::printf("%s: fitted mapped joints %.3f cm from the clip's own motion (mean, frames %d-%d)\n", file, fit_cm, start, end);
    EXPECT_LT(fit_cm, kFitTol_cm) << file;
  }
}

// INTER and HERMITE on a whole foreign skeleton start and end on the keys; ARTN and ARTN+ come
// back on the clip's own skeleton with the keys as given.
TEST(ClipTransition, EveryMethodKeepsTheKeysOnAForeignSkeleton) {
  INBETWEEN_REQUIRE_ZOO();
  auto clip = read_bvh(test::zoo_dir() / "pymo_walk_120fps.bvh");
  ASSERT_TRUE(clip);
  const JointPositions all = forward_kinematics(*clip);
  const JointProfile profile = cmu_aclstm_22_names();
  const RigMapping m = map_rig(*clip, profile, cmu_aclstm_22_aliases());
  auto t = clip_transition(*clip, all, nullptr, nullptr, nullptr, 100, 129);
  ASSERT_TRUE(t) << t.message();
  for (const JointPositions* p : {&t->inter, &t->hermite}) {
    EXPECT_EQ(p->row(0), all.row(100));
    EXPECT_EQ(p->row(29), all.row(129));
  }
  // With the shipped model: the keys are the clip's frames, the fit follows the generated motion.
  auto model = load_model(std::filesystem::path(INBETWEEN_SOURCE_DIR) / "assets/models/martial-30.safetensors");
  ASSERT_TRUE(model) << model.message();
  auto space = rig_space(*clip, all, model->info.profile, m);
  ASSERT_TRUE(space);
  auto r = make_retarget(*clip, model->info.profile, m, *space);
  ASSERT_TRUE(r) << r.message();
  TransitionGenerator gen(*model);
  auto g = clip_transition(*clip, all, &*r, &gen, &model->info, 100, 129);
  ASSERT_TRUE(g) << g.message();
  ASSERT_TRUE(g->has_model);
  for (const JointPositions* p : {&g->artn, &g->artn_plus}) {
    EXPECT_EQ(p->row(0), all.row(100));
    EXPECT_EQ(p->row(29), all.row(129));
    EXPECT_GT((p->row(15) - t->inter.row(15)).cwiseAbs().maxCoeff(), 0.0f);  // the network did something
  }
  EXPECT_LT(g->artn_fit_cm, 1.0);
  EXPECT_NEAR(g->time_stretch, 1.0, 1e-9);  // 29 frames of a 120 fps clip = the model's span
  auto bad = clip_transition(*clip, all, nullptr, nullptr, nullptr, 1060, 1070);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("frames 0 … 1063"), std::string::npos) << bad.message();
}

// Left stays left on a foreign skeleton, checked against the body itself, not the names: (a) in
// what the model sees (to_model of frame 0) the model's left shoulder and thigh lie on the body's
// geometric left, up × forward with up = chest − hip and forward = where the toes point, on every
// zoo rig the model can use; (b) through the whole transition (keys → network → fit back onto the
// clip's skeleton), the generated left hand is nearer the capture's left hand than its right.
TEST(ClipTransition, LeftStaysLeftOnForeignSkeletons) {
  INBETWEEN_REQUIRE_ZOO();
  auto model = load_model(std::filesystem::path(INBETWEEN_SOURCE_DIR) / "assets/models/general.safetensors");
  ASSERT_TRUE(model) << model.message();
  const JointProfile& profile = model->info.profile;
  auto k = [&](const char* name) { return static_cast<int>(std::find(profile.joint_names.begin(), profile.joint_names.end(), name) - profile.joint_names.begin()); };
  auto at = [](const JointPositions& p, Eigen::Index row, int j) { return Eigen::Vector3f(p.block<1, 3>(row, 3 * j).transpose()); };
  int checked = 0;
  for (const ZooFacts& f : zoo_facts()) {
    auto clip = read_bvh(test::zoo_dir() / f.file);
    ASSERT_TRUE(clip) << clip.message();
    const JointPositions all = forward_kinematics(*clip);
    const RigMapping m = map_rig(*clip, profile, cmu_aclstm_22_aliases());
    if (!m.usable()) continue;
    auto space = rig_space(*clip, all, profile, m);
    ASSERT_TRUE(space) << space.message();
    auto r = make_retarget(*clip, profile, m, *space);
    ASSERT_TRUE(r) << f.file << ": " << r.message();
    const JointPositions mp = to_model(*r, all.topRows(1));
    const Eigen::Vector3f up = at(mp, 0, k("chest")) - at(mp, 0, k("hip"));
    Eigen::Vector3f forward = (at(mp, 0, k("lFoot_end")) - at(mp, 0, k("lFoot"))) + (at(mp, 0, k("rFoot_end")) - at(mp, 0, k("rFoot")));
    forward.y() = 0;
    const Eigen::Vector3f left = up.cross(forward).normalized();
    EXPECT_GT((at(mp, 0, k("lShldr")) - at(mp, 0, k("rShldr"))).dot(left), 0.0f) << f.file << ": the shoulders are swapped";
    EXPECT_GT((at(mp, 0, k("lThigh")) - at(mp, 0, k("rThigh"))).dot(left), 0.0f) << f.file << ": the thighs are swapped";
    ++checked;
  }
  EXPECT_GE(checked, 8) << "too few zoo rigs the model can use";

  auto clip = read_bvh(test::zoo_dir() / "pymo_walk_120fps.bvh");
  ASSERT_TRUE(clip);
  const JointPositions all = forward_kinematics(*clip);
  const RigMapping m = map_rig(*clip, profile, cmu_aclstm_22_aliases());
  auto space = rig_space(*clip, all, profile, m);
  ASSERT_TRUE(space);
  auto r = make_retarget(*clip, profile, m, *space);
  ASSERT_TRUE(r) << r.message();
  TransitionGenerator gen(*model);
  auto t = clip_transition(*clip, all, &*r, &gen, &model->info, 100, 220);  // 1 s at 120 fps
  ASSERT_TRUE(t) << t.message();
  const int lh = m.skeleton_joint[k("lHand")], rh = m.skeleton_joint[k("rHand")];
  ASSERT_GE(lh, 0);
  ASSERT_GE(rh, 0);
  for (int row : {30, 60, 90}) {
    const Eigen::Vector3f gen_left = at(t->artn_plus, row, lh);
    EXPECT_LT((gen_left - at(t->truth, row, lh)).norm(), (gen_left - at(t->truth, row, rh)).norm())
        << "row " << row << ": the generated left hand is on the capture's right";
  }
}

// Export: the fitted channels spliced into the clip and written as BVH read back with every
// frame outside the transition unchanged, the keys bit for bit, and FK of the transition equal
// to what clip_transition drew.
TEST(ClipTransition, SplicedExportReadsBackWithTheClipUnchangedOutsideTheTransition) {
  INBETWEEN_REQUIRE_ZOO();
  auto model = load_model(std::filesystem::path(INBETWEEN_SOURCE_DIR) / "assets/models/martial-30.safetensors");
  ASSERT_TRUE(model) << model.message();
  for (const char* file : {"pymo_walk_120fps.bvh", "cmu_amc2bvh_jumping_jacks.bvh"}) {
    auto clip = read_bvh(test::zoo_dir() / file);
    ASSERT_TRUE(clip);
    const JointPositions all = forward_kinematics(*clip);
    const RigMapping m = map_rig(*clip, model->info.profile, cmu_aclstm_22_aliases());
    auto space = rig_space(*clip, all, model->info.profile, m);
    ASSERT_TRUE(space);
    auto r = make_retarget(*clip, model->info.profile, m, *space);
    ASSERT_TRUE(r) << r.message();
    TransitionGenerator gen(*model);
    const int start = 40, end = start + model_span_frames(clip->fps(), model->info);
    auto t = clip_transition(*clip, all, &*r, &gen, &model->info, start, end);
    ASSERT_TRUE(t) << t.message();
    Clip spliced = *clip;
    spliced.channels.middleRows(start, t->artn_plus_channels.rows()) = t->artn_plus_channels;
    auto back = parse_bvh(format_bvh(spliced), "spliced.bvh");
    ASSERT_TRUE(back) << back.message();
    ASSERT_EQ(back->frame_count(), clip->frame_count());
    EXPECT_EQ(back->channels.topRows(start + 1), clip->channels.topRows(start + 1)) << file;
    EXPECT_EQ(back->channels.bottomRows(clip->frame_count() - end), clip->channels.bottomRows(clip->frame_count() - end)) << file;
    const JointPositions read = forward_kinematics(*back).middleRows(start, end - start + 1);
    EXPECT_LT((read - t->artn_plus).cwiseAbs().maxCoeff(), 1e-3f) << file;
    // The jump at the keys, printed for both files. Definition 3 gives the root's velocity only,
    // so a limb moving fast at a key kinks there with every method (INTER too: the 30 fps jumping
    // jacks' hands). Asserted where the motion is smooth (PyMO's walk, start key): a fit that
    // flipped the chest (PyMO's collars are parallel) made it 7.8 in/frame against 0.62.
    const JointPositions played = forward_kinematics(*back);
    const double elsewhere = max_velocity_change(played, start, end);
    if (std::string(file) == "pymo_walk_120fps.bvh") {
      EXPECT_LE(velocity_change(played, start), elsewhere) << file;
    }
    std::printf("%s: velocity change at the keys %.4f, %.4f; elsewhere up to %.4f (file units/frame)\n", file,
                velocity_change(played, start), velocity_change(played, end), elsewhere);
  }
}

}  // namespace
}  // namespace inbetween
