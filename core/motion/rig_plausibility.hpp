// Whether a rig mapping looks like a body: the upper arms, forearms, thighs and shins it gives,
// against the body's height and left against right. A mapping one joint too high or onto the
// wrong chain gives bones of the wrong length; what is odd is a warning, what is clearly wrong
// keeps the model from using the rig. Not for: finding the mapping (rig_mapping.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/motion/profile.hpp"
#include "core/motion/rig_mapping.hpp"
#include "core/motion/skeleton.hpp"

namespace inbetween {

// Bone length / body height (rig_space.hpp chain_height: head to hip plus hip to toe tip along
// the bones). The model's own rig, CMU's other exporters, Mixamo-, Rokoko-, SMPL-, Xsens- and
// Bandai Namco's rigs lie between 0.11 and 0.29 (tests/core/test_rig.cpp prints them).
inline constexpr double kLimbWarnMin = 0.10, kLimbWarnMax = 0.35;     // outside: a warning
inline constexpr double kLimbRefuseMin = 0.04, kLimbRefuseMax = 0.60;  // outside: refused
// The longer of a left/right pair of bones / the shorter one.
inline constexpr double kSidesWarnRatio = 1.25;    // above: a warning
inline constexpr double kSidesRefuseRatio = 2.0;   // above: refused

// One checked bone of a mapping: profile joint `k` (rForeArm for the right upper arm) and its
// profile parent, the distance of their file joints in frame 0 (file units).
struct LimbBone {
  int k = -1, parent = -1;
  std::string what;  // "right upper arm"
  double length = 0;
};

// The upper arms, forearms, thighs and shins of `m` (profile joints with base word forearm, hand,
// shin, foot and a side, each with its profile parent) whose two joints are mapped to file joints.
// Empty when the clip has no frames.
std::vector<LimbBone> limb_bones(const Clip& clip, const JointProfile& p, const RigMapping& m);

// Appends to m.warnings what is odd and to m.problems what is clearly wrong, each naming the
// profile joints and the file joints ("right upper arm rShldr → rForeArm (shoulder.R →
// upper_arm.R) is 3 % of the body height, 10–35 % expected"). Bones against the height only
// when the mapping gives a height.
void check_limb_proportions(const Clip& clip, const JointProfile& p, RigMapping& m);

}  // namespace inbetween
