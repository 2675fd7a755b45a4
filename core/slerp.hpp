// SLERP, the DCC baseline: what Maya or Blender do between two keys of a rig — position channels
// lerped, every joint's local rotation slerped the short way — on a BVH clip, and the same on a
// positions-only profile skeleton. docs/metrics.md defines it. Not for: INTER or HERMITE on
// positions (inter.hpp, hermite.hpp), fitting generated positions (motion/retarget.hpp).
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI

#include "core/motion/kinematics.hpp"
#include "core/motion/profile.hpp"
#include "core/motion/skeleton.hpp"
#include "core/result.hpp"

namespace inbetween {

// Channel rows of clip frames first … last (0-based, inclusive): (n, clip.channels.cols()),
// n = last − first + 1, cm and degrees as in the clip. Row 0 is clip row `first` and row n − 1
// clip row `last`, bit for bit. Row i between them, with u = i / (n − 1):
//   - every position channel: (1 − u)·a + u·b of the two keys' values (so the root's and every
//     joint's local translation is lerped, whether its channels replace or add to OFFSET);
//   - a joint with three rotation channels (on three axes, as parse_bvh reads them):
//     R = slerp(q_a, q_b, u), q_a, q_b the keys' local rotations (joint_rotation) as unit
//     quaternions, q_b negated when q_a·q_b < 0 (the short way: X 100° → −100° turns +160°
//     through 180°), written back as the joint's own Euler angles in its own channel order; of
//     the Euler solutions (each angle ± k·360°, and at gimbal lock every split of the sum the
//     lock leaves free) the one nearest row i − 1's angles (row 0: key a's) plus one row's share
//     of the keys' angle change taken the short way, so the channels run without jumps, through
//     a 90° middle angle too (0° → 350° about Z runs 0, −2.5, −5, −7.5 over five rows, and the
//     last key keeps its 350);
//   - one rotation channel: a + u·Δ with Δ = b − a wrapped to [−180°, 180°) (the slerp about a
//     fixed axis); two rotation channels: each angle so, a per-angle lerp, since a slerped
//     rotation has in general no two-angle form.
// Errors name the clip and the bad index when first < 0, last ≥ frames or last ≤ first.
Result<ChannelMatrix> slerp_channels(const Clip& clip, int first, int last);

// Global positions (forward_kinematics) of slerp_channels' rows: (n, 3 × skeleton joints), file
// units and axes, End Sites included. Same errors.
Result<JointPositions> slerp_positions(const Clip& clip, int first, int last);

// The same on a profile skeleton posed by positions only (the studio's keys have no rotations).
// first, last: the keys (3J, cm, profile order); frames ≥ 2 (asserted). Each key's global joint
// rotations come from profile_global_rotations (core/data/field_metrics.hpp: shortest arc from
// the rest bone for one child, Kabsch over the child bones for several, a leaf its parent's),
// local rotations L_k = G_parent(k)⁻¹ G_k; row i, u = i / (frames − 1), slerps every L_k the short
// way, lerps the root's position and runs forward kinematics with the profile's rest offsets:
//   G_k = G_parent(k) L_k,   p_k = p_parent(k) + G_parent(k) · rest_offset_k.
// Then each key's residual (key − that rigid pose: bone lengths other than the rest offsets, the
// Kabsch residual below joints with several children) is added back, faded linearly from its
// key, so rows 0 and frames − 1 are `first` and `last` bit for bit and the rows between are the
// rigid slerped skeleton plus at most the keys' residuals. For keys that are rigid poses of the
// profile the residuals are below kSlerpProfileKeyTol_cm. Twist about a one-child bone is not
// seen in positions and is not interpolated.
inline constexpr double kSlerpProfileKeyTol_cm = 1e-3;  // float positions of a ~200 cm skeleton
JointPositions slerp_profile_positions(const JointProfile& p, const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                       const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames);

}  // namespace inbetween
