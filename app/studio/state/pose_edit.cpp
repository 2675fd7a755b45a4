// Pose editing as forward kinematics on global positions (see pose_edit.hpp).
#include "app/studio/state/pose_edit.hpp"

#include <algorithm>
#include <cmath>

namespace inbetween::studio {

bool is_in_subtree(const JointProfile& profile, int joint, int ancestor) {
  for (int j = joint; j >= 0; j = profile.parents[j])
    if (j == ancestor) return true;
  return false;
}

void rotate_subtree(const JointProfile& profile, KeyPose& pose, int joint, const Eigen::Quaternionf& rotation) {
  const Eigen::Vector3f pivot = joint_position(pose, joint);
  const Eigen::Matrix3f r = rotation.normalized().toRotationMatrix();
  for (int j = 0; j < profile.joint_count(); ++j) {
    if (j == joint || !is_in_subtree(profile, j, joint)) continue;
    set_joint_position(pose, j, pivot + r * (joint_position(pose, j) - pivot));
  }
}

void translate_pose(KeyPose& pose, const Eigen::Vector3f& delta_cm) {
  for (Eigen::Index j = 0; j < pose.size() / 3; ++j) pose.segment<3>(3 * j) += delta_cm.transpose();
}

KeyPose rest_pose(const JointProfile& profile, const Eigen::Vector3f& root_cm) {
  KeyPose pose(profile.feature_dim());
  for (int j = 0; j < profile.joint_count(); ++j) {
    const int p = profile.parents[j];
    const Eigen::Vector3f offset = profile.rest_offsets_cm.row(j).transpose();
    set_joint_position(pose, j, p < 0 ? root_cm : Eigen::Vector3f(joint_position(pose, p) + offset));
  }
  return pose;
}

std::vector<int> mirror_partners(const JointProfile& profile) {
  std::vector<int> partner(profile.joint_count());
  for (int j = 0; j < profile.joint_count(); ++j) {
    partner[j] = j;
    std::string name = profile.joint_names[j];
    if (name.size() < 2 || (name[0] != 'r' && name[0] != 'l')) continue;
    name[0] = name[0] == 'r' ? 'l' : 'r';
    auto it = std::find(profile.joint_names.begin(), profile.joint_names.end(), name);
    if (it != profile.joint_names.end()) partner[j] = static_cast<int>(it - profile.joint_names.begin());
  }
  return partner;
}

Eigen::Vector3f body_left(const JointProfile& profile, const KeyPose& pose) {
  auto find = [&](const char* name) {
    auto it = std::find(profile.joint_names.begin(), profile.joint_names.end(), name);
    return it == profile.joint_names.end() ? -1 : static_cast<int>(it - profile.joint_names.begin());
  };
  const char* pairs[][2] = {{"rButtock", "lButtock"}, {"rThigh", "lThigh"}, {"rShldr", "lShldr"}};
  for (auto& pair : pairs) {
    const int r = find(pair[0]), l = find(pair[1]);
    if (r < 0 || l < 0) continue;
    Eigen::Vector3f left = joint_position(pose, l) - joint_position(pose, r);
    left.y() = 0;
    if (left.norm() > 1e-3f) return left.normalized();
  }
  return Eigen::Vector3f::UnitX();
}

void mirror_pose(const JointProfile& profile, KeyPose& pose) {
  const Eigen::Vector3f n = body_left(profile, pose);
  const Eigen::Vector3f root = joint_position(pose, 0);
  const std::vector<int> partner = mirror_partners(profile);
  KeyPose out = pose;
  for (int j = 0; j < profile.joint_count(); ++j) {
    const Eigen::Vector3f p = joint_position(pose, j);
    set_joint_position(out, partner[j], p - 2.0f * (p - root).dot(n) * n);
  }
  pose = out;
}

float max_bone_length_change_cm(const JointProfile& profile, const KeyPose& pose, const KeyPose& reference) {
  float worst = 0;
  for (int j = 1; j < profile.joint_count(); ++j) {
    const int p = profile.parents[j];
    if (p < 0) continue;
    const float a = (joint_position(pose, j) - joint_position(pose, p)).norm();
    const float b = (joint_position(reference, j) - joint_position(reference, p)).norm();
    worst = std::max(worst, std::abs(a - b));
  }
  return worst;
}

}  // namespace inbetween::studio
