// Retargeting between a clip's own rig and the model's: positions of the clip's skeleton (file
// units and axes) → the model's profile (cm, Y up, the model's bone lengths), and generated
// profile positions → BVH channel values on the clip's own skeleton (the clip's bone lengths
// along the generated directions). docs/retargeting.md describes each step and its error.
// Not for: finding the mapping (rig_mapping.hpp) or units (rig_space.hpp).
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI

#include <array>
#include <filesystem>

#include "core/motion/motion_clip.hpp"
#include "core/motion/kinematics.hpp"
#include "core/motion/profile.hpp"
#include "core/result.hpp"
#include "core/motion/rig_mapping.hpp"
#include "core/motion/rig_space.hpp"
#include "core/motion/skeleton.hpp"

namespace inbetween {

struct Retarget {
  JointProfile profile;  // the model's, rest offsets in cm
  RigMapping mapping;    // usable()
  RigSpace space;
  float scale = 1;                                    // model cm per file unit: profile height / clip height
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();  // file axes → Y up
  // The model's own rig (every joint by name, Y up, the profile's size): to_model only selects
  // the profile's joints, so the model sees exactly what it was trained on (its profile bones
  // through unmapped joints, hip → abdomen → chest, are not rigid there).
  bool own_rig = false;
};

// Errors when the mapping is not usable (the message names what is missing) or the clip's height
// along its bones is 0.
Result<Retarget> make_retarget(const Clip& clip, const JointProfile& profile, const RigMapping& mapping,
                               const RigSpace& space);

// (frames, 3 × clip joints) file positions → (frames, 3J) model positions: axes turned to Y up,
// scaled by `scale`, virtual joints and mapped joints that sit on their parent (a zero OFFSET)
// placed (the model's rest offset from the mapped child, swung with the parent→child bone), then
// every bone set to the model's length along its direction,
// from the root down (the root keeps its scaled position). The model's own rig: the profile's
// joints, unchanged.
JointPositions to_model(const Retarget& r, const JointPositions& clip_positions);

// (frames, 3J) model positions → the same points in file units and axes (no change of lengths).
JointPositions from_model(const Retarget& r, const JointPositions& model_positions);

// Channel values for clip frames start … end (n = end − start + 1 rows, (n, channels)) whose
// mapped joints follow `targets` ((n, 3J) file units and axes, profile order): rows 0 and n − 1
// are the clip's key rows bit for bit; between them every joint starts from its local rotation
// slerped between the keys (translations lerped), then, from the root down, each mapped joint
// turns so the bones to its nearest mapped descendants point along the generated directions
// (one descendant: the smallest swing, so the twist stays the interpolated one; several: the
// weighted best-fitting rotation, Kabsch, or the swing of their mean when they are nearly
// parallel and fix no twist), and the joint that carries the hip's translation puts
// the hip on its target. Joints outside the profile (fingers, eyes) keep the interpolated local
// rotations. Angles are unwrapped to the interpolated ones (no 360° jumps). A Retarget with an
// empty profile (J = 0, targets (n, 0)) gives the slerped rotations alone.
ChannelMatrix fit_channels(const Clip& clip, const Retarget& r, int start, int end, const JointPositions& targets);

// Euler angles (degrees) of rotation R in a joint's channel order (axis: the three rotation axes,
// R = R_axis0 R_axis1 R_axis2), the solution nearest `reference` (degrees): each candidate that
// rebuilds R, each angle moved by the multiple of 360° nearest the reference; at gimbal lock
// (middle angle ±90°, only a0 ± a2 fixed) the split nearest the reference. Shared by the
// retargeting fit (reference: the lerped channels) and SLERP (reference: the previous frame).
Eigen::Vector3d euler_nearest_degrees(const Eigen::Matrix3d& R, const std::array<int, 3>& axis,
                                      const Eigen::Vector3d& reference);

// Mean distance (file units) between the mapped joints of `positions` ((n, 3 × clip joints)) and
// `targets` ((n, 3J)), over frames and mapped joints.
double mean_target_distance(const Retarget& r, const JointPositions& positions, const JointPositions& targets);

}  // namespace inbetween
