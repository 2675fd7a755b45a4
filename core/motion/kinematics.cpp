// Forward kinematics (see kinematics.hpp): channel order composed by in-place elementary
// rotations; `frame_channels` is a whole row of Clip::channels, read at Joint::first_channel.
// Not for: reading files, joint selection or features.
#include "core/motion/kinematics.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <vector>

namespace inbetween {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr int kStackJoints = 128;  // forward_kinematics_frame allocates only above this

// Global transform of one joint: x_global = rotation * x_joint + translation (cm).
struct Pose {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
};

// m = m * R_axis(angle_deg), axis 0 = X, 1 = Y, 2 = Z (right-handed, column vectors).
// R_axis only mixes two columns (i, k) of m: with (i, k) = (Y, Z) for X, (Z, X) for Y, (X, Y)
// for Z, m * R has column i = c*m_i + s*m_k and column k = c*m_k - s*m_i.
inline void right_multiply_axis(Eigen::Matrix3d& m, int axis, double angle_deg) {
  const double a = angle_deg * kRadPerDeg;
  const double c = std::cos(a);
  const double s = std::sin(a);
  const int i = (axis + 1) % 3;
  const int k = (axis + 2) % 3;
  const Eigen::Vector3d mi = m.col(i);
  const Eigen::Vector3d mk = m.col(k);
  m.col(i) = c * mi + s * mk;
  m.col(k) = c * mk - s * mi;
}

// Rotation channels right-multiply `m` in channel order; position channels replace the matching
// axis of `t` (which starts as the joint's OFFSET): a joint's position channels are its local
// translation, not an addition to OFFSET (how Blender, MotionBuilder and LAFAN1 read them; files
// with 6 channels on every joint, or a root OFFSET equal to frame 0's root position, depend on
// it). An axis without a position channel keeps OFFSET's value. Joints the reader marked
// position_channels_add (channels 0 in every frame, skeleton.hpp) add them to OFFSET instead.
inline void apply_channels(const Joint& j, const double* frame_channels, Eigen::Matrix3d& m,
                           Eigen::Vector3d& t) {
  const double* v = frame_channels + j.first_channel;
  for (size_t c = 0; c < j.channels.size(); ++c) {
    switch (j.channels[c]) {
      case Channel::Xposition:
        t.x() = j.position_channels_add ? t.x() + v[c] : v[c];
        break;
      case Channel::Yposition:
        t.y() = j.position_channels_add ? t.y() + v[c] : v[c];
        break;
      case Channel::Zposition:
        t.z() = j.position_channels_add ? t.z() + v[c] : v[c];
        break;
      case Channel::Xrotation:
        right_multiply_axis(m, 0, v[c]);
        break;
      case Channel::Yrotation:
        right_multiply_axis(m, 1, v[c]);
        break;
      case Channel::Zrotation:
        right_multiply_axis(m, 2, v[c]);
        break;
    }
  }
}

// One frame. poses: (joints) scratch, out_positions: (3 * joints) cm.
void pose_frame(const Skeleton& s, const double* frame_channels, Pose* poses,
                float* out_positions) {
  const size_t n = s.joints.size();
  for (size_t i = 0; i < n; ++i) {
    const Joint& j = s.joints[i];
    assert(j.parent < static_cast<int>(i));
    Pose& g = poses[i];
    Eigen::Vector3d local_translation = j.offset_cm;
    if (j.parent < 0) {
      g.rotation.setIdentity();
      apply_channels(j, frame_channels, g.rotation, local_translation);
      g.translation = local_translation;
    } else {
      const Pose& parent = poses[static_cast<size_t>(j.parent)];
      g.rotation = parent.rotation;
      apply_channels(j, frame_channels, g.rotation, local_translation);
      g.translation = parent.translation + parent.rotation * local_translation;
    }
    out_positions[3 * i + 0] = static_cast<float>(g.translation.x());
    out_positions[3 * i + 1] = static_cast<float>(g.translation.y());
    out_positions[3 * i + 2] = static_cast<float>(g.translation.z());
  }
}

}  // namespace

Eigen::Matrix3d joint_rotation(const Joint& j, const double* frame_channels) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d unused = Eigen::Vector3d::Zero();
  apply_channels(j, frame_channels, r, unused);
  return r;
}

Eigen::Vector3d joint_translation(const Joint& j, const double* frame_channels) {
  Eigen::Vector3d t = j.offset_cm;
  Eigen::Matrix3d unused = Eigen::Matrix3d::Identity();
  apply_channels(j, frame_channels, unused, t);
  return t;
}

JointPositions forward_kinematics(const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  assert(clip.channels.cols() == s.channel_count());
  const Eigen::Index frames = clip.channels.rows();
  const Eigen::Index joints = static_cast<Eigen::Index>(s.joints.size());
  JointPositions positions(frames, 3 * joints);
  std::vector<Pose> poses(s.joints.size());  // one scratch for all frames
  for (Eigen::Index f = 0; f < frames; ++f)
    pose_frame(s, clip.channels.row(f).data(), poses.data(), positions.row(f).data());
  return positions;
}

void forward_kinematics_frame(const Skeleton& s, const double* frame_channels,
                              float* out_positions) {
  if (s.joints.size() <= static_cast<size_t>(kStackJoints)) {
    std::array<Pose, kStackJoints> poses;
    pose_frame(s, frame_channels, poses.data(), out_positions);
  } else {
    std::vector<Pose> poses(s.joints.size());
    pose_frame(s, frame_channels, poses.data(), out_positions);
  }
}

}  // namespace inbetween
