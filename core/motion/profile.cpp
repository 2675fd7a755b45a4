// Joint profiles: the CMU acLSTM 22-joint body profile, profiles declared by joint names,
// and mapping a profile onto a skeleton by name (see profile.hpp).
#include "core/motion/profile.hpp"

#include <unordered_map>

namespace inbetween {

// Why these 22 (paper §5: J = 22, 66 coordinates): the standard.bvh skeleton has 21 body joints
// with channels (no fingers, thumbs or eyes) and two toe-tip End Sites. We keep the toe tips
// (rFoot_end, lFoot_end): they carry the foot orientation that contacts and kicks depend on.
// We drop `abdomen`: the root's rotation channels are zero in these files, so abdomen sits at a
// fixed offset from the hip and lies on the hip–chest segment; it adds no information. The
// buttocks stay because they are the roots of the leg chains (pelvis width for drawing).
// Order is parent-before-child: spine, right arm, left arm, right leg, left leg.
JointProfile cmu_aclstm_22_names() {
  JointProfile p;
  p.name = "cmu-aclstm-22";
  p.joint_names = {"hip",      "chest",    "neck",     "head",      "rCollar",   "rShldr",
                   "rForeArm", "rHand",    "lCollar",  "lShldr",    "lForeArm",  "lHand",
                   "rButtock", "rThigh",   "rShin",    "rFoot",     "rFoot_end", "lButtock",
                   "lThigh",   "lShin",    "lFoot",    "lFoot_end"};
  p.parents = {-1, 0, 1, 2, 1, 4, 5, 6, 1, 8, 9, 10, 0, 12, 13, 14, 15, 0, 17, 18, 19, 20};
  p.rest_offsets_cm.setZero(p.joint_count(), 3);
  return p;
}

namespace {

// Rest-pose global positions (all channels zero) of every skeleton joint, (joints, 3) cm.
Eigen::Matrix<double, Eigen::Dynamic, 3> rest_positions(const Skeleton& s) {
  Eigen::Matrix<double, Eigen::Dynamic, 3> g(s.joints.size(), 3);
  for (size_t i = 0; i < s.joints.size(); ++i) {
    const Joint& j = s.joints[i];
    Eigen::RowVector3d parent = j.parent >= 0 ? Eigen::RowVector3d(g.row(j.parent)) : Eigen::RowVector3d::Zero();
    g.row(i) = parent + j.offset_cm.transpose();
  }
  return g;
}

// Nearest ancestor of skeleton joint `j` that is in `listed` (skeleton index -> profile index).
int nearest_listed_ancestor(const Skeleton& s, int j, const std::unordered_map<int, int>& listed) {
  for (int a = s.joints[j].parent; a >= 0; a = s.joints[a].parent) {
    auto it = listed.find(a);
    if (it != listed.end()) return it->second;
  }
  return -1;
}

}  // namespace

Result<JointProfile> profile_from_skeleton(const Skeleton& s, const std::vector<std::string>& joint_names,
                                           const std::string& profile_name) {
  if (joint_names.empty()) return Error{"profile " + profile_name + ": no joints listed"};
  JointProfile p;
  p.name = profile_name;
  p.joint_names = joint_names;
  std::unordered_map<int, int> listed;  // skeleton index -> profile index
  std::string missing;
  std::vector<int> skel_index;
  for (size_t k = 0; k < joint_names.size(); ++k) {
    int j = s.find(joint_names[k]);
    if (j < 0) {
      missing += (missing.empty() ? "" : ", ") + joint_names[k];
      continue;
    }
    if (listed.count(j)) return Error{"profile " + profile_name + ": joint " + joint_names[k] + " listed twice"};
    listed[j] = static_cast<int>(k);
    skel_index.push_back(j);
  }
  if (!missing.empty()) return Error{"profile " + profile_name + ": skeleton has no joint named " + missing};
  const auto rest = rest_positions(s);
  p.parents.resize(joint_names.size());
  p.rest_offsets_cm.setZero(joint_names.size(), 3);
  for (size_t k = 0; k < joint_names.size(); ++k) {
    int parent = nearest_listed_ancestor(s, skel_index[k], listed);
    if (k == 0 && parent != -1)
      return Error{"profile " + profile_name + ": first joint " + joint_names[0] + " must be the root of the others"};
    if (k > 0 && parent < 0)
      return Error{"profile " + profile_name + ": joint " + joint_names[k] + " is not below " + joint_names[0]};
    if (parent >= static_cast<int>(k))
      return Error{"profile " + profile_name + ": joint " + joint_names[k] + " is listed before its parent " +
                   joint_names[parent]};
    p.parents[k] = parent;
    if (parent >= 0)
      p.rest_offsets_cm.row(k) = (rest.row(skel_index[k]) - rest.row(skel_index[parent])).cast<float>();
  }
  return p;
}

Result<ProfileMapping> map_profile(const Skeleton& s, const JointProfile& p, const std::string& source) {
  ProfileMapping m;
  std::unordered_map<int, int> listed;
  std::string problems;
  for (int k = 0; k < p.joint_count(); ++k) {
    int j = s.find(p.joint_names[k]);
    if (j < 0) {
      problems += (problems.empty() ? "" : "; ") + ("no joint " + p.joint_names[k]);
      continue;
    }
    listed[j] = k;
    m.skeleton_joint.push_back(j);
  }
  if (problems.empty()) {
    for (int k = 0; k < p.joint_count(); ++k) {
      int parent = nearest_listed_ancestor(s, m.skeleton_joint[k], listed);
      if (parent != p.parents[k]) {
        std::string want = p.parents[k] >= 0 ? p.joint_names[p.parents[k]] : "(root)";
        std::string got = parent >= 0 ? p.joint_names[parent] : "(root)";
        problems += (problems.empty() ? "" : "; ") + p.joint_names[k] + " hangs from " + got + ", profile says " + want;
      }
    }
  }
  if (!problems.empty())
    return Error{"skeleton of " + source + " does not fit profile " + p.name + ": " + problems};
  return m;
}

JointPositions with_profile_bone_lengths(const JointProfile& p, const JointPositions& m) {
  JointPositions out = m;
  if (m.cols() != p.feature_dim()) return out;
  for (Eigen::Index r = 1; r + 1 < m.rows(); ++r)
    for (int k = 1; k < p.joint_count(); ++k) {
      const int parent = p.parents[k];
      const float rest = p.rest_offsets_cm.row(k).norm();
      const Eigen::RowVector3f d = m.block<1, 3>(r, 3 * k) - m.block<1, 3>(r, 3 * parent);
      out.block<1, 3>(r, 3 * k) = out.block<1, 3>(r, 3 * parent) + (rest > 0 && d.norm() > 0 ? Eigen::RowVector3f(rest * d.normalized()) : d);
    }
  return out;
}

JointPositions select_joints(const JointPositions& all, const ProfileMapping& m) {
  const int J = static_cast<int>(m.skeleton_joint.size());
  JointPositions out(all.rows(), 3 * J);
  for (int k = 0; k < J; ++k) out.middleCols(3 * k, 3) = all.middleCols(3 * m.skeleton_joint[k], 3);
  return out;
}

}  // namespace inbetween
