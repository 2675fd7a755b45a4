// Retargeting (see retarget.hpp): profile positions from a clip's rig and BVH channels from
// generated profile positions.
#include "core/motion/retarget.hpp"

#include "core/motion/bvh.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <numbers>

namespace inbetween {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr float kMinBoneCm = 1e-4f;     // a generated bone shorter than this has no direction
constexpr double kEulerCheck = 1e-6;    // an Euler candidate must rebuild the rotation this well
// Kabsch needs two independent directions: below this ratio of the second to the first singular
// value of the direction correlation, the targets fix no twist (see best_rotation).
constexpr double kDegenerateTwist = 0.1;

// Global rest positions of the profile (J, 3) cm.
Eigen::MatrixX3f rest_positions(const JointProfile& p) {
  Eigen::MatrixX3f g(p.joint_count(), 3);
  for (int k = 0; k < p.joint_count(); ++k)
    g.row(k) = (p.parents[k] >= 0 ? Eigen::RowVector3f(g.row(p.parents[k])) : Eigen::RowVector3f::Zero()) +
               p.rest_offsets_cm.row(k);
  return g;
}

Eigen::Vector3f point(const JointPositions& m, Eigen::Index row, int joint) {
  return m.block<1, 3>(row, 3 * joint).transpose();
}

// The rotation Q minimizing Σ w_i |Q a_i − b_i|² over unit directions (Kabsch); one pair gives
// the smallest rotation from a to b.
Eigen::Matrix3d best_rotation(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                              const std::vector<double>& weight) {
  if (from.size() == 1) return Eigen::Quaterniond::FromTwoVectors(from[0], to[0]).toRotationMatrix();
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < from.size(); ++i) H += weight[i] * from[i].normalized() * to[i].normalized().transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.singularValues()[1] < kDegenerateTwist * svd.singularValues()[0]) {
    // The directions are (nearly) parallel (PyMO's two collars start where the head bone does,
    // all pointing up): they fix no turn about their common axis, and Kabsch would pick one at
    // random (a 180° flip). Take the smallest swing of their weighted mean instead, which keeps
    // the interpolated twist.
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < from.size(); ++i) a += weight[i] * from[i].normalized(), b += weight[i] * to[i].normalized();
    return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
  }
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixV() * D * svd.matrixU().transpose();
}

}  // namespace

Result<Retarget> make_retarget(const Clip& clip, const JointProfile& profile, const RigMapping& mapping,
                               const RigSpace& space) {
  if (!mapping.usable()) return Error{mapping_error(mapping, profile, clip.source)};
  if (!(space.height > 0)) return Error{clip.source + ": the skeleton has no height along its bones"};
  Retarget r;
  r.profile = profile;
  r.mapping = mapping;
  r.space = space;
  r.scale = static_cast<float>(chain_height(profile) / space.height);
  r.axes = to_y_up(space.up);
  constexpr float kSameSize = 1e-4f;  // relative height difference of the same skeleton
  r.own_rig = mapping.by_name() && space.up.axis == 1 && space.up.sign > 0 && std::abs(r.scale - 1) < kSameSize;
  if (r.own_rig) r.scale = 1;
  return r;
}

