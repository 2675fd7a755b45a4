// Limb proportions of a rig mapping (see rig_plausibility.hpp).
#include "core/motion/rig_plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/motion/kinematics.hpp"
#include "core/motion/rig_names.hpp"
#include "core/motion/rig_space.hpp"
#include "core/motion/sides.hpp"

namespace inbetween {
namespace {

// The bone that ends at a profile joint of this base word.
const char* bone_name(const std::string& base) {
  if (base == "forearm") return "upper arm";
  if (base == "hand") return "forearm";
  if (base == "shin") return "thigh";
  if (base == "foot") return "shin";
  return nullptr;
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f %%", 100 * fraction);
  return text;
}

}  // namespace

std::vector<LimbBone> limb_bones(const Clip& clip, const JointProfile& p, const RigMapping& m) {
  std::vector<LimbBone> out;
  if (clip.frame_count() == 0) return out;
  JointPositions frame0(1, 3 * static_cast<Eigen::Index>(clip.skeleton.joints.size()));
  forward_kinematics_frame(clip.skeleton, clip.channels.row(0).data(), frame0.data());
  auto at = [&](int j) { return Eigen::Vector3f(frame0.block<1, 3>(0, 3 * j).transpose()); };
  for (int k = 0; k < p.joint_count(); ++k) {
    const JointWords w = joint_words(p.joint_names[k]);
    const char* name = bone_name(w.base);
    const int parent = p.parents[k];
    if (!name || w.side == Side::kNone || parent < 0) continue;
    const int j = m.skeleton_joint[k], jp = m.skeleton_joint[parent];
    if (j < 0 || jp < 0) continue;
    out.push_back({k, parent, std::string(side_name(w.side)) + " " + name, static_cast<double>((at(j) - at(jp)).norm())});
  }
  return out;
}

void check_limb_proportions(const Clip& clip, const JointProfile& p, RigMapping& m) {
  const Skeleton& s = clip.skeleton;
  const std::vector<LimbBone> bones = limb_bones(clip, p, m);
  auto named = [&](const LimbBone& b) {
    return b.what + " " + p.joint_names[b.parent] + " → " + p.joint_names[b.k] + " (" +
           s.joints[m.skeleton_joint[b.parent]].name + " → " + s.joints[m.skeleton_joint[b.k]].name + ")";
  };
  const double height = chain_height(s, p, m);
  if (height > 0)
    for (const LimbBone& b : bones) {
      const double f = b.length / height;
      const std::string text = named(b) + " is " + percent(f) + " of the body height, " + percent(kLimbWarnMin) + "–" +
                               percent(kLimbWarnMax) + " expected";
      if (f < kLimbRefuseMin || f > kLimbRefuseMax) m.problems.push_back("implausible mapping: " + text);
      else if (f < kLimbWarnMin || f > kLimbWarnMax) m.warnings.push_back(text);
    }
  const std::vector<int> partner = side_partners(p).partner;
  for (const LimbBone& b : bones) {
    if (joint_words(p.joint_names[b.k]).side != Side::kLeft) continue;
    const auto other = std::find_if(bones.begin(), bones.end(), [&](const LimbBone& o) { return o.k == partner[b.k]; });
    if (other == bones.end() || other->k == b.k) continue;
    const double longer = std::max(b.length, other->length), shorter = std::min(b.length, other->length);
    const double ratio = shorter > 0 ? longer / shorter : INFINITY;
    char times[32];
    std::snprintf(times, sizeof times, "%.2f×", ratio);
    const LimbBone& long_one = b.length >= other->length ? b : *other;
    const LimbBone& short_one = b.length >= other->length ? *other : b;
    const std::string text = "the " + named(long_one) + " is " + times + " as long as the " + named(short_one);
    if (ratio > kSidesRefuseRatio) m.problems.push_back("implausible mapping: " + text);
    else if (ratio > kSidesWarnRatio) m.warnings.push_back(text);
  }
}

}  // namespace inbetween
