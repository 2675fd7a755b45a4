// The clip's own skeleton in the panes (see rig_view.hpp).
#include "app/studio/view/rig_view.hpp"

#include <algorithm>
#include <cmath>

namespace inbetween::studio {

namespace {

// (n, C) rows at f evenly spaced times from row 0 to row n − 1, linear between rows.
JointPositions rows_at(const JointPositions& p, int f) {
  const Eigen::Index n = p.rows();
  if (n == f || n < 2) return p;
  JointPositions out(f, p.cols());
  for (int k = 0; k < f; ++k) {
    const double t = static_cast<double>(k) * (n - 1) / (f - 1);
    const Eigen::Index a = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::floor(t)), n - 1);
    const Eigen::Index b = std::min<Eigen::Index>(a + 1, n - 1);
    const float w = static_cast<float>(t - a);
    out.row(k) = (1 - w) * p.row(a) + w * p.row(b);
  }
  return out;
}

}  // namespace

RigView rig_view(const RigClip& rig, const ClipTransition& t, int frames) {
  RigView v;
  v.parents = drawn_parents(rig.clip.skeleton, rig.positions, rig.space.unit.cm);
  auto shown = [&](const JointPositions& p) { return rows_at(display_positions(rig, p), std::max(frames, 2)); };
  v.truth = shown(t.truth);
  v.transition.inter = shown(t.inter);
  v.transition.hermite = shown(t.hermite);
  if (t.slerp.rows() > 0) v.transition.slerp = shown(t.slerp);
  // Without the model (a rig it cannot use) ARTN and ARTN+ stay empty; the caller says why.
  if (t.has_model) {
    v.transition.artn = shown(t.artn);
    v.transition.artn_plus = shown(t.artn_plus);
  }
  v.transition.index = t.index;
  v.first = v.truth.row(0);
  v.last = v.truth.row(v.truth.rows() - 1);
  return v;
}

int rig_joint_of(const RigClip& rig, int profile_joint) {
  if (profile_joint < 0 || profile_joint >= static_cast<int>(rig.mapping.skeleton_joint.size())) return -1;
  return rig.mapping.skeleton_joint[profile_joint];
}

}  // namespace inbetween::studio