JointPositions to_model(const Retarget& r, const JointPositions& clip_positions) {
  const JointProfile& p = r.profile;
  const int J = p.joint_count();
  const Eigen::MatrixX3f rest = rest_positions(p);
  JointPositions out(clip_positions.rows(), 3 * J);
  // No frames, nothing to move (and Eigen's middleCols() of a matrix without rows would offset a
  // null data pointer, which clang's UBSan reports).
  if (clip_positions.rows() == 0) return out;
  if (r.own_rig) {
    for (int k = 0; k < J; ++k) out.middleCols(3 * k, 3) = clip_positions.middleCols(3 * r.mapping.skeleton_joint[k], 3);
    return out;
  }
  std::vector<Eigen::Vector3f> x(J);
  std::vector<bool> from_neighbours(J);
  for (Eigen::Index f = 0; f < clip_positions.rows(); ++f) {
    for (int k = 0; k < J; ++k)
      if (const int j = r.mapping.skeleton_joint[k]; j >= 0) x[k] = r.scale * (r.axes * point(clip_positions, f, j));
    // Virtual joints, and mapped ones that sit on their parent (a zero OFFSET: CMU cgspeed's
    // LHipJoint, LeftShoulder), whose bone has no direction, are placed from their neighbours:
    // their child's position minus the model's rest offset child → joint, turned as the parent
    // turns from the rest pose (the best-fitting rotation of the parent's bones to its nearest
    // placed descendants) and then by the smallest swing that lays the rest parent → child bone
    // onto the clip's. The parent's turn keeps the placement the same whichever way the body
    // faces; the swing keeps the joint beside the clip's own parent → child line.
    for (int k = 0; k < J; ++k) {
      const int parent = p.parents[k];
      from_neighbours[k] = parent >= 0 && (r.mapping.skeleton_joint[k] < 0 || (x[k] - x[parent]).norm() < kMinBoneCm);
    }
    for (int k = 0; k < J; ++k) {
      if (!from_neighbours[k]) continue;
      const int parent = p.parents[k];
      int child = -1;
      for (int c = 0; c < J; ++c)
        if (p.parents[c] == k && r.mapping.skeleton_joint[c] >= 0) child = c;
      if (child < 0) continue;  // a mapped leaf on its parent: its bone takes the rest offset below
      std::vector<Eigen::Vector3d> rest_dirs, clip_dirs;
      std::vector<double> weights;
      std::vector<int> below = {parent};
      for (size_t i = 0; i < below.size(); ++i)
        for (int c = 0; c < J; ++c) {
          if (p.parents[c] != below[i]) continue;
          if (from_neighbours[c]) {
            below.push_back(c);  // no direction of its own: look through it to its children
            continue;
          }
          const Eigen::Vector3f rest_dir = (rest.row(c) - rest.row(parent)).transpose(), clip_dir = x[c] - x[parent];
          if (rest_dir.norm() < kMinBoneCm || clip_dir.norm() < kMinBoneCm) continue;
          rest_dirs.push_back(rest_dir.cast<double>());
          clip_dirs.push_back(clip_dir.cast<double>());
          weights.push_back(rest_dir.norm());
        }
      Eigen::Matrix3f turn = Eigen::Matrix3f::Identity();
      if (rest_dirs.size() >= 2) turn = best_rotation(rest_dirs, clip_dirs, weights).cast<float>();
      const Eigen::Vector3f rest_bone = turn * (rest.row(child) - rest.row(parent)).transpose();
      const Eigen::Vector3f bone = x[child] - x[parent];
      const Eigen::Matrix3f swing = Eigen::Quaternionf::FromTwoVectors(rest_bone, bone).toRotationMatrix() * turn;
      x[k] = x[child] - swing * (rest.row(child) - rest.row(k)).transpose();
    }
    // The model's bone lengths along the clip's directions, root first.
    Eigen::Vector3f* placed = reinterpret_cast<Eigen::Vector3f*>(out.row(f).data());
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
    for (int k = 0; k < J; ++k) {
      if (p.parents[k] < 0) {
        placed[k] = x[k];
        continue;
      }
      const Eigen::Vector3f d = x[k] - x[p.parents[k]];
      const Eigen::Vector3f rest_offset = p.rest_offsets_cm.row(k).transpose();
      placed[k] = placed[p.parents[k]] + (d.norm() > kMinBoneCm ? Eigen::Vector3f(rest_offset.norm() * d.normalized()) : rest_offset);
    }
  }
  return out;
}

JointPositions from_model(const Retarget& r, const JointPositions& model_positions) {
  JointPositions out(model_positions.rows(), model_positions.cols());
  const Eigen::Matrix3f back = r.axes.transpose() / r.scale;
  for (Eigen::Index f = 0; f < model_positions.rows(); ++f)
    for (int k = 0; k < r.profile.joint_count(); ++k)
      out.block<1, 3>(f, 3 * k) = (back * point(model_positions, f, k)).transpose();
  return out;
}

namespace {

// Per skeleton joint: how its channels are read and written.
struct JointChannels {
  std::array<int, 3> rotation_axis{};  // axes of the rotation channels, in channel order
  std::array<int, 3> rotation_col{};   // their columns in a channel row
  int rotations = 0;
  std::array<int, 3> position_col{-1, -1, -1};  // column of X/Y/Zposition, -1 when absent
};

JointChannels channels_of(const Joint& j) {
  JointChannels c;
  for (size_t i = 0; i < j.channels.size(); ++i) {
    const int col = j.first_channel + static_cast<int>(i);
    switch (j.channels[i]) {
      case Channel::Xposition: c.position_col[0] = col; break;
      case Channel::Yposition: c.position_col[1] = col; break;
      case Channel::Zposition: c.position_col[2] = col; break;
      case Channel::Xrotation:
      case Channel::Yrotation:
      case Channel::Zrotation:
        if (c.rotations < 3) {
          c.rotation_axis[c.rotations] = static_cast<int>(j.channels[i]) - static_cast<int>(Channel::Xrotation);
          c.rotation_col[c.rotations] = col;
        }
        ++c.rotations;
        break;
    }
  }
  return c;
}


}  // namespace

