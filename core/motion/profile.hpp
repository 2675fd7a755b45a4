// Joint profiles: which joints of a skeleton the model sees (paper §5: J = 22, 66 coordinates).
// A profile is data (names, parents, rest offsets) saved inside every model file, so a skeleton
// can be posed and drawn without any BVH. Not for: reading files or kinematics.
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <string>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "core/result.hpp"
#include "core/motion/skeleton.hpp"

namespace inbetween {

struct JointProfile {
  std::string name;                     // "cmu-aclstm-22"
  std::vector<std::string> joint_names;  // J names, parent-before-child; [0] is the root
  std::vector<int> parents;              // J entries, index into joint_names, -1 for the root
  // Rest offset of each profile joint from its profile parent (cm), (J, 3); the root's row is 0.
  Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> rest_offsets_cm;
  int joint_count() const { return static_cast<int>(joint_names.size()); }
  int feature_dim() const { return 3 * joint_count(); }
};

// Where each profile joint sits in a particular skeleton.
struct ProfileMapping {
  std::vector<int> skeleton_joint;  // J entries: index into Skeleton::joints
};

// The 22 body joints of the CMU acLSTM skeleton (../shared/data/cmu-aclstm/standard.bvh).
// Names and parents only; rest offsets are filled by profile_from_skeleton().
JointProfile cmu_aclstm_22_names();

// A profile declared as a list of joint names of `s`: parents are the nearest listed ancestor,
// rest offsets come from the skeleton's rest pose. Errors name the missing joint.
Result<JointProfile> profile_from_skeleton(const Skeleton& s, const std::vector<std::string>& joint_names,
                                           const std::string& profile_name);

// Maps a profile onto a skeleton by joint name; errors name every joint that is missing
// or whose parent differs ("skeleton of clip.bvh does not fit profile cmu-aclstm-22: ...").
Result<ProfileMapping> map_profile(const Skeleton& s, const JointProfile& p, const std::string& source);

// Positions (frames, 3J) cm laid out with the profile's own bone lengths: from the root down
// (parent before child), each joint at its parent plus |rest offset| along the motion's own
// parent → joint direction (a bone of rest length 0, or of no direction, keeps the motion's own
// offset). The root's path is kept; rows 0 and frames − 1 (the keys, posed on the skeleton) are
// returned bit for bit. What the studio's profile panes draw: the skeleton's lengths, as export.
JointPositions with_profile_bone_lengths(const JointProfile& profile, const JointPositions& motion);

// Keeps the profile's joints of all-joint positions: (frames, 3 * skeleton joints) -> (frames, 3J).
JointPositions select_joints(const JointPositions& all, const ProfileMapping& m);

}  // namespace inbetween
