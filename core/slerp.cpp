// SLERP, the DCC baseline (see slerp.hpp): channels of a BVH clip between two keys, and the
// positions-only variant on a profile skeleton. Rotations in double.
#include "core/slerp.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/data/field_metrics.hpp"
#include "core/motion/retarget.hpp"

namespace inbetween {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Keys closer than this in cos(half angle) (about 1.4e-6 rad apart) are lerped and renormalized:
// sin θ of so small an angle has no digits left to divide by.
constexpr double kSlerpNearlySame = 1e-12;

// The short-way slerp of unit quaternions: a (a⁻¹ b)^u, as the sine weights of a and b
// (Shoemake 1985), with b negated first when a·b < 0 (q and −q are the same rotation, and the
// nearer one is the arc of at most 180°).
Eigen::Quaterniond slerp_short(const Eigen::Quaterniond& a, Eigen::Quaterniond b, double u) {
  double d = a.dot(b);
  if (d < 0) {
    b.coeffs() = -b.coeffs();
    d = -d;
  }
  Eigen::Quaterniond q;
  if (d > 1 - kSlerpNearlySame) {
    q.coeffs() = (1 - u) * a.coeffs() + u * b.coeffs();
    return q.normalized();
  }
  const double theta = std::acos(d);  // half the rotation angle between the keys
  const double s = std::sin(theta);
  q.coeffs() = (std::sin((1 - u) * theta) / s) * a.coeffs() + (std::sin(u * theta) / s) * b.coeffs();
  return q;
}

// The rotation channels of one joint, in channel order.
struct RotationChannels {
  std::array<int, 3> axis{};  // 0 = X, 1 = Y, 2 = Z
  std::array<int, 3> col{};   // column in a channel row
  int count = 0;
  bool distinct_axes() const { return count == 3 && axis[0] != axis[1] && axis[1] != axis[2] && axis[0] != axis[2]; }
};

RotationChannels rotation_channels(const Joint& j) {
  RotationChannels r;
  for (size_t i = 0; i < j.channels.size(); ++i) {
    const int axis = static_cast<int>(j.channels[i]) - static_cast<int>(Channel::Xrotation);
    if (axis < 0 || r.count == 3) continue;  // a position channel (parse_bvh allows ≤ 3 rotations)
    r.axis[r.count] = axis;
    r.col[r.count] = j.first_channel + static_cast<int>(i);
    ++r.count;
  }
  return r;
}

// Δ = to − from wrapped to [−180°, 180°): the short way round about one axis.
double short_delta_deg(double from, double to) {
  const double d = to - from;
  return d - 360.0 * std::floor((d + 180.0) / 360.0);
}


}  // namespace

Result<ChannelMatrix> slerp_channels(const Clip& clip, int first, int last) {
  const int frames = clip.frame_count();
  if (first < 0 || first >= frames)
    return Error{clip.source + ": first key frame " + std::to_string(first) + " is outside the clip's frames 0.." +
                 std::to_string(frames - 1)};
  if (last < 0 || last >= frames)
    return Error{clip.source + ": last key frame " + std::to_string(last) + " is outside the clip's frames 0.." +
                 std::to_string(frames - 1)};
  if (last <= first)
    return Error{clip.source + ": last key frame " + std::to_string(last) + " is not after the first key frame " +
                 std::to_string(first)};
  const Skeleton& s = clip.skeleton;
  assert(clip.channels.cols() == s.channel_count());
  const int n = last - first + 1;
  ChannelMatrix out(n, clip.channels.cols());
  out.row(0) = clip.channels.row(first);
  out.row(n - 1) = clip.channels.row(last);
  const double* a = clip.channels.row(first).data();
  const double* b = clip.channels.row(last).data();

  const size_t joints = s.joints.size();
  std::vector<RotationChannels> rc(joints);
  std::vector<Eigen::Quaterniond> qa(joints), qb(joints);
  for (size_t j = 0; j < joints; ++j) {
    rc[j] = rotation_channels(s.joints[j]);
    qa[j] = Eigen::Quaterniond(joint_rotation(s.joints[j], a));
    qb[j] = Eigen::Quaterniond(joint_rotation(s.joints[j], b));
  }
  for (int row = 1; row < n - 1; ++row) {
    const double u = static_cast<double>(row) / static_cast<double>(n - 1);
    double* o = out.row(row).data();
    const double* previous = out.row(row - 1).data();
    // Position channels (and, until overwritten below, rotation channels) lerped.
    for (Eigen::Index c = 0; c < out.cols(); ++c) o[c] = (1 - u) * a[c] + u * b[c];
    for (size_t j = 0; j < joints; ++j) {
      const RotationChannels& r = rc[j];
      if (r.distinct_axes()) {
        const Eigen::Matrix3d R = slerp_short(qa[j], qb[j], u).toRotationMatrix();
        // Row i − 1's angles moved on by one row of the keys' lerp: the nearest solution to it
        // follows the keys' own angles where the rotation leaves a choice (gimbal lock).
        Eigen::Vector3d reference;
        for (int i = 0; i < 3; ++i) reference[i] = previous[r.col[i]] + short_delta_deg(a[r.col[i]], b[r.col[i]]) / (n - 1);
        const Eigen::Vector3d deg = euler_nearest_degrees(R, r.axis, reference);
        for (int i = 0; i < 3; ++i) o[r.col[i]] = deg[i];
      } else {
        for (int i = 0; i < r.count; ++i) o[r.col[i]] = a[r.col[i]] + u * short_delta_deg(a[r.col[i]], b[r.col[i]]);
      }
    }
  }
  return out;
}