ChannelMatrix fit_channels(const Clip& clip, const Retarget& r, int start, int end, const JointPositions& targets) {
  const Skeleton& s = clip.skeleton;
  const JointProfile& p = r.profile;
  const int n = end - start + 1, joints = static_cast<int>(s.joints.size()), J = p.joint_count();
  assert(n >= 2 && targets.rows() == n && targets.cols() == 3 * J);
  ChannelMatrix out(n, clip.channels.cols());
  out.row(0) = clip.channels.row(start);
  out.row(n - 1) = clip.channels.row(end);
  if (n == 2) return out;

  std::vector<JointChannels> ch(joints);
  std::vector<Eigen::Quaterniond> q0(joints), q1(joints);
  std::vector<Eigen::Vector3d> t0(joints), t1(joints);
  const double* a = clip.channels.row(start).data();
  const double* b = clip.channels.row(end).data();
  for (int j = 0; j < joints; ++j) {
    ch[j] = channels_of(s.joints[j]);
    q0[j] = Eigen::Quaterniond(joint_rotation(s.joints[j], a));
    q1[j] = Eigen::Quaterniond(joint_rotation(s.joints[j], b));
    if (q0[j].dot(q1[j]) < 0) q1[j].coeffs() *= -1;  // the short way round
    t0[j] = joint_translation(s.joints[j], a);
    t1[j] = joint_translation(s.joints[j], b);
  }
  // Targets of each mapped joint: its profile joint's nearest mapped descendants (through virtual
  // joints), as (profile joint, skeleton joint, path of skeleton joints below the mapped joint).
  std::vector<int> profile_of(joints, -1);
  for (int k = 0; k < J; ++k)
    if (r.mapping.skeleton_joint[k] >= 0) profile_of[r.mapping.skeleton_joint[k]] = k;
  struct Target {
    int k, joint;
    std::vector<int> path;  // skeleton joints from below the mapped joint down to `joint`
  };
  std::vector<std::vector<Target>> targets_of(joints);
  for (int k = 0; k < J; ++k) {
    const int j = r.mapping.skeleton_joint[k];
    if (j < 0) continue;
    std::vector<int> below = {k};
    for (size_t i = 0; i < below.size(); ++i)
      for (int c = 0; c < J; ++c) {
        if (p.parents[c] != below[i]) continue;
        if (r.mapping.skeleton_joint[c] < 0) {
          below.push_back(c);  // virtual: look through it
          continue;
        }
        Target t{c, r.mapping.skeleton_joint[c], {}};
        for (int x = t.joint; x != j && x >= 0; x = s.joints[x].parent) t.path.insert(t.path.begin(), x);
        targets_of[j].push_back(std::move(t));
      }
  }
  const int hip = J > 0 ? r.mapping.skeleton_joint[0] : -1;  // J = 0: no targets, slerp only
  int carrier = hip;  // the joint whose position channels move the hip
  while (carrier >= 0 && ch[carrier].position_col[0] < 0 && ch[carrier].position_col[1] < 0 && ch[carrier].position_col[2] < 0)
    carrier = s.joints[carrier].parent;

  std::vector<Eigen::Matrix3d> R(joints), G(joints);
  std::vector<Eigen::Vector3d> T(joints), P(joints);
  auto pose = [&](int j) {  // G, P of j from its parent's and its own R, T
    const int par = s.joints[j].parent;
    G[j] = par < 0 ? R[j] : G[par] * R[j];
    P[j] = par < 0 ? T[j] : P[par] + G[par] * T[j];
  };
  for (int row = 1; row < n - 1; ++row) {
    const double u = static_cast<double>(row) / (n - 1);
    const double* lerp_from = a;
    for (int j = 0; j < joints; ++j) {
      R[j] = q0[j].slerp(u, q1[j]).toRotationMatrix();
      T[j] = (1 - u) * t0[j] + u * t1[j];
    }
    // The hip onto its target: joints above the hip are never turned by the fit, so the hip's
    // position depends on the carrier's translation only through the carrier's parent frame.
    if (carrier >= 0) {
      for (int j = 0; j <= hip; ++j) pose(j);
      const Eigen::Vector3d want = point(targets, row, 0).cast<double>();
      const int par = s.joints[carrier].parent;
      const Eigen::Matrix3d frame = par < 0 ? Eigen::Matrix3d::Identity() : G[par];
      T[carrier] += frame.transpose() * (want - P[hip]);
    }
    for (int j = 0; j < joints; ++j) {
      pose(j);
      if (targets_of[j].empty() || ch[j].rotations != 3) continue;
      const int k = profile_of[j];
      std::vector<Eigen::Vector3d> from, to;
      std::vector<double> weight;
      for (const Target& t : targets_of[j]) {
        Eigen::Vector3d rel = T[t.path.back()];  // t.joint in j's frame
        for (int i = static_cast<int>(t.path.size()) - 2; i >= 0; --i) rel = T[t.path[i]] + R[t.path[i]] * rel;
        const Eigen::Vector3d want = (point(targets, row, t.k) - point(targets, row, k)).cast<double>();
        if (rel.norm() < kMinBoneCm || want.norm() < kMinBoneCm) continue;
        from.push_back(G[j] * rel);
        to.push_back(want);
        weight.push_back(rel.norm());
      }
      if (from.empty()) continue;
      const Eigen::Matrix3d Q = best_rotation(from, to, weight);
      const int par = s.joints[j].parent;
      const Eigen::Matrix3d parent_frame = par < 0 ? Eigen::Matrix3d::Identity() : G[par];
      G[j] = Q * G[j];
      R[j] = parent_frame.transpose() * G[j];
    }
    // Back to channel values.
    double* o = out.row(row).data();
    for (int c = 0; c < out.cols(); ++c) o[c] = (1 - u) * lerp_from[c] + u * b[c];
    for (int j = 0; j < joints; ++j) {
      const JointChannels& c = ch[j];
      for (int axis = 0; axis < 3; ++axis)
        if (c.position_col[axis] >= 0)
          o[c.position_col[axis]] = T[j][axis] - (s.joints[j].position_channels_add ? s.joints[j].offset_cm[axis] : 0.0);
      if (c.rotations != 3) continue;  // 1 or 2 rotation channels: their lerped angles stay
      const Eigen::Vector3d ref(o[c.rotation_col[0]], o[c.rotation_col[1]], o[c.rotation_col[2]]);
      const Eigen::Vector3d deg = euler_nearest_degrees(R[j], c.rotation_axis, ref);
      for (int i = 0; i < 3; ++i) o[c.rotation_col[i]] = deg[i];
    }
  }
  return out;
}

