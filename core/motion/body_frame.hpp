// The body's own frame for the generalizing recipe: the heading of a pose (turned to face +Z
// before generation, so a model never sees a heading) and left/right mirroring (a training
// augmentation). Global positions in cm, Y up, as everywhere in core. Not for: kinematics.
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <vector>

#include "core/motion/kinematics.hpp"
#include "core/motion/profile.hpp"

namespace inbetween {

// A turn about the vertical (Y) axis through the origin: (x, z) → (c·x − s·z, s·x + c·z).
struct VerticalTurn {
  float c = 1, s = 0;  // cos, sin of the angle
  VerticalTurn inverse() const { return {c, -s}; }
  Eigen::Vector3f apply(const Eigen::Vector3f& v) const { return {c * v.x() - s * v.z(), v.y(), s * v.x() + c * v.z()}; }
};

// Rows of (frames, 3J) positions (or one (3J) pose, or a velocity with J = 1) turned.
JointPositions turn(const JointPositions& p, const VerticalTurn& r);

// Profile joints that span the body from right to left (sides.hpp body_across_pairs: thighs and
// upper arms, else buttocks and collars). Empty pairs when the profile has none of them.
struct AcrossPairs {
  std::vector<std::pair<int, int>> right_left;  // (right joint, left joint) indices
};
AcrossPairs across_pairs(const JointProfile& p);

// The turn that makes `pose` (3J, global cm) face +Z: its across vector (Σ left − right over
// the pairs, on the floor plane) is turned onto +X, and so the facing (across × up) onto +Z.
// Identity when the across vector is shorter than kMinAcrossCm.
inline constexpr float kMinAcrossCm = 1e-3f;
VerticalTurn facing_turn(const Eigen::Ref<const Eigen::RowVectorXf>& pose, const AcrossPairs& pairs);

// mirror[j] = the joint whose left/right name is j's swapped ("rHand" ↔ "lHand", "RightArm" ↔
// "LeftArm"; sides.hpp side_partners); joints without a side map to themselves. Errors name a
// joint whose partner is missing.
Result<std::vector<int>> mirror_map(const JointProfile& p);

// Left/right mirror of positions (frames, 3J): x → −x (reflection through the YZ plane) and
// every joint's columns swapped with its partner's. Mirroring twice gives the input back.
JointPositions mirror_positions(const JointPositions& p, const std::vector<int>& mirror);

}  // namespace inbetween
