// Pose editing as forward kinematics on global positions (see pose_edit.hpp).
#include "app/studio/state/pose_edit.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/motion/sides.hpp"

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

std::vector<int> mirror_partners(const JointProfile& profile) { return side_partners(profile).partner; }

Eigen::Vector3f body_left(const JointProfile& profile, const KeyPose& pose) {
  constexpr float kMinAcrossCm = 1e-3f;  // a shorter horizontal across vector has no direction
  Eigen::Vector3f left = Eigen::Vector3f::Zero();
  for (const auto& [r, l] : body_across_pairs(profile)) left += joint_position(pose, l) - joint_position(pose, r);
  left.y() = 0;
  return left.norm() > kMinAcrossCm ? Eigen::Vector3f(left.normalized()) : Eigen::Vector3f::UnitX();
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

int child_count(const JointProfile& profile, int joint) {
  return static_cast<int>(std::count(profile.parents.begin(), profile.parents.end(), joint));
}

Eigen::Quaternionf rotation_from_rest(const JointProfile& profile, const KeyPose& pose, int joint) {
  constexpr float kMinBoneCm = 1e-3f;  // shorter offsets carry no direction
  Eigen::Matrix3f h = Eigen::Matrix3f::Zero();  // Σ rest · posedᵀ over the children
  Eigen::Vector3f rest_sum = Eigen::Vector3f::Zero(), posed_sum = Eigen::Vector3f::Zero();
  int used = 0;
  for (int c = 0; c < profile.joint_count(); ++c) {
    if (profile.parents[c] != joint) continue;
    const Eigen::Vector3f r = profile.rest_offsets_cm.row(c).transpose();
    const Eigen::Vector3f d = joint_position(pose, c) - joint_position(pose, joint);
    if (r.norm() < kMinBoneCm || d.norm() < kMinBoneCm) continue;
    const Eigen::Vector3f rn = r.normalized(), dn = d.normalized();
    h += rn * dn.transpose();
    rest_sum += rn, posed_sum += dn;
    ++used;
  }
  if (used == 0) return Eigen::Quaternionf::Identity();
  Eigen::JacobiSVD<Eigen::Matrix3f> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3f sv = svd.singularValues();
  if (used == 1 || sv(1) < 1e-3f * sv(0)) {
    if (rest_sum.norm() < kMinBoneCm || posed_sum.norm() < kMinBoneCm) return Eigen::Quaternionf::Identity();
    return Eigen::Quaternionf::FromTwoVectors(rest_sum, posed_sum);
  }
  const Eigen::Matrix3f v = svd.matrixV(), u = svd.matrixU();
  Eigen::Matrix3f fix = Eigen::Matrix3f::Identity();
  fix(2, 2) = (v * u.transpose()).determinant() < 0 ? -1.0f : 1.0f;
  return Eigen::Quaternionf(Eigen::Matrix3f(v * fix * u.transpose())).normalized();
}

Eigen::Quaternionf local_rotation(const JointProfile& profile, const KeyPose& pose, int joint) {
  const int parent = profile.parents[joint];
  const Eigen::Quaternionf g = rotation_from_rest(profile, pose, joint);
  return parent < 0 ? g : (rotation_from_rest(profile, pose, parent).conjugate() * g).normalized();
}

Eigen::Vector3f euler_zxy_deg(const Eigen::Quaternionf& q) {
  // R = Rz·Rx·Ry gives R(2,1) = sin x, R(0,1) = −sin z cos x, R(1,1) = cos z cos x,
  // R(2,0) = −cos x sin y, R(2,2) = cos x cos y.
  const Eigen::Matrix3f r = q.normalized().toRotationMatrix();
  const float kDeg = 180.0f / 3.14159265f;
  const float x = std::asin(std::clamp(r(2, 1), -1.0f, 1.0f));
  float z = 0, y = 0;
  if (std::abs(r(2, 1)) < 0.9999f) {
    z = std::atan2(-r(0, 1), r(1, 1));
    y = std::atan2(-r(2, 0), r(2, 2));
  } else {
    // Gimbal lock (x = ±90°): only z ± y is defined; put it all in z.
    z = std::atan2(r(1, 0), r(0, 0));
  }
  return {z * kDeg, x * kDeg, y * kDeg};
}

Eigen::Quaternionf from_euler_zxy_deg(const Eigen::Vector3f& zxy) {
  const float kRad = 3.14159265f / 180.0f;
  return Eigen::Quaternionf(Eigen::AngleAxisf(zxy[0] * kRad, Eigen::Vector3f::UnitZ()) *
                            Eigen::AngleAxisf(zxy[1] * kRad, Eigen::Vector3f::UnitX()) *
                            Eigen::AngleAxisf(zxy[2] * kRad, Eigen::Vector3f::UnitY()));
}

void set_local_rotation(const JointProfile& profile, KeyPose& pose, int joint, const Eigen::Quaternionf& local) {
  const int parent = profile.parents[joint];
  const Eigen::Quaternionf parent_g = parent < 0 ? Eigen::Quaternionf::Identity() : rotation_from_rest(profile, pose, parent);
  const Eigen::Quaternionf now = rotation_from_rest(profile, pose, joint);
  rotate_subtree(profile, pose, joint, (parent_g * local * now.conjugate()).normalized());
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
