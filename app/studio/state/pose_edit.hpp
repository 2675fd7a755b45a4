// Pose editing on key poses stored as global joint positions (3J, cm): forward kinematics on the
// model's profile skeleton. Rotating a joint turns its subtree about it (bone lengths kept),
// mirroring swaps the profile's r*/l* joints, the rest pose is FK of the rest offsets.
// Not for: undo (history.hpp) or picking (picking.hpp).
#pragma once
#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <Eigen/Geometry>
#include <vector>

#include "core/motion/profile.hpp"

namespace inbetween::studio {

using KeyPose = Eigen::RowVectorXf;  // (3J) global positions, cm, Y up

inline Eigen::Vector3f joint_position(const KeyPose& pose, int joint) {
  return pose.segment<3>(3 * joint).transpose();
}
inline void set_joint_position(KeyPose& pose, int joint, const Eigen::Vector3f& p) {
  pose.segment<3>(3 * joint) = p.transpose();
}

// True when `joint` is `ancestor` or below it in the profile.
bool is_in_subtree(const JointProfile& profile, int joint, int ancestor);

// Rotates every joint strictly below `joint` about the joint's position by `rotation`
// (global frame). The root's subtree is the whole body (a turn about the hip).
void rotate_subtree(const JointProfile& profile, KeyPose& pose, int joint, const Eigen::Quaternionf& rotation);

// Moves the whole pose by `delta_cm`.
void translate_pose(KeyPose& pose, const Eigen::Vector3f& delta_cm);

// FK of the rest offsets with the root at `root_cm`.
KeyPose rest_pose(const JointProfile& profile, const Eigen::Vector3f& root_cm);

// The index of each joint's mirror partner (core/motion/sides.hpp side_partners: rX <-> lX,
// RightX <-> LeftX); a joint without one maps to itself.
std::vector<int> mirror_partners(const JointProfile& profile);

// The body's left direction in the horizontal plane: the sum of left − right over the body's
// across pairs (core/motion/sides.hpp body_across_pairs: thighs and upper arms, the pairs the
// model's facing turn uses), else +X; unit length.
Eigen::Vector3f body_left(const JointProfile& profile, const KeyPose& pose);

// Mirror left/right: reflect through the vertical plane through the root whose normal is the body's
// left direction, then swap r*/l* partners, so the pose stays where it is and faces the same way.
void mirror_pose(const JointProfile& profile, KeyPose& pose);

// How many profile joints hang directly below `joint` (0: a leaf of the profile, whose rotation
// moves no joint the model sees).
int child_count(const JointProfile& profile, int joint);

// The rotation that turns `joint`'s rest frame into the pose, as positions show it (global frame):
// the best fit (Kabsch) of the rest offsets of its children onto their offsets in the pose; with
// one child (or children in a line) the shortest turn of that bone, so a twist about it reads as
// none. Identity for a leaf.
Eigen::Quaternionf rotation_from_rest(const JointProfile& profile, const KeyPose& pose, int joint);

// `joint`'s rotation relative to its parent's (both from rotation_from_rest): what a BVH channel
// triple of the joint would hold.
Eigen::Quaternionf local_rotation(const JointProfile& profile, const KeyPose& pose, int joint);

// Euler angles in the BVH channel order of the CMU skeletons, "Zrotation Xrotation Yrotation":
// R = Rz(z) · Rx(x) · Ry(y), degrees (z, x, y), x in [−90, 90].
Eigen::Vector3f euler_zxy_deg(const Eigen::Quaternionf& rotation);
Eigen::Quaternionf from_euler_zxy_deg(const Eigen::Vector3f& zxy_deg);

// Turns `joint`'s subtree about the joint so that its local_rotation becomes `local`.
void set_local_rotation(const JointProfile& profile, KeyPose& pose, int joint, const Eigen::Quaternionf& local);

// Largest |bone length − rest length| over the profile's bones (cm): 0 for FK-edited rest poses.
float max_bone_length_change_cm(const JointProfile& profile, const KeyPose& pose, const KeyPose& reference);

}  // namespace inbetween::studio
