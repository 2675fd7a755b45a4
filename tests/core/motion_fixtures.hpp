// Small hand-built skeletons shared by the core tests (kinematics, SLERP, the field's metrics):
// a BVH joint from its parts, and an 11-joint profile whose joints have one, two or three
// children. Not for: real data (test_support.hpp finds ../shared/data).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/motion/profile.hpp"
#include "core/motion/skeleton.hpp"

namespace inbetween::test {

inline Joint make_joint(const std::string& name, int parent, Eigen::Vector3d offset_cm, std::vector<Channel> channels,
                        int first_channel, bool end_site = false) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.offset_cm = offset_cm;
  j.channels = std::move(channels);
  j.first_channel = first_channel;
  j.end_site = end_site;
  return j;
}

// hip (root) with spine and two legs (three coplanar child bones: a best-fit rotation of rank 2),
// spine → chest with neck and two collars (three independent bones: rank 3), one-child chains
// below, leaves at the ends. Offsets in cm.
inline JointProfile eleven_joint_profile() {
  JointProfile p;
  p.name = "test-11";
  p.joint_names = {"hip", "spine", "chest", "neck", "head", "lcollar", "rcollar", "lleg", "lfoot", "rleg", "rfoot"};
  p.parents = {-1, 0, 1, 2, 3, 2, 2, 0, 7, 0, 9};
  p.rest_offsets_cm.resize(11, 3);
  p.rest_offsets_cm << 0, 0, 0,  0, 10, 0,  0, 12, 1,  0, 6, 0,  0, 9, 0,  8, 3, -1,  -8, 3, -1,
                       9, -4, 0,  0, -40, 2,  -9, -4, 0,  0, -40, 2;
  return p;
}

}  // namespace inbetween::test