Result<JointPositions> slerp_positions(const Clip& clip, int first, int last) {
  Result<ChannelMatrix> channels = slerp_channels(clip, first, last);
  if (!channels) return channels.error();
  const Eigen::Index joints = static_cast<Eigen::Index>(clip.skeleton.joints.size());
  JointPositions positions(channels->rows(), 3 * joints);
  for (Eigen::Index row = 0; row < channels->rows(); ++row)
    forward_kinematics_frame(clip.skeleton, channels->row(row).data(), positions.row(row).data());
  return positions;
}

JointPositions slerp_profile_positions(const JointProfile& p, const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                       const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames) {
  const int J = p.joint_count();
  assert(frames >= 2 && first.size() == 3 * J && last.size() == 3 * J);
  const std::vector<Eigen::Quaterniond> ga = profile_global_rotations(p, first.data());
  const std::vector<Eigen::Quaterniond> gb = profile_global_rotations(p, last.data());
  std::vector<Eigen::Quaterniond> la(static_cast<size_t>(J)), lb(static_cast<size_t>(J));
  for (int k = 0; k < J; ++k) {
    const int parent = p.parents[k];
    la[k] = parent < 0 ? ga[k] : ga[parent].conjugate() * ga[k];
    lb[k] = parent < 0 ? gb[k] : gb[parent].conjugate() * gb[k];
  }
  JointPositions out(frames, 3 * J);
  std::vector<Eigen::Quaterniond> g(static_cast<size_t>(J));
  std::vector<Eigen::Vector3d> x(static_cast<size_t>(J));
  for (int row = 0; row < frames; ++row) {
    const double u = static_cast<double>(row) / static_cast<double>(frames - 1);
    for (int k = 0; k < J; ++k) {
      const int parent = p.parents[k];
      const Eigen::Quaterniond local = slerp_short(la[k], lb[k], u);
      if (parent < 0) {
        g[k] = local;
        const Eigen::Vector3d from = first.segment<3>(3 * k).transpose().cast<double>();
        const Eigen::Vector3d to = last.segment<3>(3 * k).transpose().cast<double>();
        x[k] = (1 - u) * from + u * to;
      } else {
        g[k] = g[parent] * local;
        x[k] = x[parent] + g[parent] * p.rest_offsets_cm.row(k).transpose().cast<double>();
      }
      out.block<1, 3>(row, 3 * k) = x[k].transpose().cast<float>();
    }
  }
  // Key residuals (bone lengths that differ from the rest offsets, the best-fit rotation of a joint
  // with several children, twist about one-child bones) faded out linearly from each key, so the
  // keys are the given poses bit for bit, as a DCC's curves pass through its keys.
  const Eigen::RowVectorXf r_first = first - out.row(0), r_last = last - out.row(frames - 1);
  for (int row = 1; row + 1 < frames; ++row) {
    const float u = static_cast<float>(row) / static_cast<float>(frames - 1);
    out.row(row) += (1 - u) * r_first + u * r_last;
  }
  out.row(0) = first;
  out.row(frames - 1) = last;
  return out;
}

}  // namespace inbetween