Eigen::Vector3d euler_nearest_degrees(const Eigen::Matrix3d& R, const std::array<int, 3>& axis, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d e = R.eulerAngles(axis[0], axis[1], axis[2]);
  const double pi = std::numbers::pi;
  const std::array<Eigen::Vector3d, 3> candidates = {e, Eigen::Vector3d(e[0] + pi, pi - e[1], e[2] + pi),
                                                     Eigen::Vector3d(e[0] + pi, -pi - e[1], e[2] + pi)};
  auto rebuild = [&](const Eigen::Vector3d& a) {
    return (Eigen::AngleAxisd(a[0], Eigen::Vector3d::Unit(axis[0])) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::Unit(axis[1])) *
            Eigen::AngleAxisd(a[2], Eigen::Vector3d::Unit(axis[2])))
        .toRotationMatrix();
  };
  Eigen::Vector3d best = e * kDegPerRad;
  double best_dist = 1e300;
  auto consider = [&](const Eigen::Vector3d& deg_in) {
    if ((rebuild(deg_in / kDegPerRad) - R).cwiseAbs().maxCoeff() > kEulerCheck) return;
    Eigen::Vector3d deg = deg_in;
    for (int i = 0; i < 3; ++i) deg[i] += 360.0 * std::round((reference[i] - deg[i]) / 360.0);
    const double dist = (deg - reference).squaredNorm();
    if (dist < best_dist) best_dist = dist, best = deg;
  };
  for (const Eigen::Vector3d& c : candidates) consider(c * kDegPerRad);
  // Gimbal lock (middle angle ±90°): the middle rotation turns axis 2 onto σ·axis 0, so R depends
  // on a0 + σ·a2 only and every split of that sum is a solution. Take the split nearest the
  // reference (move both angles by half the difference), so curves do not jump between frames.
  const double sigma = (Eigen::AngleAxisd(e[1], Eigen::Vector3d::Unit(axis[1])) * Eigen::Vector3d::Unit(axis[2]))
                           .dot(Eigen::Vector3d::Unit(axis[0]));
  if (std::abs(sigma) > 1 - 1e-9) {
    const double s = sigma > 0 ? 1.0 : -1.0;
    const double sum = (e[0] + s * e[2]) * kDegPerRad;
    double d = sum - (reference[0] + s * reference[2]);
    d -= 360.0 * std::round(d / 360.0);
    consider(Eigen::Vector3d(reference[0] + d / 2, e[1] * kDegPerRad, reference[2] + s * d / 2));
  }
  return best;
}

double mean_target_distance(const Retarget& r, const JointPositions& positions, const JointPositions& targets) {
  double sum = 0;
  long count = 0;
  for (Eigen::Index f = 0; f < positions.rows(); ++f)
    for (int k = 0; k < r.profile.joint_count(); ++k)
      if (const int j = r.mapping.skeleton_joint[k]; j >= 0) {
        sum += (point(positions, f, j) - point(targets, f, k)).norm();
        ++count;
      }
  return count ? sum / count : 0;
}

}  // namespace inbetween
